// gratingHazeColor — the colour Z_s(sinθi) = ∫ η_s w̄ dλ of pitted grooves' diffuse part (core
// grating-efficiency.ts η_s), row 1 of uGratingZero, drawn as the pits' haze, a mirror lobe
// pitHazeLobe: wide along the grooves (core grating-brdf.ts; approximation).
#include "table-sample.glsl"
vec3 gratingHazeColor( float sinThetaI ) {
	float u = clamp( sinThetaI * ( 8.0 / 17.0 ) + 8.5 / 17.0, 0.5 / 17.0, 16.5 / 17.0 ); // (clamp((sinθi + 1) / 2, 0, 1) · 16 + 0.5) / 17, one multiply-add
	return SC_TABLE_SAMPLE( uGratingZero, vec2( u, 0.75 ) ).rgb;
}
