/**
 * The change from the bare base (core reflectance-change.ts): its texels are the clamped
 * reflectance less the clamped Δ = 0 column of their row, its footprint levels are the table's
 * less the bare base (a box mean is linear), what clamping at the texels instead of after the
 * lookup costs, and the refusals.
 */
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  ParameterError, buildFresnelFilmReflectanceTexture, buildMultilayerReflectanceTexture, buildPrefilteredReflectanceTexture, buildReflectanceTexture,
  firstFilterFootprintNm, prefilterLevelCount, reflectanceChangeFromBare, type TextureData,
} from '../../src/core/index.js';
import { prefilterLevelWidthNm } from '../../src/core/textures/reflectance-prefilter.js';
import { JEWEL_BEETLE_STACK } from '../../src/three/presets.js';

const FILMS = [
  { nFilm: 1.33, nSubstrate: 1.5 },
  { nFilm: 2.3, nSubstrate: 1.33 },
  { nFilm: 1.45, nSubstrate: { re: 0.2, im: 3.5 } },
];

test('texels: max(R, 0) less max(R(0, cosθi), 0) per row and channel, A and the axes kept; the first column is 0', () => {
  const tables: TextureData[] = [
    ...FILMS.map((f) => buildFresnelFilmReflectanceTexture({ ...f, illuminant: 'D65' })),
    buildMultilayerReflectanceTexture({ stack: JEWEL_BEETLE_STACK, scaleSamples: 64, cosSamples: 8 }),
  ];
  for (const t of tables) {
    const c = reflectanceChangeFromBare(t);
    assert.deepEqual([c.width, c.height, c.uAxis, c.vAxis], [t.width, t.height, t.uAxis, t.vAxis]);
    assert.equal(c.meta.changeFromBare, true);
    for (let j = 0; j < t.height; j++) {
      const o = j * t.width * 4;
      for (const i of [0, 1, t.width >> 1, t.width - 1]) {
        const k = o + 4 * i;
        for (let ch = 0; ch < 3; ch++) assert.equal(c.data[k + ch], Math.fround(Math.max(t.data[k + ch], 0) - Math.max(t.data[o + ch], 0)), `${t.name} row ${j} texel ${i} channel ${ch}`);
        assert.equal(c.data[k + 3], t.data[k + 3]);
      }
      for (let ch = 0; ch < 3; ch++) assert.equal(c.data[o + ch], 0);
    }
  }
});

test('footprint levels of the change: the clamped table\'s levels less the bare base, to float rounding; against the lookup clamped after the levels, the difference measured', () => {
  for (const f of FILMS) {
    const t = buildFresnelFilmReflectanceTexture({ ...f, illuminant: 'D65' });
    const n = t.width, h = t.height, w1 = firstFilterFootprintNm(t.uAxis.max / (n - 1)), levels = prefilterLevelCount(t.uAxis.max, w1);
    const rows = new Array<number>(h).fill(w1);
    const change = buildPrefilteredReflectanceTexture(reflectanceChangeFromBare(t), rows, levels, 'level-major');
    const clamped = { ...t, data: t.data.map((v, i) => (i % 4 === 3 ? v : Math.max(v, 0))) };
    const levelsOfClamped = buildPrefilteredReflectanceTexture(clamped, rows, levels, 'level-major');
    const levelsOfR = buildPrefilteredReflectanceTexture(t, rows, levels, 'level-major');
    const step = t.uAxis.max / (n - 1);
    let linear = 0, clampOrder = 0, negatives = 0, beyond = 0;
    for (let l = 0; l < levels; l++) for (let j = 0; j < h; j++) {
      const o = (l * h + j) * n * 4, bare = [0, 1, 2].map((ch) => Math.max(t.data[j * n * 4 + ch], 0));
      // a box reaching past Δmax: the levels take R as 0 there, the change as R_bare (C = 0)
      const inside = l === 0 ? n : Math.floor(n - 1 - (0.5 * prefilterLevelWidthNm(w1, l)) / step) + 1;
      for (let i = 0; i < n; i++) for (let ch = 0; ch < 3; ch++) {
        const k = o + 4 * i;
        const old = Math.max(levelsOfR.data[k + ch], 0) - bare[ch];
        if (i >= inside) { beyond = Math.max(beyond, Math.abs(change.data[k + ch] - old)); continue; }
        linear = Math.max(linear, Math.abs(change.data[k + ch] - (levelsOfClamped.data[k + ch] - bare[ch])));
        // what the shader took before: the lookup clamped after the levels, less the clamped bare base
        clampOrder = Math.max(clampOrder, Math.abs(change.data[k + ch] - old));
        if (levelsOfR.data[k + ch] < 0) negatives++;
      }
    }
    console.log(`# change levels, film ${f.nFilm} on ${JSON.stringify(f.nSubstrate)}: linear to ${linear.toExponential(2)}; against clamping after the levels ${clampOrder.toExponential(2)} (${negatives} negative level texels); boxes past Δmax ${beyond.toExponential(2)}`);
    assert.ok(linear < 1e-4, `linearity ${linear}`);
    assert.ok(clampOrder < 0.06, `clamp order ${clampOrder}`);
    // at grazing incidence (row 0) every film reflects all: R = R_bare = 1 and the change is 0 at
    // every level, also where a wide box reaches past Δmax and the levels of R fall to half
    const last = ((levels - 1) * h * n + n - 1) * 4;
    assert.ok(Math.abs(levelsOfR.data[last] - 0.5) < 0.01 && Math.abs(change.data[last]) < 1e-6, `row 0, widest level, last texel: R ${levelsOfR.data[last]}, change ${change.data[last]}`);
  }
});

test('refusals: a table of waves rows, or one whose u axis does not start at 0, names the table', () => {
  const paper = buildReflectanceTexture({ opdSamples: 16, maxWaves: 2 });
  assert.throws(() => reflectanceChangeFromBare(paper), (e: unknown) => e instanceof ParameterError && /table/.test(e.message) && /cos_theta_i/.test(e.message));
  const film = buildFresnelFilmReflectanceTexture({ opdSamples: 16, cosSamples: 4 });
  const shifted = { ...film, uAxis: { ...film.uAxis, min: 10 } };
  assert.throws(() => reflectanceChangeFromBare(shifted), (e: unknown) => e instanceof ParameterError && /table/.test(e.message) && /from 0/.test(e.message));
  assert.throws(() => reflectanceChangeFromBare({ ...film, data: new Float32Array(3) }), (e: unknown) => e instanceof ParameterError && /floats/.test(e.message));
});
