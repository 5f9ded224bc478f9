/**
 * componentTexels (glsl/component-texels.glsl) — the packed micro OPD texels of every structure
 * component for one direction D at (D·N ∈ [0, 1], D·U ∈ [−1, 1]), U the component's axis
 * (mix(T, B, uAxis)). Returns [t0, t1]; t1 is 0 for a one-component structure.
 */
import { tsl } from './tsl.js';
import { componentTexel } from './component-texel.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, dot, mix, vec2, vec4 } = tsl;

export function componentTexels(s: StructureNodes, D: TslNode, N: TslNode, T: TslNode, B: TslNode): [TslNode, TslNode] {
  const dn = clamp(dot(D, N), 0, 1);
  const x = (k: 0 | 1) => vec2(dn, dot(D, mix(T, B, s.u(`uAxis${k}`))));
  const t0 = componentTexel(s, 0, x(0)).toVar();
  const t1 = s.components > 1 ? componentTexel(s, 1, x(1)).toVar() : vec4(0);
  return [t0, t1];
}
