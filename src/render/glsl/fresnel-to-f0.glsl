// fresnelToF0 — the F0 whose Schlick curve F0 + (1 − F0)(1 − cosθ)^5 (f90 = 1) passes through a
// reflectance F at cosθ: F0 = (F − x⁵) / (1 − x⁵), x = 1 − cosθ (as three.js's Schlick_to_F0).
// Lets three.js's split-sum environment BRDF (DFG) carry a reflectance evaluated at the view
// angle; an approximation: it bends R's angular dependence into Schlick's shape. Clamped to [0, 1].
vec3 fresnelToF0( vec3 F, float cosTheta ) {
	float x = clamp( 1.0 - cosTheta, 0.0, 1.0 );
	float x5 = x * x * x * x * x;
	return clamp( ( F - vec3( x5 ) ) / max( 1.0 - x5, 1e-4 ), 0.0, 1.0 );
}
