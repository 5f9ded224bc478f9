/**
 * Texture representation of the physical (Fresnel) mode, issue 4 item 1 and item 2. The
 * renderer stays generic: it samples 2D tables; only what the axes mean changes.
 *
 * Film table R(Δ, cosθi) — `buildFresnelFilmReflectanceTexture`:
 *   u = Δ = 2 n_f d cosθ_f in nm, [0, opdMaxNm]: the same OPD the paper's pipeline already
 *       produces (eq. 8 = eq. 9 + eq. 10 at θi = θo, micro-opd-texture.ts × the global
 *       thickness), so the film's phase 2β = 2πΔ/λ is read off u alone;
 *   v = cosθi ∈ [0, 1] in the outside medium (L·N, or H·N for a specular lobe): what the
 *       Fresnel amplitudes r₁₂, r₂₃ depend on (they are independent of d).
 * Texel = linear-sRGB colour of the unpolarised Airy reflectance (thin-film-airy.ts) under the
 * light's spectrum (eq. 1–4 with S), unclipped; alpha = CIE Y. The film must be transparent
 * (real n_f) and at least as dense as the outside medium (n_f ≥ n₀), so that Δ is real at every
 * angle; the substrate may be any complex index (metal: anodised titanium, aluminium).
 *
 * Multilayer table R(s, cosθi) — `buildMultilayerReflectanceTexture`:
 *   u = s, a thickness scale factor in [0, scaleMax] that multiplies every layer of the stack
 *       (so a global "thickness" texture can hold s: thinner or thicker lamellae, one table);
 *   v = cosθi ∈ [0, 1]. Texel from the transfer-matrix method (multilayer.ts).
 *
 * `quantity: 'transmittance'` stores the colour of 1 − R under the light instead: the light not
 * reflected, which for a transparent film or stack on a transparent substrate (a bubble) is the
 * light that passes through, to tint what is seen through it (one pass, one film).
 *
 * Approximations: indices are constant over λ; bilinear interpolation between texels (its
 * error is measured by `measureFresnelFilmTexture` / `measureMultilayerTexture` in ΔE2000).
 */
import { linearSRGBToXYZ, spectrumToXYZ, xyzToLinearSRGB, xyzWeights, type Vec3 } from './colorimetry.js';
import { deltaE2000, xyzToLab } from './colour-difference.js';
import { checkComplexIndex, formatComplexIndex, type Complex, type ComplexIndex } from './complex.js';
import { checkChoice, checkInteger, checkNumber, ParameterError } from './errors.js';
import { interfaceAmplitudes } from './fresnel.js';
import { parseIlluminant, type Illuminant } from './illuminants.js';
import { checkStack, stackAngle, tmmPowerRaw, tmmReflectanceFast, type MultilayerStack } from './multilayer.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from './spectral-grid.js';
import { sampleBilinear, type TextureData } from './texture-data.js';
import { checkIndex } from './thin-film.js';
import { airyFilmSpectra } from './thin-film-airy.js';

export const TEXTURE_QUANTITIES = ['reflectance', 'transmittance'] as const;
export type TextureQuantity = (typeof TEXTURE_QUANTITIES)[number];

/**
 * Default sizes, chosen so that the bilinear lookup stays within ΔE2000 ≤ 1 of direct
 * evaluation at cosθi ≥ GRAZING_COS (under D65, at cell centres of every cosθi cell and 40
 * evenly spread u cells; test/fresnel-texture.test.ts re-measures): film 1024 × 32 — soap film
 * 0.67, oil on water 0.11, TiO2 on Ti 0.07, built in ≈ 0.5 s; multilayer 1024 × 64 — Morpho
 * chitin/air × 10 on chitin 0.74, built in ≈ 2.2 s (one core, Node 20). Narrower resonances
 * (more periods, higher index contrast) need larger tables: measure with
 * measureMultilayerTexture.
 */
export const DEFAULT_FRESNEL_OPD_MAX_NM = 5000;
export const DEFAULT_FRESNEL_OPD_SAMPLES = 1024;
export const DEFAULT_FRESNEL_COS_SAMPLES = 32;
export const DEFAULT_MULTILAYER_SCALE_MAX = 2;
export const DEFAULT_MULTILAYER_SCALE_SAMPLES = 1024;
export const DEFAULT_MULTILAYER_COS_SAMPLES = 64;

