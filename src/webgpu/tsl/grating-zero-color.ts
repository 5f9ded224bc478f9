/**
 * gratingZeroColor (glsl/grating-zero-color.glsl) — the zero order's colour Z(sinθi) = ∫ η₀ w̄ dλ
 * of a physically based grating (linear sRGB relative to white) at sinθi = U·L, linear between
 * the 17 samples over [−1, 1] (texel centres on the ends): row 0 of uGratingZero.
 */
import { tsl } from './tsl.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, vec2 } = tsl;

/** The texture coordinate of sinθi ∈ [−1, 1] on the grating tables' 17 sinθi samples (texel centres on the ends). */
export function gratingSinCoordinate(sinThetaI: TslNode): TslNode {
  // (clamp((sinθi + 1) / 2, 0, 1) · 16 + 0.5) / 17 as one multiply-add, as the GLSL
  return clamp(sinThetaI.mul(8 / 17).add(8.5 / 17), 0.5 / 17, 16.5 / 17);
}

export function gratingZeroColor(s: StructureNodes, sinThetaI: TslNode): TslNode {
  return s.texel('uGratingZero', vec2(gratingSinCoordinate(sinThetaI), 0.25)).rgb;
}
