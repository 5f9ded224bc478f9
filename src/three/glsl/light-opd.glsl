// lightOpd — the OPD of every structure component for one light direction L (paper §3.1), given
// the eye's packed texels e0, e1 (componentTexels of E), which every light of a point shares;
// see structureOpdFromTexels for the returned layout. Both stages use it: the fragment stage for
// each light and the mirror direction, the vertex stage through structureOpd.
#include "component-texels.glsl"
#include "micro-opd-decode.glsl"
#include "structure-opd-from-texels.glsl"
vec4 lightOpd( vec3 L, vec3 N, vec3 T, vec3 B, vec4 e0, vec4 e1, float globalValue ) {
	vec4 l0, l1;
	componentTexels( L, N, T, B, l0, l1 );
	return structureOpdFromTexels( l0, l1, e0, e1, globalValue );
}
