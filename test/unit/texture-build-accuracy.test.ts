// The fast texture builds (cosine series of m waves, Fourier series of the Airy sum, both on the
// tabulated spectral exponential sum; multilayer phase functions) against the exact 1 nm sums,
// at every texel, in
// ΔE2000 relative to the light’s white. The brief allows 0.05; the measured maximum over the
// film and R(Δ, m) cases is ≈ 0.004 (assertion 0.01), multilayers up to 0.010 (Morpho; 0.03).
// Timings are in `bench` (not asserted here).
import test from 'node:test';
import assert from 'node:assert/strict';
import { spectrumToXYZ, type Vec3 } from '../../src/core/colour/colorimetry.js';
import { deltaE2000 } from '../../src/core/colour/colour-difference.js';
import { material } from '../../src/core/optics/dispersion.js';
import {
  airyFourierCoefficients, buildFresnelFilmReflectanceTexture, buildFresnelFilmReflectanceTextureExact, buildMultilayerReflectanceTexture,
  buildMultilayerReflectanceTextureExact, texelToLab, type FresnelFilmTextureOptions, type MultilayerTextureOptions,
} from '../../src/core/textures/fresnel-texture.js';
import { interfaceAmplitudes } from '../../src/core/optics/fresnel.js';
import { parseIlluminant } from '../../src/core/colour/illuminants.js';
import { buildReflectanceTexture, buildReflectanceTextureExact, type ReflectanceTextureOptions } from '../../src/core/textures/reflectance-texture.js';
import { SAMPLE_COUNT } from '../../src/core/colour/spectral-grid.js';
import type { TextureData } from '../../src/core/textures/texture-data.js';

const LIMIT = 0.01;

function maxTexelDeltaE(fast: TextureData, exact: TextureData, illuminant: string): { max: number; at: number } {
  assert.equal(fast.width, exact.width); assert.equal(fast.height, exact.height);
  const white = spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(1), parseIlluminant(illuminant)) as Vec3;
  let max = 0, at = -1;
  for (let o = 0; o < exact.data.length; o += 4) {
    const a = texelToLab([fast.data[o], fast.data[o + 1], fast.data[o + 2]], white);
    const b = texelToLab([exact.data[o], exact.data[o + 1], exact.data[o + 2]], white);
    const e = deltaE2000(a, b);
    if (!(e <= max)) { max = e; at = o / 4; } // NaN becomes the maximum and fails below
  }
  return { max, at };
}

test('R(Δ, m): the cosine-series build matches the exact 1 nm integral at every texel, for every kind of light', () => {
  const cases: (ReflectanceTextureOptions & { illuminant: string })[] = [
    { illuminant: 'E' }, { illuminant: 'D65' }, { illuminant: 'F11' }, { illuminant: 'blackbody:1800' }, { illuminant: 'blackbody:20000' },
    { illuminant: 'E', opdMaxNm: 20000, opdSamples: 8192, maxWaves: 2 }, // the bench's thick-film table
    { illuminant: 'A', opdMaxNm: 1200, opdSamples: 300, maxWaves: 100 },
  ];
  for (const o of cases) {
    const fast = buildReflectanceTexture(o), exact = buildReflectanceTextureExact(o);
    const { max, at } = maxTexelDeltaE(fast, exact, o.illuminant);
    assert.ok(max <= LIMIT, `${JSON.stringify(o)}: ΔE2000 ${max} at texel (${at % exact.width}, ${Math.floor(at / exact.width)})`);
    for (let c = 3; c < exact.data.length; c += 4) assert.ok(Math.abs(fast.data[c] - exact.data[c]) < 1e-5, `Y at ${c >> 2}`);
    assert.deepEqual(fast.meta, exact.meta);
  }
});

test('Fresnel film R(Δ, cosθi): the Airy Fourier-series build matches the exact sum at every texel', () => {
  const cases: (FresnelFilmTextureOptions & { illuminant: string })[] = [
    { nFilm: 1.33, illuminant: 'D65' },
    { nFilm: 1.33, illuminant: 'F11', quantity: 'transmittance' },
    { nFilm: 1.5, nOutside: 1.33, nSubstrate: 1.33, illuminant: 'E' }, // oil on water, constant indices
    { nFilm: 2.4, nSubstrate: { re: 2.2, im: 3.0 }, illuminant: 'A' }, // TiO2-like on a titanium-like metal
    { nFilm: 3.0, nSubstrate: { re: 0.5, im: 6 }, illuminant: 'blackbody:3000' }, // strong contrast: long series near grazing
    { nFilm: 4.0, nSubstrate: { re: 0.05, im: 4 }, illuminant: 'E', opdSamples: 256 }, // silver-like: rows near grazing take the exact sum
    { nFilm: 1.45, nSubstrate: 4.0, illuminant: 'D65', opdMaxNm: 12000, opdSamples: 2048, cosSamples: 16 },
  ];
  for (const o of cases) {
    const fast = buildFresnelFilmReflectanceTexture(o), exact = buildFresnelFilmReflectanceTextureExact(o);
    const { max, at } = maxTexelDeltaE(fast, exact, o.illuminant);
    assert.ok(max <= LIMIT, `${JSON.stringify(o)}: ΔE2000 ${max} at texel (${at % exact.width}, ${Math.floor(at / exact.width)})`);
    assert.deepEqual(fast.meta, exact.meta);
  }
});

