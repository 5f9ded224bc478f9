/**
 * The footprint level atlas (core footprint-level-atlas.ts): where each level lies, that its
 * texels are the box means the full stack holds, what its fewer Δ samples cost in colour against
 * the full stack and against the exact box mean, and that the shaders place levels as the core.
 */
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import {
  ATLAS_FULL_LEVELS, ParameterError, buildFootprintLevelAtlas, buildFresnelFilmReflectanceTexture, buildPrefilteredReflectanceTexture,
  buildReflectanceIntegralTexture, deltaE2000, firstFilterFootprintNm, fitsFootprintLevelAtlas, footprintLevelAtlasPlacement,
  footprintLevelAtlasShelves, linearSRGBToXYZ, prefilterLevelCount, xyzToLab,
} from '../../src/core/index.js';
import { filteredReflectance, prefilterLevel, prefilterLevelWidthNm } from '../../src/core/textures/reflectance-prefilter.js';

const white = linearSRGBToXYZ([1, 1, 1]);
const deltaE = (a: number[], b: number[]) => deltaE2000(xyzToLab(linearSRGBToXYZ([a[0], a[1], a[2]]), white), xyzToLab(linearSRGBToXYZ([b[0], b[1], b[2]]), white));

test('atlas placement: every level a run of texels inside the atlas, none overlapping, on footprintLevelAtlasShelves shelves; the full levels first', () => {
  for (const [width, levels] of [[1024, 20], [1024, 9], [256, 15], [4096, 24]]) {
    assert.ok(fitsFootprintLevelAtlas(width, levels), `${width} × ${levels}`);
    const shelves = footprintLevelAtlasShelves(levels);
    const used = new Map<number, [number, number][]>();
    for (let l = 0; l < levels; l++) {
      const { offset, samples, shelf } = footprintLevelAtlasPlacement(l, width);
      if (l < ATLAS_FULL_LEVELS) assert.deepEqual([offset, samples, shelf], [0, width, l]);
      assert.ok(samples >= 2 && offset >= 0 && offset + samples <= width && shelf < shelves, `level ${l}: ${offset}, ${samples}, shelf ${shelf} of ${shelves}`);
      for (const [a, b] of used.get(shelf) ?? []) assert.ok(offset >= b || offset + samples <= a, `level ${l} overlaps [${a}, ${b}) on shelf ${shelf}`);
      used.set(shelf, [...(used.get(shelf) ?? []), [offset, offset + samples]]);
    }
    assert.equal(used.size, shelves);
  }
  assert.equal(footprintLevelAtlasShelves(20), 9);
  // a width that is not a power of two, or too narrow for its widest level, does not fit
  assert.ok(!fitsFootprintLevelAtlas(1000, 20) && !fitsFootprintLevelAtlas(64, 24) && fitsFootprintLevelAtlas(1024, 2));
});

test('atlas texels: the full levels are the level-major stack\'s, bit for bit; a wider level\'s samples are the box means of the running integral at their own Δ', () => {
  const film = buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nSubstrate: 1.5, illuminant: 'D65' });
  const n = film.width, h = film.height, step = film.uAxis.max / (n - 1);
  const w1 = firstFilterFootprintNm(step), levels = prefilterLevelCount(film.uAxis.max, w1);
  const atlas = buildFootprintLevelAtlas(film, w1, levels);
  const stack = buildPrefilteredReflectanceTexture(film, new Array<number>(h).fill(w1), levels, 'level-major');
  assert.deepEqual([atlas.width, atlas.height], [n, h * footprintLevelAtlasShelves(levels)]);
  assert.deepEqual(atlas.data.subarray(0, n * h * ATLAS_FULL_LEVELS * 4), stack.data.subarray(0, n * h * ATLAS_FULL_LEVELS * 4));
  const I = buildReflectanceIntegralTexture(film);
  const integral = (j: number, c: number) => (opdNm: number) => {
    const x = Math.min(Math.max(opdNm / step, 0), n - 1), i = Math.min(Math.floor(x), n - 2), f = x - i;
    return I.data[(j * n + i) * 4 + c] * (1 - f) + I.data[(j * n + i + 1) * 4 + c] * f;
  };
  let worst = 0;
  for (const l of [ATLAS_FULL_LEVELS, ATLAS_FULL_LEVELS + 1, 12, levels - 1]) {
    const { offset, samples, shelf } = footprintLevelAtlasPlacement(l, n);
    for (const j of [0, 17, h - 1]) for (const i of [0, 1, samples >> 1, samples - 1]) {
      const opdNm = (i / (samples - 1)) * film.uAxis.max;
      for (let c = 0; c < 3; c++) {
        const want = filteredReflectance(integral(j, c), opdNm, prefilterLevelWidthNm(w1, l));
        worst = Math.max(worst, Math.abs(atlas.data[((shelf * h + j) * n + offset + i) * 4 + c] - want));
      }
    }
  }
  assert.ok(worst < 1e-5, `largest difference from the box mean ${worst}`);
});

