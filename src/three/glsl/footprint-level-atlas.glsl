// footprintLevelAtlasPlacement — where whole level l of the footprint level atlas lies (core
// footprintLevelAtlasPlacement, footprint-level-atlas.ts) in a table of n Δ samples (a power of
// two): (first column, samples along Δ, shelf). Levels l < 7 (ATLAS_FULL_LEVELS) keep n samples
// on shelf l; from level 7 on pair p = ⌊(l − 7) / 2⌋ + 1 has n / 2^p samples, pair 1 side by side
// on shelf 7, every later pair on shelf 8 from column n − 4 n / 2^p.
#ifndef FOOTPRINT_LEVEL_ATLAS_PLACEMENT
#define FOOTPRINT_LEVEL_ATLAS_PLACEMENT
vec3 footprintLevelAtlasPlacement( float l, float n ) {
	if ( l < 7.0 ) return vec3( 0.0, n, l );
	int k = int( l ) - 7;
	int p = ( k >> 1 ) + 1;
	float samples = float( int( n ) >> p );
	float second = float( k & 1 );
	return p == 1 ? vec3( second * samples, samples, 7.0 ) : vec3( n - ( 4.0 - second ) * samples, samples, 8.0 );
}
#endif
