// physicalGratingEnvOrders — the environment seen through the diffraction orders ±1…±3: order m of
// wavelength λ reaches E from the direction L whose tangential part is Lt = −E_t + c U, c = mλ/Λ (the
// grating equation); per band b the direction is taken at one wavelength uGratingBandNm[b]
// (approximation: the band's light arrives from one direction) and the radiance there,
// GRATING_ENV_FETCH, is weighted by B_{m,b}(U·L). Under a uniform environment this adds
// Σ_m ∫ η_m w̄ dλ exactly. m < 0 is order |m| of −U. Directions with no real L (|Lt| ≥ 1) add nothing.
// U lies in the plane of N (structureDirection), so |Lt|² = |E_t|² − 2c E_t·U + c² and
// U·L = U·Lt = c − E_t·U are scalars, and L = c U − E_t + √(1 − |Lt|²) N is built in the
// environment's frame (GRATING_ENV_FRAME, linear) from three vectors taken there once.
// GRATING_ENV_FETCH reads the radiance unscaled; the sum is scaled once, by GRATING_ENV_SCALE.
vec3 physicalGratingEnvOrders( vec3 E, vec3 N, vec3 U, float roughness ) {
	vec3 Et = E - dot( E, N ) * N;
	float e2 = dot( Et, Et ), eu = dot( Et, U );
	vec3 wEt = GRATING_ENV_FRAME( Et ), wU = GRATING_ENV_FRAME( U ), wN = GRATING_ENV_FRAME( N );
	vec3 sum = vec3( 0.0 );
	vec3 bandPerPitch = uGratingBandNm / uGratingPitchNm;
	for ( int k = 0; k < 2; k ++ ) {
		float sg = k == 0 ? 1.0 : - 1.0;
		float eus = sg * eu;
		for ( int m = 1; m <= 3; m ++ ) {
			for ( int b = 0; b < 3; b ++ ) {
				float c = float( m ) * bandPerPitch[ b ];
				float t2 = e2 - 2.0 * c * eus + c * c;
				if ( t2 >= 1.0 ) continue;
				vec3 w = ( sg * c ) * wU - wEt + sqrt( 1.0 - t2 ) * wN;
				sum += gratingBandColor( m, b, c - eus ) * GRATING_ENV_FETCH( w, roughness );
			}
		}
	}
	return sum * GRATING_ENV_SCALE;
}
