// Opal (core opal.ts, spectrum --structure opal): the Bragg–Snell peak over angles, the finite
// stack's peak width, the fcc geometry and mixing rule, the seeded domain map, bad input.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import {
  buildOpalDomainMap, FCC_FILL_FRACTION, opalBraggWavelengthNm, opalEffectiveIndex, opalPeakFwhmNm, opalPlaneSpacingNm, ParameterError,
} from '../../src/core/index.js';
import { computeSpectrum } from '../../src/apps/cli/spectrum.js';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
const quiet = () => {};

/** The spectrum's largest peak (1 nm grid) refined by a parabola through its neighbours, nm. */
function peakNm(j: { wavelength_nm: number[]; reflectance: number[] }): number {
  const r = j.reflectance;
  let i = 1;
  for (let k = 1; k < r.length - 1; k++) if (r[k] > r[i]) i = k;
  const a = r[i - 1], b = r[i], c = r[i + 1];
  return j.wavelength_nm[i] + (0.5 * (a - c)) / (a - 2 * b + c);
}

test('fcc geometry and mixing rule: d111 = D √(2/3), n_eff² = 0.74 n_s² + 0.26 n_m²', () => {
  assert.ok(Math.abs(FCC_FILL_FRACTION - 0.7405) < 1e-4);
  assert.ok(Math.abs(opalPlaneSpacingNm(250) - 204.124) < 1e-3);
  assert.ok(Math.abs(opalEffectiveIndex(1.45, 1) - Math.sqrt(0.74048 * 2.1025 + 0.25952)) < 1e-4);
  assert.equal(opalEffectiveIndex(1.45, 1.45), 1.45);
  // Sanders 1964: silica spheres of about 250 nm reflect green at normal incidence (air voids here)
  const l0 = opalBraggWavelengthNm({ sphereDiameterNm: 250, nSphere: 1.45, nMatrix: 1, thetaRad: 0 });
  assert.ok(l0 > 540 && l0 < 560, `λ(0°) = ${l0}`);
});

test('spectrum --structure opal: the peak follows the Bragg–Snell law within 2 nm over 0–60°, three lattices', () => {
  let worst = 0;
  for (const [d, nm] of [[200, 1.0], [260, 1.0], [300, 1.33]] as const) {
    for (let deg = 0; deg <= 60; deg += 10) {
      const j = computeSpectrum({ structure: 'opal', illuminant: 'E', sphereDiameterNm: String(d), nMatrix: String(nm), thetaInDeg: String(deg) }, quiet) as any;
      const law = 2 * d * Math.sqrt(2 / 3) * Math.sqrt(opalEffectiveIndex(1.45, nm) ** 2 - Math.sin((deg * Math.PI) / 180) ** 2);
      if (law < 380 || law > 800) continue;
      const err = Math.abs(peakNm(j) - law);
      worst = Math.max(worst, err);
      assert.ok(err <= 2, `D ${d}, n_m ${nm}, θ ${deg}°: peak ${peakNm(j).toFixed(2)} vs law ${law.toFixed(2)}`);
      assert.ok(Math.abs(j.bragg_wavelength_nm - law) < 1e-9);
    }
  }
  console.log(`# opal: worst |peak − Bragg–Snell| = ${worst.toFixed(3)} nm`);
  // the peak moves to the blue with the angle (play of colour)
  const at = (deg: number) => peakNm(computeSpectrum({ structure: 'opal', illuminant: 'E', thetaInDeg: String(deg) }, quiet) as any);
  assert.ok(at(0) - at(45) > 60, `blue shift 0° → 45°: ${at(0).toFixed(1)} → ${at(45).toFixed(1)}`);
});

test('opal peak width: N planes give FWHM ≈ 0.886 λ / N (measured within 5 %), narrowing as 1/N', () => {
  for (const planes of [10, 20, 32]) {
    const j = computeSpectrum({ structure: 'opal', illuminant: 'E', planes: String(planes) }, quiet) as any;
    const r: number[] = j.reflectance, l: number[] = j.wavelength_nm;
    let i = 0;
    for (let k = 0; k < r.length; k++) if (r[k] > r[i]) i = k;
    const half = r[i] / 2;
    let lo = i, hi = i;
    while (r[lo] > half) lo--;
    while (r[hi] > half) hi++;
    const left = l[lo] + (half - r[lo]) / (r[lo + 1] - r[lo]), right = l[hi - 1] + (r[hi - 1] - half) / (r[hi - 1] - r[hi]);
    const fwhm = right - left;
    const predicted = opalPeakFwhmNm(j.bragg_wavelength_nm, planes);
    assert.ok(Math.abs(fwhm / predicted - 1) < 0.05, `N ${planes}: FWHM ${fwhm.toFixed(2)} vs ${predicted.toFixed(2)} nm`);
  }
});

