// reflectanceIntegral — I(Δ, row) = ∫_0^Δ R dΔ' from the running-integral texture
// (core reflectance-prefilter.ts), odd in Δ (R is even). y is the row's texture coordinate.
// Approximation (labelled): beyond the texture's Δmax the integral is held at its last value,
// so a footprint reaching past Δmax averages in zeros there; Δ itself is validated to fit.
#ifdef FILTER_OPD
vec3 reflectanceIntegral( float opdNm, float y ) {
	float n = uReflectanceMeta.y;
	float x = clamp( abs( opdNm ) / uReflectanceMeta.x, 0.0, 1.0 );
	vec3 i = texture( uReflectanceIntegral, vec2( ( x * ( n - 1.0 ) + 0.5 ) / n, y ) ).rgb;
	return opdNm < 0.0 ? - i : i;
}
#endif
