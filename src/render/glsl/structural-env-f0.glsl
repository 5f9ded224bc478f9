// structuralEnvF0 — the F0 three.js's environment BRDF (computeMultiscattering) uses for a base
// F0: blended toward the structure's mirror-direction F0, tinted by the base's hue (a metal's
// colour, structuralTint); three.js's iridescence enters the same way.
vec3 structuralEnvF0( vec3 baseF0 ) {
	return mix( baseF0, scMirrorF0 * structuralTint( baseF0 ), scStrength );
}