export interface FresnelFilmTextureOptions {
  /** Film index, real, [nOutside, 10]; default 1.33 (soap water). */
  nFilm?: number;
  /** Outside medium, real, (0, 10]; default 1 (air). */
  nOutside?: number;
  /** Substrate n or n + iκ; default 1 (air: a free film, a bubble). */
  nSubstrate?: ComplexIndex;
  /** Largest Δ in nm, (0, 1e6]; default DEFAULT_FRESNEL_OPD_MAX_NM. */
  opdMaxNm?: number;
  /** Texels along Δ, 2 … 8192; default DEFAULT_FRESNEL_OPD_SAMPLES. */
  opdSamples?: number;
  /** Texels along cosθi, 2 … 1024; default DEFAULT_FRESNEL_COS_SAMPLES. */
  cosSamples?: number;
  /** Light spectrum (default E). */
  illuminant?: Illuminant | string;
  /** 'reflectance' (default) or 'transmittance' (the colour of 1 − R). */
  quantity?: TextureQuantity;
}

function resolveIlluminant(i: Illuminant | string | undefined): Illuminant {
  return typeof i === 'string' ? parseIlluminant(i) : i ?? parseIlluminant('E');
}

interface CheckedFilmTexture {
  nFilm: number; nOutside: number; nSubstrate: Complex; opdMaxNm: number; width: number; height: number; illuminant: Illuminant; quantity: TextureQuantity;
}

function checkFilmTextureOptions(o: FresnelFilmTextureOptions): CheckedFilmTexture {
  const nOutside = checkIndex('nOutside', o.nOutside ?? 1);
  const nFilm = checkIndex('nFilm', o.nFilm ?? 1.33);
  if (nFilm < nOutside) throw new ParameterError('nFilm', `must be in [nOutside = ${nOutside}, 10] for the (Δ, cosθi) table (a less dense film totally reflects beyond its critical angle, where Δ is not real), got ${nFilm}`);
  return {
    nFilm, nOutside,
    nSubstrate: checkComplexIndex('nSubstrate', o.nSubstrate ?? 1),
    opdMaxNm: checkNumber('opdMaxNm', o.opdMaxNm ?? DEFAULT_FRESNEL_OPD_MAX_NM, { min: 0, max: 1e6, minExclusive: true, unit: 'nm' }),
    width: checkInteger('opdSamples', o.opdSamples ?? DEFAULT_FRESNEL_OPD_SAMPLES, 2, 8192),
    height: checkInteger('cosSamples', o.cosSamples ?? DEFAULT_FRESNEL_COS_SAMPLES, 2, 1024),
    illuminant: resolveIlluminant(o.illuminant),
    quantity: checkChoice('quantity', o.quantity ?? 'reflectance', TEXTURE_QUANTITIES),
  };
}

function writeTexel(data: Float32Array, o: number, x: number, y: number, z: number): void {
  const rgb = xyzToLinearSRGB([x, y, z]);
  data[o] = rgb[0]; data[o + 1] = rgb[1]; data[o + 2] = rgb[2]; data[o + 3] = y;
}

/**
 * Builds the film table R(Δ, cosθi) described in the file comment, by the exact Airy sum
 * (both polarisations, all multiple reflections, phase shifts) on the 1 nm grid. The Fresnel
 * coefficients of each row are computed once (indices constant over λ); the inner loop is the
 * Airy sum r = (r₁₂ + r₂₃ e^{iφ}) / (1 + r₁₂ r₂₃ e^{iφ}), φ = 2πΔ/λ, inlined in real arithmetic.
 */
