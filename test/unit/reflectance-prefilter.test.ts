// Footprint filtering of R(Δ, m) by its running integral: the filtered value is the average of
// the direct evaluation over the footprint.
import test from 'node:test';
import assert from 'node:assert/strict';
import { buildReflectanceIntegralTexture, filteredReflectance } from '../../src/core/textures/reflectance-prefilter.js';
import { buildReflectanceTexture, equalWavesSpectrum, sampleBilinear, spectrumToXYZ, xyzToLinearSRGB, ParameterError, buildIntensityTexture } from '../../src/core/index.js';

const tex = buildReflectanceTexture({ opdSamples: 4096, maxWaves: 8 });
const integral = buildReflectanceIntegralTexture(tex);

/** Independent average of the direct colour over [a, b] by the midpoint rule with n points. */
function directAverage(a: number, b: number, m: number, n = 400): number[] {
  const acc = [0, 0, 0];
  for (let k = 0; k < n; k++) {
    const rgb = xyzToLinearSRGB(spectrumToXYZ(equalWavesSpectrum(Math.abs(a + ((k + 0.5) * (b - a)) / n), m)));
    for (let c = 0; c < 3; c++) acc[c] += rgb[c] / n;
  }
  return acc;
}

test('filtered lookup equals the average of the direct colour over the footprint', () => {
  for (const [opd, w, m] of [[800, 40, 2], [2500, 300, 2], [1200, 120, 8], [30, 100, 2], [4000, 900, 4]] as const) {
    const want = directAverage(opd - w / 2, opd + w / 2, m);
    for (let c = 0; c < 3; c++) {
      const got = filteredReflectance((x) => sampleBilinear(integral, x, m)[c], opd, w);
      assert.ok(Math.abs(got - want[c]) < 2e-3, `Δ=${opd} w=${w} m=${m} c=${c}: ${got} vs ${want[c]}`);
    }
  }
});

test('a wide footprint averages two waves to half the white (incoherent limit)', () => {
  const got = filteredReflectance((x) => sampleBilinear(integral, x, 2)[3], 3000, 3000);
  assert.ok(Math.abs(got - 0.5) < 0.02, `Y = ${got}`);
});

test('a narrow footprint tends to the plain lookup', () => {
  const plain = sampleBilinear(tex, 1500.3, 2)[1];
  const got = filteredReflectance((x) => sampleBilinear(integral, x, 2)[1], 1500.3, 0.5);
  assert.ok(Math.abs(got - plain) < 5e-3);
});

test('only reflectance textures can be integrated', () => {
  assert.throws(() => buildReflectanceIntegralTexture(buildIntensityTexture()), (e: unknown) => e instanceof ParameterError && /reflectance/.test(e.message));
});

// The prefiltered texture: the one-fetch form of the same filter.
import {
  buildPrefilteredReflectanceTexture, firstFilterFootprintNm, inversePiecewiseLog2, piecewiseLog2, prefilterLevel, prefilterLevelCount, prefilterLevelWidthNm,
  setPrefilterKernelEnabled,
} from '../../src/core/textures/reflectance-prefilter.js';
import { cropReflectanceRows } from '../../src/three/reflectance-rows.js';
import { buildFresnelFilmReflectanceTexture, deltaE2000, linearSRGBToXYZ, xyzToLab } from '../../src/core/index.js';

/** ΔE2000 of two linear-sRGB colours, white = (1, 1, 1). */
const white = linearSRGBToXYZ([1, 1, 1]);
const deltaE = (a: number[], b: number[]) => deltaE2000(xyzToLab(linearSRGBToXYZ([a[0], a[1], a[2]]), white), xyzToLab(linearSRGBToXYZ([b[0], b[1], b[2]]), white));

const stepNm = tex.uAxis.max / (tex.width - 1);
const rowWaves = [2, 8];
const rows = cropReflectanceRows(tex, rowWaves);
const w1 = rowWaves.map((m) => firstFilterFootprintNm(stepNm, m));
const levels = prefilterLevelCount(tex.uAxis.max, Math.min(...w1));
const pre = buildPrefilteredReflectanceTexture(rows, w1, levels);
const rowIntegral = buildReflectanceIntegralTexture(rows);

