// The paper's textures as data: lookup against direct evaluation, normalisation, bad input.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  DEFAULT_MAX_WAVES, DEFAULT_OPD_MAX_NM, ParameterError, buildGratingOpdTables, buildIntensityTexture, buildReflectanceTexture,
  buildThicknessMap, buildThinFilmOpdTables, deltaE2000, equalWavesSpectrum, illuminantToLinearSRGB, linearSRGBToXYZ,
  buildConstantOpdTables, intensityFormula, microOpdFormula, microOpdPerNm, parseIlluminant, sampleBilinear, singleSlitIntensity, spectrumToXYZ, thicknessMapFromGrey,
  thinFilmOpdInPerNm, thinFilmOpdOutPerNm, xyzToLab, SAMPLE_COUNT, type TextureData,
} from '../../src/core/index.js';

const reflectance = buildReflectanceTexture();
const white = spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(1));

test('reflectance texture: default covers a 1400 nm film and a CD, with ≥ 32 rows', () => {
  assert.ok(DEFAULT_MAX_WAVES >= 32 && reflectance.height === DEFAULT_MAX_WAVES);
  assert.ok(DEFAULT_OPD_MAX_NM >= 1400 * (1.33 + 1.33 ** 2 / Math.sqrt(1.33 ** 2 - 1)));
  assert.ok(DEFAULT_OPD_MAX_NM >= 2 * 1600);
  assert.equal(reflectance.data.length, reflectance.width * reflectance.height * 4);
});

test('reflectance texture: Δ = 0 column is the white of the light in every row', () => {
  const w = illuminantToLinearSRGB();
  for (let m = 1; m <= reflectance.height; m++) {
    const t = sampleBilinear(reflectance, 0, m);
    for (let c = 0; c < 3; c++) assert.ok(Math.abs(t[c] - w[c]) < 1e-5, `m=${m}`);
  }
});

test('reflectance texture: bilinear lookup within ΔE2000 1 of direct evaluation over the whole table', () => {
  // worst case for bilinear is half-way between texels; sample every 3rd interval of every row
  let worst = 0;
  const step = reflectance.uAxis.max / (reflectance.width - 1);
  for (let m = 1; m <= reflectance.height; m++) {
    for (let i = 0; i < reflectance.width - 1; i += 3) {
      const opd = (i + 0.5) * step;
      const direct = spectrumToXYZ(equalWavesSpectrum(opd, m));
      const lookup = linearSRGBToXYZ(sampleBilinear(reflectance, opd, m));
      const de = deltaE2000(xyzToLab(direct, white), xyzToLab(lookup, white));
      if (de > worst) worst = de;
    }
  }
  assert.ok(worst < 1, `max ΔE2000 = ${worst}`);
});

test('reflectance texture under D65 matches direct evaluation under D65 at texel centres', () => {
  const d65 = parseIlluminant('D65');
  const t = buildReflectanceTexture({ illuminant: d65, opdSamples: 512, maxWaves: 4 });
  for (const i of [0, 7, 100, 511]) for (const m of [1, 2, 4]) {
    const opd = (i * t.uAxis.max) / (t.width - 1);
    const direct = spectrumToXYZ(equalWavesSpectrum(opd, m), d65);
    const got = linearSRGBToXYZ(sampleBilinear(t, opd, m));
    got.forEach((v, c) => assert.ok(Math.abs(v - direct[c]) < 1e-5, `i=${i} m=${m}`));
  }
});

