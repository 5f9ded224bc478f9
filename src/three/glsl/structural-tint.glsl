// structuralTint — the hue of a base F0 with unit luminance: c / Y(c) (linear sRGB, Rec. 709
// luminance). The structure's reflectance is computed for one scalar substrate; a metal base's
// colour (glTF: the base colour is the metal's F0) tints it by this factor, an approximation.
// A grey F0 (every dielectric) gives (1, 1, 1): the structure's colour unchanged.
vec3 structuralTint( vec3 c ) {
	float y = dot( c, vec3( 0.2126729, 0.7151522, 0.072175 ) );
	return y > 1e-4 ? c / y : vec3( 1.0 );
}
