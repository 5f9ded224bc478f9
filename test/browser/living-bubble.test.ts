/**
 * The living soap bubble (core film-drainage.ts, render/living-film.ts) in headless Chromium:
 * over 10 simulated minutes the mean thickness of the top cap falls monotonically, the colour
 * bands (iso-thickness lines) move downward, a black film forms at the top, the thickness
 * stays within [black film, LIVING_FILM_MAX_NM] and finite; the frame at a time T is the same
 * whatever was simulated before; one step costs a small part of a 512² frame.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { LIVING_FILM_DEFAULTS, LIVING_FILM_MAX_NM } from '../../src/core/index.js';
import { call, session } from './helpers.js';

let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

interface Stats { timeS: number; topMeanNm: number; bottomMeanNm: number; minNm: number; maxNm: number; bandMeansNm: number[]; bandStdNm: number[]; topBlackFraction: number; finite: boolean }
const TIMES = [0, 60, 120, 180, 240, 300, 360, 420, 480, 540, 600];
let stats: Stats[];

/** Height y of the iso-thickness line `level`: the lowest band below which, going up, every band is thinner than level. */
function isoHeight(bands: number[], level: number): number {
  let k = bands.length;
  while (k > 0 && bands[k - 1] < level) k--;
  return -1 + k / 10;
}

test('living film over 10 minutes: top thins monotonically, stays in range and finite, a black film forms at the top', async () => {
  const r = await call<{ stats: Stats[]; errors: string[] }>(s, 'livingFilmStats', { timesS: TIMES });
  assert.deepEqual([...r.errors, ...s.pageErrors], []);
  stats = r.stats;
  console.log(`# top mean (nm): ${stats.map((x) => x.topMeanNm.toFixed(0)).join(' → ')}`);
  for (let i = 1; i < stats.length; i++) assert.ok(stats[i].topMeanNm < stats[i - 1].topMeanNm - 20, `top mean falls: ${stats[i - 1].topMeanNm} → ${stats[i].topMeanNm} at ${stats[i].timeS} s`);
  for (const x of stats) {
    assert.ok(x.finite, `finite at ${x.timeS} s`);
    assert.ok(x.minNm >= LIVING_FILM_DEFAULTS.blackFilmNm - 1e-3 && x.maxNm <= LIVING_FILM_MAX_NM, `range at ${x.timeS} s: ${x.minNm} … ${x.maxNm} nm`);
  }
  // gravity: thin at the top, thick at the bottom, and the contrast grows
  assert.ok(stats.at(-1)!.bottomMeanNm > 1000 && stats.at(-1)!.topMeanNm < 150, `at 600 s: top ${stats.at(-1)!.topMeanNm}, bottom ${stats.at(-1)!.bottomMeanNm}`);
  assert.equal(stats[0].topBlackFraction, 0);
  assert.ok(stats.at(-1)!.topBlackFraction > 0.02 && stats.at(-1)!.minNm < LIVING_FILM_DEFAULTS.blackFilmNm + 0.5, `black film at the top at 600 s: ${(100 * stats.at(-1)!.topBlackFraction).toFixed(1)} % of the cap`);
});

test('living film: the colour bands (iso-thickness lines at 700 and 500 nm) move downward', () => {
  for (const level of [700, 500]) {
    const ys = stats.map((x) => isoHeight(x.bandMeansNm, level));
    console.log(`# iso-${level} nm height y: ${ys.map((y) => y.toFixed(1)).join(' → ')}`);
    for (let i = 1; i < ys.length; i++) assert.ok(ys[i] <= ys[i - 1] + 1e-9, `iso-${level} nm never moves up: ${ys[i - 1]} → ${ys[i]} at ${TIMES[i]} s`);
    assert.ok(ys[0] - ys.at(-1)! >= 0.8, `iso-${level} nm moves down by ${(ys[0] - ys.at(-1)!).toFixed(1)} in y`);
  }
});

test('living film: the swirls carry thin and thick patches along the bands (longitudinal variation ≫ without swirls)', async () => {
  const still = await call<{ stats: Stats[]; errors: string[] }>(s, 'livingFilmStats', { timesS: [300], params: { swirlRadPerS: 0 } });
  assert.deepEqual(still.errors, []);
  const mid = (x: Stats) => x.bandStdNm.slice(6, 16).reduce((a: number, b: number) => a + b, 0) / 10; // y ∈ [−0.4, 0.6]
  const withSwirl = mid(stats[5]), without = mid(still.stats[0]);
  console.log(`# mean along-band std of h at 300 s, y ∈ [−0.4, 0.6]: ${withSwirl.toFixed(1)} nm with swirls, ${without.toFixed(1)} nm without`);
  assert.ok(withSwirl > 2.5 * without, `swirls: ${withSwirl} vs ${without} nm`);
});

test('render --time-s: the frame at T is the same whatever came before; a later T differs', async () => {
  const frame = async (t: number) => {
    const r = await call<{ pngBase64: string; errors: string[] }>(s, 'render', { scene: 'soap-bubble', width: 96, height: 96, params: { livingTimeS: t } });
    assert.deepEqual(r.errors, []);
    return r.pngBase64;
  };
  const a = await frame(300);
  await frame(450); // forward, then back: resimulated from 0
  const b = await frame(300);
  assert.equal(a, b, 'same T, same image');
  assert.notEqual(await frame(360), a, 'T = 360 s differs from 300 s');
  const r = await call<{ pngBase64: string }>(s, 'render', { scene: 'soap-bubble', width: 96, height: 96 });
  assert.notEqual(r.pngBase64, a, 'without livingTimeS the static map is back');
});

test('living film: bad times and the physical amplitudes are ParameterErrors', async () => {
  for (const [params, name] of [[{ livingTimeS: -1 }, 'livingTimeS'], [{ livingTimeS: 5000 }, 'livingTimeS'], [{ livingTimeS: 10, amplitudes: 'physical' }, 'livingTimeS']] as const) {
    const r = await call<{ error: string | null; parameter: string | null }>(s, 'tryParams', 'soap-bubble', params);
    assert.equal(r.parameter, name, `${JSON.stringify(params)}: ${r.error}`);
  }
});

test('living film cost: one step + resampling is ≤ 20 % of a 512² bubble frame', async () => {
  const c = await call<{ frameMs: number; stepMs: number; ratio: number; errors: string[] }>(s, 'livingFilmCost', { frames: 5 });
  assert.deepEqual(c.errors, []);
  console.log(`# living film: step ${c.stepMs.toFixed(1)} ms, frame ${c.frameMs.toFixed(1)} ms at 512², ratio ${(100 * c.ratio).toFixed(1)} %`);
  assert.ok(c.ratio <= 0.2, `${(100 * c.ratio).toFixed(1)} %`);
});