/** The prefiltered texture's value at texel i of row j, level l. */
const texel = (j: number, l: number, i: number) => Array.from(pre.data.subarray(((j * levels + l) * pre.width + i) * 4, ((j * levels + l) * pre.width + i) * 4 + 3));

test('piecewiseLog2: exact at powers of two, within 0.086 of log2, inverted by inversePiecewiseLog2', () => {
  for (const e of [-3, 0, 1, 5]) assert.equal(piecewiseLog2(2 ** e), e);
  let worst = 0;
  for (let x = 0.3; x < 40; x *= 1.013) {
    worst = Math.max(worst, Math.abs(piecewiseLog2(x) - Math.log2(x)));
    assert.ok(Math.abs(inversePiecewiseLog2(piecewiseLog2(x)) - x) < 1e-12 * x);
  }
  assert.ok(worst < 0.0861 && worst > 0.08, `worst ${worst}`);
});

test('prefilter levels: the shader\'s level of each ladder width is that level; clamped at both ends', () => {
  assert.ok(prefilterLevelWidthNm(w1[1], levels - 1) >= tex.uAxis.max && prefilterLevelWidthNm(w1[1], levels - 2) < tex.uAxis.max, 'the widest level just spans Δmax');
  for (let l = 1; l < levels; l++) assert.ok(Math.abs(prefilterLevel(prefilterLevelWidthNm(w1[0], l), w1[0], levels) - l) < 1e-9);
  assert.deepEqual([prefilterLevelWidthNm(10, 1), prefilterLevelWidthNm(10, 2), prefilterLevelWidthNm(10, 3), prefilterLevelWidthNm(10, 4)], [10, 15, 20, 30]);
  assert.equal(prefilterLevel(0, w1[0], levels), 0);
  assert.equal(prefilterLevel(0.4 * w1[0], w1[0], levels), 0);
  assert.equal(prefilterLevel(1e9, w1[0], levels), levels - 1);
});

test('prefiltered texture: level 0 is R, level l the integral\'s box mean of width w_l at every texel', () => {
  let worst = 0;
  for (let j = 0; j < 2; j++) {
    for (let i = 0; i < rows.width; i += 7) assert.deepEqual(texel(j, 0, i), Array.from(rows.data.subarray((j * rows.width + i) * 4, (j * rows.width + i) * 4 + 3)));
    for (let l = 1; l < levels; l += 3) {
      const w = prefilterLevelWidthNm(w1[j], l);
      for (let i = 0; i < rows.width; i += 97) {
        const got = texel(j, l, i);
        for (let c = 0; c < 3; c++) {
          const want = filteredReflectance((x) => sampleBilinear(rowIntegral, x, j)[c], i * stepNm, w);
          worst = Math.max(worst, Math.abs(got[c] - want));
        }
      }
    }
  }
  assert.ok(worst < 2e-5, `worst ${worst}`);
});

test('prefiltered lookup between levels: the blend approximation against the exact box mean (ΔE2000 mean < 0.2)', () => {
  // the shader's lookup at a footprint between two levels: the linear blend the bilinear filter gives
  const blended = (j: number, opdTexel: number, w: number) => {
    const l = prefilterLevel(w, w1[j], levels), l0 = Math.floor(l), f = l - l0;
    const a = texel(j, l0, opdTexel), b = texel(j, Math.min(l0 + 1, levels - 1), opdTexel);
    return a.map((v, c) => v * (1 - f) + b[c] * f);
  };
  let worst = 0, sum = 0, count = 0;
  for (let j = 0; j < 2; j++) {
    for (const ratio of [1.22, 1.73, 2.45, 3.46, 6.9, 13.9, 27.7]) {
      const w = w1[j] * ratio;
      for (let i = 40; i < rows.width - 40; i += 53) {
        const exact = [0, 1, 2].map((c) => filteredReflectance((x) => sampleBilinear(rowIntegral, x, j)[c], i * stepNm, w));
        const d = deltaE(blended(j, i, w), exact);
        worst = Math.max(worst, d); sum += d; count++;
      }
    }
  }
  console.log(`# blend between footprint levels vs the exact box: ΔE2000 max ${worst.toFixed(3)}, mean ${(sum / count).toFixed(4)} (${count} lookups)`);
  // measured: max 3.33 (a narrow peak at the box's edge), mean 0.093
  assert.ok(worst < 7, `worst ${worst}`);
  assert.ok(sum / count < 0.2, `mean ${sum / count}`);
});

