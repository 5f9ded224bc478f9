// envRadiance — the environment seen along a view-space direction, from three.js's PMREM cube
// texture at its sharpest level (a film and a CD's aluminium are mirrors). PMREM cube maps are
// indexed by world directions, so the view-space direction is rotated back by the view matrix.
#ifdef USE_ENV
vec3 envRadiance( vec3 dirView ) {
	vec3 w = normalize( ( vec4( dirView, 0.0 ) * viewMatrix ).xyz );
	return textureLod( uEnvMap, w, 0.0 ).rgb;
}
#endif