test('a tilted domain: the Bragg peak depends on the angle to the planes, θout defaults to their mirror direction', () => {
  const flat = computeSpectrum({ structure: 'opal', illuminant: 'E' }, quiet) as any;
  const tilted = computeSpectrum({ structure: 'opal', illuminant: 'E', thetaInDeg: '20', domainTiltDeg: '20' }, quiet) as any;
  assert.equal(tilted.theta_out_deg, -20);
  assert.equal(tilted.theta_in_planes_deg, 0);
  assert.ok(Math.abs(tilted.bragg_wavelength_nm - flat.bragg_wavelength_nm) < 1e-9, 'light along the planes\' normal: the normal-incidence peak');
  const off = computeSpectrum({ structure: 'opal', illuminant: 'E', thetaInDeg: '20', domainTiltDeg: '-20' }, quiet) as any;
  assert.ok(off.bragg_wavelength_nm < flat.bragg_wavelength_nm - 50, 'tilted away: 40° to the planes, bluer');
});

test('domain map: seeded (same seed, same map), tilts within the cap, every domain present, spacing spread', () => {
  const a = buildOpalDomainMap({ size: 64, domains: 16, maxTiltDeg: 25, seed: 7 });
  const b = buildOpalDomainMap({ size: 64, domains: 16, maxTiltDeg: 25, seed: 7 });
  const c = buildOpalDomainMap({ size: 64, domains: 16, maxTiltDeg: 25, seed: 8 });
  assert.deepEqual(a.data, b.data);
  assert.notDeepEqual(a.data, c.data);
  const ids = new Set<number>();
  let maxSin = 0, minR = Infinity, maxR = 0;
  for (let i = 0; i < 64 * 64; i++) {
    maxSin = Math.max(maxSin, Math.hypot(a.data[4 * i + 1], a.data[4 * i + 2]));
    minR = Math.min(minR, a.data[4 * i]); maxR = Math.max(maxR, a.data[4 * i]);
    ids.add(a.data[4 * i + 3]);
  }
  assert.ok(maxSin <= Math.sin((25 * Math.PI) / 180) + 1e-6 && maxSin > Math.sin((10 * Math.PI) / 180), `largest tilt sin ${maxSin}`);
  assert.ok(ids.size >= 14, `${ids.size} of 16 domains visible`);
  assert.ok(minR >= 0.98 && maxR <= 1.02 && maxR > minR, `spacing ${minR}…${maxR}`);
  // periodic in u: the first and last columns belong to the same domains
  let same = 0;
  for (let j = 0; j < 64; j++) if (a.data[4 * (j * 64)] === a.data[4 * (j * 64 + 63)]) same++;
  assert.ok(same >= 60, `seam: ${same}/64 rows continue across u = 0/1`);
});

test('opal: bad input is a ParameterError naming the parameter; the CLI exits 2 with one line', () => {
  assert.throws(() => opalPlaneSpacingNm(20), (e: unknown) => e instanceof ParameterError && e.parameter === 'sphereDiameterNm');
  assert.throws(() => opalEffectiveIndex(1.45, -1), (e: unknown) => e instanceof ParameterError && e.parameter === 'nMatrix');
  assert.throws(() => buildOpalDomainMap({ maxTiltDeg: 80 }), (e: unknown) => e instanceof ParameterError && e.parameter === 'maxTiltDeg');
  assert.throws(() => computeSpectrum({ structure: 'opal', illuminant: 'E', planes: '0' }, quiet), /--planes: must be an integer in \[1, 4096\]/);
  assert.throws(() => computeSpectrum({ structure: 'opal', illuminant: 'E', thicknessNm: '300' }, quiet), /--thickness-nm: is not used with --structure opal/);
  assert.throws(() => computeSpectrum({ structure: 'thin-film', illuminant: 'E', nSphere: '1.4' }, quiet), /--n-sphere: is not used with --structure thin-film; it is only used with --structure opal/);
  const r = spawnSync(process.execPath, [BIN, 'spectrum', '--structure', 'opal', '--sphere-diameter-nm', '5000'], { encoding: 'utf8' });
  assert.equal(r.status, 2);
  assert.equal(r.stderr.trim().split('\n').length, 1);
  assert.match(r.stderr, /--sphere-diameter-nm: must be in \[50, 2000\] nm, got 5000/);
  const ok = spawnSync(process.execPath, [BIN, 'spectrum', '--structure', 'opal', '--theta-in-deg', '30'], { encoding: 'utf8' });
  assert.equal(ok.status, 0, ok.stderr);
  assert.equal(JSON.parse(ok.stdout).structure, 'opal');
});
