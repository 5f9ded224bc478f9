// uvTangent — the surface direction along which uv's u grows, from screen-space derivatives of
// the view-space position p and uv (Schüler's cotangent frame, as three.js's getTangentFrame
// for tangent-space normal maps without tangents). Not normalised; B from the v derivative.
vec3 uvTangent( vec3 p, vec3 N, vec2 uv, out vec3 B ) {
	vec3 q0 = dFdx( p ), q1 = dFdy( p );
	vec2 st0 = dFdx( uv ), st1 = dFdy( uv );
	vec3 q1perp = cross( q1, N ), q0perp = cross( N, q0 );
	B = q1perp * st0.y + q0perp * st1.y;
	return q1perp * st0.x + q0perp * st1.x;
}
