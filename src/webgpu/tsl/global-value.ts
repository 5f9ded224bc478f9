/**
 * globalValue (glsl/global-value.glsl) — the global texture (paper §3.1, Fig. 6a) at uv: the
 * normalised thickness the film scale multiplies (repeating along s); 1 without a global texture.
 */
import { tsl } from './tsl.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { float } = tsl;

export function globalValue(s: StructureNodes, uv: TslNode): TslNode {
  return s.useGlobalMap ? s.texel('uGlobalMap', uv, 'wrap-s').r : float(1);
}
