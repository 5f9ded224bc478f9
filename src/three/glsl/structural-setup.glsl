// structuralSetup — once per pixel, before three.js's lights: the frame (N = three.js's shading
// normal, normal maps included; V = the view direction; p = the view-space position), the eye's
// texels, and the structure's reflectance F in the mirror direction reflect(−V, N) relative to a
// white reflector (× uWhiteInv: Δ = 0 of a one-wave structure is F = 1) and, with physical
// amplitudes, the bare base's (Δ = 0: the substrate alone), the blend weight and the direct tint (structuralTint of
// three.js's blended specular colour). REFLECTANCE_CHANGE (a physical table read as its change
// from the bare base): scMirrorF is R − R_bare and scBareF 0. Derivatives (footprint, uv frame):
// uniform control flow.
void structuralSetup( vec3 N, vec3 V, vec3 p, vec3 specularBlended ) {
	scN = N;
#ifdef ISOTROPIC_STRUCTURE
	scT = vec3( 0.0 );
	scB = vec3( 0.0 );
#else
	scT = structureDirection( N, p, scB );
#endif
	scG = globalValue( vScUv );
	componentTexels( V, N, scT, scB, scE0, scE1 );
#ifdef ISOTROPIC_STRUCTURE
	scMirrorOpd = structureOpdFromTexels( scE0, scE1, scE0, scE1, scG );
#else
	scMirrorOpd = lightOpd( reflect( - V, N ), N, scT, scB, scE0, scE1, scG );
#endif
	scFootprint = opdFootprint( scMirrorOpd );
	float cosV = clamp( dot( N, V ), 0.0, 1.0 );
#ifdef REFLECTANCE_CHANGE
	// the levels read are the change from the bare base (core reflectance-change.ts, clamped at
	// its texels): one lookup gives R − R_bare, so the bare base is 0 here
	scMirrorF = structureColor( scMirrorOpd, cosV, scFootprint ) * uWhiteInv;
	scBareF = vec3( 0.0 );
#elif defined( PHYSICAL_AMPLITUDES )
	scMirrorF = max( structureColor( scMirrorOpd, cosV, scFootprint ), 0.0 ) * uWhiteInv;
	scBareF = max( bareReflectance( cosV ), 0.0 ) * uWhiteInv;
#else
	scMirrorF = max( structureColor( scMirrorOpd, cosV, scFootprint ), 0.0 ) * uWhiteInv;
	scBareF = vec3( 1.0 );
#endif
	scStrength = clamp( uStructureStrength, 0.0, 1.0 );
#ifdef USE_STRUCTURE_STRENGTH_MAP
	scStrength *= texture( uStructureStrengthMap, vScUv ).r;
#endif
	scTintDirect = structuralTint( specularBlended );
}
