// componentTexels — the packed micro OPD tables (paper §3.1, Fig. 4) of every structure
// component, read for one direction D at (D·N ∈ [0, 1], D·U ∈ [−1, 1]) with U the component's
// axis (componentTexel). A packed texel is (in R, in couples, out R, out couples): the same fetch
// serves a direction as the light (in) and as the eye (out). t1 is 0 for a one-component structure.
// OPD_FORMULA0 / OPD_FORMULA1 (the component's tables are the library's own, unchanged: core
// microOpdFormula): the texel is computed from the formula the table samples instead of fetched,
// and holds Δ/scale itself rather than the table's normalised value (structureOpdFromTexels
// decodes only a fetched one): 1 a thin film (uOpdFormulaK = (n_f, n_a)), 2 a grating (eq. 11:
// Δ/d = D·U in and out), 3 a constant (uOpdFormulaK = (in, out)); 0 reads the table.
#include "component-texel.glsl"
void componentTexels( vec3 D, vec3 N, vec3 T, vec3 B, out vec4 t0, out vec4 t1 ) {
	float dn = clamp( dot( D, N ), 0.0, 1.0 );
	vec2 x0 = vec2( dn, dot( D, mix( T, B, uAxis0 ) ) );
	t0 = componentTexel( uOpd0, uOpdInMeta0, x0, OPD_FORMULA0, uOpdFormula0 );
#if NUM_COMPONENTS > 1
	vec2 x1 = vec2( dn, dot( D, mix( T, B, uAxis1 ) ) );
	t1 = componentTexel( uOpd1, uOpdInMeta1, x1, OPD_FORMULA1, uOpdFormula1 );
#else
	t1 = vec4( 0.0 );
#endif
}