test('multilayer R(s, cosθi): the phase-function build matches the TMM at every texel and wavelength', () => {
  // The scenes' stacks at the renderer's table size (physical-structures.ts), a lossy one, 1 − R.
  const beetle = { nOutside: 1, layers: [{ n: 1.55, thicknessNm: 90 }, { n: 1.68, thicknessNm: 78 }], repeat: 12, nSubstrate: 1.55 };
  const morpho = { nOutside: 1, layers: [{ n: 1.28, thicknessNm: 80 }, { n: 1, thicknessNm: 120 }], repeat: 10, nSubstrate: 1.28 };
  const bragg = { nOutside: 1, layers: [{ n: 2.35, thicknessNm: 550 / (4 * 2.35) }, { n: 1.46, thicknessNm: 550 / (4 * 1.46) }], repeat: 8, nSubstrate: 1.52 };
  const lossy = { nOutside: 1, layers: [{ n: { re: 2.0, im: 0.05 }, thicknessNm: 120 }, { n: 1.4, thicknessNm: 90 }], repeat: 5, nSubstrate: { re: 0.5, im: 3 } };
  const size = { scaleMax: 2, scaleSamples: 129, cosSamples: 128 };
  const cases: (MultilayerTextureOptions & { illuminant: string; limit: number })[] = [
    { stack: beetle, ...size, illuminant: 'D65', limit: 0.005 },
    { stack: morpho, ...size, illuminant: 'D65', limit: 0.03 }, // measured 0.010
    { stack: bragg, ...size, illuminant: 'F11', limit: 0.005 },
    { stack: lossy, scaleSamples: 64, cosSamples: 16, illuminant: 'A', limit: 0.005 },
    { stack: beetle, scaleSamples: 64, cosSamples: 16, illuminant: 'E', quantity: 'transmittance', limit: 0.005 },
  ];
  for (const o of cases) {
    const fast = buildMultilayerReflectanceTexture(o), exact = buildMultilayerReflectanceTextureExact(o);
    const { max, at } = maxTexelDeltaE(fast, exact, o.illuminant);
    assert.ok(max <= o.limit, `${JSON.stringify(o.stack)} ${o.quantity ?? ''}: ΔE2000 ${max} at texel (${at % exact.width}, ${Math.floor(at / exact.width)})`);
  }
});

test('dispersive films take the exact sum (same table as the exact build)', () => {
  const o = { nFilm: material('tio2'), nSubstrate: material('titanium'), opdSamples: 64, cosSamples: 8, illuminant: 'D65' };
  const fast = buildFresnelFilmReflectanceTexture(o), exact = buildFresnelFilmReflectanceTextureExact(o);
  assert.deepEqual(Array.from(fast.data), Array.from(exact.data));
});

test('Airy Fourier coefficients: the series sums to the Airy reflectance; too long a series is refused', () => {
  const n0 = { re: 1, im: 0 }, nf = { re: 2.0, im: 0 }, ns = { re: 1.2, im: 5 };
  const nSin = 0.6;
  const a = interfaceAmplitudes(n0, nf, nSin), b = interfaceAmplitudes(nf, ns, nSin);
  const series = airyFourierCoefficients(a.rs, b.rs, a.rp, b.rp);
  assert.ok(series && series.terms > 3);
  for (const phi of [0, 0.7, 2.9, 5.5]) {
    let R: number = series.re[0];
    for (let d = 1; d <= series.terms; d++) R += 2 * (series.re[d] * Math.cos(d * phi) - series.im[d] * Math.sin(d * phi));
    let direct = 0;
    for (const [r12, r23] of [[a.rs, b.rs], [a.rp, b.rp]]) {
      const zr = Math.cos(phi), zi = Math.sin(phi);
      const ar = r23.re * zr - r23.im * zi, ai = r23.re * zi + r23.im * zr;
      const numR = r12.re + ar, numI = r12.im + ai, denR = 1 + r12.re * ar - r12.im * ai, denI = r12.re * ai + r12.im * ar;
      direct += 0.5 * (numR * numR + numI * numI) / (denR * denR + denI * denI);
    }
    assert.ok(Math.abs(R - direct) < 1e-6, `φ = ${phi}: ${R} vs ${direct}`);
  }
  // |r₁₂ r₂₃| → 1 (grazing onto a near-perfect mirror): the series would need thousands of terms.
  assert.equal(airyFourierCoefficients({ re: -0.999, im: 0 }, { re: -0.999, im: 0 }, { re: -0.999, im: 0 }, { re: -0.999, im: 0 }), null);
});
