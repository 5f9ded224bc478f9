// gratingOrderColor — T_m(λ*, w, sinθi) of order m ∈ {1, 2, 3} (core grating-order-texture.ts):
// the order's efficiency × colour weights averaged over a Pearson VII kernel of width w around
// λ*. Bilinear in (λ*, log w) inside one sinθi tile of 13 width rows (the coordinate is clamped to
// the tile's end rows, so the filter never reads the next tile), linear between two sinθi tiles
// (two fetches). λ* outside the table: dark (an approximation for very wide lobes); widths below
// the table read its narrowest (a line's colour), above it T falls as 1/w (approximation).
#include "table-sample.glsl"
vec3 gratingOrderColor( int m, float lambdaStar, float widthNm, float sinThetaI ) {
	if ( lambdaStar < uGratingOrdersMeta.x || lambdaStar > uGratingOrdersMeta.y ) return vec3( 0.0 );
	// texel coordinates as one multiply-add each: the factors depend on uniforms only (once per pixel)
	float u = ( lambdaStar - uGratingOrdersMeta.x ) * ( 130.0 / ( 131.0 * ( uGratingOrdersMeta.y - uGratingOrdersMeta.x ) ) ) + 0.5 / 131.0;
	float fw = log2( widthNm ) * ( 0.30103 / uGratingOrdersMeta.w ) - uGratingOrdersMeta.z / uGratingOrdersMeta.w; // (log₁₀ w − z) / step
	float tail = fw > 12.0 ? exp2( ( uGratingOrdersMeta.z + 12.0 * uGratingOrdersMeta.w ) * 3.321928 ) / widthNm : 1.0;
	fw = clamp( fw, 0.0, 12.0 );
	float fs = clamp( 8.0 * sinThetaI + 8.0, 0.0, 16.0 ); // clamp((sinθi + 1) / 2, 0, 1) · 16
	float s0 = min( floor( fs ), 15.0 );
	// row (tile0 + fw + 0.5) / 663 of 3 orders × 17 × 13, tile0 = ((m − 1) 17 + s0) 13; the next tile 13 rows on
	float y0 = ( s0 * 13.0 + fw ) / 663.0 + ( float( ( m - 1 ) * 17 * 13 ) + 0.5 ) / 663.0;
	vec3 a = SC_TABLE_SAMPLE( uGratingOrders, vec2( u, y0 ) ).rgb;
	vec3 b = SC_TABLE_SAMPLE( uGratingOrders, vec2( u, y0 + 13.0 / 663.0 ) ).rgb;
	return mix( a, b, fs - s0 ) * tail;
}
