// componentTexel — one component's packed micro OPD texel (see componentTexels) for a direction
// with x = (D·N ∈ [0, 1], D·U ∈ [−1, 1]): fetched from the table (formula 0, bilinear at
// ((D·N, (D·U + 1) / 2) (n − 1) + 0.5) / n, texel centres on the axis end points), or computed
// from the formula the library's own unchanged table samples (core microOpdFormula): 1 a thin
// film (formulaParams = (n_f, n_a)), 2 a grating (paper eq. 11: Δ/d = D·U, in and out, taken as
// given: a unit D and U keep it within [−1, 1] up to rounding), 3 a constant (formulaParams =
// (in, out)).
// formula is a compile-time constant (OPD_FORMULA0 / OPD_FORMULA1), so one case is compiled.
#include "opd-texel-encode.glsl"
#include "thin-film-opd-texel.glsl"
vec4 componentTexel( sampler2D table, vec4 inMeta, vec4 outMeta, vec2 x, const int formula, vec2 formulaParams ) {
	if ( formula == 1 ) return thinFilmOpdTexel( x.x, formulaParams, inMeta, outMeta );
	if ( formula == 2 ) return opdTexelEncode( vec2( x.y ), 1.0, inMeta, outMeta );
	if ( formula == 3 ) return opdTexelEncode( formulaParams, 1.0, inMeta, outMeta );
	return texture( table, ( vec2( x.x, clamp( x.y * 0.5 + 0.5, 0.0, 1.0 ) ) * ( inMeta.zw - 1.0 ) + 0.5 ) / inMeta.zw );
}
