/**
 * structuralLightBrdf (glsl/structural-light-brdf.glsl) — for a structure whose colour lies in
 * its diffraction orders (gratings, the own lobe), the specular BRDF of a light from L seen from
 * V: the reflectance R(Δ_L) at the facet angle L·H, tinted (the paper's shading: R × light
 * colour × N·L). Each light's own Δ.
 */
import { tsl } from './tsl.js';
import { lightOpd } from './light-opd.js';
import { structureColor } from './structure-color.js';
import type { StructuralPixelState } from './structural-setup.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, dot, max, normalize } = tsl;

export function structuralLightBrdf(s: StructureNodes, st: StructuralPixelState, L: TslNode, V: TslNode): TslNode {
  const opd = lightOpd(s, L, st.N, st.T, st.B, st.e0, st.e1, st.globalValue);
  const cosI = clamp(dot(L, normalize(L.add(V))), 0, 1);
  return max(structureColor(s, opd, cosI, st.footprint), 0).mul(s.u('uWhiteInv').mul(st.tintDirect));
}
