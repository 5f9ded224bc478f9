// gratingIblFetch — StructuralPhysicalMaterial's environment (three.js's PMREM, not yet × envMapIntensity) along
// a direction w already in the environment's lookup frame (view direction rotated back by the view
// matrix, then by envMapRotation; any length: a cube lookup reads only its direction), at roughness r.
// A PMREM cube is read from uGratingEnvMap, its float32 copy with the same levels (the same texels
// and filter: the same radiance; a half-float fetch costs more on a software rasteriser).
vec3 gratingIblFetch( vec3 w, float roughness ) {
#ifdef ENVMAP_TYPE_CUBE_UV
	return textureCubeUV( envMap, w, roughness ).rgb; // three.js r180–r186: the PMREM atlas
#else
	return textureLod( uGratingEnvMap, w, roughnessToMip( roughness ) ).rgb;
#endif
}
