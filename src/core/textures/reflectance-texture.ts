/**
 * The reflectance texture R(Δ, m) of the paper's §3.2 (Fig. 3, Fig. 7): texel (Δ, m) holds the
 * linear-sRGB colour of m equal waves with successive OPD Δ (interference.ts), integrated
 * against the CIE 1931 functions and the light's spectrum S (eq. 1–4; S = E by default, the
 * paper's case), through the paper's XYZ→RGB matrix. Unclipped linear sRGB; alpha holds Y.
 *
 * u axis: Δ from 0 to opdMaxNm (R is even in Δ: look up |Δ|). v axis: m = 1 … maxWaves, one
 * row per whole m (sample rows at their centres: m is not interpolated).
 */
import { XYZ_TO_LINEAR_SRGB, xyzToLinearSRGB, xyzWeights } from '../colour/colorimetry.js';
import { checkInteger, checkNumber } from '../errors.js';
import { parseIlluminant, type Illuminant } from '../colour/illuminants.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from '../colour/spectral-grid.js';
import { tabulateSpectralExponential } from '../colour/spectral-fourier.js';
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

interface CheckedReflectanceOptions { opdMaxNm: number; maxWaves: number; width: number; illuminant: Illuminant }

function checkReflectanceOptions(options: ReflectanceTextureOptions): CheckedReflectanceOptions {
  return {
    opdMaxNm: checkNumber('opdMaxNm', options.opdMaxNm ?? DEFAULT_OPD_MAX_NM, { min: 0, max: 1e6, minExclusive: true, unit: 'nm' }),
    maxWaves: checkInteger('maxWaves', options.maxWaves ?? DEFAULT_MAX_WAVES, 1, 256),
    width: checkInteger('opdSamples', options.opdSamples ?? DEFAULT_OPD_SAMPLES, 2, 8192),
    illuminant: typeof options.illuminant === 'string' ? parseIlluminant(options.illuminant) : options.illuminant ?? parseIlluminant('E'),
  };
}

/**
 * Builds R(Δ, m) through the cosine series of m equal waves (interference.ts, eq. 5–7):
 *   R_m(Δ) = sin²(mπΔ/λ) / (m² sin²(πΔ/λ)) = (1/m²) [m + 2 Σ_{p=1}^{m−1} (m − p) cos(2π pΔ/λ)],
 * so each tristimulus value is X_m(Δ) = (1/m²) [m W_x + 2 Σ_p (m − p) C_x(pΔ)] with
 * W_x = Σ_k w_x[k] and C_x(s) = Re E_x(s) of spectral-fourier.ts, tabulated once per light at
 * s = n · Δstep (pΔ of texel i is the grid point p·i). Same table as
 * buildReflectanceTextureExact up to the envelope interpolation of spectral-fourier.ts
 * (ΔE2000 ≤ 0.05 at every texel, test/texture-build-accuracy.test.ts); ≈ 30× faster.
 */
export function buildReflectanceTexture(options: ReflectanceTextureOptions = {}): TextureData {
  const c = checkReflectanceOptions(options);
  const { opdMaxNm, maxWaves, width, illuminant } = c;
  const { wx, wy, wz } = xyzWeights(illuminant);
  let Wx = 0, Wy = 0, Wz = 0;
  for (let k = 0; k < SAMPLE_COUNT; k++) { Wx += wx[k]; Wy += wy[k]; Wz += wz[k]; }
  const stepNm = opdMaxNm / (width - 1);
  const table = tabulateSpectralExponential(wx, wy, wz, stepNm, Math.max(1, (maxWaves - 1) * (width - 1) + 1), true);
  const v = table.values;
  const data = new Float32Array(width * maxWaves * 4);
  const M = XYZ_TO_LINEAR_SRGB;
  for (let i = 0; i < width; i++) {
    // Running sums over p < m of C(p i) and p C(p i): Σ_{p<m} (m − p) C = m S0 − S1.
    let s0x = 0, s0y = 0, s0z = 0, s1x = 0, s1y = 0, s1z = 0;
    for (let m = 1; m <= maxWaves; m++) {
      if (m > 1) {
        const p = m - 1, n = p * i * 3;
        const x = v[n], y = v[n + 1], z = v[n + 2];
        s0x += x; s0y += y; s0z += z; s1x += p * x; s1y += p * y; s1z += p * z;
      }
      const inv = 1 / (m * m);
      const X = (m * Wx + 2 * (m * s0x - s1x)) * inv, Y = (m * Wy + 2 * (m * s0y - s1y)) * inv, Z = (m * Wz + 2 * (m * s0z - s1z)) * inv;
      const o = ((m - 1) * width + i) * 4;
      data[o] = M[0] * X + M[1] * Y + M[2] * Z; data[o + 1] = M[3] * X + M[4] * Y + M[5] * Z; data[o + 2] = M[6] * X + M[7] * Y + M[8] * Z; data[o + 3] = Y;
    }
  }
  return reflectanceTextureData(c, data);
}

/**
 * Builds R(Δ, m) by direct evaluation on the 1 nm grid (exact for the model, no approximation):
 * the reference of buildReflectanceTexture, ≈ 0.3 s at the default size.
 */
export function buildReflectanceTextureExact(options: ReflectanceTextureOptions = {}): TextureData {
  const c = checkReflectanceOptions(options);
  const { opdMaxNm, maxWaves, width } = c;
  const { wx, wy, wz } = xyzWeights(c.illuminant);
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
  return reflectanceTextureData(c, data);
}

function reflectanceTextureData(c: CheckedReflectanceOptions, data: Float32Array): TextureData {
  const { opdMaxNm, maxWaves, width, illuminant } = c;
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
