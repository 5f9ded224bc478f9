/**
 * A WebGL2 renderer without OES_texture_float_linear (some mobile GPUs): a 32-bit float
 * texture with a linear filter is incomplete there and reads as black, so the materials set
 * their float tables to nearest and filter them by hand (MANUAL_FILTER, glsl/table-sample.glsl),
 * and bind three.js's half-float PMREM instead of a float32 copy (mirror-environment.ts); the
 * node materials on WebGPURenderer's WebGL2 backend filter by hand there too, with the tables
 * set to nearest (webgpu/tsl/structure-nodes.ts); the living film steps in half float. A page
 * with the extension hidden before its renderers draws the client-bench rows, the viewer's
 * scenes and the node materials as a page with it.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, session } from './helpers.js';

interface RowPixels { floatLinear: boolean; rows: Array<{ name: string; pixels: number[]; manualFilter: boolean; linearFloatTables: number }>; errors: string[] }

/** Every kind of table read: 2D lookups, the 3D footprint levels, the level atlas, the wrapping global texture, formulas and fetched micro tables, gratings' tables, spectral weights, both materials. */
const ROWS = [
  'three-physical',
  'film paper, per-light OPD',
  'film physical, per-light OPD',
  'oil-slick (fresnel)',
  'jewel-beetle (paper)',
  'cd',
  'cd (physical gratings)',
  'morpho-wing',
  'spectral-reference',
  'physical shading: film physical',
  'physical shading: film physical, mirror value',
  'physical shading: cd',
  'physical shading: cd (physical gratings)',
];

/** Half float against float: about 3× the measured 6.8e-3 nm, 1.4e-4 nm, 3.9e-6 and 3.9e-5. */
const LIVING_LIMIT = { maxNm: 0.02, meanNm: 4.5e-4, global: 1.2e-5, render: 1.2e-4 } as const;

let withExtension: HarnessSession, without: HarnessSession;
before(async () => {
  [withExtension, without] = await Promise.all([session(), session()]);
  assert.equal(await call<boolean>(without, 'hideFloatTextureLinear'), true); // before the page's first renderer
});
after(async () => { await withExtension?.close(); await without?.close(); });

test('without OES_texture_float_linear the structures draw as with it: tables filtered by hand', async (t) => {
  const a = await call<RowPixels>(withExtension, 'clientRowPixels', ROWS, 64);
  const b = await call<RowPixels>(without, 'clientRowPixels', ROWS, 64);
  assert.deepEqual([a.errors, b.errors], [[], []]);
  assert.equal(a.floatLinear, true);
  assert.equal(b.floatLinear, false);
  for (let k = 0; k < ROWS.length; k++) {
    const ra = a.rows[k], rb = b.rows[k];
    let maxDiff = 0, differing = 0, sum = 0;
    for (let i = 0; i < ra.pixels.length; i++) {
      if (i % 4 === 3) continue;
      const d = Math.abs(ra.pixels[i] - rb.pixels[i]);
      if (d) { differing++; maxDiff = Math.max(maxDiff, d); }
      sum += rb.pixels[i];
    }
    const mean = sum / (ra.pixels.length * 0.75);
    t.diagnostic(`${ROWS[k]}: max |Δ| ${maxDiff}/255 in ${differing} channels; mean ${mean.toFixed(1)}/255; MANUAL_FILTER ${ra.manualFilter} → ${rb.manualFilter}`);
    if (k === 0) continue; // three.js's own material: the reference that the page is lit alike
    assert.equal(ra.manualFilter, false, `${ROWS[k]}: no MANUAL_FILTER with the extension`);
    assert.equal(rb.manualFilter, true, `${ROWS[k]}: MANUAL_FILTER without it`);
    assert.equal(rb.linearFloatTables, 0, `${ROWS[k]}: every float table nearest`);
    assert.ok(ra.linearFloatTables > 0, `${ROWS[k]}: with the extension the tables filter linearly`);
    // measured 0 in every row: SwiftShader's filter and the shader's by hand agree exactly
    assert.ok(maxDiff <= 2, `${ROWS[k]}: the pictures differ by up to ${maxDiff}/255`);
    assert.ok(differing <= 0.01 * ra.pixels.length, `${ROWS[k]}: ${differing} channels differ`);
  }
  assert.deepEqual([withExtension.pageErrors, without.pageErrors], [[], []]);
});

