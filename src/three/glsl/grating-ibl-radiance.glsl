// gratingIblRadiance — StructuralPhysicalMaterial's environment (three.js's PMREM, envMapRotation,
// envMapIntensity) in a view-space direction L at roughness r, as three.js's getIBLRadiance reads
// it in the mirror direction: the radiance an order's lobe gathers from around L.
#include "grating-ibl-fetch.glsl"
vec3 gratingIblRadiance( vec3 L, float roughness ) {
	return gratingIblFetch( envMapRotation * transformDirectionByInverseViewMatrix( L, viewMatrix ), roughness ) * envMapIntensity;
}