export function buildFresnelFilmReflectanceTexture(options: FresnelFilmTextureOptions = {}): TextureData {
  const c = checkFilmTextureOptions(options);
  const { wx, wy, wz } = xyzWeights(c.illuminant);
  const twoPiOverLambda = new Float64Array(SAMPLE_COUNT);
  for (let k = 0; k < SAMPLE_COUNT; k++) twoPiOverLambda[k] = (2 * Math.PI) / WAVELENGTHS_NM[k];
  const data = new Float32Array(c.width * c.height * 4);
  const n0: Complex = { re: c.nOutside, im: 0 }, nf: Complex = { re: c.nFilm, im: 0 };
  const transmit = c.quantity === 'transmittance';
  for (let j = 0; j < c.height; j++) {
    const cosThetaI = j / (c.height - 1);
    const nSin = c.nOutside * Math.sqrt(Math.max(0, 1 - cosThetaI * cosThetaI));
    const i12 = interfaceAmplitudes(n0, nf, nSin), i23 = interfaceAmplitudes(nf, c.nSubstrate, nSin);
    const pols = [[i12.rs, i23.rs], [i12.rp, i23.rp]] as const;
    for (let i = 0; i < c.width; i++) {
      const opdNm = (i * c.opdMaxNm) / (c.width - 1);
      let X = 0, Y = 0, Z = 0;
      for (let k = 0; k < SAMPLE_COUNT; k++) {
        const phi = opdNm * twoPiOverLambda[k];
        const er = Math.cos(phi), ei = Math.sin(phi);
        let R = 0;
        if (j === 0) R = 2; // cosθi = 0: grazing incidence, |r₁₂| = 1, R = 1 (the Airy quotient is 0/0 at Δ = 0)
        else for (let p = 0; p < 2; p++) {
          const r12 = pols[p][0], r23 = pols[p][1];
          // r₂₃ e^{iφ}
          const ar = r23.re * er - r23.im * ei, ai = r23.re * ei + r23.im * er;
          const numR = r12.re + ar, numI = r12.im + ai;
          const denR = 1 + r12.re * ar - r12.im * ai, denI = r12.re * ai + r12.im * ar;
          R += (numR * numR + numI * numI) / (denR * denR + denI * denI);
        }
        R *= 0.5;
        if (transmit) R = 1 - R;
        X += R * wx[k]; Y += R * wy[k]; Z += R * wz[k];
      }
      writeTexel(data, (j * c.width + i) * 4, X, Y, Z);
    }
  }
  const what = transmit ? '1 − R (light not reflected)' : 'reflectance R';
  return {
    name: transmit ? 'fresnel_film_transmittance' : 'fresnel_film_reflectance',
    description: `Linear-sRGB colour of the exact Airy ${what} of a film n_f = ${c.nFilm} in n₀ = ${c.nOutside} on n_s = ${formatComplexIndex(c.nSubstrate)} (s, p averaged) under illuminant ${c.illuminant.name}`,
    width: c.width,
    height: c.height,
    data,
    uAxis: { quantity: 'opd_nm', unit: 'nm', min: 0, max: c.opdMaxNm, samples: c.width, label: 'OPD Δ = 2 n_f d cosθ_f (nm)' },
    vAxis: { quantity: 'cos_theta_i', unit: '1', min: 0, max: 1, samples: c.height, label: 'cosθi (outside medium)' },
    channels: ['linear_srgb_r', 'linear_srgb_g', 'linear_srgb_b', 'cie_y'],
    meta: {
      mode: 'fresnel', structure: 'thin-film', quantity: c.quantity, illuminant: c.illuminant.name,
      nFilm: c.nFilm, nOutside: c.nOutside, nSubstrate: { re: c.nSubstrate.re, im: c.nSubstrate.im },
      opdMaxNm: c.opdMaxNm, polarisation: 'unpolarised, (Rs + Rp)/2',
      colourSpace: 'linear sRGB (paper matrix), unclipped; Y of a perfect reflector = 1',
      lookup: 'u = Δ (eq. 8, = eq. 9 + eq. 10 at θi = θo), v = cosθi; indices constant over λ',
    },
  };
}

export interface MultilayerTextureOptions {
  /** The stack (one period, repeat, substrate, outside medium), see multilayer.ts. */
  stack: MultilayerStack;
  /** Largest thickness scale factor, (0, 100]; default DEFAULT_MULTILAYER_SCALE_MAX. */
  scaleMax?: number;
  /** Texels along the scale factor, 2 … 8192; default DEFAULT_MULTILAYER_SCALE_SAMPLES. */
  scaleSamples?: number;
  /** Texels along cosθi, 2 … 1024; default DEFAULT_MULTILAYER_COS_SAMPLES. */
  cosSamples?: number;
  illuminant?: Illuminant | string;
  quantity?: TextureQuantity;
}

/**
 * Builds the multilayer table R(s, cosθi): u = thickness scale factor s ∈ [0, scaleMax] (every
 * layer's thickness × s; s = 1 is the stack as given), v = cosθi ∈ [0, 1], by the TMM.
 * Colour as in the film table. Cost grows with layers × log₂(repeat) per texel and λ.
 */
