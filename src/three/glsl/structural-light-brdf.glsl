// structuralLightBrdf — under STRUCTURE_OWN_LOBE (gratings: the colour lies in the diffraction
// orders, away from the microfacet lobe) the specular BRDF of a light from L seen from V: the
// structure's reflectance R(Δ_L) at the facet angle L·H, tinted (the paper's shading: R × light
// colour × N·L, as StructuralColorMaterial with shininess 0). Each light's own Δ.
vec3 structuralLightBrdf( vec3 L, vec3 V ) {
	vec4 opd = lightOpd( L, scN, scT, scB, scE0, scE1, scG );
	float cosI = clamp( dot( L, normalize( L + V ) ), 0.0, 1.0 );
	return max( structureColor( opd, cosI, scFootprint ), 0.0 ) * ( uWhiteInv * scTintDirect ); // one product per pixel, shared by the lights
}
