// cubeFaceDirection — the direction of texel (s, t) ∈ [0, 1]² of cube-map face `face` (0 … 5 =
// +X, −X, +Y, −Y, +Z, −Z), by the OpenGL ES 3.0 cube-map selection rule (§3.8.10, table 3.21),
// so that a samplerCube lookup in that direction reads the same texel. Not normalised.
vec3 cubeFaceDirection( float face, vec2 st ) {
	float sc = 2.0 * st.x - 1.0, tc = 2.0 * st.y - 1.0;
	if ( face < 0.5 ) return vec3( 1.0, - tc, - sc );
	if ( face < 1.5 ) return vec3( - 1.0, - tc, sc );
	if ( face < 2.5 ) return vec3( sc, 1.0, tc );
	if ( face < 3.5 ) return vec3( sc, - 1.0, - tc );
	if ( face < 4.5 ) return vec3( sc, - tc, 1.0 );
	return vec3( - sc, - tc, - 1.0 );
}
