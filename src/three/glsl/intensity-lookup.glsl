// intensityLookup — the single-slit highlight sin²x/x², x = π u (paper eq. 12), from the
// intensity texture over |u| ∈ [0, uMax]; beyond uMax the side lobes are < 1/(π uMax)²: 0.
// INTENSITY_FORMULA (the texture is the core's own, unchanged: core intensityFormula): the same
// function evaluated instead of read (no fetch, no bilinear error), with x held at ≥ 10⁻³, where
// the quotient sin x / x would lose digits: below it sinc² is within x²/3 ≤ 3.4·10⁻⁷ of 1, so
// the held value is that close to exact (an approximation, labelled; the core's
// singleSlitIntensity takes 1 − x²/6 there).
#include "table-sample.glsl"
#ifdef USE_INTENSITY
float intensityLookup( float u ) {
	float a = abs( u );
	if ( a > uIntensityMeta.x ) return 0.0;
#ifdef INTENSITY_FORMULA
	float x = max( 3.14159265358979 * a, 1e-3 );
	float sincX = sin( x ) / x;
	return sincX * sincX;
#else
	float n = uIntensityMeta.y;
	return SC_TABLE_SAMPLE( uIntensity, vec2( ( a / uIntensityMeta.x * ( n - 1.0 ) + 0.5 ) / n, 0.5 ) ).r;
#endif
}
#endif
