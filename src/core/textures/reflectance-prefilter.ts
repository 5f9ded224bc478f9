/**
 * Anti-aliasing of the reflectance lookup (an extension of the paper): where the OPD changes
 * faster than a pixel — thick films, grazing angles, gratings — the colour must be the average
 * of R(Δ, m) over the pixel's OPD footprint [Δ − w/2, Δ + w/2], not R at its centre.
 *
 * We store, per row m, the running integral of R along Δ (a 1-D summed-area table):
 *   I(Δ_i, m) = ∫_0^{Δ_i} R(Δ', m) dΔ'   (trapezoidal rule on the texture's own samples),
 * so any footprint costs two lookups: R̄ = (I(Δ + w/2) − I(Δ − w/2)) / w, with w taken from the
 * screen-space derivative of Δ. Because R is even in Δ, I is odd: I(−Δ) = −I(Δ).
 * Approximation: a box filter (not a pixel-shaped one), and I between texels is linear (what
 * the GPU's bilinear filter gives), i.e. R is taken piecewise-constant at scales below a texel —
 * so callers use the plain lookup when w is under about two texels.
 * Values are stored relative to the row's start (float32: the integral reaches ~Δmax, its
 * differences stay accurate to ~1e-7 relative, about 5e-4 in colour for w of one texel).
 */
import type { TextureData } from './texture-data.js';
import { ParameterError } from '../errors.js';

/** Builds I(Δ, m) from a reflectance texture (u axis Δ in nm from 0, rows m). Channels as the source; units colour·nm. */
export function buildReflectanceIntegralTexture(reflectance: TextureData): TextureData {
  if (reflectance.uAxis.quantity !== 'opd_nm' || reflectance.uAxis.min !== 0) {
    throw new ParameterError('reflectance', 'must be a reflectance texture with an OPD axis starting at 0 nm');
  }
  const { width: w, height: h } = reflectance;
  const step = (reflectance.uAxis.max - reflectance.uAxis.min) / (w - 1);
  const data = new Float32Array(w * h * 4);
  for (let j = 0; j < h; j++) {
    for (let c = 0; c < 4; c++) {
      let acc = 0;
      for (let i = 0; i < w; i++) {
        const o = (j * w + i) * 4 + c;
        if (i > 0) acc += 0.5 * step * (reflectance.data[o - 4] + reflectance.data[o]);
        data[o] = acc;
      }
    }
  }
  return {
    ...reflectance,
    name: `${reflectance.name}-integral`,
    description: `Running integral ∫_0^Δ R dΔ' of ${reflectance.name} along Δ, for footprint filtering`,
    data,
    channels: reflectance.channels.map((c) => `integral_${c}_nm`) as unknown as [string, string, string, string],
    meta: { ...reflectance.meta, integralOf: reflectance.name, filtered: 'R̄(Δ, w) = (I(|Δ| + w/2) − I(|Δ| − w/2)) / w, I odd in Δ' },
  };
}

/**
 * CPU version of the filtered lookup (what the shader does), for tests and the CPU model:
 * average of R over [Δ − w/2, Δ + w/2] from the integral texture, w > 0 in nm. `sample` is a
 * bilinear lookup of the integral texture at (Δ ≥ 0, m).
 */
export function filteredReflectance(sample: (opdNm: number) => number, opdNm: number, footprintNm: number): number {
  const odd = (x: number) => (x < 0 ? -sample(-x) : sample(x));
  return (odd(opdNm + footprintNm / 2) - odd(opdNm - footprintNm / 2)) / footprintNm;
}