test('without OES_texture_float_linear the node materials on the WebGL2 backend draw as with it', async (t) => {
  for (const c of ['paper-film', 'cd', 'cd-physical']) {
    const a = await call<{ rgba: number[]; errors: string[] }>(withExtension, 'webgpuRender', c, 'webgpu-webgl', { size: 48 });
    const b = await call<{ rgba: number[]; errors: string[] }>(without, 'webgpuRender', c, 'webgpu-webgl', { size: 48 });
    assert.deepEqual([a.errors, b.errors], [[], []]);
    let maxDiff = 0, sumA = 0, sumB = 0;
    for (let i = 0; i < a.rgba.length; i++) { maxDiff = Math.max(maxDiff, Math.abs(a.rgba[i] - b.rgba[i])); sumA += Math.abs(a.rgba[i]); sumB += Math.abs(b.rgba[i]); }
    t.diagnostic(`${c}, WebGPURenderer on WebGL2: max |Δ| ${maxDiff.toExponential(2)}; mean |rgba| ${(sumA / a.rgba.length).toFixed(4)} with the extension, ${(sumB / b.rgba.length).toFixed(4)} without`);
    // measured 0 (before the tables were set to nearest, the means fell from 0.248, 0.154, 0.355 to 0.150, 0.138, 0.138)
    assert.ok(maxDiff <= 1e-6, `${c}: the renders differ by up to ${maxDiff}`);
  }
  assert.deepEqual([withExtension.pageErrors, without.pageErrors], [[], []]);
});

test('without OES_texture_float_linear the living film steps in half float: its thickness and global texture at 30 s, and a bubble film on it', async (t) => {
  const a = await call<{ h: number[]; global: number[]; halfFloatCube: boolean; errors: string[] }>(withExtension, 'livingFilmDump', 30);
  const b = await call<{ h: number[]; global: number[]; halfFloatCube: boolean; errors: string[] }>(without, 'livingFilmDump', 30);
  assert.deepEqual([a.errors, b.errors], [[], []]);
  assert.deepEqual([a.halfFloatCube, b.halfFloatCube], [false, true]);
  let maxNm = 0, sumNm = 0, sumH = 0, maxGlobal = 0;
  for (let i = 0; i < a.h.length; i++) { const d = Math.abs(a.h[i] - b.h[i]); maxNm = Math.max(maxNm, d); sumNm += d; sumH += a.h[i]; }
  for (let i = 0; i < a.global.length; i++) maxGlobal = Math.max(maxGlobal, Math.abs(a.global[i] - b.global[i]));
  const meanNm = sumNm / a.h.length;
  t.diagnostic(`living film at 30 s, half float against float: max |Δh| ${maxNm.toExponential(2)} nm, mean |Δh| ${meanNm.toExponential(2)} nm (mean h ${(sumH / a.h.length).toFixed(1)} nm); global texture max |Δ| ${maxGlobal.toExponential(2)}`);
  assert.ok(sumH / a.h.length > 100, 'the film has a thickness');
  assert.ok(maxNm <= LIVING_LIMIT.maxNm, `max |Δh| ${maxNm} nm`);
  assert.ok(meanNm <= LIVING_LIMIT.meanNm, `mean |Δh| ${meanNm} nm`);
  assert.ok(maxGlobal <= LIVING_LIMIT.global, `global texture max |Δ| ${maxGlobal}`);
  // the film material reads the simulation's global texture (a float render target, nearest there)
  const o = { material: 'color', livingFilmTimeS: 30, size: 48 };
  const ra = await call<{ rgba: number[]; errors: string[] }>(withExtension, 'webgpuRender', 'paper-film', 'webgl', o);
  const rb = await call<{ rgba: number[]; errors: string[] }>(without, 'webgpuRender', 'paper-film', 'webgl', o);
  assert.deepEqual([ra.errors, rb.errors], [[], []]);
  let maxDiff = 0, sum = 0;
  for (let i = 0; i < ra.rgba.length; i++) { maxDiff = Math.max(maxDiff, Math.abs(ra.rgba[i] - rb.rgba[i])); sum += Math.abs(ra.rgba[i]); }
  t.diagnostic(`a paper film on the living film at 30 s: max |Δrgba| ${maxDiff.toExponential(2)} (mean |rgba| ${(sum / ra.rgba.length).toFixed(4)})`);
  assert.ok(maxDiff <= LIVING_LIMIT.render, `the renders differ by up to ${maxDiff}`);
});

