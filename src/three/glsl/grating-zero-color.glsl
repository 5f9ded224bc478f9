// gratingZeroColor — the zero order's colour Z(sinθi) = ∫ η₀ w̄ dλ (linear sRGB relative to white)
// at sinθi = U·L, linear between the 17 samples over [−1, 1] (texel centres on the ends).
#include "table-sample.glsl"
vec3 gratingZeroColor( float sinThetaI ) {
	float u = clamp( sinThetaI * ( 8.0 / 17.0 ) + 8.5 / 17.0, 0.5 / 17.0, 16.5 / 17.0 ); // (clamp((sinθi + 1) / 2, 0, 1) · 16 + 0.5) / 17, one multiply-add
	return SC_TABLE_SAMPLE( uGratingZero, vec2( u, 0.25 ) ).rgb;
}
