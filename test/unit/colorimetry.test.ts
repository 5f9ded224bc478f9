// Colorimetry against published CIE values (CIE 015:2018; CVRL tables).
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  CMF_XBAR, CMF_YBAR, CMF_ZBAR, LAMBDA_MIN_NM, SAMPLE_COUNT, WAVELENGTHS_NM,
  illuminantToLinearSRGB, linearSRGBToXYZ, parseIlluminant, spectrumToXYZ, xyzToLinearSRGB, ParameterError,
} from '../../src/core/index.js';

const sum = (a: ArrayLike<number>) => Array.from(a).reduce((s, v) => s + v, 0);
const chroma = (xyz: number[]) => [xyz[0] / (xyz[0] + xyz[1] + xyz[2]), xyz[1] / (xyz[0] + xyz[1] + xyz[2])];
const ones = () => new Float64Array(SAMPLE_COUNT).fill(1);

test('grid is 360–830 nm every 1 nm (471 samples)', () => {
  assert.equal(SAMPLE_COUNT, 471);
  assert.equal(WAVELENGTHS_NM[0], 360);
  assert.equal(WAVELENGTHS_NM[470], 830);
  assert.equal(CMF_XBAR.length, 471);
});

test('CMF sums over 360–830 nm at 1 nm match the published 106.865 / 106.857 / 106.892', () => {
  assert.ok(Math.abs(sum(CMF_XBAR) - 106.865) < 0.002, `Σx̄ = ${sum(CMF_XBAR)}`);
  assert.ok(Math.abs(sum(CMF_YBAR) - 106.857) < 0.002, `Σȳ = ${sum(CMF_YBAR)}`);
  assert.ok(Math.abs(sum(CMF_ZBAR) - 106.892) < 0.002, `Σz̄ = ${sum(CMF_ZBAR)}`);
});

test('CMF values at published points: ȳ(555) = 1, x̄(600) = 1.0622, z̄(450) = 1.7721', () => {
  const at = (a: Float64Array, l: number) => a[l - LAMBDA_MIN_NM];
  assert.ok(Math.abs(at(CMF_YBAR, 555) - 1) < 1e-4);
  assert.ok(Math.abs(at(CMF_XBAR, 600) - 1.0622) < 1e-4);
  assert.ok(Math.abs(at(CMF_ZBAR, 450) - 1.7721) < 1e-4);
});

test('a perfect reflector has Y = 1 under every illuminant (the paper normalisation)', () => {
  for (const name of ['E', 'D65', 'A', 'F11', 'blackbody:3000', 'blackbody:20000']) {
    const [, y] = spectrumToXYZ(ones(), parseIlluminant(name));
    assert.ok(Math.abs(y - 1) < 1e-12, `${name}: Y = ${y}`);
  }
  // without an illuminant: c = ∫ȳ dλ (paper eq. 4)
  assert.ok(Math.abs(spectrumToXYZ(ones())[1] - 1) < 1e-12);
  // a 50 % grey reflects half
  assert.ok(Math.abs(spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(0.5))[1] - 0.5) < 1e-12);
});

test('D65 white → linear sRGB ≈ (1, 1, 1) through the paper matrix', () => {
  const rgb = xyzToLinearSRGB(spectrumToXYZ(ones(), parseIlluminant('D65')));
  for (const c of rgb) assert.ok(Math.abs(c - 1) < 2e-3, `rgb = ${rgb}`);
  assert.deepEqual(illuminantToLinearSRGB(parseIlluminant('D65')).map((c) => Math.round(c * 100) / 100), [1, 1, 1]);
});

test('illuminant chromaticities match CIE 015 (D65 0.3127/0.3290, A 0.4476/0.4074, F11 0.3805/0.3769)', () => {
  const cases: [string, number, number][] = [['D65', 0.3127, 0.329], ['A', 0.4476, 0.4074], ['F11', 0.3805, 0.3769]];
  for (const [name, x, y] of cases) {
    const [cx, cy] = chroma(spectrumToXYZ(ones(), parseIlluminant(name)));
    assert.ok(Math.abs(cx - x) < 6e-4 && Math.abs(cy - y) < 6e-4, `${name}: (${cx}, ${cy})`);
  }
});

test('a blackbody at 2856 K is illuminant A (A is Planck with the 1968 c2 at 2848 K)', () => {
  const a = chroma(spectrumToXYZ(ones(), parseIlluminant('A')));
  const b = chroma(spectrumToXYZ(ones(), parseIlluminant('blackbody:2856')));
  assert.ok(Math.abs(a[0] - b[0]) < 2e-4 && Math.abs(a[1] - b[1]) < 2e-4, `${a} vs ${b}`);
});

test('Planckian locus: 6500 K at x ≈ 0.3135, y ≈ 0.3236', () => {
  const [x, y] = chroma(spectrumToXYZ(ones(), parseIlluminant('blackbody:6500')));
  assert.ok(Math.abs(x - 0.3135) < 1e-3 && Math.abs(y - 0.3236) < 1e-3, `(${x}, ${y})`);
});

test('XYZ ↔ linear sRGB round-trips and stays unclipped', () => {
  const xyz = [0.2, 0.5, 0.9];
  const back = linearSRGBToXYZ(xyzToLinearSRGB(xyz));
  back.forEach((v, i) => assert.ok(Math.abs(v - xyz[i]) < 1e-12));
  // a spectral green is outside sRGB: its red component is negative, not clipped
  const green = new Float64Array(SAMPLE_COUNT); green[520 - 360] = 1;
  assert.ok(xyzToLinearSRGB(spectrumToXYZ(green))[0] < 0);
});

test('bad illuminants and spectra are rejected with the parameter named', () => {
  for (const bad of ['D50', '', 'blackbody:', 'blackbody:abc', 'blackbody:100', 'blackbody:1e9', 'blackbody:NaN']) {
    assert.throws(() => parseIlluminant(bad), (e: unknown) => e instanceof ParameterError && /illuminant/.test(e.message), bad);
  }
  assert.throws(() => spectrumToXYZ(new Float64Array(10)), /reflectance: must have 471 samples/);
});
