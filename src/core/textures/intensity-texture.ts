/**
 * Intensity texture (paper §4.2, eq. 12, Fig. 3): the single-slit highlight sin²x / x²,
 * tabulated over u = x / π = a (sinθi + sinθo) / λref ∈ [0, uMax] (it is even in u).
 * The paper evaluates eq. 12 at one representative wavelength instead of per wavelength — an
 * approximation it states; λref (default 550 nm) is in the descriptor.
 * The renderer computes a (sinθi + sinθo) from the grating tables scaled by the slit width a.
 */
import { checkInteger, checkNumber } from '../errors.js';
import { singleSlitIntensity } from '../optics/grating.js';
import { textureFingerprint, type TextureData } from './texture-data.js';

export interface IntensityTextureOptions {
  /** Samples along u (default 1024, 2 … 8192). */
  samples?: number;
  /** Largest u = a (sinθi + sinθo)/λref (default 8: eight side lobes). */
  uMax?: number;
  /** Representative wavelength λref in nm (default 550, 360 … 830). */
  lambdaRefNm?: number;
}

/** Builds the intensity texture (see the module header); units and ranges in IntensityTextureOptions. */
export function buildIntensityTexture(options: IntensityTextureOptions = {}): TextureData {
  const samples = checkInteger('samples', options.samples ?? 1024, 2, 8192);
  const uMax = checkNumber('uMax', options.uMax ?? 8, { min: 0, max: 1000, minExclusive: true });
  const lambdaRefNm = checkNumber('lambdaRefNm', options.lambdaRefNm ?? 550, { min: 360, max: 830, unit: 'nm' });
  const data = new Float32Array(samples * 4);
  for (let i = 0; i < samples; i++) {
    const v = singleSlitIntensity((Math.PI * i * uMax) / (samples - 1));
    data[4 * i] = v; data[4 * i + 1] = v; data[4 * i + 2] = v; data[4 * i + 3] = 1;
  }
  const tex: TextureData = {
    name: 'intensity', description: 'Single-slit intensity sin²x/x², x = πu (paper eq. 12)', width: samples, height: 1, data,
    uAxis: { quantity: 'slit_opd_per_lambda', unit: '1', min: 0, max: uMax, samples, label: 'u = a(sinθi+sinθo)/λref' },
    vAxis: { quantity: 'none', unit: '1', min: 0, max: 0, samples: 1, label: '' },
    channels: ['intensity', 'intensity', 'intensity', 'unused'],
    meta: { lambdaRefNm, uMax, equation: 'paper eq. 12', lookup: 'intensity(|u|); beyond uMax the lobes are < 1/(π uMax)², treat as 0' },
  };
  built.set(tex, { uMax, fingerprint: textureFingerprint(tex, ['uMax', 'lambdaRefNm']) });
  return tex;
}

const built = new WeakMap<TextureData, { uMax: number; fingerprint: number }>();

/**
 * The formula behind a texture buildIntensityTexture made, unchanged since (texels and meta):
 * the single-slit sin²x / x², x = π u, over u ∈ [0, uMax], 0 beyond; null for any other
 * texture (edited in place, copied, loaded from files). A renderer may evaluate it instead of
 * reading the texture. Cost: one pass over the texels.
 */
export function intensityFormula(t: TextureData): { readonly kind: 'single-slit'; readonly uMax: number } | null {
  const b = built.get(t);
  if (!b || textureFingerprint(t, ['uMax', 'lambdaRefNm']) !== b.fingerprint) return null;
  return { kind: 'single-slit', uMax: b.uMax };
}
