// intensityLookup — the single-slit highlight sin²x/x², x = π u (paper eq. 12), from the
// intensity texture over |u| ∈ [0, uMax]; beyond uMax the side lobes are < 1/(π uMax)²: 0.
#ifdef USE_INTENSITY
float intensityLookup( float u ) {
	float a = abs( u );
	if ( a > uIntensityMeta.x ) return 0.0;
	float n = uIntensityMeta.y;
	return texture( uIntensity, vec2( ( a / uIntensityMeta.x * ( n - 1.0 ) + 0.5 ) / n, 0.5 ) ).r;
}
#endif
