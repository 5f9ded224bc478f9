// spectralReflectance — the spectral reference (no reflectance texture): the product of the
// components' m-equal-wave spectra R(λ) = sin²(m π Δ/λ) / (m² sin²(π Δ/λ)) integrated against
// CIE 1931 × light spectrum at SPECTRAL_SAMPLES wavelengths (weights w sum to Y = 1 for a
// perfect reflector), then the paper's XYZ → linear sRGB matrix. Same model as the texture,
// evaluated directly; the ground truth of the tests and the benchmark's baseline.
#ifdef SPECTRAL_REFERENCE
#include "equal-waves.glsl"
vec3 spectralReflectance( vec4 opd ) {
	vec3 xyz = vec3( 0.0 );
	for ( int k = 0; k < SPECTRAL_SAMPLES; k ++ ) {
		vec4 w = texelFetch( uSpectralWeights, ivec2( k, 0 ), 0 );
		float inv = w.w; // π / λ, precomputed
		float r = equalWaves( opd.x * inv, uWaves0 );
#if NUM_COMPONENTS > 1
		r *= equalWaves( opd.y * inv, uWaves1 );
#endif
		xyz += r * w.xyz;
	}
	// the paper's matrix (columns as GLSL stores them)
	mat3 m = mat3( 3.240479, -0.969256, 0.055648, -1.537150, 1.875992, -0.204043, -0.498535, 0.041556, 1.057311 );
	return m * xyz;
}
#endif
