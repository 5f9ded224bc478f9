// lightLobe — how much of a light reaches the eye, given nl = N·L > 0 (our choice; the paper
// multiplies the reflectance by the light colour and is silent on the angular lobe):
// uShininess = 0: N·L alone (gratings: their R(Δ) and sinc² already select the directions);
// uShininess = n > 0: normalised Blinn-Phong, (n + 8)/8 · (N·H)^n · N·L (a film is a mirror).
float lightLobe( vec3 N, vec3 L, vec3 E, float nl ) {
	if ( uShininess <= 0.0 ) return nl;
	vec3 H = normalize( L + E );
	return ( uShininess + 8.0 ) / 8.0 * pow( max( dot( N, H ), 0.0 ), uShininess ) * nl;
}
