// domainNormal — the structure normal of a crystal domain (an opal's (111) lattice planes): the
// surface normal N tilted by the global texture's G, B channels, which hold the plane normal's
// components along the surface frame (T, B) (|(G, B)| = sin of the tilt; core opal.ts). The
// tilted normal replaces N for the OPD lookups, the light lobes and the mirror direction: a
// domain reflects like a mirror facing its planes' normal.
#include "table-sample.glsl"
#include "surface-frame.glsl"
vec3 domainNormal( vec3 N, vec4 tangent, vec2 uv ) {
	vec3 T = surfaceFrame( N, tangent.xyz );
	vec3 B = cross( N, T ) * ( tangent.w < 0.0 ? - 1.0 : 1.0 );
	vec2 s = SC_TABLE_SAMPLE_WRAP_S( uGlobalMap, uv ).gb;
	float c = sqrt( max( 1.0 - dot( s, s ), 0.0 ) );
	return normalize( s.x * T + s.y * B + c * N );
}
