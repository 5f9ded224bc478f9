// structuralLightFresnel — the F of three.js's BRDF_GGX from three.js's own Schlick F and the
// light's structuralLightReflectance r: max(F + r, 0) with physical amplitudes, so zero
// thickness gives three.js's F exactly; mix(F, r, strength) with the paper's equal waves.
vec3 structuralLightFresnel( vec3 F, vec3 r ) {
#ifdef PHYSICAL_AMPLITUDES
	return max( F + r, 0.0 );
#else
	return mix( F, r, scStrength );
#endif
}
