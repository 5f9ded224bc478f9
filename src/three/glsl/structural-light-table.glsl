// structuralLightTable — StructuralPhysicalMaterial with a structure looked up once per light
// (STRUCTURE_PER_LIGHT, STRUCTURE_OWN_LOBE or PHYSICAL_GRATING): every light's structure terms,
// computed once per pixel right after structuralSetup and before three.js's light loops, for
// each light three.js shades with RE_Direct (point, spot, directional, and sun lights with
// SC_SUN_LIGHTS), its direction from three.js's own get*LightInfo. The patched loops hand each
// light its terms (scLight) before RE_Direct. The same values as computed inside the loops.
// Why: the structure's per-pixel state (frame, eye texels, footprint) is then dead while
// three.js shades, which lowers register pressure (a Mali-G52 spills 10 registers for the
// physical-shading CD where it spilled 31: docs/shader-cost.md).
#if defined( STRUCTURE_PER_LIGHT ) || defined( STRUCTURE_OWN_LOBE ) || defined( PHYSICAL_GRATING )
#define SC_LIGHT_TABLE
#include "structural-light-terms.glsl"
ScLightTerms scLight; // the light RE_Direct is shading (set by the patched light loops)
#if NUM_POINT_LIGHTS > 0
ScLightTerms scPointLight[ NUM_POINT_LIGHTS ];
#endif
#if NUM_SPOT_LIGHTS > 0
ScLightTerms scSpotLight[ NUM_SPOT_LIGHTS ];
#endif
#ifdef SC_SUN_LIGHTS
#if NUM_SUN_LIGHTS > 0
ScLightTerms scSunLight[ NUM_SUN_LIGHTS ];
#endif
#endif
#if NUM_DIR_LIGHTS > 0
ScLightTerms scDirLight[ NUM_DIR_LIGHTS ];
#endif
// p = three.js's geometryPosition (view space), V = its geometryViewDir, alpha = its roughness²
void structuralLightTable( vec3 p, vec3 V, float alpha ) {
	IncidentLight light;
#if NUM_POINT_LIGHTS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_POINT_LIGHTS; i ++ ) {
		getPointLightInfo( pointLights[ i ], p, light );
		scPointLight[ i ] = structuralLightTerms( light.direction, V, alpha );
	}
	#pragma unroll_loop_end
#endif
#if NUM_SPOT_LIGHTS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHTS; i ++ ) {
		getSpotLightInfo( spotLights[ i ], p, light );
		scSpotLight[ i ] = structuralLightTerms( light.direction, V, alpha );
	}
	#pragma unroll_loop_end
#endif
#ifdef SC_SUN_LIGHTS
#if NUM_SUN_LIGHTS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SUN_LIGHTS; i ++ ) {
		getSunLightInfo( sunLights[ i ], light );
		scSunLight[ i ] = structuralLightTerms( light.direction, V, alpha );
	}
	#pragma unroll_loop_end
#endif
#endif
#if NUM_DIR_LIGHTS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
		getDirectionalLightInfo( directionalLights[ i ], light );
		scDirLight[ i ] = structuralLightTerms( light.direction, V, alpha );
	}
	#pragma unroll_loop_end
#endif
}
#endif