test('atlas lookups (the shader\'s two fetches, linear along each level\'s own Δ samples) against the full stack\'s and the exact box mean, on three films', () => {
  // measured (4000 seeded lookups each: a cosθi row, Δ in [0, 4000] nm, a width log-uniform in
  // [w₁, 2000 nm]), ΔE2000 median / p99 / max:
  //   soap-like 1.33 on 1.5: atlas against the full stack 0.0052 / 0.42 / 0.78; against the exact box 0.0140 / 1.42 / 2.14 (the full stack 0.0076 / 1.38 / 2.06)
  //   2.3 on 1.33:           0.0067 / 0.85 / 1.77; 0.0223 / 3.10 / 4.36 (the full stack 0.0129 / 3.04 / 4.65)
  //   1.45 on a metal:       0.0011 / 0.12 / 0.77; 0.0037 / 0.33 / 1.18 (the full stack 0.0022 / 0.32 / 1.05)
  const cases = [
    { nFilm: 1.33, nSubstrate: 1.5 as const, against: [0.015, 1.0, 1.6], exact: [0.03, 2.0, 3.5] },
    { nFilm: 2.3, nSubstrate: 1.33 as const, against: [0.015, 1.8, 3.5], exact: [0.05, 4.5, 7.0] },
    { nFilm: 1.45, nSubstrate: { re: 0.2, im: 3.5 }, against: [0.005, 0.3, 1.6], exact: [0.01, 0.7, 2.4] },
  ];
  for (const k of cases) {
    const film = buildFresnelFilmReflectanceTexture({ nFilm: k.nFilm, nSubstrate: k.nSubstrate, illuminant: 'D65' });
    const n = film.width, h = film.height, step = film.uAxis.max / (n - 1);
    const w1 = firstFilterFootprintNm(step), levels = prefilterLevelCount(film.uAxis.max, w1);
    const atlas = buildFootprintLevelAtlas(film, w1, levels);
    const stack = buildPrefilteredReflectanceTexture(film, new Array<number>(h).fill(w1), levels, 'level-major');
    const I = buildReflectanceIntegralTexture(film);
    const linear = (d: Float32Array, base: number, x: number, count: number, c: number) => {
      const xc = Math.min(Math.max(x, 0), count - 1), i = Math.min(Math.floor(xc), count - 2), f = xc - i;
      return d[base + i * 4 + c] * (1 - f) + d[base + (i + 1) * 4 + c] * f;
    };
    const fromAtlas = (l: number, j: number, opdNm: number, c: number) => {
      const { offset, samples, shelf } = footprintLevelAtlasPlacement(l, n);
      return linear(atlas.data, ((shelf * h + j) * n + offset) * 4, (opdNm / film.uAxis.max) * (samples - 1), samples, c);
    };
    const fromStack = (l: number, j: number, opdNm: number, c: number) => linear(stack.data, (l * h + j) * n * 4, opdNm / step, n, c);
    let seed = 7;
    const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    const against: number[] = [], exact: number[] = [];
    for (let s = 0; s < 4000; s++) {
      const j = Math.floor(random() * h), opdNm = random() * 4000, w = w1 * Math.exp(random() * Math.log(2000 / w1));
      const l = prefilterLevel(w, w1, levels), l0 = Math.min(Math.floor(l), levels - 2), f = l - l0;
      const blend = (at: typeof fromAtlas) => [0, 1, 2].map((c) => at(l0, j, opdNm, c) * (1 - f) + at(l0 + 1, j, opdNm, c) * f);
      const got = blend(fromAtlas);
      against.push(deltaE(got, blend(fromStack)));
      exact.push(deltaE(got, [0, 1, 2].map((c) => filteredReflectance((x) => linear(I.data, j * n * 4, x / step, n, c), opdNm, w))));
    }
    const stats = (e: number[]) => { e.sort((a, b) => a - b); return [e[2000], e[3960], e[3999]]; };
    const a = stats(against), e = stats(exact);
    console.log(`# atlas, film ${k.nFilm} on ${JSON.stringify(k.nSubstrate)}: against the full stack ${a.map((x) => x.toFixed(4)).join(' / ')}, against the exact box ${e.map((x) => x.toFixed(4)).join(' / ')}`);
    a.forEach((x, i) => assert.ok(x < k.against[i], `film ${k.nFilm}, against the stack, ${['median', 'p99', 'max'][i]} ${x}`));
    e.forEach((x, i) => assert.ok(x < k.exact[i], `film ${k.nFilm}, against the box, ${['median', 'p99', 'max'][i]} ${x}`));
  }
});

test('the shaders place the atlas\'s levels as the core: GLSL and TSL read level ATLAS_FULL_LEVELS as the first paired one', () => {
  const glsl = readFileSync(new URL('../../src/three/glsl/footprint-level-atlas.glsl', import.meta.url), 'utf8');
  const tsl = readFileSync(new URL('../../src/webgpu/tsl/footprint-level-atlas.ts', import.meta.url), 'utf8');
  assert.match(glsl, new RegExp(`if \\( l < ${ATLAS_FULL_LEVELS}\\.0 \\)`));
  assert.match(glsl, new RegExp(`int\\( l \\) - ${ATLAS_FULL_LEVELS};`));
  assert.match(tsl, new RegExp(`l\\.lessThan\\(${ATLAS_FULL_LEVELS}\\)`));
  assert.match(tsl, new RegExp(`l\\.sub\\(${ATLAS_FULL_LEVELS}\\)`));
  // the shelves: ATLAS_FULL_LEVELS for pair 1, one more for every later pair
  assert.match(glsl, new RegExp(`samples, ${ATLAS_FULL_LEVELS}\\.0 \\) : vec3\\( [^;]*samples, ${ATLAS_FULL_LEVELS + 1}\\.0 \\)`));
});

test('the atlas refuses a table it cannot pack and bad level counts, naming the parameter', () => {
  const film = buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nSubstrate: 1.5, opdSamples: 1000 });
  const refuses = (fn: () => unknown, p: string) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && e.parameter === p, p);
  refuses(() => buildFootprintLevelAtlas(film, 10, 20), 'reflectance');
  const even = buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nSubstrate: 1.5 });
  refuses(() => buildFootprintLevelAtlas(even, 10, 1), 'levels');
  refuses(() => buildFootprintLevelAtlas(even, 10, 65), 'levels');
  refuses(() => buildFootprintLevelAtlas(even, 0, 20), 'firstFootprintNm');
});
