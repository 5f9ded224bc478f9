// displayGamut — removes negative linear-sRGB components (thin films and gratings make colours
// outside the sRGB gamut) by mixing toward the colour's own luminance grey, as the core's
// linearSRGBToGamut does (an approximation: hue kept, saturation lost). Values above 1 are
// left to the renderer's tone mapping. Off under UNCLIPPED_OUTPUT (the tests read raw floats).
vec3 displayGamut( vec3 c ) {
#ifdef UNCLIPPED_OUTPUT
	return c;
#else
	float y = max( 0.0, dot( c, vec3( 0.2126729, 0.7151522, 0.072175 ) ) );
	float m = min( c.r, min( c.g, c.b ) );
	float t = m < 0.0 ? ( y > 0.0 ? min( 1.0, - m / ( y - m ) ) : 1.0 ) : 0.0;
	return max( mix( c, vec3( y ), t ), 0.0 );
#endif
}
