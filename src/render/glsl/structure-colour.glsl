// structureColour — the reflected colour for one light (paper §3.2 and §5): the reflectance of
// every component at its OPD, multiplied (the CD's two gratings, after Sun et al.), times the
// slit intensity when the structure has one. Linear sRGB, for a white light of Y = 1 under E
// (lookup path) or under the light spectrum itself (SPECTRAL_REFERENCE).
vec3 structureColour( vec4 opd ) {
#ifdef SPECTRAL_REFERENCE
	vec3 c = spectralReflectance( opd );
#else
	vec3 c = reflectanceLookup( opd.x, uWaves0 );
#if NUM_COMPONENTS > 1
	c *= reflectanceLookup( opd.y, uWaves1 );
#endif
#endif
#ifdef USE_INTENSITY
	c *= intensityLookup( opd.z );
#endif
	return c;
}
