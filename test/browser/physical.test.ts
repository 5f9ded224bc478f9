/**
 * Physical amplitudes (issue 4 item 1), exact light spectra (item 4) and the OPD-range check,
 * read back from float render targets and compared with the CPU core: the Airy/Fresnel film on
 * several substrates, the black very thin film, the bubble's transmitted light (1 − R), the
 * exact vs paper light path under F11, and bad input.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, cpuFilmRGB, deltaE, session } from './helpers.js';
import {
  airyFilmReflectanceSpectrum, indexAtReference, material, equalWavesSpectrum, illuminantToLinearSRGB, parseIlluminant, spectrumToXYZ, thinFilmOpd, xyzToLinearSRGB,
  type ComplexIndex,
} from '../../src/core/index.js';
import { compareLightPaths } from '../../src/core/color/light-spectrum-error.js';

let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

const THICKNESSES = Array.from({ length: 14 }, (_, i) => 20 + i * 100); // 20 … 1320 nm
const ANGLES = [0, 30, 55, 75];

function cpuAiryRGB(thicknessNm: number, thetaDeg: number, nFilm: number, nSubstrate: ComplexIndex, illuminant: string): number[] {
  const R = airyFilmReflectanceSpectrum({ nFilm, nSubstrate, thicknessNm }, Math.cos((thetaDeg * Math.PI) / 180));
  return xyzToLinearSRGB(spectrumToXYZ(R, parseIlluminant(illuminant)));
}

function report(name: string, list: number[]): number {
  const max = Math.max(...list);
  console.log(`# ${name}: ΔE2000 max ${max.toFixed(3)}, mean ${(list.reduce((a, b) => a + b, 0) / list.length).toFixed(3)} over ${list.length} cases`);
  return max;
}

async function physicalSweep(nFilm: number, nSubstrate: ComplexIndex, illuminant: string, lightPath: 'paper' | 'exact', thicknesses = THICKNESSES) {
  const cases = [];
  for (const thetaDeg of ANGLES) for (const thicknessNm of thicknesses) cases.push({ thicknessNm, thetaDeg, nFilm, illuminant, lightPath, physical: { nSubstrate } });
  const res = await call<{ rgb: number[][]; errors: string[] }>(s, 'renderPatch', cases);
  assert.deepEqual(res.errors, []);
  return cases.map((c, i) => {
    const cos = Math.cos((c.thetaDeg * Math.PI) / 180);
    const gpu = res.rgb[i].map((v) => v / cos);
    assert.ok(gpu.every(Number.isFinite), `finite at ${JSON.stringify(c)}`);
    return { c, gpu, cpu: cpuAiryRGB(c.thicknessNm, c.thetaDeg, nFilm, nSubstrate, illuminant) };
  });
}

test('physical film (soap in air, D65, exact path): GPU read-back matches the CPU Airy sum within ΔE2000 1', async () => {
  const rows = await physicalSweep(1.33, 1, 'D65', 'exact');
  assert.ok(report('physical soap film vs CPU Airy (D65)', rows.map((r) => deltaE(r.gpu, r.cpu, 'D65'))) < 1);
  // physical, not the paper's normalised model: at normal incidence a soap film reflects a few percent, never ~1
  const maxY = Math.max(...rows.filter((r) => r.c.thetaDeg === 0).map((r) => 0.2126 * r.gpu[0] + 0.7152 * r.gpu[1] + 0.0722 * r.gpu[2]));
  assert.ok(maxY > 0.03 && maxY < 0.2, `soap film luminance at normal incidence peaks at ${maxY}`);
});

test('physical film on substrates (oil on water, TiO2 on titanium, glass coating): within ΔE2000 1 of the CPU', async () => {
  const subs: [string, number, ComplexIndex][] = [['oil 1.5 on water 1.33', 1.5, 1.33], ['TiO2 2.4 on Ti 2.16+2.92i', 2.4, { re: 2.16, im: 2.92 }], ['MgF2-like 1.38 on glass 1.52', 1.38, 1.52]];
  for (const [name, nFilm, nSub] of subs) {
    // Δ of every direction pair must fit the 5000 nm texture (checked at set time): TiO2 up to 900 nm
    const thick = nFilm > 2 ? THICKNESSES.filter((t) => t <= 900) : THICKNESSES;
    const rows = await physicalSweep(nFilm, nSub, 'E', 'paper', thick.filter((_t, i) => i % 2 === 0));
    assert.ok(report(`physical ${name} vs CPU (E)`, rows.map((r) => deltaE(r.gpu, r.cpu, 'E'))) < 1, name);
  }
});

test('dispersive film on a dispersive metal (catalogue TiO2 on titanium): GPU within ΔE2000 1 of the CPU Airy sum with n(λ), and visibly unlike the constant-index film', async () => {
  const tio2 = material('tio2'), ti = material('titanium');
  const cases = [];
  for (const thetaDeg of [0, 45]) for (const thicknessNm of [30, 120, 250, 500, 800]) cases.push({ thicknessNm, thetaDeg, illuminant: 'D65', lightPath: 'exact', physical: { filmMaterial: 'tio2', substrateMaterial: 'titanium' } });
  const res = await call<{ rgb: number[][]; errors: string[] }>(s, 'renderPatch', cases);
  assert.deepEqual(res.errors, []);
  const d: number[] = [], vsConstant: number[] = [];
  cases.forEach((c, i) => {
    const cos = Math.cos((c.thetaDeg * Math.PI) / 180);
    const gpu = res.rgb[i].map((v) => v / cos);
    const cpu = xyzToLinearSRGB(spectrumToXYZ(airyFilmReflectanceSpectrum({ nFilm: tio2, nSubstrate: ti, thicknessNm: c.thicknessNm }, cos), parseIlluminant('D65')));
    // the same film with both indices frozen at their 550 nm values
    const frozen = xyzToLinearSRGB(spectrumToXYZ(airyFilmReflectanceSpectrum({ nFilm: indexAtReference(tio2).re, nSubstrate: indexAtReference(ti), thicknessNm: c.thicknessNm }, cos), parseIlluminant('D65')));
    d.push(deltaE(gpu, cpu, 'D65'));
    vsConstant.push(deltaE(gpu, frozen, 'D65'));
  });
  assert.ok(report('dispersive TiO2 on Ti vs CPU Airy with n(λ) (D65)', d) < 1);
  console.log(`# dispersive vs constant (550 nm) indices: ΔE2000 max ${Math.max(...vsConstant).toFixed(2)}`);
  assert.ok(Math.max(...vsConstant) > 3, 'dispersion changes the colour of a thick TiO2 film');
});

test('a very thin soap film is black with physical amplitudes (half-wave loss) but white in the paper model', async () => {
  const res = await call<{ rgb: number[][]; errors: string[] }>(s, 'renderPatch', [
    { thicknessNm: 5, thetaDeg: 0, nFilm: 1.33, illuminant: 'D65', lightPath: 'exact', physical: { nSubstrate: 1 } },
    { thicknessNm: 5, thetaDeg: 0, nFilm: 1.33, waves: 2, illuminant: 'D65' },
    { thicknessNm: 110, thetaDeg: 0, nFilm: 1.33, illuminant: 'D65', lightPath: 'exact', physical: { nSubstrate: 1 } },
  ]);
  assert.deepEqual(res.errors, []);
  const Y = (c: number[]) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  console.log(`# 5 nm film: physical Y ${Y(res.rgb[0]).toExponential(2)}, paper Y ${Y(res.rgb[1]).toFixed(3)}; 110 nm physical Y ${Y(res.rgb[2]).toFixed(4)}`);
  assert.ok(Y(res.rgb[0]) < 0.002, 'physical 5 nm film is black');
  assert.ok(Y(res.rgb[1]) > 0.8, 'paper 5 nm film reflects like white');
  assert.ok(Y(res.rgb[2]) > 20 * Y(res.rgb[0]), 'a thicker film reflects again');
});

test("transmitted light through a physical film is tinted by 1 − R in the direction the CPU predicts", async () => {
  const cases = [{ thicknessNm: 300, thetaDeg: 0 }, { thicknessNm: 420, thetaDeg: 0 }, { thicknessNm: 520, thetaDeg: 40 }];
  const res = await call<{ ratio: number[][]; errors: string[] }>(s, 'renderTransmissionPatch', cases.map((c) => ({ ...c, illuminant: 'D65' })));
  assert.deepEqual(res.errors, []);
  const d65 = parseIlluminant('D65'), white = illuminantToLinearSRGB(d65);
  cases.forEach((c, i) => {
    const R = airyFilmReflectanceSpectrum({ nFilm: 1.33, thicknessNm: c.thicknessNm }, Math.cos((c.thetaDeg * Math.PI) / 180));
    const T = xyzToLinearSRGB(spectrumToXYZ(R.map((r) => 1 - r), d65)).map((v, k) => v / white[k]);
    const gpu = res.ratio[i];
    console.log(`# ${c.thicknessNm} nm @ ${c.thetaDeg}°: GPU through/without ${gpu.map((v) => v.toFixed(4)).join(' ')}; CPU 1 − R ${T.map((v) => v.toFixed(4)).join(' ')}`);
    // a single film on a flat patch: the transmission factor itself, per channel
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(gpu[k] - T[k]) < 0.01, `channel ${k}: ${gpu[k]} vs ${T[k]}`);
    // it is a tint, not a grey: the channel the CPU dims most is the one the GPU dims most
    const argmin = (v: number[]) => v.indexOf(Math.min(...v));
    assert.equal(argmin(gpu), argmin(T));
    assert.ok(Math.max(...gpu) - Math.min(...gpu) > 0.01, 'channels differ');
  });
});

test('bubble scene with physical amplitudes: renders, and the backdrop seen through it is tinted', async () => {
  const req = { scene: 'soap-bubble', width: 96, height: 96, params: { amplitudes: 'physical', opacity: 0, envMapIntensity: 0, strength: 0 } };
  const withTint = await call<{ data: number[]; errors: string[] }>(s, 'renderFloat', req);
  const without = await call<{ data: number[]; errors: string[] }>(s, 'renderFloat', { ...req, hide: ['bubble-transmission'] });
  assert.deepEqual(withTint.errors, []);
  assert.deepEqual(s.pageErrors, []);
  let changed = 0, inside = 0;
  for (let y = 30; y < 66; y++) for (let x = 30; x < 66; x++) {
    const o = (y * 96 + x) * 4;
    inside++;
    const d = Math.abs(withTint.data[o] - without.data[o]) + Math.abs(withTint.data[o + 1] - without.data[o + 1]) + Math.abs(withTint.data[o + 2] - without.data[o + 2]);
    if (d > 1e-3) changed++;
    // transmission only removes light: luminance never grows (a single channel may, relative to white)
    const Y = (d: number[]) => 0.2126 * d[o] + 0.7152 * d[o + 1] + 0.0722 * d[o + 2];
    assert.ok(Y(withTint.data) <= Y(without.data) * 1.0001 + 1e-6);
  }
  console.log(`# physical bubble: ${changed}/${inside} centre pixels tinted by the transmission pass`);
  assert.ok(changed > inside * 0.5);
  // the paper mode draws no transmission pass
  const paper = await call<{ data: number[] }>(s, 'renderFloat', { ...req, params: { ...req.params, amplitudes: 'paper' } });
  const paperHidden = await call<{ data: number[] }>(s, 'renderFloat', { ...req, params: { ...req.params, amplitudes: 'paper' }, hide: ['bubble-transmission'] });
  assert.deepEqual(paper.data, paperHidden.data);
});

test('exact light path under F11 matches the CPU exact integral within ΔE2000 1; the paper path is off by what light-spectrum-error predicts', async () => {
  const thick = [150, 250, 330, 420, 500, 640, 800, 950];
  const cases = thick.flatMap((t) => [{ thicknessNm: t, thetaDeg: 0, waves: 2, illuminant: 'F11', lightPath: 'exact' }, { thicknessNm: t, thetaDeg: 0, waves: 2, illuminant: 'F11', lightPath: 'paper' }]);
  const res = await call<{ rgb: number[][]; errors: string[] }>(s, 'renderPatch', cases);
  assert.deepEqual(res.errors, []);
  const exactDE: number[] = [], paperDE: number[] = [], predicted: number[] = [];
  thick.forEach((t, i) => {
    const cpuExact = cpuFilmRGB(t, 0, 1.33, 2, 'F11');
    exactDE.push(deltaE(res.rgb[2 * i], cpuExact, 'F11'));
    paperDE.push(deltaE(res.rgb[2 * i + 1], cpuExact, 'F11'));
    predicted.push(compareLightPaths(equalWavesSpectrum(thinFilmOpd(t, 0, 0, 1.33, 1), 2), 'F11').deltaE2000);
  });
  console.log(`# F11 exact path vs CPU: max ${Math.max(...exactDE).toFixed(3)}; paper path vs CPU exact: ${paperDE.map((v) => v.toFixed(2)).join(' ')}; predicted ${predicted.map((v) => v.toFixed(2)).join(' ')}`);
  assert.ok(Math.max(...exactDE) < 1);
  assert.ok(Math.max(...paperDE) > 3, 'the paper path is visibly wrong under F11 somewhere');
  paperDE.forEach((d, i) => assert.ok(Math.abs(d - predicted[i]) < 1, `paper-path error ${d} matches the prediction ${predicted[i]}`));
  // switching back and forth is free after the first build (cached per light) and consistent
  const again = await call<{ rgb: number[][] }>(s, 'renderPatch', cases.slice(0, 4));
  assert.ok(deltaE(again.rgb[0], res.rgb[0], 'F11') < 0.01 && deltaE(again.rgb[1], res.rgb[1], 'F11') < 0.01);
});

test('the OPD must fit the reflectance texture: set-time ParameterError naming the parameter and the allowed maximum', async () => {
  // thin film n 1.33: largest in-factor + largest out-factor (eq. 9, 10 over all angles) 3.347, texture Δmax 5000 nm → at most 1493.7 nm
  const bad = await call<{ error: string | null; parameter: string | null }>(s, 'tryMaterial', 'setScale', 2000);
  assert.equal(bad.parameter, 'components[0].scaleNm');
  assert.match(bad.error!, /at most 1493\.7 nm/);
  const ok = await call<{ error: string | null }>(s, 'tryMaterial', 'setScale', 1490);
  assert.equal(ok.error, null);
  const scene = await call<{ error: string | null; parameter: string | null }>(s, 'tryParams', 'cd', { trackPitchNm: 3000 });
  assert.equal(scene.parameter, 'components[0].scaleNm');
  assert.match(scene.error!, /at most 2500\.0 nm/);
  const phys = await call<{ error: string | null; parameter: string | null }>(s, 'tryPhysical', { thicknessMaxNm: 1000, opdMaxNm: 5000 }, { setScale: 2500 });
  assert.equal(phys.parameter, 'components[0].scaleNm');
});

test('physical material: bad input throws ParameterError naming the parameter', async () => {
  const cases: [Record<string, unknown>, Record<string, unknown> | undefined, string][] = [
    [{ nFilm: 1.2, nOutside: 1.33 }, undefined, 'nFilm'],
    [{ nSubstrate: { re: 1, im: -2 } }, undefined, 'nSubstrate'],
    [{ thicknessMaxNm: -5 }, undefined, 'thicknessMaxNm'],
    [{ thicknessMinNm: 500, thicknessMaxNm: 400 }, undefined, 'thicknessMinNm'],
    [{ lightPath: 'approximate' }, undefined, 'lightPath'],
    [{}, { lightPath: 'both' }, 'lightPath'],
    [{}, { mode: 'spectral' }, 'mode'],
    [{ illuminant: 'D50' }, undefined, 'illuminant'],
  ];
  for (const [opts, after, name] of cases) {
    const r = await call<{ error: string | null; parameter: string | null }>(s, 'tryPhysical', opts, after);
    assert.ok(r.parameter?.startsWith(name), `${JSON.stringify(opts)} ${JSON.stringify(after)} → ${r.parameter}: ${r.error}`);
  }
});

test("a renderer whose 3D textures are too small for a physical table's footprint levels gets the 2D levels (the packed atlas): the picture within the atlas's blend", async () => {
  // the page's renderer (MAX_3D_TEXTURE_SIZE 2048) against one reporting 256 (WebGL2's minimum) for a 1024-texel table
  const r = await call<{ as3D: boolean[]; maxDiff: number; maxValue: number; filterDiff: number; errors: string[] }>(s, 'renderPhysicalTableLayouts', 256);
  assert.deepEqual(r.errors, []);
  console.log(`# 3D vs 2D footprint levels: max difference ${r.maxDiff.toExponential(2)} of a brightest channel ${r.maxValue.toFixed(3)}; the filter itself changes up to ${r.filterDiff.toFixed(4)}`);
  assert.deepEqual(r.as3D, [true, false]);
  assert.ok(r.maxValue > 0.1, 'the sphere is lit');
  assert.ok(r.filterDiff > 0.005, 'the footprint levels above 0 are read');
  // the 2D levels of a 1024-sample table are the atlas, whose wide levels have fewer Δ samples:
  // measured 3.7e-4 (the full stack in 2D measured 1.9e-7)
  assert.ok(r.maxDiff < 1e-3, `3D and 2D layouts differ by ${r.maxDiff}`);
});

test('a physical film\'s indices changed in place (three drag steps) draw what a new material of those indices draws, in the same GPU textures and program', async () => {
  const r = await call<{ sameTextures: boolean; newPrograms: number; maxDiff: number; changed: number; maxValue: number; errors: string[] }>(s, 'renderPhysicalFilmIndexInPlace');
  assert.deepEqual(r.errors, []);
  console.log(`# in place vs new material: max difference ${r.maxDiff.toExponential(2)}; the index change moved the picture by up to ${r.changed.toFixed(3)} (brightest ${r.maxValue.toFixed(3)})`);
  assert.ok(r.maxValue > 0.1, 'the sphere is lit');
  assert.ok(r.changed > 0.15, 'the new indices change the picture');
  assert.equal(r.sameTextures, true, 'the reflectance textures are re-uploaded in place');
  assert.equal(r.newPrograms, 0, 'no shader is compiled for an index change');
  assert.ok(r.maxDiff < 1e-6, `in place and new material differ by ${r.maxDiff}`);
});
