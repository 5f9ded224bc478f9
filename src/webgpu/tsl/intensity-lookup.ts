/**
 * intensityLookup (glsl/intensity-lookup.glsl) — the single-slit highlight sin²x/x², x = π u
 * (paper eq. 12), from the intensity texture over |u| ∈ [0, uMax], 0 beyond; INTENSITY_FORMULA
 * (the core's own texture): the function itself, x held at ≥ 10⁻³ (below it sinc² is within
 * 3.4·10⁻⁷ of 1: an approximation, labelled).
 */
import { tsl } from './tsl.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { abs, float, max, select, sin, vec2 } = tsl;

export function intensityLookup(s: StructureNodes, u: TslNode): TslNode {
  const meta = s.u('uIntensityMeta');
  const a = abs(u);
  let value: TslNode;
  if (s.intensityFormula) {
    const x = max(a.mul(Math.PI), 1e-3);
    const sincX = sin(x).div(x);
    value = sincX.mul(sincX);
  } else {
    const n = meta.y;
    value = s.texel('uIntensity', vec2(a.div(meta.x).mul(n.sub(1)).add(0.5).div(n), 0.5)).r;
  }
  return select(a.greaterThan(meta.x), float(0), value);
}
