// pointAttenuation — three.js's point-light falloff (inverse power with a smooth cut-off), so
// our point lights dim like MeshStandardMaterial's. distance and cutoff in scene units.
float pointAttenuation( float distance, float cutoff, float decay ) {
	float f = 1.0 / max( pow( distance, decay ), 0.01 );
	if ( cutoff > 0.0 ) {
		float q = clamp( 1.0 - pow( distance / cutoff, 4.0 ), 0.0, 1.0 );
		f *= q * q;
	}
	return f;
}
