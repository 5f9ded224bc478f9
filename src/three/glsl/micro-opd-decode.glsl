// microOpdDecode — one micro OPD table value from its texel channels (normalised value,
// couples) and the table's meta (offset, range, width, height): returns (Δ/scale, couples) with
// Δ/scale = offset + range · value (nm of OPD per nm of scale) and couples = 0 where the
// direction does not enter the structure (total internal reflection): the caller then treats
// the point as a single wave.
vec2 microOpdDecode( vec2 texel, vec4 meta ) {
	return vec2( meta.x + meta.y * texel.x, texel.y < 0.5 ? 0.0 : 1.0 );
}
