// varyings.glsl — what the vertex stage passes to the fragment stage, declared once for both:
// the view-space position, normal and tangent (w: the bitangent's sign), the surface uv, and
// under PER_VERTEX_OPD the OPD of every light and of the mirror direction (paper §5: the OPD is
// interpolated, never the colour). Layout of an OPD: see structureOpdFromTexels.
varying vec3 vViewPosition;
varying vec3 vNormal;
varying vec4 vTangent;
varying vec2 vUv;
#ifdef PER_VERTEX_OPD
#if NUM_DIR_LIGHTS > 0
varying vec4 vOpdDir[ NUM_DIR_LIGHTS ];
#endif
#if NUM_POINT_LIGHTS > 0
varying vec4 vOpdPoint[ NUM_POINT_LIGHTS ];
#endif
varying vec4 vOpdEnv;
#endif
