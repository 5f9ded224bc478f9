// table-sample.glsl — SC_TABLE_SAMPLE( t, uv ), SC_TABLE_SAMPLE_3D( t, uvw ) and
// SC_TABLE_SAMPLE_WRAP_S( t, uv ): level 0 of one of the structure's 32-bit float tables (the
// last for the global texture, which repeats along s), linearly filtered. The GPU's filter, or with
// MANUAL_FILTER the same filter by hand (textureBilinear, textureBilinearWrapS,
// textureTrilinear): on a WebGL2 renderer without OES_texture_float_linear a float texture
// with a linear filter is incomplete and every read of it is black. The tables have no
// mipmaps, so the explicit level 0 is the level every read takes.
#ifndef TABLE_SAMPLE
#define TABLE_SAMPLE
#include "texture-bilinear.glsl"
#include "texture-bilinear-wrap-s.glsl"
#include "texture-trilinear.glsl"
#ifdef MANUAL_FILTER
#define SC_TABLE_SAMPLE( t, uv ) textureBilinear( t, uv )
#define SC_TABLE_SAMPLE_3D( t, uvw ) textureTrilinear( t, uvw )
#define SC_TABLE_SAMPLE_WRAP_S( t, uv ) textureBilinearWrapS( t, uv )
#else
#define SC_TABLE_SAMPLE( t, uv ) texture( t, uv )
#define SC_TABLE_SAMPLE_3D( t, uvw ) texture( t, uvw )
#define SC_TABLE_SAMPLE_WRAP_S( t, uv ) textureLod( t, uv, 0.0 )
#endif
#endif
