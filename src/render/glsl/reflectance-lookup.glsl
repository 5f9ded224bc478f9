// reflectanceLookup — R(|Δ|, m) from the reflectance texture (paper §3.2, Fig. 7): the linear
// sRGB colour of m equal waves with successive OPD Δ (nm), built under illuminant E.
// m is a whole number: sample the centre of row m (never interpolate between rows).
// Beyond opdMax the texture's last column is used (clamp; the default opdMax covers the scenes).
#ifndef SPECTRAL_REFERENCE
vec3 reflectanceLookup( float opdNm, float waves ) {
	float n = uReflectanceMeta.y;
	float x = clamp( abs( opdNm ) / uReflectanceMeta.x, 0.0, 1.0 );
	vec2 uv = vec2( ( x * ( n - 1.0 ) + 0.5 ) / n, ( waves - 0.5 ) / uReflectanceMeta.z );
	return texture( uReflectance, uv ).rgb;
}
#endif
