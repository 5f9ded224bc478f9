// structureOpdFromTexels — the OPD of every structure component (paper §3.1:
// Δ = scale · (micro_in(L) + micro_out(E)), the scale from the global texture) from the packed
// texels of the light direction (l0, l1) and of the eye (e0, e1), see componentTexels.
// Where a direction does not couple, Δ = 0: R(0, m) = 1 at every λ, the same as one wave.
// Returns (Δ0 nm, Δ1 nm, intensity argument u = a (D·U_L + D·U_E) / λref, unused).
// Without a global map (USE_GLOBAL_MAP) globalValue is 1 and no component is scaled by it.
// A fetched texel (OPD_FORMULAk 0) is decoded with its table's meta; a computed one already
// holds (Δ/scale, couples) (componentTexel).
#ifdef USE_GLOBAL_MAP
#define SC_GLOBAL_SCALE( on, g ) mix( 1.0, g, on )
#else
#define SC_GLOBAL_SCALE( on, g ) 1.0
#endif
#if OPD_FORMULA0 == 0
#define SC_OPD_DECODE0( texel, meta ) microOpdDecode( texel, meta )
#else
#define SC_OPD_DECODE0( texel, meta ) ( texel )
#endif
#if OPD_FORMULA1 == 0
#define SC_OPD_DECODE1( texel, meta ) microOpdDecode( texel, meta )
#else
#define SC_OPD_DECODE1( texel, meta ) ( texel )
#endif
vec4 structureOpdFromTexels( vec4 l0, vec4 l1, vec4 e0, vec4 e1, float globalValue ) {
	vec4 r = vec4( 0.0 );
	vec2 in0 = SC_OPD_DECODE0( l0.rg, uOpdInMeta0 );
	vec2 out0 = SC_OPD_DECODE0( e0.ba, uOpdOutMeta0 );
	r.x = uScale0 * SC_GLOBAL_SCALE( uGlobal0, globalValue ) * ( in0.x + out0.x ) * in0.y * out0.y;
	float perNm = in0.x + out0.x;
#if NUM_COMPONENTS > 1
	vec2 in1 = SC_OPD_DECODE1( l1.rg, uOpdInMeta1 );
	vec2 out1 = SC_OPD_DECODE1( e1.ba, uOpdOutMeta1 );
	r.y = uScale1 * SC_GLOBAL_SCALE( uGlobal1, globalValue ) * ( in1.x + out1.x ) * in1.y * out1.y;
#ifdef USE_INTENSITY
	perNm = mix( perNm, in1.x + out1.x, uIntensityComponent );
#endif
#endif
#ifdef USE_INTENSITY
	// Paper eq. 12 at one wavelength λref (the paper's stated simplification).
	r.z = perNm * ( uIntensityMeta.z / uIntensityMeta.w );
#endif
	return r;
}
