// textureBilinear — level 0 of a 2D texture at uv ∈ [0, 1]², bilinearly filtered by hand: the
// four texels around uv · size − 0.5, loaded (texelFetch) on integer coordinates clamped to
// the edge, blended by the fractions, as the GPU's linear filter with clamp to edge does. For
// 32-bit float tables on a renderer that does not filter them (MANUAL_FILTER, table-sample.glsl).
#ifndef TEXTURE_BILINEAR
#define TEXTURE_BILINEAR
vec4 textureBilinear( sampler2D t, vec2 uv ) {
	ivec2 size = textureSize( t, 0 );
	vec2 p = uv * vec2( size ) - 0.5;
	vec2 i0 = floor( p );
	vec2 f = p - i0;
	ivec2 a = clamp( ivec2( i0 ), ivec2( 0 ), size - 1 ), b = clamp( ivec2( i0 ) + 1, ivec2( 0 ), size - 1 );
	return mix( mix( texelFetch( t, a, 0 ), texelFetch( t, ivec2( b.x, a.y ), 0 ), f.x ),
		mix( texelFetch( t, ivec2( a.x, b.y ), 0 ), texelFetch( t, b, 0 ), f.x ), f.y );
}
#endif
