// componentTexel — one component's packed micro OPD texel (see componentTexels) for a direction
// with x = (D·N ∈ [0, 1], D·U ∈ [−1, 1]): fetched from the table (formula 0, bilinear at
// ((D·N, (D·U + 1) / 2) (n − 1) + 0.5) / n, texel centres on the axis end points; normalised
// values, decoded by microOpdDecode), or computed from the formula the library's own unchanged
// table samples (core microOpdFormula) and returned decoded, as (Δin/scale, couples, Δout/scale,
// couples): 1 a thin film (formulaParams = (n_f, n_a)), 2 a grating (paper eq. 11: Δ/d = D·U,
// in and out, taken as given: a unit D and U keep it within [−1, 1] up to rounding), 3 a
// constant (formulaParams = (in, out)). A computed texel skips the table's encoding, whose
// round trip through inMeta / outMeta is arithmetic a GPU compiler does not fold away.
// formula is a compile-time constant (OPD_FORMULA0 / OPD_FORMULA1), so one case is compiled.
#include "table-sample.glsl"
#include "thin-film-opd-texel.glsl"
vec4 componentTexel( sampler2D table, vec4 inMeta, vec2 x, const int formula, vec2 formulaParams ) {
	if ( formula == 1 ) return thinFilmOpdTexel( x.x, formulaParams );
	if ( formula == 2 ) return vec4( x.y, 1.0, x.y, 1.0 );
	if ( formula == 3 ) return vec4( formulaParams.x, 1.0, formulaParams.y, 1.0 );
	return SC_TABLE_SAMPLE( table, ( vec2( x.x, clamp( x.y * 0.5 + 0.5, 0.0, 1.0 ) ) * ( inMeta.zw - 1.0 ) + 0.5 ) / inMeta.zw );
}
