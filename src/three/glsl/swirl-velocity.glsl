// swirlVelocity — the divergence-free swirl field of the living film (core film-drainage.ts) at
// unit direction p, rad/s: u = p × ∇_s ψ, ψ = Σ_k a_k exp(−|p − c_k|² / σ²), from the vortices
// uVortex[k] = (centre c_k, strength a_k) and width uVortexSigma (declared by the includer).
vec3 swirlVelocity( vec3 p ) {
	vec3 u = vec3( 0.0 );
	for ( int k = 0; k < LIVING_FILM_VORTICES; k ++ ) {
		vec3 d = p - uVortex[ k ].xyz;
		float s2 = uVortexSigma * uVortexSigma;
		vec3 grad = - 2.0 * d / s2 * uVortex[ k ].w * exp( - dot( d, d ) / s2 );
		grad -= dot( grad, p ) * p; // tangential part
		u += cross( p, grad );
	}
	return u;
}
