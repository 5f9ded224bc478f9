// lights.glsl — the subset of three.js's light uniforms this material reads.
// three.js uploads struct members by name, so declaring only the members used is enough;
// NUM_DIR_LIGHTS / NUM_POINT_LIGHTS are replaced by three.js with the scene's light counts.
// Directions and positions are in view space (three.js's convention for these uniforms).
#if NUM_DIR_LIGHTS > 0
struct DirectionalLight { vec3 direction; vec3 color; };
uniform DirectionalLight directionalLights[ NUM_DIR_LIGHTS ];
#endif
#if NUM_POINT_LIGHTS > 0
struct PointLight { vec3 position; vec3 color; float distance; float decay; };
uniform PointLight pointLights[ NUM_POINT_LIGHTS ];
#endif
