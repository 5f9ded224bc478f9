// opdFootprint — the pixel's Δ footprint per component (nm) for FILTER_OPD: fwidth of the
// lookup's own Δ; (0, 0), no filtering, otherwise. A derivative (fragment stage only): call it
// in uniform control flow, before any per-pixel branch.
vec2 opdFootprint( vec4 opd ) {
#ifdef FILTER_OPD
	return fwidth( opd.xy );
#else
	return vec2( 0.0 );
#endif
}
