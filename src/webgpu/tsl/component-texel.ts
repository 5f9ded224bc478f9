/**
 * componentTexel (glsl/component-texel.glsl) — component k's packed micro OPD texel for a
 * direction with x = (D·N ∈ [0, 1], D·U ∈ [−1, 1]): fetched from the table (formula 0, bilinear
 * at (D·N, (D·U + 1) / 2), texel centres on the axis end points; normalised values), or computed
 * from the formula the core's unchanged table samples and returned decoded, (Δin/scale, couples,
 * Δout/scale, couples): 1 a thin film (uOpdFormula = (n_f, n_a)), 2 a grating (paper eq. 11:
 * Δ/d = D·U in and out), 3 a constant (uOpdFormula = (in, out)). The formula is a switch of the
 * structure; structureOpdFromTexels decodes only a fetched texel.
 */
import { tsl } from './tsl.js';
import { thinFilmOpdTexel } from './thin-film-opd-texel.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, float, vec2, vec4 } = tsl;

export function componentTexel(s: StructureNodes, k: 0 | 1, x: TslNode): TslNode {
  const formula = s.formulas[k];
  if (formula === 1) return thinFilmOpdTexel(x.x, s.u(`uOpdFormula${k}`));
  if (formula === 2) return vec4(x.y, float(1), x.y, float(1));
  if (formula === 3) { const p = s.u(`uOpdFormula${k}`); return vec4(p.x, float(1), p.y, float(1)); }
  const inMeta = s.u(`uOpdInMeta${k}`);
  return s.texel(`uOpd${k}`, vec2(x.x, clamp(x.y.mul(0.5).add(0.5), 0, 1)).mul(inMeta.zw.sub(1)).add(0.5).div(inMeta.zw));
}