test('thin-film tables: normalised to [0, 1], and lookup recovers eq. 9 and eq. 10 within 0.1 nm at d = 1400 nm', () => {
  const { opdIn, opdOut } = buildThinFilmOpdTables(1.33, 1);
  for (const t of [opdIn, opdOut]) for (let k = 0; k < t.width * t.height; k++) {
    assert.ok(t.data[4 * k] >= 0 && t.data[4 * k] <= 1);
    assert.equal(t.data[4 * k + 1], 1, 'a film in air always couples');
  }
  for (let c = 0.05; c < 1; c += 0.0371) {
    const s = Math.sqrt(1 - c * c);
    const dIn = 1400 * microOpdPerNm(opdIn, sampleBilinear(opdIn, c, 0.2)[0]);
    const dOut = 1400 * microOpdPerNm(opdOut, sampleBilinear(opdOut, c, -0.4)[0]);
    assert.ok(Math.abs(dIn - 1400 * thinFilmOpdInPerNm(s, 1.33, 1)) < 0.1, `L·N=${c}`);
    assert.ok(Math.abs(dOut - 1400 * thinFilmOpdOutPerNm(s, 1.33, 1)) < 0.1, `E·N=${c}`);
  }
});

test('thin-film tables mark total internal reflection (n_f < n_a) as not coupling', () => {
  const { opdIn } = buildThinFilmOpdTables(1, 1.5);
  const critical = Math.sqrt(1 - (1 / 1.5) ** 2); // cosθ at the critical angle
  const below = sampleBilinear(opdIn, critical / 2, 0); // grazing side: TIR
  const above = sampleBilinear(opdIn, 0.95, 0);
  assert.equal(below[1], 0);
  assert.equal(above[1], 1);
});

test('grating tables: Δ/d = D·U exactly', () => {
  const { opdIn } = buildGratingOpdTables();
  for (const du of [-1, -0.73, 0, 0.31, 1]) {
    assert.ok(Math.abs(microOpdPerNm(opdIn, sampleBilinear(opdIn, 0.5, du)[0]) - du) < 1e-6);
  }
});

test('intensity texture is sinc² (eq. 12)', () => {
  const t = buildIntensityTexture();
  for (const u of [0, 0.5, 1, 1.43, 3]) {
    assert.ok(Math.abs(sampleBilinear(t, u, 0)[0] - singleSlitIntensity(Math.PI * u)) < 2e-4, `u=${u}`);
  }
});

test('thickness maps: normalised, and drainage is thin at the top and thick at the bottom', () => {
  for (const name of ['drainage', 'swirl', 'rings'] as const) {
    const t = buildThicknessMap(name, { size: 64 });
    let lo = 1, hi = 0;
    for (let k = 0; k < 64 * 64; k++) { lo = Math.min(lo, t.data[4 * k]); hi = Math.max(hi, t.data[4 * k]); }
    assert.ok(lo >= 0 && hi <= 1 && hi - lo > 0.3, `${name}: ${lo}…${hi}`);
    assert.equal(t.meta.thicknessMaxNm, 1400);
  }
  const d = buildThicknessMap('drainage', { size: 64 });
  assert.ok(sampleBilinear(d, 0.5, 1)[0] < 0.05, 'top is a thin (black) film');
  assert.ok(sampleBilinear(d, 0.5, 0)[0] > 0.8, 'bottom is thick');
});

test('user thickness map from grey levels: flipped so v = 0 is the bottom row of the image', () => {
  const t = thicknessMapFromGrey(2, 2, [0, 0.25, 0.5, 1], 'test');
  assert.deepEqual([t.data[0], t.data[4], t.data[8], t.data[12]], [0.5, 1, 0, 0.25]);
  assert.throws(() => thicknessMapFromGrey(2, 2, [0, 2, 0, 0], 'x'), /grey: values must be in \[0, 1\]/);
  assert.throws(() => thicknessMapFromGrey(2, 2, [0, 1], 'x'), /grey/);
});

test('texture builders reject bad sizes and ranges', () => {
  const rejects = (fn: () => unknown, p: RegExp) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && p.test(e.message));
  rejects(() => buildReflectanceTexture({ maxWaves: 0 }), /maxWaves/);
  rejects(() => buildReflectanceTexture({ opdSamples: 9000 }), /opdSamples.*8192/);
  rejects(() => buildReflectanceTexture({ opdMaxNm: -1 }), /opdMaxNm/);
  rejects(() => buildReflectanceTexture({ illuminant: 'X' }), /illuminant/);
  rejects(() => buildThinFilmOpdTables(NaN), /nFilm/);
  rejects(() => buildThicknessMap('nope' as never), /thicknessMap.*drainage, swirl, rings/);
  rejects(() => buildIntensityTexture({ lambdaRefNm: 900 }), /lambdaRefNm/);
});

