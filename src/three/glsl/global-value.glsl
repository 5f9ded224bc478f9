// globalValue — the global texture (paper §3.1, Fig. 6a) at surface coordinates uv: the
// normalised thickness the film scale multiplies; 1 without a global texture.
#include "table-sample.glsl"
float globalValue( vec2 uv ) {
#ifdef USE_GLOBAL_MAP
	return SC_TABLE_SAMPLE_WRAP_S( uGlobalMap, uv ).r;
#else
	return 1.0;
#endif
}
