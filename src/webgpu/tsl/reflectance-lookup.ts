/**
 * reflectanceLookup (glsl/reflectance-lookup.glsl) — R(|Δ|, v) from the reflectance texture
 * (paper §3.2, Fig. 7), linear sRGB. v is the row: paper amplitudes v = k + 1 for component k
 * (the row's centre), PHYSICAL_AMPLITUDES v = cosθi ∈ [0, 1] (rows interpolated). FILTER_OPD:
 * the mean of R over the pixel's Δ footprint w (nm) from the prefiltered texture at level
 * footprintLevel(w, w₁): paper rows stacked row-major, the bilinear filter blending the two
 * nearest levels; physical rows stacked level-major, read as two fetches (one per level, each
 * blending two cosθi rows) mixed here: the node materials use the 2D stack of levels, not its 3D
 * copy; where the structure's levels are the packed atlas (FOOTPRINT_LEVEL_ATLAS), each level's
 * Δ coordinate is its own (footprintLevelAtlasPlacement). Approximation (labelled): between levels the linear blend of the neighbouring widths'
 * means.
 */
import { tsl } from './tsl.js';
import { footprintLevel } from './footprint-level.js';
import { footprintLevelAtlasPlacement } from './footprint-level-atlas.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { abs, clamp, float, floor, min, mix, vec2 } = tsl;

export function reflectanceLookup(s: StructureNodes, opdNm: TslNode, v: TslNode, firstFootprintNm: TslNode, footprintNm: TslNode): TslNode {
  const meta = s.u('uReflectanceMeta');
  const n = meta.y, rows = meta.z;
  // u = |Δ| / Δmax through the uniform 1 / Δmax; x = the texel centre
  const u = min(abs(opdNm).mul(meta.w), 1);
  const x = u.mul(n.sub(1).div(n)).add(float(0.5).div(n));
  if (s.filterOpd) {
    const levels = s.u('uPrefilterMeta').x;
    const level = footprintLevel(footprintNm, firstFootprintNm, levels);
    const texelsY = rows.mul(levels);
    if (s.physical && s.levelAtlas) {
      const r = clamp(v, 0, 1).mul(rows.sub(1));
      const l0 = min(floor(level), levels.sub(2));
      const atlasY = rows.mul(s.u('uPrefilterMeta').w);
      const at = (l: TslNode) => {
        const a = footprintLevelAtlasPlacement(l, n);
        return s.texel('uReflectancePrefiltered', vec2(a.x.add(u.mul(a.y.sub(1))).add(0.5).div(n), a.z.mul(rows).add(r).add(0.5).div(atlasY))).rgb;
      };
      return mix(at(l0), at(l0.add(1)), level.sub(l0));
    }
    if (s.physical) {
      const r = clamp(v, 0, 1).mul(rows.sub(1));
      const l0 = min(floor(level), levels.sub(2));
      const c0 = s.texel('uReflectancePrefiltered', vec2(x, l0.mul(rows).add(r).add(0.5).div(texelsY))).rgb;
      const c1 = s.texel('uReflectancePrefiltered', vec2(x, l0.add(1).mul(rows).add(r).add(0.5).div(texelsY))).rgb;
      return mix(c0, c1, level.sub(l0));
    }
    return s.texel('uReflectancePrefiltered', vec2(x, v.sub(1).mul(levels).add(level).add(0.5).div(texelsY))).rgb;
  }
  const y = s.physical ? clamp(v, 0, 1).mul(rows.sub(1)).add(0.5).div(rows) : v.sub(0.5).div(rows);
  return s.texel('uReflectance', vec2(x, y)).rgb;
}
