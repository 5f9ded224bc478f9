// reflectanceLookup — R(|Δ|, v) from the reflectance texture (paper §3.2, Fig. 7): the linear
// sRGB colour of the structure at OPD Δ (nm). v is the row: with the paper's equal waves the
// bound texture holds only the material's rows (one per component, the material crops them),
// v = k + 1 for component k (whole number: the centre of the row, never interpolated); with
// PHYSICAL_AMPLITUDES v = cosθi ∈ [0, 1] (rows interpolated). The material validates at set
// time that Δ stays within the texture's Δmax, so the clamp below only guards rounding.
// FILTER_OPD (anti-aliasing): the mean of R over the pixel's Δ footprint w (nm) from the
// prefiltered texture (core buildPrefilteredReflectanceTexture) at level footprintLevel(w, w₁),
// w₁ = firstFootprintNm the component's narrowest filtered width. Paper rows are stacked
// row-major (row (v − 1) · levels + level): the GPU's bilinear filter blends the two nearest
// levels, one fetch. Physical rows (cosθi) add a third continuous axis and are stacked
// level-major (row level · rows + r): with PREFILTERED_3D the levels are read as a 3D texture
// (Δ, cosθi row, level) and the GPU's trilinear filter blends all three in one fetch; without it
// (a renderer whose 3D textures are too small, or a shader that measured faster so) two fetches,
// one per level, each blending two cosθi rows, mixed here. With FOOTPRINT_LEVEL_ATLAS those two
// fetches read the packed atlas (core footprint-level-atlas.ts), where a wide level has fewer Δ
// samples over the same range: each level's Δ coordinate is its own (footprintLevelAtlasPlacement).
// Approximation (labelled): between levels the linear blend of the neighbouring widths' means.
#include "table-sample.glsl"
#ifndef SPECTRAL_REFERENCE
#include "footprint-level.glsl"
#include "footprint-level-atlas.glsl"
vec3 reflectanceLookup( float opdNm, float v, float firstFootprintNm, float footprintNm ) {
	float n = uReflectanceMeta.y;
	// u = |Δ| / Δmax through the uniform 1 / Δmax (no division per lookup); x = the texel centre
	float u = min( abs( opdNm ) * uReflectanceMeta.w, 1.0 );
	float x = u * ( ( n - 1.0 ) / n ) + 0.5 / n;
#ifdef FILTER_OPD
	float levels = uPrefilterMeta.x;
	float level = footprintLevel( footprintNm, firstFootprintNm, levels );
	float texelsY = uReflectanceMeta.z * levels;
#if defined( PHYSICAL_AMPLITUDES ) && defined( PREFILTERED_3D )
	float r = clamp( v, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 );
	return SC_TABLE_SAMPLE_3D( uReflectancePrefiltered3D, vec3( x, ( r + 0.5 ) / uReflectanceMeta.z, ( level + 0.5 ) / levels ) ).rgb;
#elif defined( PHYSICAL_AMPLITUDES ) && defined( FOOTPRINT_LEVEL_ATLAS )
	float r = clamp( v, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 );
	float l0 = min( floor( level ), levels - 2.0 );
	float atlasY = uReflectanceMeta.z * uPrefilterMeta.w;
	vec3 a0 = footprintLevelAtlasPlacement( l0, n ), a1 = footprintLevelAtlasPlacement( l0 + 1.0, n );
	vec3 c0 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( ( a0.x + u * ( a0.y - 1.0 ) + 0.5 ) / n, ( a0.z * uReflectanceMeta.z + r + 0.5 ) / atlasY ) ).rgb;
	vec3 c1 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( ( a1.x + u * ( a1.y - 1.0 ) + 0.5 ) / n, ( a1.z * uReflectanceMeta.z + r + 0.5 ) / atlasY ) ).rgb;
	return mix( c0, c1, level - l0 );
#elif defined( PHYSICAL_AMPLITUDES )
	float r = clamp( v, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 );
	float l0 = min( floor( level ), levels - 2.0 );
	vec3 c0 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( l0 * uReflectanceMeta.z + r + 0.5 ) / texelsY ) ).rgb;
	vec3 c1 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( ( l0 + 1.0 ) * uReflectanceMeta.z + r + 0.5 ) / texelsY ) ).rgb;
	return mix( c0, c1, level - l0 );
#else
	return SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( ( v - 1.0 ) * levels + level + 0.5 ) / texelsY ) ).rgb;
#endif
#else
#ifdef PHYSICAL_AMPLITUDES
	float y = ( clamp( v, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 ) + 0.5 ) / uReflectanceMeta.z;
#else
	float y = ( v - 0.5 ) / uReflectanceMeta.z;
#endif
	return SC_TABLE_SAMPLE( uReflectance, vec2( x, y ) ).rgb;
#endif
}
#endif
