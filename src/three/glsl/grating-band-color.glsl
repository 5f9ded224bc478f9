// gratingBandColor — B_{m,b}(sinθi) = ∫ over band b of η_m w̄ dλ (m ∈ {1, 2, 3}, b ∈ {0, 1, 2}: 360–495,
// 495–585, 585–830 nm; core grating-order-texture.ts), linear between the 17 sinθi samples.
#include "table-sample.glsl"
vec3 gratingBandColor( int m, int b, float sinThetaI ) {
	float u = clamp( sinThetaI * ( 8.0 / 17.0 ) + 8.5 / 17.0, 0.5 / 17.0, 16.5 / 17.0 ); // (clamp((sinθi + 1) / 2, 0, 1) · 16 + 0.5) / 17, one multiply-add
	return SC_TABLE_SAMPLE( uGratingBands, vec2( u, ( float( ( m - 1 ) * 3 + b ) + 0.5 ) / 9.0 ) ).rgb;
}
