// structuralLightReflectance — the structure's reflectance for a light from L seen from V, the F
// of three.js's BRDF_GGX (or, STRUCTURE_OWN_LOBE, the whole specular BRDF: a grating's colour
// lies in its diffraction orders, away from the microfacet lobe). STRUCTURE_PER_LIGHT: the OPD
// of this light (gratings; films with the exact per-light OPD), its footprint taken as the
// mirror direction's (an approximation: a light's derivatives would need uniform control flow);
// otherwise the mirror direction's reflectance, shared by every light (an approximation inside
// a narrow highlight).
vec3 structuralLightReflectance( vec3 L, vec3 V ) {
#ifdef STRUCTURE_PER_LIGHT
	vec4 opd = lightOpd( L, scN, scT, scB, scE0, scE1, scG );
	return max( lightColour( opd, L, V, scFootprint ), 0.0 ) * uWhiteInv * scTintDirect;
#else
	return scMirrorF * scTintDirect;
#endif
}
