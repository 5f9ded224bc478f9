// structuralLightReflectance — the structure's share of the F of three.js's BRDF_GGX for a light
// from L seen from V (structuralLightFresnel joins it to three.js's own Schlick F). Physical
// amplitudes (PHYSICAL_AMPLITUDES): strength · (R − R_bare) · tint, the structure's change over
// the bare base (the same texture at Δ = 0); the paper's equal waves: R · tint.
// STRUCTURE_PER_LIGHT (gratings; films with the exact per-light OPD): R at this light's Δ and
// facet angle L·H. Otherwise the mirror direction's R (and R_bare) at N·V, computed once per
// pixel and shared by every light (an approximation inside a narrow highlight, where L is near
// the mirror direction): no texture fetch per light. REFLECTANCE_CHANGE: the lookup is already
// R − R_bare (core reflectance-change.ts), one fetch per light where R and R_bare took two.
vec3 structuralLightReflectance( vec3 L, vec3 V ) {
#ifdef STRUCTURE_PER_LIGHT
	float cosI = clamp( dot( L, normalize( L + V ) ), 0.0, 1.0 );
	vec4 opd = lightOpd( L, scN, scT, scB, scE0, scE1, scG );
#ifdef REFLECTANCE_CHANGE
	vec3 R = structureColor( opd, cosI, scFootprint ) * uWhiteInv;
	vec3 bare = vec3( 0.0 );
#else
	vec3 R = max( structureColor( opd, cosI, scFootprint ), 0.0 ) * uWhiteInv;
#ifdef PHYSICAL_AMPLITUDES
	vec3 bare = max( bareReflectance( cosI ), 0.0 ) * uWhiteInv;
#endif
#endif
#else
	vec3 R = scMirrorF;
	vec3 bare = scBareF;
#endif
#ifdef PHYSICAL_AMPLITUDES
	return scStrength * ( R - bare ) * scTintDirect;
#else
	return R * scTintDirect;
#endif
}
