// Interference, thin film and grating: identities and limits of the paper's §3.2, §4.1, §4.2.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  SAMPLE_COUNT, WAVELENGTHS_NM, ParameterError, diffractionOrderAngle, equalWavesReflectance, equalWavesSpectrum,
  gratingOpd, singleSlitIntensity, spectrumToXYZ, thinFilmIsTotallyReflected, thinFilmOpd, thinFilmOpdInPerNm,
  thinFilmOpdOutPerNm, thinFilmOpdSpecular,
} from '../../src/core/index.js';

const deg = Math.PI / 180;

/** Independent evaluation of |Σ_k e^{i2πkΔ/λ}|²/m² by summing the phasors. */
function phasorSum(opdNm: number, m: number, lambdaNm: number): number {
  let re = 0, im = 0;
  for (let k = 0; k < m; k++) { re += Math.cos((2 * Math.PI * k * opdNm) / lambdaNm); im += Math.sin((2 * Math.PI * k * opdNm) / lambdaNm); }
  return (re * re + im * im) / (m * m);
}

test('m equal waves: closed form equals the phasor sum of the paper', () => {
  for (const m of [1, 2, 3, 7, 32]) for (const opd of [0, 13.7, 250, 1234.5, 4999]) for (const l of [360, 455.5, 600, 830]) {
    assert.ok(Math.abs(equalWavesReflectance(opd, m, l) - phasorSum(opd, m, l)) < 1e-9, `m=${m} Δ=${opd} λ=${l}`);
  }
});

test('m = 1 gives R = 1 at every wavelength and Y = 1', () => {
  const r = equalWavesSpectrum(777, 1);
  assert.ok(r.every((v) => v === 1));
  assert.ok(Math.abs(spectrumToXYZ(r)[1] - 1) < 1e-12);
});

test('energy: 0 ≤ R ≤ 1, R = 1 at Δ = kλ, and R averages 1/m over one period of Δ', () => {
  for (const m of [2, 5, 16]) {
    const l = 500;
    let mean = 0;
    const n = 20000;
    for (let i = 0; i < n; i++) {
      const r = equalWavesReflectance(((i + 0.5) / n) * l, m, l);
      assert.ok(r >= 0 && r <= 1 + 1e-12);
      mean += r / n;
    }
    assert.ok(Math.abs(mean - 1 / m) < 1e-6, `m=${m}: mean ${mean}`);
    assert.ok(Math.abs(equalWavesReflectance(3 * l, m, l) - 1) < 1e-9);
  }
});

test('thin film: eq. 9 + eq. 10 at equal angles equals eq. 8', () => {
  for (const nf of [1.33, 1.5, 2.4]) for (const na of [1, 1.2]) for (const th of [0, 15, 45, 70, 89]) {
    const d = 640;
    const split = thinFilmOpd(d, th * deg, th * deg, nf, na);
    const eq8 = d * (2 * (nf * nf - na * na * Math.sin(th * deg) ** 2)) / Math.sqrt(nf * nf - na * na * Math.sin(th * deg) ** 2);
    assert.ok(Math.abs(split - eq8) < 1e-9 * d, `nf=${nf} θ=${th}: ${split} vs ${eq8}`);
    assert.ok(Math.abs(thinFilmOpdSpecular(d, th * deg, nf, na) - eq8) < 1e-9 * d);
  }
});

test('thin film limits: normal incidence Δ = 2 n_f d; d = 0 gives Δ = 0 and a white reflection', () => {
  assert.ok(Math.abs(thinFilmOpd(500, 0, 0, 1.33, 1) - 1330) < 1e-9);
  assert.equal(thinFilmOpd(0, 30 * deg, 30 * deg, 1.33, 1), 0);
  const xyz = spectrumToXYZ(equalWavesSpectrum(0, 2));
  assert.ok(Math.abs(xyz[1] - 1) < 1e-12);
  // OPD shrinks towards grazing incidence: 2d√(n²−sin²θ)
  assert.ok(thinFilmOpd(500, 80 * deg, 80 * deg, 1.33, 1) < thinFilmOpd(500, 10 * deg, 10 * deg, 1.33, 1));
});

test('thin film with n_f < n_a: total internal reflection beyond the critical angle', () => {
  // air gap (n_f = 1) in glass (n_a = 1.5): critical angle asin(1/1.5) = 41.8°
  assert.equal(thinFilmIsTotallyReflected(Math.sin(40 * deg), 1, 1.5), false);
  assert.equal(thinFilmIsTotallyReflected(Math.sin(43 * deg), 1, 1.5), true);
  assert.ok(Number.isNaN(thinFilmOpdInPerNm(Math.sin(60 * deg), 1, 1.5)));
  assert.ok(Number.isNaN(thinFilmOpdOutPerNm(Math.sin(60 * deg), 1, 1.5)));
  assert.ok(Number.isFinite(thinFilmOpd(200, 30 * deg, 30 * deg, 1, 1.5)));
});

test('grating: Δ = 0 in the specular direction and Δ = kλ in the k-th order', () => {
  const d = 1600;
  for (const thI of [-40, 0, 25, 60]) assert.ok(Math.abs(gratingOpd(d, thI * deg, -thI * deg)) < 1e-9);
  for (const k of [1, 2, -1]) for (const l of [450, 550, 650]) {
    const thO = diffractionOrderAngle(k, l, d, 20 * deg);
    if (Number.isNaN(thO)) continue;
    const opd = gratingOpd(d, 20 * deg, thO);
    assert.ok(Math.abs(opd - k * l) < 1e-6, `k=${k} λ=${l}: ${opd}`);
    // all m waves in phase at that wavelength
    assert.ok(Math.abs(equalWavesReflectance(opd, 16, l) - 1) < 1e-9);
  }
});

test('single slit (eq. 12): 1 at x = 0, zeros at x = kπ, 1/x² envelope', () => {
  assert.equal(singleSlitIntensity(0), 1);
  for (const k of [1, 2, 5]) assert.ok(singleSlitIntensity(k * Math.PI) < 1e-25);
  for (const x of [0.3, 2, 7.7]) assert.ok(singleSlitIntensity(x) <= 1 / (x * x) + 1e-15);
  assert.ok(Math.abs(singleSlitIntensity(1e-7) - 1) < 1e-12);
});

test('bad physical parameters are rejected with the parameter named', () => {
  const rejects = (fn: () => unknown, param: RegExp) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && param.test(e.message));
  rejects(() => thinFilmOpd(-1, 0, 0, 1.33), /thicknessNm/);
  rejects(() => thinFilmOpd(NaN, 0, 0, 1.33), /thicknessNm/);
  rejects(() => thinFilmOpd(100, 0, 0, 0), /nFilm.*\(0, 10\]/);
  rejects(() => thinFilmOpd(100, 0, 0, 1.33, -1), /nOutside/);
  rejects(() => thinFilmOpd(100, Math.PI / 2, 0, 1.33), /thetaIRad/);
  rejects(() => gratingOpd(0, 0, 0), /pitchNm/);
  rejects(() => gratingOpd(-5, 0, 0), /pitchNm/);
  rejects(() => equalWavesSpectrum(100, 0), /waves.*\[1, 4096\]/);
  rejects(() => equalWavesSpectrum(100, 2.5), /waves/);
  rejects(() => equalWavesSpectrum(NaN, 2), /opdNm/);
  assert.equal(WAVELENGTHS_NM.length, SAMPLE_COUNT);
});
