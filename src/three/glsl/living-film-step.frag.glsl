// living-film-step.frag.glsl — one fixed time step of the living film's thickness (core
// film-drainage.ts eq. 3) for one face of the cube map: backtrace along the characteristic
// velocity 3 k h² ĝ + u_swirl (semi-Lagrangian, seamless cube sampling), then the sources
// −2 k h³ y (drainage divergence), −E (evaporation) and the bottom drop's relaxation; thinning
// stops at the black film. uInit = 1 writes the initial profile instead (thicker downward, with
// a small deterministic ripple). Channel R = h in nm; with HALF_FLOAT_SPLIT (half-float targets,
// on a renderer that does not filter float textures) h = R + G (halfFloatSplit).
#include "cube-face-direction.glsl"
#include "half-float-split.glsl"
uniform samplerCube uPrev;
uniform float uFace;
uniform float uInit;
uniform float uDt;           // s
uniform float uK;            // ρ g / (12 μ R), 1/(nm² s)
uniform float uEvap;         // nm/s
uniform float uBlack;        // nm
uniform vec2 uInitial;       // (top, bottom) nm
uniform vec3 uDrop;          // (thickness nm, relaxation time s, from height y)
uniform vec4 uVortex[ LIVING_FILM_VORTICES ];
uniform float uVortexSigma;
#include "swirl-velocity.glsl"
varying vec2 vUv;
#ifdef HALF_FLOAT_SPLIT
#define SC_FILM_READ( d ) dot( textureCube( uPrev, d ).rg, vec2( 1.0 ) )
#else
#define SC_FILM_READ( d ) textureCube( uPrev, d ).r
#endif
void main() {
	vec3 p = normalize( cubeFaceDirection( uFace, vUv ) );
	float h;
	if ( uInit > 0.5 ) {
		float ripple = 0.04 * sin( 7.0 * p.x + 3.0 * p.z ) * sin( 5.0 * p.y + 2.0 * p.x ) + 0.03 * sin( 11.0 * p.z - 4.0 * p.y );
		h = mix( uInitial.x, uInitial.y, 0.5 * ( 1.0 - p.y ) ) * ( 1.0 + ripple );
	} else {
		float h0 = SC_FILM_READ( p );
		vec3 g = - ( vec3( 0.0, 1.0, 0.0 ) - p.y * p ); // down the slope, |g| = sinθ
		vec3 c = 3.0 * uK * h0 * h0 * g + swirlVelocity( p );
		vec3 q = normalize( p - c * uDt );
		h = SC_FILM_READ( q );
		h -= 2.0 * uK * h * h * h * p.y * uDt;
		h -= uEvap * uDt;
		float w = smoothstep( uDrop.z, - 0.95, p.y );
		h += w * ( uDrop.x - h ) * ( uDt / uDrop.y );
	}
#ifdef HALF_FLOAT_SPLIT
	gl_FragColor = vec4( halfFloatSplit( max( h, uBlack ) ), 0.0, 1.0 );
#else
	gl_FragColor = vec4( max( h, uBlack ), 0.0, 0.0, 1.0 );
#endif
}
