// structural-pbr-state.glsl — per-pixel state of the physical-shading path, set once by
// structuralSetup before three.js's light loops and read by every light (global variables of the
// fragment stage): the shading frame (N, and the structure direction T, B; zero for an
// isotropic structure), the eye's packed texels, the global value, the Δ footprint, the
// mirror direction's Δ and the structure's reflectance there (and the bare base's: Δ = 0), the blend weight and
// the tint of the direct lights.
vec3 scN, scT, scB;
vec4 scE0, scE1;
float scG;
vec2 scFootprint;
vec4 scMirrorOpd;
vec3 scMirrorF, scBareF;
float scStrength;
vec3 scTintDirect;
