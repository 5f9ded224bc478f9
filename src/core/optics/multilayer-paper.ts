/**
 * The paper's equal-wave model for a multilayer: a stack of
 * `repeat` identical periods reflects like m = repeat equal waves whose successive OPD is one
 * period's round trip, Δ = 2 Σ_k n_k d_k cosθ_k.
 *
 * To reuse the film's micro OPD tables (one index per table), a period is replaced by one layer
 * of the same optical thickness: thickness D = Σ d_k and effective index n_eff = Σ n_k d_k / D.
 * Approximation (labelled): exact at normal incidence; off normal, the refraction angle of
 * n_eff stands for each layer's own (the error grows with the index contrast and the angle).
 * Amplitudes are equal (the paper's model): no Fresnel weights, no phase shifts.
 */
import { checkNumber, ParameterError } from '../errors.js';

export interface EqualWavePeriod {
  /** Effective (real) index of the period, Σ n_k d_k / Σ d_k. */
  readonly nEffective: number;
  /** Period thickness Σ d_k, nm. */
  readonly periodNm: number;
  /** Round-trip OPD of one period at normal incidence, 2 Σ n_k d_k, nm. */
  readonly opdNormalNm: number;
}

/** Layers as {n (real, (0, 10]), thicknessNm (> 0, ≤ 1e5)}; complex indices are not allowed here (no absorption in the paper's model). */
export function equalWavePeriod(layers: readonly { n: number; thicknessNm: number }[]): EqualWavePeriod {
  if (!Array.isArray(layers) || layers.length < 1) throw new ParameterError('layers', 'must be a non-empty array of {n, thicknessNm}');
  let nd = 0, d = 0;
  layers.forEach((l, i) => {
    const n = checkNumber(`layers[${i}].n`, l.n, { min: 0, max: 10, minExclusive: true });
    const t = checkNumber(`layers[${i}].thicknessNm`, l.thicknessNm, { min: 0, max: 1e5, minExclusive: true, unit: 'nm' });
    nd += n * t; d += t;
  });
  return { nEffective: nd / d, periodNm: d, opdNormalNm: 2 * nd };
}
