// structureOpd — the OPD of every structure component for one light direction L and the eye E
// (paper §3.1); see structureOpdFromTexels for the returned layout. Used per vertex, where
// there is nothing to share between lights.
#include "component-texels.glsl"
#include "light-opd.glsl"
vec4 structureOpd( vec3 L, vec3 E, vec3 N, vec3 T, vec3 B, float globalValue ) {
	vec4 e0, e1;
	componentTexels( E, N, T, B, e0, e1 );
	return lightOpd( L, N, T, B, e0, e1, globalValue );
}
