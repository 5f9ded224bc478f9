// opdTexelEncode — a packed micro OPD texel (in normalised, in couples, out normalised, out
// couples; see componentTexels) from the values Δ/scale (in, out) of a direction, encoded with
// the tables' own meta (offset, range, width, height) as the tables encode them, so that
// microOpdDecode reads a computed texel and a fetched one alike.
vec4 opdTexelEncode( vec2 perNm, float couples, vec4 inMeta, vec4 outMeta ) {
	return vec4( ( perNm.x - inMeta.x ) / inMeta.y, couples, ( perNm.y - outMeta.x ) / outMeta.y, couples );
}
