// reflectanceLookup — R(|Δ|, v) from the reflectance texture (paper §3.2, Fig. 7): the linear
// sRGB colour of the structure at OPD Δ (nm). v is the row: with the paper's equal waves the
// bound texture holds only the material's rows (one per component, the material crops them),
// v = k + 1 for component k (whole number: the centre of the row, never interpolated) and
// waves = that component's m; with PHYSICAL_AMPLITUDES v = cosθi ∈ [0, 1] (rows interpolated),
// waves unused. The material validates at set time that Δ stays within the
// texture's Δmax, so the clamp below only guards rounding.
// FILTER_OPD (anti-aliasing): with the pixel's Δ footprint w above a threshold, the box mean
// (I(|Δ| + w/2) − I(|Δ| − w/2)) / w from the running integral; below it the plain lookup.
// Threshold (our choice): 2 texels (the integral is linear between texels, a narrower box adds
// nothing) and, for m equal waves, λmin / (8 m) = 47.5 nm / m — an eighth of the narrowest
// feature of R(Δ) (its peaks are ~λ/m wide), below which a box changes the colour by ≪ 1 ΔE
// but would cost a second fetch (the paper's 6144-texel table has 0.8 nm texels).
#ifndef SPECTRAL_REFERENCE
#include "reflectance-integral.glsl"
vec3 reflectanceLookup( float opdNm, float v, float waves, float footprintNm ) {
	float n = uReflectanceMeta.y;
#ifdef PHYSICAL_AMPLITUDES
	float y = ( clamp( v, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 ) + 0.5 ) / uReflectanceMeta.z;
#else
	float y = ( v - 0.5 ) / uReflectanceMeta.z;
#endif
	float a = abs( opdNm );
#ifdef FILTER_OPD
#ifdef PHYSICAL_AMPLITUDES
	float minFootprint = 2.0 * uReflectanceMeta.x / ( n - 1.0 );
#else
	float minFootprint = max( 2.0 * uReflectanceMeta.x / ( n - 1.0 ), 47.5 / waves );
#endif
	if ( footprintNm > minFootprint ) {
		return ( reflectanceIntegral( a + 0.5 * footprintNm, y ) - reflectanceIntegral( a - 0.5 * footprintNm, y ) ) / footprintNm;
	}
#endif
	float x = clamp( a / uReflectanceMeta.x, 0.0, 1.0 );
	return texture( uReflectance, vec2( ( x * ( n - 1.0 ) + 0.5 ) / n, y ) ).rgb;
}
#endif