export function buildMultilayerReflectanceTexture(options: MultilayerTextureOptions): TextureData {
  if (!options || typeof options !== 'object') throw new ParameterError('options', 'must be an object with a stack');
  const stack = checkStack(options.stack, 'stack.');
  const scaleMax = checkNumber('scaleMax', options.scaleMax ?? DEFAULT_MULTILAYER_SCALE_MAX, { min: 0, max: 100, minExclusive: true });
  const width = checkInteger('scaleSamples', options.scaleSamples ?? DEFAULT_MULTILAYER_SCALE_SAMPLES, 2, 8192);
  const height = checkInteger('cosSamples', options.cosSamples ?? DEFAULT_MULTILAYER_COS_SAMPLES, 2, 1024);
  const illuminant = resolveIlluminant(options.illuminant);
  const quantity = checkChoice('quantity', options.quantity ?? 'reflectance', TEXTURE_QUANTITIES);
  const transmit = quantity === 'transmittance';
  const { wx, wy, wz } = xyzWeights(illuminant);
  const data = new Float32Array(width * height * 4);
  for (let j = 0; j < height; j++) {
    const a = stackAngle(stack, j / (height - 1));
    for (let i = 0; i < width; i++) {
      const scale = (i * scaleMax) / (width - 1);
      let X = 0, Y = 0, Z = 0;
      for (let k = 0; k < SAMPLE_COUNT; k++) {
        let R = tmmReflectanceFast(stack, a, WAVELENGTHS_NM[k], scale);
        if (transmit) R = 1 - R;
        X += R * wx[k]; Y += R * wy[k]; Z += R * wz[k];
      }
      writeTexel(data, (j * width + i) * 4, X, Y, Z);
    }
  }
  const periodNm = stack.layers.reduce((s, l) => s + l.d, 0);
  return {
    name: transmit ? 'multilayer_transmittance' : 'multilayer_reflectance',
    description: `Linear-sRGB colour of the TMM ${transmit ? '1 − R' : 'reflectance'} of ${stack.repeat} × [${stack.layers.map((l) => `${formatComplexIndex(l.n)}:${l.d}`).join(', ')}] on ${formatComplexIndex(stack.ns)} under ${illuminant.name}`,
    width, height, data,
    uAxis: { quantity: 'thickness_scale', unit: '1', min: 0, max: scaleMax, samples: width, label: 'thickness scale s (all layers × s)' },
    vAxis: { quantity: 'cos_theta_i', unit: '1', min: 0, max: 1, samples: height, label: 'cosθi (outside medium)' },
    channels: ['linear_srgb_r', 'linear_srgb_g', 'linear_srgb_b', 'cie_y'],
    meta: {
      mode: 'fresnel', structure: 'multilayer', quantity, illuminant: illuminant.name,
      layers: stack.layers.map((l) => ({ n: { re: l.n.re, im: l.n.im }, thicknessNm: l.d })), repeat: stack.repeat,
      nOutside: stack.n0, nSubstrate: { re: stack.ns.re, im: stack.ns.im }, periodThicknessNm: periodNm, scaleMax,
      polarisation: 'unpolarised, (Rs + Rp)/2',
      colourSpace: 'linear sRGB (paper matrix), unclipped; Y of a perfect reflector = 1',
    },
  };
}

/** Result of a lookup-vs-direct measurement. */
export interface TextureErrorReport {
  /** Largest ΔE2000 over the probed cell centres, the corner cell included. */
  readonly maxDeltaE2000: number;
  /**
   * Largest ΔE2000 at cosθi ≥ GRAZING_COS (θi ≤ 81.4°): the accuracy claim of the tables. In the
   * grazing band cosθi < GRAZING_COS the reflectance climbs to R = 1 at cosθi = 0 within about
   * one row, and at the corner (u → 0, cosθi → 0) it is discontinuous (a vanishing film reflects
   * nothing, grazing light is totally reflected), so R depends on about u / cosθi there and a
   * table linear in cosθi cannot resolve it; maxDeltaE2000 includes that band.
   */
  readonly maxDeltaE2000NonGrazing: number;
  /** The excluded band: cosθi < grazingCosBelow. */
  readonly grazingCosBelow: number;
  readonly meanDeltaE2000: number;
  /** Axis coordinates (u, v) of the largest error at cosθi ≥ GRAZING_COS. */
  readonly worstAt: readonly [number, number];
  readonly probes: number;
}

/** CIELAB of a linear-sRGB texel relative to the light's white (Y = 1). */
export function texelToLab(rgb: readonly number[], whiteXYZ: readonly number[]): Vec3 {
  return xyzToLab(linearSRGBToXYZ(rgb), whiteXYZ);
}

