// uniforms.glsl — the material's own uniforms, shared by the vertex and fragment stages.
// Units: OPDs and scales in nm; table meta = (opdPerNmOffset, opdPerNmRange, width, height).
// ISOTROPIC_STRUCTURE: no component's tables depend on D·U (a film), so the mirror direction
// reflect(−E, N), which has the eye's D·N, reads the eye's own texels.
#ifndef OPD_FORMULA0
#define OPD_FORMULA0 0
#endif
#ifndef OPD_FORMULA1
#define OPD_FORMULA1 0
#endif
uniform sampler2D uOpd0;       // packed micro OPD tables: (in R, in couples, out R, out couples)
uniform vec2 uOpdFormula0;     // the tables' formula parameters (componentTexel; unused for formula 0 and 2)
uniform vec4 uOpdInMeta0;
uniform vec4 uOpdOutMeta0;
uniform float uScale0;        // film thickness for a global value 1, or grating pitch (nm)
uniform float uAxis0;         // 0: structure axis U = tangent, 1: U = bitangent
uniform float uWaves0;        // interfering waves m (whole number ≥ 1)
uniform float uGlobal0;       // 1: scale by the global texture, 0: not
#if NUM_COMPONENTS > 1
uniform sampler2D uOpd1;
uniform vec2 uOpdFormula1;
uniform vec4 uOpdInMeta1;
uniform vec4 uOpdOutMeta1;
uniform float uScale1;
uniform float uAxis1;
uniform float uWaves1;
uniform float uGlobal1;
#endif
#ifdef USE_GLOBAL_MAP
uniform sampler2D uGlobalMap; // R = normalised global value (e.g. thickness / thicknessMax)
#endif
#ifdef USE_INTENSITY
uniform sampler2D uIntensity; // sinc² over u = a (sinθi + sinθo) / λref ∈ [0, uIntensityMeta.x]
uniform vec4 uIntensityMeta;  // (uMax, samples, slit width a in nm, λref in nm)
uniform float uIntensityComponent; // which component's D·U the slit lies along (0 or 1)
#endif
#ifdef SPECTRAL_REFERENCE
uniform sampler2D uSpectralWeights; // SPECTRAL_SAMPLES × 1: (w_x, w_y, w_z, π / λ in 1/nm)
#else
uniform sampler2D uReflectance; // R(Δ, m) (paper amplitudes: only the components' rows m, in component order) or R(Δ, cosθi), linear sRGB under illuminant E
uniform vec4 uReflectanceMeta;  // (opdMax nm, opd samples, rows (m or cosθi), 1 / opdMax nm⁻¹)
uniform vec4 uPrefilterMeta;    // (footprint levels, first footprint of component 0 nm, of component 1 nm, row blocks of the physical 2D levels: one per level, or the atlas's shelves)
#ifdef FILTER_OPD
uniform sampler2D uReflectancePrefiltered; // R box-filtered along Δ (core buildPrefilteredReflectanceTexture): paper rows j at row j · levels + footprint level l, physical rows (cosθi) j at row l · rows + j, or with FOOTPRINT_LEVEL_ATLAS the packed atlas (core buildFootprintLevelAtlas)
#ifdef PREFILTERED_3D
uniform highp sampler3D uReflectancePrefiltered3D; // the same texels as a 3D texture (Δ, cosθi row j, footprint level l), physical rows
#endif
#endif
#endif
#ifdef TRANSMISSION_PASS
uniform float uEncodeTint;    // 1: the target holds sRGB-encoded values (the canvas), encode the factor
#endif
uniform vec3 uWhiteInv;       // 1 / linear-sRGB of a white reflector under E (lookup) or the light (spectral)
uniform vec3 uLightRatio;     // illuminantToLinearSRGB(light) / illuminantToLinearSRGB(E), per channel
uniform float uStrength;      // scale of the structural reflection (1 = the paper's normalised R)
uniform float uShininess;     // 0: lights weighted by N·L; n > 0: Blinn-Phong lobe (n + 8)/8 (N·H)^n N·L
uniform float uEnvMapIntensity;  // scale of the environment reflection
uniform float uOpacity;       // alpha of the surface (premultiplied blending)
#ifdef STRUCTURE_DIR_CIRCULAR
uniform vec3 uStructureCenter; // the structure's direction U runs around this point (object space)…
uniform vec3 uStructureAxis;   // …about this axis (object space, unit)
#endif
#ifdef STRUCTURE_DIR_UV
uniform float uStructureRotation; // U = the uv tangent rotated by this angle (rad, counter-clockwise)
#endif
#ifdef USE_ENV
uniform samplerCube uEnvMap;  // three.js PMREM cube texture (world directions)
#endif
