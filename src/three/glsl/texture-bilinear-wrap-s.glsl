// textureBilinearWrapS — textureBilinear for a texture that repeats along s and is clamped
// along t (the global texture: RepeatWrapping on s, ClampToEdgeWrapping on t): the four
// texels' column indices wrap, their row indices clamp to the edge.
#ifndef TEXTURE_BILINEAR_WRAP_S
#define TEXTURE_BILINEAR_WRAP_S
vec4 textureBilinearWrapS( sampler2D t, vec2 uv ) {
	ivec2 size = textureSize( t, 0 );
	vec2 p = uv * vec2( size ) - 0.5;
	vec2 i0 = floor( p );
	vec2 f = p - i0;
	float w = float( size.x );
	int x0 = int( i0.x - w * floor( i0.x / w ) ), x1 = int( i0.x + 1.0 - w * floor( ( i0.x + 1.0 ) / w ) );
	int y0 = clamp( int( i0.y ), 0, size.y - 1 ), y1 = clamp( int( i0.y ) + 1, 0, size.y - 1 );
	return mix( mix( texelFetch( t, ivec2( x0, y0 ), 0 ), texelFetch( t, ivec2( x1, y0 ), 0 ), f.x ),
		mix( texelFetch( t, ivec2( x0, y1 ), 0 ), texelFetch( t, ivec2( x1, y1 ), 0 ), f.x ), f.y );
}
#endif
