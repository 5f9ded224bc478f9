// structural.frag.glsl — fragment stage of StructuralColorMaterial (paper Fig. 3): for every
// light, OPD → reflectance (× intensity) × light colour; plus the environment reflection, for
// which the light direction is the eye direction mirrored about the normal.
// Light weighting (our choice, the paper is silent): each light contributes R · colour · lobe,
// lobe = N·L (uShininess = 0: gratings, whose own R and sinc² make the lobe) or a normalised
// Blinn-Phong highlight (a film is a mirror: a point light shows only near its reflection).
// MIRROR_LIGHTS (an approximation, for mirror-like structures with a narrow lobe): every light
// uses the OPD of the mirror direction reflect(−E, N) — inside a narrow highlight L is close to
// it — so a pixel does one OPD + reflectance lookup in all instead of one per light.
// PHYSICAL_AMPLITUDES (physical amplitudes): the texture's rows are cosθi — N·E for the mirror
// direction, L·H for a light (the incidence angle on the facet H that mirrors L into E).
// FILTER_OPD: the Δ footprint of the pixel is fwidth of the mirror direction's Δ (environment,
// MIRROR_LIGHTS), taken before any per-pixel branch; a light's is lightFootprint (its own fwidth
// for gratings, the mirror's scaled for films).
// DOMAIN_TILT: the normal is the crystal domain's plane normal from the global texture (opal).
// TRANSMISSION_PASS: outputs only the colour of light passing straight through (1 − R texture at
// the eye's Δ and N·E), which the blending multiplies into what is behind.
#include "uniforms.glsl"
#include "lights.glsl"
#include "surface-frame.glsl"
#include "uv-tangent-frame.glsl"
#include "global-value.glsl"
#ifdef DOMAIN_TILT
#include "domain-normal.glsl"
#endif
#include "component-texels.glsl"
#include "micro-opd-decode.glsl"
#include "structure-opd-from-texels.glsl"
#include "light-opd.glsl"
#include "opd-footprint.glsl"
#include "light-footprint.glsl"
#include "reflectance-lookup.glsl"
#include "spectral-reflectance.glsl"
#include "intensity-lookup.glsl"
#include "structure-color.glsl"
#include "light-color.glsl"
#include "env-radiance.glsl"
#include "point-attenuation.glsl"
#include "display-gamut.glsl"
#include "light-lobe.glsl"
#include "varyings.glsl"
#ifdef PHYSICAL_GRATING
// a physically based grating (src/three/physical-grating.ts): its own BRDF per light, the zero order for the environment
#include "physical-grating-uniforms.glsl"
#include "ggx-distribution.glsl"
#include "smith-g2.glsl"
#include "grating-zero-color.glsl"
#include "grating-haze-color.glsl"
#include "pit-haze-lobe.glsl"
#include "grating-order-color.glsl"
#include "grating-band-color.glsl"
#include "physical-grating-orders.glsl"
#include "physical-grating-light.glsl"
#ifdef USE_ENV
// a view-space vector in the environment's lookup frame (world: PMREM cube maps are indexed by
// world directions; linear), and the radiance along one there at the sharpest level (envRadiance's)
#define GRATING_ENV_FRAME( v ) ( ( vec4( v, 0.0 ) * viewMatrix ).xyz )
#define GRATING_ENV_FETCH( w, roughness ) textureLod( uEnvMap, w, 0.0 ).rgb
#define GRATING_ENV_SCALE 1.0
#include "physical-grating-env-orders.glsl"
#endif
#include "physical-grating-shade.glsl"
#endif
void main() {
	vec3 N = normalize( vNormal );
	vec3 E = isOrthographic ? vec3( 0.0, 0.0, 1.0 ) : normalize( - vViewPosition );
	if ( dot( N, E ) < 0.0 ) N = - N; // two-sided: the side facing the eye reflects
#ifdef DOMAIN_TILT
	N = domainNormal( N, vTangent, vUv ); // the domain's lattice-plane normal
#endif
#ifdef ISOTROPIC_STRUCTURE
	vec3 T = vec3( 0.0 ), B = vec3( 0.0 ); // D·U does not matter: skip building the frame
#else
#ifdef STRUCTURE_DIR_UV
	// U from the uv frame (screen-space derivatives), rotated by uStructureRotation
	vec3 Bu;
	vec3 Tu = uvTangent( vViewPosition, N, vUv, Bu );
	vec3 T = surfaceFrame( N, cos( uStructureRotation ) * normalize( Tu ) + sin( uStructureRotation ) * normalize( Bu ) );
	vec3 B = cross( N, T );
#else
	vec3 T = surfaceFrame( N, vTangent.xyz );
	vec3 B = cross( N, T ) * ( vTangent.w < 0.0 ? - 1.0 : 1.0 );
#endif
#endif
#ifdef PHYSICAL_GRATING
	// a physically based grating replaces the whole OPD path (physical-grating.ts)
	gl_FragColor = vec4( displayGamut( physicalGratingShade( N, E, normalize( mix( T, B, uGratingAxis ) ), uLightRatio ) ), uOpacity );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	return;
#endif
	float g = globalValue( vUv );
#ifdef SPECTRAL_REFERENCE
	vec3 lightTint = vec3( 1.0 ); // the weights already hold the light's spectrum
#else
	vec3 lightTint = uLightRatio; // texture built under E; exact for a white surface
#endif
#ifndef PER_VERTEX_OPD
	vec4 e0, e1;
	componentTexels( E, N, T, B, e0, e1 ); // the eye's texels, shared by every light of this pixel
#endif
	vec3 Lr = reflect( - E, N );
#if defined( USE_ENV ) || defined( MIRROR_LIGHTS ) || defined( FILTER_OPD ) || defined( TRANSMISSION_PASS )
#define NEED_MIRROR_OPD
#endif
	float cosE = clamp( dot( N, E ), 0.0, 1.0 );
#ifdef NEED_MIRROR_OPD
#ifdef PER_VERTEX_OPD
	vec4 mirrorOpd = vOpdEnv;
#else
#ifdef ISOTROPIC_STRUCTURE
	vec4 mirrorOpd = structureOpdFromTexels( e0, e1, e0, e1, g ); // Lr·N = E·N and D·U is irrelevant
#else
	vec4 mirrorOpd = lightOpd( Lr, N, T, B, e0, e1, g );
#endif
#endif
	vec2 footprint = opdFootprint( mirrorOpd );
#ifdef TRANSMISSION_PASS
	// straight through along −E: Δ and cosθi of the eye direction (a film: isotropic, Lr's Δ = E's)
	vec3 t = max( structureColor( mirrorOpd, cosE, footprint ) * uWhiteInv, 0.0 );
	if ( uEncodeTint > 0.5 ) t = pow( t, vec3( 1.0 / 2.2 ) );
	gl_FragColor = vec4( t, 1.0 );
	return;
#endif
	vec3 mirrorColor = structureColor( mirrorOpd, cosE, footprint );
#endif
	vec3 direct = vec3( 0.0 );  // Σ R(Δ_light) · light · lobe
	vec3 lightSum = vec3( 0.0 ); // Σ light · lobe (MIRROR_LIGHTS: R(Δ_mirror) applied once)
	vec4 opd;
#if NUM_DIR_LIGHTS > 0
	for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
		vec3 L = directionalLights[ i ].direction;
		float nl = dot( N, L );
#ifdef MIRROR_LIGHTS
		if ( nl <= 0.0 ) continue;
		lightSum += directionalLights[ i ].color * lightLobe( N, L, E, nl );
#else
		// LIGHT_FOOTPRINT_DERIVATIVES: the OPD and its footprint before any per-pixel branch
		// (derivatives need uniform control flow); otherwise an unlit pixel skips the OPD
#ifndef LIGHT_FOOTPRINT_DERIVATIVES
		if ( nl <= 0.0 ) continue;
#endif
#ifdef PER_VERTEX_OPD
		opd = vOpdDir[ i ];
#else
		opd = lightOpd( L, N, T, B, e0, e1, g );
#endif
#ifdef FILTER_OPD
		vec2 fp = lightFootprint( opd, mirrorOpd, footprint );
#else
		vec2 fp = vec2( 0.0 );
#endif
#ifdef LIGHT_FOOTPRINT_DERIVATIVES
		if ( nl <= 0.0 ) continue;
#endif
		float lobe = lightLobe( N, L, E, nl );
		direct += lightColor( opd, L, E, fp ) * directionalLights[ i ].color * lobe;
#endif
	}
