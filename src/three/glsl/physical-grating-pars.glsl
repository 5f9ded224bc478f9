// physical-grating-pars.glsl — what StructuralPhysicalMaterial adds for a physically based grating
// (PHYSICAL_GRATING): the grating's uniforms and functions, and the view direction they need.
#ifdef PHYSICAL_GRATING
#include "physical-grating-uniforms.glsl"
#include "ggx-distribution.glsl"
#include "smith-g2.glsl"
#include "grating-zero-color.glsl"
#include "grating-haze-color.glsl"
#include "pit-haze-lobe.glsl"
#include "grating-order-color.glsl"
#include "grating-band-color.glsl"
#include "physical-grating-orders.glsl"
#include "physical-grating-fresnel.glsl"
#include "physical-grating-haze.glsl"
vec3 scV; // the view direction (set by structuralSetup's caller)
#include "physical-grating-env-f0.glsl"
#if defined( USE_ENVMAP ) && ( defined( ENVMAP_TYPE_PMREM ) || defined( ENVMAP_TYPE_CUBE_UV ) )
#include "grating-ibl-radiance.glsl"
// a view-space vector in the environment's lookup frame (linear), and the radiance along one there
#define GRATING_ENV_FRAME( v ) ( envMapRotation * ( vec4( v, 0.0 ) * viewMatrix ).xyz )
#define GRATING_ENV_FETCH( w, roughness ) gratingIblFetch( w, roughness )
#define GRATING_ENV_SCALE envMapIntensity
#include "physical-grating-env-orders.glsl"
#endif
#endif
