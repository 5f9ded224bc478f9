// structuralLightFresnel — the F of three.js's BRDF_GGX for a light from L seen from V, given
// three.js's own Schlick F: physical amplitudes (REFLECTANCE_COS_AXIS): F + strength ·
// (R(Δ, L·H) − R(0, L·H)) · tint, the structure's change over the bare base at the facet angle
// (zero thickness gives three.js's F exactly); the paper's equal waves: mix(F, R · tint,
// strength). STRUCTURE_PER_LIGHT: Δ of this light (gratings; films with the exact per-light OPD);
// otherwise the mirror direction's Δ, shared by every light (an approximation inside a narrow
// highlight), with the row still at this light's L·H.
vec3 structuralLightFresnel( vec3 L, vec3 V, vec3 F ) {
	float cosI = clamp( dot( L, normalize( L + V ) ), 0.0, 1.0 );
#ifdef STRUCTURE_PER_LIGHT
	vec4 opd = lightOpd( L, scN, scT, scB, scE0, scE1, scG );
#else
	vec4 opd = scMirrorOpd;
#endif
#ifdef REFLECTANCE_COS_AXIS
	vec3 R = max( structureColour( opd, cosI, scFootprint ), 0.0 ) * uWhiteInv;
	vec3 bare = max( structureColour( vec4( 0.0 ), cosI, vec2( 0.0 ) ), 0.0 ) * uWhiteInv;
	return max( F + scStrength * ( R - bare ) * scTintDirect, 0.0 );
#else
#ifdef STRUCTURE_PER_LIGHT
	vec3 R = max( structureColour( opd, cosI, scFootprint ), 0.0 ) * uWhiteInv;
#else
	vec3 R = scMirrorF;
#endif
	return mix( F, R * scTintDirect, scStrength );
#endif
}
