// footprintLevel — the level of the prefiltered reflectance texture a Δ footprint w (nm) reads
// (core prefilterLevel): ℓ = 1 + 2 L(w / w₁), w₁ = firstFootprintNm, clamped to [0, levels − 1].
// L is the piecewise-linear log₂ (core piecewiseLog2): a float's bits read as an integer are
// 2²³ (exponent + 127 + mantissa), so L(x) = bits / 2²³ − 127 with no transcendental (a true
// log₂ is a polynomial per lookup on a software rasteriser); the texture's widths follow L.
#ifndef FOOTPRINT_LEVEL
#define FOOTPRINT_LEVEL
float footprintLevel( float footprintNm, float firstFootprintNm, float levels ) {
	float x = max( footprintNm / firstFootprintNm, 1e-6 );
	return clamp( 2.0 * float( floatBitsToInt( x ) ) / 8388608.0 - 253.0, 0.0, levels - 1.0 );
}
#endif
