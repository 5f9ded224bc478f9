// surfaceFrame — an orthonormal tangent frame from a normal and a (possibly missing) tangent.
// Meshes without a tangent attribute read (0, 0, 0, 1); an isotropic structure (a film) does not
// care which tangent it gets, so any perpendicular direction is used then. Returns T; B = N × T · w.
vec3 surfaceFrame( vec3 N, vec3 t ) {
	vec3 T = t - N * dot( N, t );
	if ( dot( T, T ) < 1e-8 ) T = abs( N.x ) < 0.9 ? cross( N, vec3( 1.0, 0.0, 0.0 ) ) : cross( N, vec3( 0.0, 1.0, 0.0 ) );
	return normalize( T );
}