#endif
#if NUM_POINT_LIGHTS > 0
	for ( int i = 0; i < NUM_POINT_LIGHTS; i ++ ) {
		vec3 toLight = pointLights[ i ].position - vViewPosition;
		float dist = length( toLight );
		vec3 L = toLight / dist;
		float nl = dot( N, L );
#ifdef MIRROR_LIGHTS
		if ( nl <= 0.0 ) continue;
		lightSum += pointLights[ i ].color * lightLobe( N, L, E, nl ) * pointAttenuation( dist, pointLights[ i ].distance, pointLights[ i ].decay );
#else
#ifndef LIGHT_FOOTPRINT_DERIVATIVES
		if ( nl <= 0.0 ) continue;
#endif
#ifdef PER_VERTEX_OPD
		opd = vOpdPoint[ i ];
#else
		opd = lightOpd( L, N, T, B, e0, e1, g );
#endif
#ifdef FILTER_OPD
		vec2 fp = lightFootprint( opd, mirrorOpd, footprint );
#else
		vec2 fp = vec2( 0.0 );
#endif
#ifdef LIGHT_FOOTPRINT_DERIVATIVES
		if ( nl <= 0.0 ) continue;
#endif
		float lobe = lightLobe( N, L, E, nl ) * pointAttenuation( dist, pointLights[ i ].distance, pointLights[ i ].decay );
		direct += lightColor( opd, L, E, fp ) * pointLights[ i ].color * lobe;
#endif
	}
#endif
#ifdef MIRROR_LIGHTS
	direct += mirrorColor * lightSum;
#endif
	vec3 col = uStrength * lightTint * direct;
#ifdef USE_ENV
	// The environment's RGB is its own light: use the reflectance relative to a white reflector
	// under the texture's light (E; in spectral mode the light itself), so Δ = 0 mirrors it unchanged.
	vec3 envC = mirrorColor * uWhiteInv;
	// not tinted by the illuminant: a reflectance of 1 returns the environment unchanged
	col += uEnvMapIntensity * envRadiance( Lr ) * envC;
#endif
	gl_FragColor = vec4( displayGamut( col ), uOpacity );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}
