// physical-grating-uniforms.glsl — the uniforms of a physically based grating (PHYSICAL_GRATING,
// src/three/physical-grating.ts; tables: core textures/grating-order-texture.ts). U, the grating
// vector across the grooves, is the bitangent or the tangent (uGratingAxis).
uniform sampler2D uGratingOrders;  // T_m(λ*, w, sinθi), m = 1…3: rows ((m − 1)·17 + sin sample)·13 + width sample
uniform sampler2D uGratingZero;    // row 0: Z(sinθi) = ∫ η₀ w̄ dλ, row 1: Z_s (the grooves' diffuse part); 17 samples over sinθi ∈ [−1, 1]
uniform sampler2D uGratingBands;   // B_{m,b}(sinθi): rows (m − 1)·3 + band, 17 sinθi samples
uniform vec3 uGratingBandNm;       // the wavelength each band's environment direction is taken at, nm
uniform vec4 uGratingOrdersMeta;   // (λ* min nm, λ* max nm, log10 of the narrowest width, log10 step)
uniform float uGratingPitchNm;     // Λ, nm
uniform float uGratingAxis;       // 1: U = the bitangent (a disc: the grooves along the tangent), 0: U = the tangent
uniform float uGratingRoughness;   // StructuralColorMaterial's roughness (α = roughness²); the physical material uses its own
#if defined( USE_ENVMAP ) && defined( ENVMAP_TYPE_PMREM )
uniform samplerCube uGratingEnvMap; // StructuralPhysicalMaterial: three.js's PMREM as a float32 copy of its whole mip chain (mirror-environment.ts floatEnvironment), or the PMREM itself before the copy is made
#endif
