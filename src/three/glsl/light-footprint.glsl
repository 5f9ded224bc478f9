// lightFootprint — a light's Δ footprint (nm), FILTER_OPD only. LIGHT_FOOTPRINT_DERIVATIVES
// (anisotropic structures, gratings: Δ has no common factor): fwidth of the light's own Δ,
// which needs uniform control flow. Otherwise (ISOTROPIC_STRUCTURE, films: per component
// Δ = g · f(cosθ) with g the global value) the mirror direction's footprint scaled by
// |Δ_light| / |Δ_mirror|: exact for the change of g (a thickness map), and the change of the
// angles taken at the mirror's relative rate (an approximation, labelled); no derivative, so
// an unlit pixel can skip the light.
#if defined( FILTER_OPD ) && ! defined( ISOTROPIC_STRUCTURE )
#define LIGHT_FOOTPRINT_DERIVATIVES
#endif
vec2 lightFootprint( vec4 opd, vec4 mirrorOpd, vec2 mirrorFootprint ) {
#ifdef LIGHT_FOOTPRINT_DERIVATIVES
	return fwidth( opd.xy );
#else
	return mirrorFootprint * abs( opd.xy ) / max( abs( mirrorOpd.xy ), vec2( 1e-3 ) );
#endif
}
