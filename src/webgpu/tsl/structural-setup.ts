/**
 * structuralSetup (glsl/structural-setup.glsl) — once per pixel, before three.js's lights: the
 * frame (N = three.js's shading normal, normal maps included; V = the view direction; p = the
 * view-space position), the eye's texels, the global value, the structure's reflectance in the
 * mirror direction reflect(−V, N) relative to a white reflector (× uWhiteInv) and, with
 * physical amplitudes, the bare base's (Δ = 0), the blend weight and the tint of the direct
 * lights (structuralTint of three.js's blended specular colour). The derivatives (footprint,
 * uv frame) are taken here, in uniform control flow.
 */
import { tsl } from './tsl.js';
import { bareReflectance } from './bare-reflectance.js';
import { componentTexels } from './component-texels.js';
import { globalValue } from './global-value.js';
import { lightOpd } from './light-opd.js';
import { structureColor } from './structure-color.js';
import { structureDirection, type DirectionNodes } from './structure-direction.js';
import { structureOpdFromTexels } from './structure-opd-from-texels.js';
import { structuralTint } from './structural-tint.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, dot, fwidth, max, reflect, uv, vec2, vec3 } = tsl;

/** What a material adds to its structure: the blend weight (float node, with its map's R multiplied in) and the direction. */
export interface StructuralShadingInput {
  strength: TslNode;
  direction: DirectionNodes;
}

/** The per-pixel state every light reads (structural-pbr-state.glsl). */
export interface StructuralPixelState {
  N: TslNode; T: TslNode; B: TslNode;
  e0: TslNode; e1: TslNode;
  globalValue: TslNode;
  footprint: TslNode;
  mirrorF: TslNode; bareF: TslNode;
  strength: TslNode;
  tintDirect: TslNode;
}

export function structuralSetup(s: StructureNodes, input: StructuralShadingInput, N: TslNode, V: TslNode, p: TslNode, specularBlended: TslNode): StructuralPixelState {
  const [T, B] = s.isotropic ? [vec3(0), vec3(0)] : structureDirection(input.direction, N, p);
  const g = globalValue(s, uv()).toVar();
  const [e0, e1] = componentTexels(s, V, N, T, B);
  const mirrorOpd = (s.isotropic ? structureOpdFromTexels(s, e0, e1, e0, e1, g) : lightOpd(s, reflect(V.negate(), N), N, T, B, e0, e1, g)).toVar();
  const footprint = (s.filterOpd ? fwidth(mirrorOpd.xy) : vec2(0)).toVar();
  const cosV = clamp(dot(N, V), 0, 1);
  const whiteInv = s.u('uWhiteInv');
  // REFLECTANCE_CHANGE: the lookup is R − R_bare (core reflectance-change.ts, clamped at its texels), the bare base 0
  const mirrorF = (s.reflectanceChange ? structureColor(s, mirrorOpd, cosV, footprint) : max(structureColor(s, mirrorOpd, cosV, footprint), 0)).mul(whiteInv).toVar();
  const bareF = s.reflectanceChange ? vec3(0) : s.physical ? max(bareReflectance(s, cosV), 0).mul(whiteInv).toVar() : vec3(1);
  return {
    N, T, B, e0, e1, globalValue: g, footprint, mirrorF, bareF,
    strength: clamp(input.strength, 0, 1).toVar(),
    tintDirect: structuralTint(specularBlended).toVar(),
  };
}
