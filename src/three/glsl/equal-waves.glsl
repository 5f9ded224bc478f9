// equalWaves — R(λ) of m equal waves with successive OPD Δ (paper §3.2), from the half phase
// x = π Δ / λ: R = (sin(m x) / (m sin x))² = (U_{m−1}(cos x) / m)², with U the Chebyshev
// polynomial of the second kind (U_0 = 1, U_1 = 2c, U_{k+1} = 2c U_k − U_{k−1}). One cosine
// and m − 1 multiply-adds instead of two sines and a division, and exact (R = 1) where every
// wave is in phase, where the sine form is 0/0. m is a whole number in [1, 256] (the reflectance texture's row limit).
float equalWaves( float halfPhase, float waves ) {
	float c2 = 2.0 * cos( halfPhase );
	float prev = 0.0, cur = 1.0;
	for ( int k = 1; k < 256; k ++ ) {
		if ( float( k ) >= waves ) break;
		float next = c2 * cur - prev;
		prev = cur;
		cur = next;
	}
	float q = cur / waves;
	return q * q;
}
