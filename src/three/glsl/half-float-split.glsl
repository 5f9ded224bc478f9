// halfFloatSplit — x > 0 as the sum of two half floats (IEEE 754 binary16, 11-bit significand):
// hi = x rounded to the nearest half float of its binade (exactly representable, so stored
// exactly in a half-float target), lo = x − hi (|lo| ≤ half a unit in the last place of hi,
// stored rounded to 2⁻¹¹ of itself). hi + lo, filtered channel by channel (filtering is linear),
// gives x to about 2⁻²² of it. The same rule as the node materials' halfFloatSplit.
#ifndef HALF_FLOAT_SPLIT_FN
#define HALF_FLOAT_SPLIT_FN
vec2 halfFloatSplit( float x ) {
	// the binade's lower power of two 2^e ≤ x < 2^(e + 1), corrected where log2 rounds across it
	float guess = exp2( floor( log2( x ) ) );
	float low = x < guess ? 0.5 * guess : ( x >= 2.0 * guess ? 2.0 * guess : guess );
	float ulp = low / 1024.0;
	float hi = round( x / ulp ) * ulp;
	return vec2( hi, x - hi );
}
#endif
