// structuralLightTerms — one light's structure terms for StructuralPhysicalMaterial's light table
// (structural-light-table.glsl), for a light from L seen from V (alpha = three.js's roughness²):
// a: the own lobe's colour (structuralLightBrdf) or the F's share (structuralLightReflectance);
// b: a physically based grating's orders and haze, strength × tint × (orders + haze), per steradian
// (its zero order's colour, physicalGratingFresnel, stays in three.js's loop: one fetch)
struct ScLightTerms { vec3 a; vec3 b; };
ScLightTerms structuralLightTerms( vec3 L, vec3 V, float alpha ) {
	ScLightTerms t;
#if defined( PHYSICAL_GRATING )
	t.a = vec3( 0.0 );
	t.b = scStrength * scTintDirect * ( physicalGratingOrders( L, V, scN, normalize( mix( scT, scB, uGratingAxis ) ), alpha ) + physicalGratingHaze( L, V, alpha ) );
#elif defined( STRUCTURE_OWN_LOBE )
	t.a = structuralLightBrdf( L, V );
	t.b = vec3( 0.0 );
#else
	t.a = structuralLightReflectance( L, V );
	t.b = vec3( 0.0 );
#endif
	return t;
}
