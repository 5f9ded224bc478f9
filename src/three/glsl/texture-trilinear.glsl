// textureTrilinear — level 0 of a 3D texture at uvw ∈ [0, 1]³, trilinearly filtered by hand:
// the eight texels around uvw · size − 0.5, loaded on integer coordinates clamped to the edge,
// blended by the fractions (textureBilinear's rule on three axes). For the 32-bit float 3D
// tables on a renderer that does not filter them (MANUAL_FILTER, table-sample.glsl).
#ifndef TEXTURE_TRILINEAR
#define TEXTURE_TRILINEAR
vec4 textureTrilinear( highp sampler3D t, vec3 uvw ) {
	ivec3 size = textureSize( t, 0 );
	vec3 p = uvw * vec3( size ) - 0.5;
	vec3 i0 = floor( p );
	vec3 f = p - i0;
	ivec3 a = clamp( ivec3( i0 ), ivec3( 0 ), size - 1 ), b = clamp( ivec3( i0 ) + 1, ivec3( 0 ), size - 1 );
	vec4 c0 = mix( mix( texelFetch( t, a, 0 ), texelFetch( t, ivec3( b.x, a.y, a.z ), 0 ), f.x ),
		mix( texelFetch( t, ivec3( a.x, b.y, a.z ), 0 ), texelFetch( t, ivec3( b.x, b.y, a.z ), 0 ), f.x ), f.y );
	vec4 c1 = mix( mix( texelFetch( t, ivec3( a.x, a.y, b.z ), 0 ), texelFetch( t, ivec3( b.x, a.y, b.z ), 0 ), f.x ),
		mix( texelFetch( t, ivec3( a.x, b.y, b.z ), 0 ), texelFetch( t, b, 0 ), f.x ), f.y );
	return mix( c0, c1, f.z );
}
#endif
