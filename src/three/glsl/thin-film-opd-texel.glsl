// thinFilmOpdTexel — the micro OPD texel of a thin film (paper eq. 9 and 10 without d, the
// functions core buildThinFilmOpdTables tabulates) at dn = D·N ∈ [0, 1], evaluated instead of
// read and returned decoded (Δin/d, couples, Δout/d, couples): Δin/d = (n_f² − 2 n_a² sin²θ) / √q
// and Δout/d = n_f² / √q with q = n_f² − n_a² sin²θ, sin²θ = 1 − dn². q ≤ 0 (total internal
// reflection) gives couples 0 and Δ 0, as the table's texels. indices = (n_f, n_a).
vec4 thinFilmOpdTexel( float dn, vec2 indices ) {
	float nf2 = indices.x * indices.x;
	float na2Sin2 = indices.y * indices.y * ( 1.0 - dn * dn );
	float q = nf2 - na2Sin2;
	float couples = q > 0.0 ? 1.0 : 0.0;
	float invRootQ = inversesqrt( max( q, 1e-20 ) );
	vec2 perD = couples * vec2( ( nf2 - 2.0 * na2Sin2 ) * invRootQ, nf2 * invRootQ );
	return vec4( perD.x, couples, perD.y, couples );
}
