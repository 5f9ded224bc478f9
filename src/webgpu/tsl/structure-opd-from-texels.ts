/**
 * structureOpdFromTexels (glsl/structure-opd-from-texels.glsl) — the OPD of every component
 * (paper §3.1: Δ = scale · global · (micro_in(L) + micro_out(E))) from the packed texels of the
 * light (l0, l1) and the eye (e0, e1); Δ = 0 where a direction does not couple. Returns
 * (Δ0 nm, Δ1 nm, intensity argument u = a (D·U_L + D·U_E) / λref (paper eq. 12), 0). A
 * fetched texel (formula 0) is decoded with its table's meta; a computed one already holds
 * (Δ/scale, couples) (componentTexel).
 */
import { tsl } from './tsl.js';
import { microOpdDecode } from './micro-opd-decode.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { float, mix, vec4 } = tsl;

export function structureOpdFromTexels(s: StructureNodes, l0: TslNode, l1: TslNode, e0: TslNode, e1: TslNode, globalValue: TslNode): TslNode {
  const component = (k: 0 | 1, l: TslNode, e: TslNode) => {
    const fetched = s.formulas[k] === 0;
    const din = fetched ? microOpdDecode(l.xy, s.u(`uOpdInMeta${k}`)) : l.xy, dout = fetched ? microOpdDecode(e.zw, s.u(`uOpdOutMeta${k}`)) : e.zw;
    const perNm = din.x.add(dout.x);
    const opd = (s.useGlobalMap ? s.u(`uScale${k}`).mul(mix(float(1), globalValue, s.u(`uGlobal${k}`))) : s.u(`uScale${k}`)).mul(perNm).mul(din.y).mul(dout.y);
    return { opd, perNm };
  };
  const c0 = component(0, l0, e0);
  let opd1: TslNode = float(0), perNm = c0.perNm, u: TslNode = float(0);
  if (s.components > 1) {
    const c1 = component(1, l1, e1);
    opd1 = c1.opd;
    if (s.useIntensity) perNm = mix(perNm, c1.perNm, s.u('uIntensityComponent'));
  }
  // paper eq. 12 at one wavelength λref (the paper's stated simplification)
  if (s.useIntensity) u = perNm.mul(s.u('uIntensityMeta').z.div(s.u('uIntensityMeta').w));
  return vec4(c0.opd, opd1, u, 0);
}
