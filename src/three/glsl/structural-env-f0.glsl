// structuralEnvF0 — the F0 three.js's environment BRDF (computeMultiscattering) uses, for a base
// F0 (three.js's dielectric or metallic one), with the structure's mirror-direction reflectance:
// physical amplitudes (PHYSICAL_AMPLITUDES): the base F0 plus the structure's change over the
// bare base, F_structure − F_bare (the same texture at Δ = 0: the substrate without film or
// layers), so a structure of zero thickness is three.js's own material, and near grazing view,
// where both reflectances approach 1, the difference stays well defined; the paper's equal waves
// (no amplitudes): the reflectance itself as the F0. Tinted by the base's hue (structuralTint),
// blended by the strength, clamped to [0, 1].
vec3 structuralEnvF0( vec3 baseF0 ) {
#ifdef PHYSICAL_AMPLITUDES
	return clamp( baseF0 + scStrength * ( scMirrorF - scBareF ) * structuralTint( baseF0 ), 0.0, 1.0 );
#else
	return mix( baseF0, scMirrorF * structuralTint( baseF0 ), scStrength );
#endif
}
