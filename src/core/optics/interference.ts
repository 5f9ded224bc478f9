/**
 * Interference of m equal waves (paper §3.2): waves of equal amplitude, each delayed from the
 * previous one by the same optical path difference Δ. Their normalised reflectance at λ is
 *   R(λ) = |Σ_{k=0}^{m-1} e^{i 2π k Δ / λ}|² / m² = sin²(m φ/2) / (m² sin²(φ/2)),  φ = 2πΔ/λ,
 * which is 1 when Δ is a whole number of wavelengths and averages 1/m over Δ.
 * m = 1 is a single wave: R = 1 at every wavelength.
 */
import { checkInteger, checkNumber } from '../errors.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from '../colour/spectral-grid.js';

/** Largest number of waves accepted by the API (the reflectance texture may hold fewer rows). */
export const MAX_WAVES = 4096;

/**
 * R(λ) of m equal waves with successive OPD opdNm (any sign; R is even in Δ).
 * lambdaNm > 0, m integer ≥ 1. Closed form of the paper's sum; near φ = 2πk the limit 1 is used.
 */
export function equalWavesReflectance(opdNm: number, waves: number, lambdaNm: number): number {
  const halfPhi = (Math.PI * opdNm) / lambdaNm;
  const s = Math.sin(halfPhi);
  if (Math.abs(s) < 1e-9) return 1;
  const num = Math.sin(waves * halfPhi);
  return (num * num) / (waves * waves * s * s);
}

/** R(λ) of m equal waves on the package grid (360–830 nm, 1 nm). opdNm finite, waves in [1, MAX_WAVES]. */
export function equalWavesSpectrum(opdNm: number, waves: number): Float64Array {
  checkNumber('opdNm', opdNm, { unit: 'nm' });
  checkInteger('waves', waves, 1, MAX_WAVES);
  const out = new Float64Array(SAMPLE_COUNT);
  for (let i = 0; i < SAMPLE_COUNT; i++) out[i] = equalWavesReflectance(opdNm, waves, WAVELENGTHS_NM[i]);
  return out;
}
