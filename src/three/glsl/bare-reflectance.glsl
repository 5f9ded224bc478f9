// bareReflectance — structureColor at Δ = 0 for every component: the bare base a
// physical-amplitude structure's change is measured against (R_bare). Lookup path: the
// texture's Δ = 0 column at row cosθi (physical amplitudes), one fetch shared by every component
// (same row, same Δ), times the slit intensity at u = 0; no footprint filter, since a constant Δ
// has no footprint (structureColor with a zero footprint takes the same plain lookup, but
// carries the filter's code). With FILTER_OPD the column is read from level 0 of the footprint
// levels (the table itself, stacked level-major; in 2D the first of uPrefilterMeta.w row blocks,
// one per level or the atlas's shelves), the texture the lookups read, so the table needs no GPU
// copy of its own. Spectral path: structureColor itself.
#include "table-sample.glsl"
#include "structure-color.glsl"
vec3 bareReflectance( float cosI ) {
#if defined( SPECTRAL_REFERENCE ) || ! defined( PHYSICAL_AMPLITUDES )
	return structureColor( vec4( 0.0 ), cosI, vec2( 0.0 ) );
#else
	float y = ( clamp( cosI, 0.0, 1.0 ) * ( uReflectanceMeta.z - 1.0 ) + 0.5 ) / uReflectanceMeta.z;
#if defined( FILTER_OPD ) && defined( PREFILTERED_3D )
	vec3 c = SC_TABLE_SAMPLE_3D( uReflectancePrefiltered3D, vec3( 0.5 / uReflectanceMeta.y, y, 0.5 / uPrefilterMeta.x ) ).rgb;
#elif defined( FILTER_OPD )
	vec3 c = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( 0.5 / uReflectanceMeta.y, y / uPrefilterMeta.w ) ).rgb;
#else
	vec3 c = SC_TABLE_SAMPLE( uReflectance, vec2( 0.5 / uReflectanceMeta.y, y ) ).rgb;
#endif
#if NUM_COMPONENTS > 1
	c *= c;
#endif
#ifdef USE_INTENSITY
	c *= intensityLookup( 0.0 );
#endif
	return c;
#endif
}
