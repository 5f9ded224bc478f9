/**
 * gratingOrderColor (glsl/grating-order-color.glsl) — T_m(λ*, w, sinθi) of order m ∈ {1, 2, 3}
 * (core grating-order-texture.ts): the order's efficiency × colour weights averaged over a
 * Pearson VII kernel of width w (nm) around λ* (nm). Bilinear in (λ*, log w) inside one sinθi
 * tile of 13 width rows (the coordinate is clamped to the tile's end rows, so the filter never
 * reads the next tile), linear between two sinθi tiles (two fetches). λ* outside the table:
 * dark (an approximation for very wide lobes); widths below the table read its narrowest (a
 * line's colour), above it T falls as 1/w (approximation).
 */
import { tsl } from './tsl.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, exp2, float, floor, log2, min, mix, select, vec2, vec3 } = tsl;

/** Rows of uGratingOrders: 3 orders × 17 sinθi samples × 13 widths. */
const ROWS = 663;

export function gratingOrderColor(s: StructureNodes, m: 1 | 2 | 3, lambdaStarNm: TslNode, widthNm: TslNode, sinThetaI: TslNode): TslNode {
  const meta = s.u('uGratingOrdersMeta');
  // texel coordinates as one multiply-add each, as the GLSL (the factors depend on uniforms only)
  const u = lambdaStarNm.sub(meta.x).mul(float(130).div(meta.y.sub(meta.x).mul(131))).add(0.5 / 131);
  const fwTable = log2(widthNm).mul(float(0.30103).div(meta.w)).sub(meta.z.div(meta.w));
  const tail = select(fwTable.greaterThan(12), exp2(meta.z.add(meta.w.mul(12)).mul(3.321928)).div(widthNm), float(1));
  const fw = clamp(fwTable, 0, 12);
  const fs = clamp(sinThetaI.mul(8).add(8), 0, 16);
  const s0 = min(floor(fs), 15);
  const y0 = s0.mul(13).add(fw).div(ROWS).add(((m - 1) * 17 * 13 + 0.5) / ROWS);
  const a = s.texel('uGratingOrders', vec2(u, y0)).rgb;
  const b = s.texel('uGratingOrders', vec2(u, y0.add(13 / ROWS))).rgb;
  const outside = lambdaStarNm.lessThan(meta.x).or(lambdaStarNm.greaterThan(meta.y));
  return select(outside, vec3(0), mix(a, b, fs.sub(s0)).mul(tail));
}
