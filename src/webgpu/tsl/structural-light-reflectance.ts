/**
 * structuralLightFresnel (glsl/structural-light-reflectance.glsl) — the F of three.js's GGX
 * BRDF for a light from L seen from V, given three.js's own Schlick F. Physical amplitudes:
 * F + strength · (R − R_bare) · tint (zero thickness gives three.js's F); the paper's equal
 * waves: mix(F, R · tint, strength). perLight: R at this light's Δ and facet angle L·H;
 * otherwise the mirror direction's R shared by every light (an approximation inside a narrow
 * highlight, where L is near the mirror direction).
 */
import { tsl } from './tsl.js';
import { bareReflectance } from './bare-reflectance.js';
import { lightOpd } from './light-opd.js';
import { structureColor } from './structure-color.js';
import type { StructuralPixelState } from './structural-setup.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, dot, max, mix, normalize } = tsl;

export function structuralLightFresnel(s: StructureNodes, st: StructuralPixelState, perLight: boolean, L: TslNode, V: TslNode, F: TslNode): TslNode {
  let R = st.mirrorF, bare = st.bareF;
  if (perLight) {
    const whiteInv = s.u('uWhiteInv');
    const cosI = clamp(dot(L, normalize(L.add(V))), 0, 1);
    const opd = lightOpd(s, L, st.N, st.T, st.B, st.e0, st.e1, st.globalValue);
    if (s.reflectanceChange) R = structureColor(s, opd, cosI, st.footprint).mul(whiteInv);
    else {
      R = max(structureColor(s, opd, cosI, st.footprint), 0).mul(whiteInv);
      if (s.physical) bare = max(bareReflectance(s, cosI), 0).mul(whiteInv);
    }
  }
  if (s.physical) return max(F.add(st.strength.mul(R.sub(bare)).mul(st.tintDirect)), 0);
  return mix(F, R.mul(st.tintDirect), st.strength);
}
