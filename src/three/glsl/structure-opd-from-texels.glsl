// structureOpdFromTexels — the OPD of every structure component (paper §3.1:
// Δ = scale · (micro_in(L) + micro_out(E)), the scale from the global texture) from the packed
// texels of the light direction (l0, l1) and of the eye (e0, e1), see componentTexels.
// Where a direction does not couple, Δ = 0: R(0, m) = 1 at every λ, the same as one wave.
// Returns (Δ0 nm, Δ1 nm, intensity argument u = a (D·U_L + D·U_E) / λref, unused).
// Without a global map (USE_GLOBAL_MAP) globalValue is 1 and no component is scaled by it.
#ifdef USE_GLOBAL_MAP
#define SC_GLOBAL_SCALE( on, g ) mix( 1.0, g, on )
#else
#define SC_GLOBAL_SCALE( on, g ) 1.0
#endif
vec4 structureOpdFromTexels( vec4 l0, vec4 l1, vec4 e0, vec4 e1, float globalValue ) {
	vec4 r = vec4( 0.0 );
	vec2 in0 = microOpdDecode( l0.rg, uOpdInMeta0 );
	vec2 out0 = microOpdDecode( e0.ba, uOpdOutMeta0 );
	r.x = uScale0 * SC_GLOBAL_SCALE( uGlobal0, globalValue ) * ( in0.x + out0.x ) * in0.y * out0.y;
	float perNm = in0.x + out0.x;
#if NUM_COMPONENTS > 1
	vec2 in1 = microOpdDecode( l1.rg, uOpdInMeta1 );
	vec2 out1 = microOpdDecode( e1.ba, uOpdOutMeta1 );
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
