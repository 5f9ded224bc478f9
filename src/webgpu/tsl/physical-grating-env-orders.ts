/**
 * physicalGratingEnvOrders (glsl/physical-grating-env-orders.glsl) — the environment seen
 * through the diffraction orders ±1…±3 of a physically based grating: order m of wavelength λ
 * reaches E from the direction L whose tangential part is −E_t + (mλ/Λ) U (the grating
 * equation); per band b the direction is taken at one wavelength uGratingBandNm[b]
 * (approximation: the band's light arrives from one direction) and the radiance there,
 * radiance(L) (gratingIblRadiance at a roughness), is weighted by B_{m,b}(U·L). Under a uniform
 * environment this adds Σ_m ∫ η_m w̄ dλ exactly. m < 0 is order |m| of −U. Directions with no
 * real L (|L_t| ≥ 1) add nothing. E, N, U: view space, unit. U lies in the plane of N, so
 * |L_t|² = |E_t|² − 2c E_t·U + c² and U·L = c − E_t·U are scalars, and L = c U − E_t + √(1 − |L_t|²) N
 * is built in world space from three vectors taken there once (as the GLSL builds it in the
 * environment's frame). fetch(w) reads the environment along a world-space w of any length,
 * unscaled; the sum is × scale once (the material's envMapIntensity).
 */
import { tsl } from './tsl.js';
import { gratingBandColor } from './grating-band-color.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { cameraWorldMatrix, dot, max, select, sqrt, vec3, vec4 } = tsl;

export function physicalGratingEnvOrders(s: StructureNodes, E: TslNode, N: TslNode, U: TslNode, fetch: (w: TslNode) => TslNode, scale: TslNode): TslNode {
  const bandPerPitch = s.u('uGratingBandNm').div(s.u('uGratingPitchNm')).toVar();
  const Et = E.sub(N.mul(dot(E, N))).toVar();
  const e2 = dot(Et, Et).toVar(), eu = dot(Et, U).toVar();
  const world = (v: TslNode) => cameraWorldMatrix.mul(vec4(v, 0)).xyz.toVar();
  const wEt = world(Et), wU = world(U), wN = world(N);
  const bands = [bandPerPitch.x, bandPerPitch.y, bandPerPitch.z];
  let sum: TslNode = vec3(0);
  for (const sign of [1, -1]) {
    const eus = eu.mul(sign);
    for (const m of [1, 2, 3] as const) {
      for (const b of [0, 1, 2] as const) {
        const c = bands[b].mul(m);
        const t2 = e2.sub(c.mul(2).mul(eus)).add(c.mul(c)).toVar();
        const w = wU.mul(c.mul(sign)).sub(wEt).add(wN.mul(sqrt(max(t2.oneMinus(), 0))));
        sum = sum.add(select(t2.lessThan(1), gratingBandColor(s, m, b, c.sub(eus)).mul(fetch(w)), vec3(0)));
      }
    }
  }
  return sum.mul(scale);
}