test('prefiltered texture rejects bad widths and level counts, naming the parameter', () => {
  assert.throws(() => buildPrefilteredReflectanceTexture(rows, [w1[0]], levels), (e: unknown) => e instanceof ParameterError && /firstFootprintNm/.test(e.message));
  assert.throws(() => buildPrefilteredReflectanceTexture(rows, [0, 1], levels), (e: unknown) => e instanceof ParameterError && /firstFootprintNm/.test(e.message));
  assert.throws(() => buildPrefilteredReflectanceTexture(rows, w1, 1), (e: unknown) => e instanceof ParameterError && /levels/.test(e.message));
  assert.throws(() => buildPrefilteredReflectanceTexture(rows, w1, 65), (e: unknown) => e instanceof ParameterError && /levels/.test(e.message));
});

test('prefiltered texture: the WebAssembly kernel and the JavaScript loops give the same texels, bit for bit', () => {
  // a physical film table, the paper's two rows, and short odd rows where every texel is near an
  // edge (the mirrored start, the held end, boxes wider than the row)
  const short = { ...rows, width: 37, data: rows.data.slice(0, 37 * 2 * 4).map((_v, i) => Math.abs(Math.sin(i * 0.37))), height: 2, uAxis: { ...rows.uAxis, max: 36 * 5, samples: 37 } };
  const film = buildFresnelFilmReflectanceTexture({ nFilm: 1.4, nSubstrate: 1.5 });
  const filmW1 = firstFilterFootprintNm((film.uAxis.max - film.uAxis.min) / (film.width - 1));
  const cases: [typeof rows, number[], number][] = [
    [rows, w1, levels],
    [short, [3, 7.3], 12],
    [film, new Array<number>(film.height).fill(0).map((_v, j) => filmW1 * (1 + (j % 3) * 0.37)), prefilterLevelCount(film.uAxis.max, filmW1)],
  ];
  try {
    for (const [t, widths, n] of cases) {
      setPrefilterKernelEnabled(false);
      const js = buildPrefilteredReflectanceTexture(t, widths, n);
      assert.equal(setPrefilterKernelEnabled(true), true, 'the kernel runs in Node');
      const wasm = buildPrefilteredReflectanceTexture(t, widths, n);
      assert.equal(wasm.data.length, js.data.length);
      let differing = 0;
      for (let i = 0; i < js.data.length; i++) if (!Object.is(js.data[i], wasm.data[i])) differing++;
      assert.equal(differing, 0, `${t.name}: ${differing} of ${js.data.length} texels differ`);
    }
  } finally {
    setPrefilterKernelEnabled(true);
  }
});

