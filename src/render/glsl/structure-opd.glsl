// structureOpd — the OPD of every structure component for one light direction L and the eye E
// (paper §3.1); see structureOpdFromTexels for the returned layout. Used per vertex, where
// there is nothing to share between lights.
#include "component-texels.glsl"
#include "micro-opd-decode.glsl"
#include "structure-opd-from-texels.glsl"
vec4 structureOpd( vec3 L, vec3 E, vec3 N, vec3 T, vec3 B, float globalValue ) {
	vec4 l0, l1, e0, e1;
	componentTexels( L, N, T, B, l0, l1 );
	componentTexels( E, N, T, B, e0, e1 );
	return structureOpdFromTexels( l0, l1, e0, e1, globalValue );
}
