/**
 * The reflectance texture R(Δ, m) of the paper's §3.2 (Fig. 3, Fig. 7): texel (Δ, m) holds the
 * linear-sRGB colour of m equal waves with successive OPD Δ (interference.ts), integrated
 * against the CIE 1931 functions and the light's spectrum S (eq. 1–4; S = E by default, the
 * paper's case), through the paper's XYZ→RGB matrix. Unclipped linear sRGB; alpha holds Y.
 *
 * u axis: Δ from 0 to opdMaxNm (R is even in Δ: look up |Δ|). v axis: m = 1 … maxWaves, one
 * row per whole m (sample rows at their centres: m is not interpolated).
 */
import { xyzToLinearSRGB, xyzWeights } from '../colour/colorimetry.js';
import { checkInteger, checkNumber } from '../errors.js';
import { parseIlluminant, type Illuminant } from '../colour/illuminants.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from '../colour/spectral-grid.js';
import type { TextureData } from './texture-data.js';

export interface ReflectanceTextureOptions {
  /** Largest OPD in nm (default DEFAULT_OPD_MAX_NM). */
  opdMaxNm?: number;
  /** Rows m = 1 … maxWaves (default 32, at least 1, at most 256). */
  maxWaves?: number;
  /** Texels along Δ (default DEFAULT_OPD_SAMPLES, 2 … 8192 = WebGL2's common MAX_TEXTURE_SIZE). */
  opdSamples?: number;
  /** Light spectrum S of eq. 1–4 (default E, the paper's). */
  illuminant?: Illuminant | string;
}

/**
 * Default Δmax: the largest eq. 9 + eq. 10 sum for a 1400 nm film of n_f ≤ 1.5 in air at any
 * pair of angles, 1400 · (1.5 + 1.5²/√(1.5² − 1)) = 4918 nm, rounded up; it also covers a CD
 * (d (sinθi + sinθo) < 2 · 1600 nm).
 */
export const DEFAULT_OPD_MAX_NM = 5000;
export const DEFAULT_MAX_WAVES = 32;
export const DEFAULT_OPD_SAMPLES = 6144;

/** Builds R(Δ, m) by direct evaluation on the 1 nm grid (exact for the model, no approximation). */
export function buildReflectanceTexture(options: ReflectanceTextureOptions = {}): TextureData {
  const opdMaxNm = checkNumber('opdMaxNm', options.opdMaxNm ?? DEFAULT_OPD_MAX_NM, { min: 0, max: 1e6, minExclusive: true, unit: 'nm' });
  const maxWaves = checkInteger('maxWaves', options.maxWaves ?? DEFAULT_MAX_WAVES, 1, 256);
  const width = checkInteger('opdSamples', options.opdSamples ?? DEFAULT_OPD_SAMPLES, 2, 8192);
  const illuminant = typeof options.illuminant === 'string' ? parseIlluminant(options.illuminant) : options.illuminant ?? parseIlluminant('E');
  const { wx, wy, wz } = xyzWeights(illuminant);
  const invLambdaPi = new Float64Array(SAMPLE_COUNT);
  for (let k = 0; k < SAMPLE_COUNT; k++) invLambdaPi[k] = Math.PI / WAVELENGTHS_NM[k];
  const data = new Float32Array(width * maxWaves * 4);
  const X = new Float64Array(maxWaves), Y = new Float64Array(maxWaves), Z = new Float64Array(maxWaves);
  for (let i = 0; i < width; i++) {
    const opdNm = (i * opdMaxNm) / (width - 1);
    X.fill(0); Y.fill(0); Z.fill(0);
    for (let k = 0; k < SAMPLE_COUNT; k++) {
      const half = opdNm * invLambdaPi[k];
      const s = Math.sin(half);
      const ax = wx[k], ay = wy[k], az = wz[k];
      if (Math.abs(s) < 1e-9) {
        // Δ a whole number of wavelengths: every wave in phase, R = 1 (m² before the 1/m²).
        for (let m = 0; m < maxWaves; m++) { const n2 = (m + 1) * (m + 1); X[m] += n2 * ax; Y[m] += n2 * ay; Z[m] += n2 * az; }
        continue;
      }
      // sin(m·half) by the Chebyshev recurrence sin((m+1)x) = 2 cos x sin(mx) − sin((m−1)x);
      // R_m = sin²(m·half) / (m² sin² half), the 1/m² applied after the sum.
      const twoC = 2 * Math.cos(half), inv = 1 / (s * s);
      let prev = 0, cur = s;
      for (let m = 0; m < maxWaves; m++) {
        const q = cur * cur * inv;
        X[m] += q * ax; Y[m] += q * ay; Z[m] += q * az;
        const next = twoC * cur - prev;
        prev = cur; cur = next;
      }
    }
    for (let m = 0; m < maxWaves; m++) {
      const n2 = (m + 1) * (m + 1);
      const rgb = xyzToLinearSRGB([X[m] / n2, Y[m] / n2, Z[m] / n2]);
      const o = (m * width + i) * 4;
      data[o] = rgb[0]; data[o + 1] = rgb[1]; data[o + 2] = rgb[2]; data[o + 3] = Y[m] / n2;
    }
  }
  return {
    name: 'reflectance',
    description: `Linear-sRGB colour of m equal waves with successive OPD Δ under illuminant ${illuminant.name} (paper §3.2, Fig. 7)`,
    width,
    height: maxWaves,
    data,
    uAxis: { quantity: 'opd_nm', unit: 'nm', min: 0, max: opdMaxNm, samples: width, label: 'OPD Δ (nm)' },
    vAxis: { quantity: 'waves', unit: '1', min: 1, max: maxWaves, samples: maxWaves, label: 'waves m' },
    channels: ['linear_srgb_r', 'linear_srgb_g', 'linear_srgb_b', 'cie_y'],
    meta: { illuminant: illuminant.name, opdMaxNm, maxWaves, colourSpace: 'linear sRGB (paper matrix), unclipped; Y of a perfect reflector = 1', lookup: 'R(|Δ|); rows are whole m, sample at row centres' },
  };
}