test('prefiltered texture, level-major: the same texels as row-major, row l · height + j for row j\'s level l, in both paths; level 0 is the table', () => {
  const film = buildFresnelFilmReflectanceTexture({ nFilm: 1.4, nSubstrate: 1.5 });
  const filmW1 = firstFilterFootprintNm((film.uAxis.max - film.uAxis.min) / (film.width - 1));
  const n = prefilterLevelCount(film.uAxis.max, filmW1), h = film.height, row = film.width * 4;
  const widths = new Array<number>(h).fill(filmW1);
  try {
    for (const kernel of [true, false]) {
      setPrefilterKernelEnabled(kernel);
      const byRow = buildPrefilteredReflectanceTexture(film, widths, n);
      const byLevel = buildPrefilteredReflectanceTexture(film, widths, n, 'level-major');
      assert.equal(byLevel.meta.layout, 'level-major');
      assert.equal(byRow.meta.layout, 'row-major');
      assert.equal(byLevel.data.length, byRow.data.length);
      let differing = 0;
      for (let j = 0; j < h; j++) {
        for (let l = 0; l < n; l++) {
          const a = (j * n + l) * row, b = (l * h + j) * row;
          for (let i = 0; i < row; i++) if (!Object.is(byRow.data[a + i], byLevel.data[b + i])) differing++;
        }
      }
      assert.equal(differing, 0, `kernel ${kernel}: ${differing} texels differ`);
      assert.deepEqual(byLevel.data.subarray(0, h * row), film.data, 'level 0 is the table, row for row');
    }
  } finally {
    setPrefilterKernelEnabled(true);
  }
  assert.throws(() => buildPrefilteredReflectanceTexture(film, widths, n, 'column-major' as never), (e: unknown) => e instanceof ParameterError && /layout/.test(e.message));
});

test('prefiltered physical film, level-major: the blend between levels against the exact box mean over Δ, cosθi row and width', () => {
  // the default physical film table (1024 × 32 over 5000 nm, D65), the layout glTF films use
  const film = buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nSubstrate: 1.5, illuminant: 'D65' });
  const n = film.width, h = film.height, step = film.uAxis.max / (n - 1);
  const filmW1 = firstFilterFootprintNm(step);
  const count = prefilterLevelCount(film.uAxis.max, filmW1);
  const stack = buildPrefilteredReflectanceTexture(film, new Array<number>(h).fill(filmW1), count, 'level-major');
  const I = buildReflectanceIntegralTexture(film);
  /** Linear along Δ at texel coordinate x of row `row` (what the GPU's filter gives on one row). */
  const along = (d: Float32Array, row: number, x: number, c: number) => {
    const xc = Math.min(Math.max(x, 0), n - 1), i = Math.min(Math.floor(xc), n - 2), f = xc - i;
    return d[(row * n + i) * 4 + c] * (1 - f) + d[(row * n + i + 1) * 4 + c] * f;
  };
  let seed = 7;
  const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  const errors: number[] = [];
  for (let s = 0; s < 4000; s++) {
    // a texel row (cosθi), Δ in [0, 4000] nm, a width log-uniform in [w₁, 2000 nm]
    const j = Math.floor(random() * h), opdNm = random() * 4000, w = filmW1 * Math.exp(random() * Math.log(2000 / filmW1));
    const l = prefilterLevel(w, filmW1, count), l0 = Math.min(Math.floor(l), count - 2), f = l - l0;
    const got = [0, 1, 2].map((c) => along(stack.data, l0 * h + j, opdNm / step, c) * (1 - f) + along(stack.data, (l0 + 1) * h + j, opdNm / step, c) * f);
    const exact = [0, 1, 2].map((c) => filteredReflectance((x) => along(I.data, j, x / step, c), opdNm, w));
    errors.push(deltaE(got, exact));
  }
  errors.sort((a, b) => a - b);
  const at = (p: number) => errors[Math.min(errors.length - 1, Math.floor(p * errors.length))];
  console.log(`# physical film, blend between footprint levels vs the exact box: ΔE2000 median ${at(0.5).toFixed(4)}, p99 ${at(0.99).toFixed(3)}, max ${at(1).toFixed(3)} (${errors.length} lookups, ${count} levels)`);
  // measured: median 0.0076, p99 1.38, max 2.06. With one level per octave instead of two (11
  // levels, about half the bytes) the same lookups measured median 0.022, p99 2.61, max 3.54:
  // these bounds fail it.
  assert.ok(at(0.5) < 0.015, `median ${at(0.5)}`);
  assert.ok(at(0.99) < 2.0, `p99 ${at(0.99)}`);
  assert.ok(at(1) < 3.5, `max ${at(1)}`);
});
