/**
 * domainNormal (glsl/domain-normal.glsl) — the structure normal of a crystal domain (an opal's
 * (111) lattice planes): the surface normal N tilted by the global texture's G, B channels, the
 * plane normal's components along the surface frame (T, B) (|(G, B)| = sin of the tilt; core
 * opal.ts). It replaces N for the OPD lookups, the light lobes and the mirror direction.
 */
import { tsl } from './tsl.js';
import { surfaceFrame } from './surface-frame.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { cross, dot, max, normalize, select, sqrt } = tsl;

export function domainNormal(s: StructureNodes, N: TslNode, tangent: TslNode, uv: TslNode): TslNode {
  const T = surfaceFrame(N, tangent.xyz);
  const B = cross(N, T).mul(select(tangent.w.lessThan(0), -1, 1));
  const g = s.texel('uGlobalMap', uv, 'wrap-s').gb;
  const c = sqrt(max(dot(g, g).oneMinus(), 0));
  return normalize(T.mul(g.x).add(B.mul(g.y)).add(N.mul(c)));
}
