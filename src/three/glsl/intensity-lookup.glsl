// intensityLookup — the single-slit highlight sin²x/x², x = π u (paper eq. 12), from the
// intensity texture over |u| ∈ [0, uMax]; beyond uMax the side lobes are < 1/(π uMax)²: 0.
// INTENSITY_FORMULA (the texture is the core's own, unchanged: core intensityFormula): the same
// function evaluated instead of read (no fetch, no bilinear error); 1 − x²/6 for sin x / x
// below x = 10⁻³, where the quotient loses digits (the core's singleSlitIntensity does the same).
#ifdef USE_INTENSITY
float intensityLookup( float u ) {
	float a = abs( u );
	if ( a > uIntensityMeta.x ) return 0.0;
#ifdef INTENSITY_FORMULA
	float x = 3.14159265358979 * a;
	float sincX = x < 1e-3 ? 1.0 - x * x / 6.0 : sin( x ) / x;
	return sincX * sincX;
#else
	float n = uIntensityMeta.y;
	return texture( uIntensity, vec2( ( a / uIntensityMeta.x * ( n - 1.0 ) + 0.5 ) / n, 0.5 ) ).r;
#endif
}
#endif