test('without OES_texture_float_linear the node living film on the WebGL2 backend steps in half float, as LivingFilmSimulation', async (t) => {
  const r = await call<{ maxDiffNm: number; meanDiffNm: number; meanNm: number; maxGlobalDiff: number }>(without, 'webgpuLivingFilmThickness', 'webgpu-webgl', 30);
  t.diagnostic(`node living film (WebGL2 backend) against LivingFilmSimulation, both half float, at 30 s: max |Δh| ${r.maxDiffNm.toExponential(2)} nm, mean |Δh| ${r.meanDiffNm.toExponential(2)} nm (mean h ${r.meanNm.toFixed(1)} nm); global texture max |Δ| ${r.maxGlobalDiff.toExponential(2)}`);
  assert.ok(r.meanNm > 100, 'the film has a thickness');
  // about 3× the measured 2.4e-4 nm, 3.9e-7 nm and 2.4e-7: the same half-float steps on both
  assert.ok(r.maxDiffNm <= 7.5e-4, `max |Δh| ${r.maxDiffNm} nm`);
  assert.ok(r.meanDiffNm <= 1.2e-6, `mean |Δh| ${r.meanDiffNm} nm`);
  assert.ok(r.maxGlobalDiff <= 7.5e-7, `global texture max |Δ| ${r.maxGlobalDiff}`);
});

test('without OES_texture_float_linear every viewer scene renders as with it', async (t) => {
  const { PNG } = await import('pngjs');
  const scenes = ['soap-bubble', 'star-bubble', 'cd', 'dvd', 'bluray', 'morpho-wing', 'jewel-beetle', 'dielectric-mirror', 'oil-slick', 'anodized-titanium', 'holographic-foil', 'opal'];
  for (const scene of scenes) {
    const req = { scene, width: 64, height: 64 };
    const ra = await call<{ pngBase64: string; errors: string[] }>(withExtension, 'render', req);
    const rb = await call<{ pngBase64: string; errors: string[] }>(without, 'render', req);
    assert.deepEqual([ra.errors, rb.errors], [[], []]);
    const pa = PNG.sync.read(Buffer.from(ra.pngBase64, 'base64')).data, pb = PNG.sync.read(Buffer.from(rb.pngBase64, 'base64')).data;
    let maxDiff = 0, differing = 0;
    for (let i = 0; i < pa.length; i++) { const d = Math.abs(pa[i] - pb[i]); if (d) { differing++; maxDiff = Math.max(maxDiff, d); } }
    t.diagnostic(`${scene}: max |Δ| ${maxDiff}/255 in ${differing} channels`);
    // measured 0 in every scene
    assert.ok(maxDiff <= 2 && differing <= 0.01 * pa.length, `${scene}: up to ${maxDiff}/255 in ${differing} channels`);
  }
});