/** Lower end of the cosθi range covered by maxDeltaE2000NonGrazing (θi ≤ 81.4°). */
export const GRAZING_COS = 0.15;

function probeGrid(tex: TextureData, uCells: number, f: (u: number, v: number) => Vec3, whiteXYZ: Vec3): TextureErrorReport {
  let max = 0, maxNoCorner = 0, sum = 0, count = 0;
  let worst: [number, number] = [0, 0];
  const cellsU = tex.width - 1, cellsV = tex.height - 1;
  const stride = Math.max(1, Math.floor(cellsU / Math.max(1, uCells)));
  const du = (tex.uAxis.max - tex.uAxis.min) / cellsU, dv = (tex.vAxis.max - tex.vAxis.min) / cellsV;
  for (let jc = 0; jc < cellsV; jc++) {
    const v = tex.vAxis.min + (jc + 0.5) * dv;
    for (let ic = 0; ic < cellsU; ic += stride) {
      const u = tex.uAxis.min + (ic + 0.5) * du; // cell centre: the worst case of bilinear interpolation
      const lookup = sampleBilinear(tex, u, v);
      const e = deltaE2000(texelToLab(lookup, whiteXYZ), xyzToLab(f(u, v), whiteXYZ));
      sum += e; count++;
      if (e > max) max = e;
      if (v >= GRAZING_COS && e > maxNoCorner) { maxNoCorner = e; worst = [u, v]; }
    }
  }
  return { maxDeltaE2000: max, maxDeltaE2000NonGrazing: maxNoCorner, grazingCosBelow: GRAZING_COS, meanDeltaE2000: sum / count, worstAt: worst, probes: count };
}

/**
 * Measures a film table against direct evaluation: at the centre of every cell along cosθi and
 * of `uCells` evenly spread cells along Δ (default all), ΔE2000 between the bilinear lookup and
 * the colour of airyFilmSpectra (the checked, object-based Airy code, not the table's inlined
 * loop) for the thickness d = Δ / (2 n_f cosθ_f). Returns max, mean and where the max is.
 */
export function measureFresnelFilmTexture(tex: TextureData, options: FresnelFilmTextureOptions = {}, uCells = Infinity): TextureErrorReport {
  const c = checkFilmTextureOptions(options);
  const white = spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(1), c.illuminant);
  return probeGrid(tex, Math.min(uCells, tex.width - 1), (opdNm, cosThetaI) => {
    const sin2 = ((c.nOutside / c.nFilm) ** 2) * (1 - cosThetaI * cosThetaI);
    const cosThetaF = Math.sqrt(1 - sin2);
    const s = airyFilmSpectra({ nOutside: c.nOutside, nFilm: c.nFilm, nSubstrate: c.nSubstrate, thicknessNm: opdNm / (2 * c.nFilm * cosThetaF) }, cosThetaI);
    const R = c.quantity === 'transmittance' ? s.reflectance.map((x) => 1 - x) : s.reflectance;
    return spectrumToXYZ(R, c.illuminant);
  }, white);
}

/**
 * Measures a multilayer table against direct TMM evaluation (multilayerSpectra path through
 * tmmPowerRaw at the exact s and cosθi) at cell centres; see measureFresnelFilmTexture.
 */
export function measureMultilayerTexture(tex: TextureData, options: MultilayerTextureOptions, uCells = Infinity): TextureErrorReport {
  const stack = checkStack(options.stack, 'stack.');
  const illuminant = resolveIlluminant(options.illuminant);
  const transmit = (options.quantity ?? 'reflectance') === 'transmittance';
  const white = spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(1), illuminant);
  return probeGrid(tex, Math.min(uCells, tex.width - 1), (scale, cosThetaI) => {
    const a = stackAngle(stack, cosThetaI);
    const R = new Float64Array(SAMPLE_COUNT);
    for (let k = 0; k < SAMPLE_COUNT; k++) { const r = tmmPowerRaw(stack, a, WAVELENGTHS_NM[k], scale).R; R[k] = transmit ? 1 - r : r; }
    return spectrumToXYZ(R, illuminant);
  }, white);
}

/** Wall-clock time of fn in ms (performance.now), with its result. */
export function timed<T>(fn: () => T): { result: T; ms: number } {
  const t0 = performance.now();
  const result = fn();
  return { result, ms: performance.now() - t0 };
}
