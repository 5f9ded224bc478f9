// living-film-equirect.frag.glsl — the living film's thickness as the bubble's global texture:
// texel (u, v) of the sphere's own parametrisation (three.js SphereGeometry: φ = 2πu,
// θ = (1 − v)π, direction (−cosφ sinθ, cosθ, sinφ sinθ)) reads the cube map in that direction;
// R = h / uMaxNm (the global value, ≤ 1). With HALF_FLOAT_SPLIT the cube holds h = R + G.
uniform samplerCube uFilm;
uniform float uMaxNm;
varying vec2 vUv;
void main() {
	float phi = 6.28318530718 * vUv.x, theta = ( 1.0 - vUv.y ) * 3.14159265359;
	vec3 d = vec3( - cos( phi ) * sin( theta ), cos( theta ), sin( phi ) * sin( theta ) );
#ifdef HALF_FLOAT_SPLIT
	float g = dot( textureCube( uFilm, d ).rg, vec2( 1.0 ) ) / uMaxNm;
#else
	float g = textureCube( uFilm, d ).r / uMaxNm;
#endif
	gl_FragColor = vec4( g, g, g, 1.0 );
}