test('constant micro tables: Δ/scale is the same for every direction', async () => {
  const { buildConstantOpdTables } = await import('../../src/core/index.js');
  const { opdIn, opdOut } = buildConstantOpdTables(0.5, 0.25);
  for (const [dn, du] of [[0, -1], [0.3, 0.2], [1, 1]]) {
    assert.ok(Math.abs(microOpdPerNm(opdIn, sampleBilinear(opdIn, dn, du)[0]) - 0.5) < 1e-7);
    assert.ok(Math.abs(microOpdPerNm(opdOut, sampleBilinear(opdOut, dn, du)[0]) - 0.25) < 1e-7);
  }
  assert.throws(() => buildConstantOpdTables(NaN, 0), /opdPerNmIn/);
});

test('microOpdFormula names the formula of the core\'s own tables, and nothing once they are copied or edited', () => {
  const film = buildThinFilmOpdTables(1.45, 1.1);
  assert.deepEqual(microOpdFormula(film), { kind: 'thin-film', nFilm: 1.45, nOutside: 1.1 });
  assert.deepEqual(microOpdFormula(buildGratingOpdTables()), { kind: 'grating' });
  assert.deepEqual(microOpdFormula(buildConstantOpdTables(0.5, 0.25)), { kind: 'constant', opdPerNmIn: 0.5, opdPerNmOut: 0.25 });
  const copy = (t: TextureData): TextureData => ({ ...t, data: new Float32Array(t.data) });
  assert.equal(microOpdFormula({ opdIn: copy(film.opdIn), opdOut: copy(film.opdOut) }), null, 'fresh copies of the texels');
  assert.equal(microOpdFormula({ opdIn: film.opdIn, opdOut: buildThinFilmOpdTables(1.45, 1.1).opdOut }), null, 'halves of two builds');
  const edited = buildThinFilmOpdTables(1.33);
  edited.opdIn.data[4 * 77] *= 1.001;
  assert.equal(microOpdFormula(edited), null, 'one texel edited in place');
  const coupling = buildThinFilmOpdTables(1.33);
  coupling.opdOut.data[4 * 500 + 1] = 0;
  assert.equal(microOpdFormula(coupling), null, 'one texel\'s coupling (channel 1) edited in place');
  const unused = buildThinFilmOpdTables(1.33);
  unused.opdIn.data[4 * 77 + 2] = 5; unused.opdOut.data[4 * 78 + 3] = -1;
  assert.deepEqual(microOpdFormula(unused), { kind: 'thin-film', nFilm: 1.33, nOutside: 1 }, 'the unused channels 2 and 3 are not read');
  const meta = buildThinFilmOpdTables(1.33);
  (meta.opdOut.meta as Record<string, unknown>).opdPerNmRange = 2 * Number(meta.opdOut.meta.opdPerNmRange);
  assert.equal(microOpdFormula(meta), null, 'the meta range edited in place');
});

test('intensityFormula recognises the core\'s own sinc² texture, and nothing once it is copied or edited', () => {
  const t = buildIntensityTexture({ uMax: 6 });
  assert.deepEqual(intensityFormula(t), { kind: 'single-slit', uMax: 6 });
  assert.equal(intensityFormula({ ...t, data: new Float32Array(t.data) }), null, 'a copy of the texels');
  const edited = buildIntensityTexture();
  edited.data[40] *= 0.5;
  assert.equal(intensityFormula(edited), null, 'one texel edited in place');
  const meta = buildIntensityTexture();
  (meta.meta as Record<string, unknown>).uMax = 4;
  assert.equal(intensityFormula(meta), null, 'uMax edited in place');
});
