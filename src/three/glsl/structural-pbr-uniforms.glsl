// structural-pbr-uniforms.glsl — the uniforms and varyings the physical-shading path
// (StructuralPhysicalMaterial) adds to three.js's MeshPhysicalMaterial shader, besides the
// structure's own (uniforms.glsl). STRUCTURE_DIR_UV: the direction U is derived from the uv
// derivatives, rotated by uStructureRotation (rad, counter-clockwise from the uv tangent) and
// optionally by a direction texture (RG = direction in tangent space, [0, 1] → [−1, 1], as
// KHR_materials_anisotropy stores it). STRUCTURE_DIR_CIRCULAR: U runs around a centre point
// (object space) about an axis (object space), a disc's tracks. Otherwise U is the geometry's
// tangent attribute. (uStructureRotation is declared with the structure's uniforms, uniforms.glsl.)
uniform float uStructureStrength; // blend of the structure's reflectance over three.js's Schlick F, [0, 1]
#ifdef USE_STRUCTURE_STRENGTH_MAP
uniform sampler2D uStructureStrengthMap; // R multiplies uStructureStrength (glTF iridescenceTexture)
#endif
#ifdef STRUCTURE_DIR_UV
#ifdef USE_STRUCTURE_DIRECTION_MAP
uniform sampler2D uStructureDirectionMap;
#endif
#endif
#include "structural-pbr-varyings.glsl"
