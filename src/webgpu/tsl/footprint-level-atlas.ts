/**
 * footprintLevelAtlasPlacement (glsl/footprint-level-atlas.glsl) — where whole level l of the
 * footprint level atlas lies (core footprintLevelAtlasPlacement) in a table of n Δ samples (a
 * power of two): vec3(first column, samples along Δ, shelf). Levels l < 7 (ATLAS_FULL_LEVELS)
 * keep n samples on shelf l; from level 7 on pair p = ⌊(l − 7) / 2⌋ + 1 has n / 2^p samples,
 * pair 1 side by side on shelf 7, every later pair on shelf 8 from column n − 4 n / 2^p.
 */
import { tsl } from './tsl.js';
import type { TslNode } from './structure-nodes.js';

const { exp2, float, floor, select, vec3 } = tsl;

export function footprintLevelAtlasPlacement(l: TslNode, n: TslNode): TslNode {
  const p = floor(l.sub(7).mul(0.5)).add(1);
  const samples = n.mul(exp2(p.negate()));
  const second = l.sub(5).sub(p.mul(2));
  const paired = select(p.equal(1), vec3(second.mul(samples), samples, 7), vec3(n.sub(samples.mul(4)).add(second.mul(samples)), samples, 8));
  return select(l.lessThan(7), vec3(float(0), n, l), paired);
}
