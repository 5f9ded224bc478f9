// componentTexels — the packed micro OPD tables (paper §3.1, Fig. 4) of every structure
// component, read for one direction D at (D·N ∈ [0, 1], D·U ∈ [−1, 1]) with U the component's
// axis. A packed texel is (in R, in couples, out R, out couples): the same fetch serves a
// direction as the light (in) and as the eye (out). Texel centres sit on the axis end points:
// uv = (x (n − 1) + 0.5) / n. t1 is 0 for a one-component structure.
void componentTexels( vec3 D, vec3 N, vec3 T, vec3 B, out vec4 t0, out vec4 t1 ) {
	float dn = clamp( dot( D, N ), 0.0, 1.0 );
	vec2 x0 = vec2( dn, clamp( dot( D, mix( T, B, uAxis0 ) ) * 0.5 + 0.5, 0.0, 1.0 ) );
	t0 = texture( uOpd0, ( x0 * ( uOpdInMeta0.zw - 1.0 ) + 0.5 ) / uOpdInMeta0.zw );
#if NUM_COMPONENTS > 1
	vec2 x1 = vec2( dn, clamp( dot( D, mix( T, B, uAxis1 ) ) * 0.5 + 0.5, 0.0, 1.0 ) );
	t1 = texture( uOpd1, ( x1 * ( uOpdInMeta1.zw - 1.0 ) + 0.5 ) / uOpdInMeta1.zw );
#else
	t1 = vec4( 0.0 );
#endif
}
