/**
 * structural-color/webgpu on WebGPURenderer: StructuralPhysicalNodeMaterial on the WebGPU
 * backend (SwiftShader's Vulkan adapter in headless Chromium) and on the WebGL2 fallback
 * (forceWebGL), against StructuralPhysicalMaterial on WebGLRenderer in the same scene and
 * against three.js's own MeshPhysicalNodeMaterial; the float tables filtered by hand where the
 * device has no 'float32-filterable' (a second page, the feature hidden before its renderer);
 * a slider move rebuilds nothing; physically based gratings (amplitudes 'physical') in both
 * node materials against both WebGL materials, and the physical CD's streaks; the living film's
 * WebGLRenderTarget thickness refused, LivingFilmNodeSimulation's against it (thickness, and the
 * bubble drawn with it); no console error. Images 48² (the discs 64²), float read-back.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { chromium, type Browser, type Page } from 'playwright-core';
import { chromiumPath, startStaticServer, type StaticServer } from '../../src/apps/node/browser.js';
import { TEST_HARNESS_PAGE } from './helpers.js';
import { deltaE, percentile } from './helpers.js';
import { linearSRGBToXYZ, xyzToLab } from '../../src/core/index.js';

/** Chromium's WebGPU on SwiftShader (Vulkan), WebGL2 on SwiftShader through ANGLE; the page from 127.0.0.1. */
const WEBGPU_FLAGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--ignore-gpu-blocklist'];

interface Render { width: number; height: number; rgba: number[]; programs: number; errors: string[] }

let server: StaticServer, browser: Browser;
const pageErrors: string[] = [];

async function openPage(): Promise<Page> {
  const page = await browser.newPage();
  page.on('pageerror', (e) => pageErrors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(`console: ${m.text()}`); });
  page.setDefaultTimeout(240_000);
  await page.goto(`${server.url}${TEST_HARNESS_PAGE}`);
  await page.waitForFunction(() => (window as unknown as { structuralColor?: { ready: boolean } }).structuralColor?.ready === true);
  return page;
}

function call<T>(page: Page, fn: string, ...args: unknown[]): Promise<T> {
  return page.evaluate(([f, a]) => ((window as any).structuralColor[f as string] as (...x: unknown[]) => unknown)(...(a as unknown[])), [fn, args] as const) as Promise<T>;
}

let page: Page;
before(async () => {
  server = await startStaticServer();
  browser = await chromium.launch({ executablePath: chromiumPath(), headless: true, args: WEBGPU_FLAGS });
  page = await openPage();
});
after(async () => { await browser?.close(); await server?.close(); });

/** Pixels covered in both images (alpha > 0.5). */
function covered(a: Render, b: Render): number[] {
  const out: number[] = [];
  for (let i = 0; i < a.width * a.height; i++) if (a.rgba[4 * i + 3] > 0.5 && b.rgba[4 * i + 3] > 0.5) out.push(i);
  return out;
}
function rgb(r: Render, i: number): number[] { return [r.rgba[4 * i], r.rgba[4 * i + 1], r.rgba[4 * i + 2]]; }

/** Mean ΔE2000 over the pixels both cover, or those `mask` covers (CIELAB of linear sRGB, white = 1). */
function meanDeltaE(a: Render, b: Render, mask?: Render): number {
  const px = mask ? covered(mask, mask) : covered(a, b);
  assert.ok(px.length > 100, `too few covered pixels: ${px.length}`);
  return px.reduce((s, i) => s + deltaE(rgb(a, i), rgb(b, i)), 0) / px.length;
}
function maxAbs(a: Render, b: Render): number {
  let m = 0;
  for (let i = 0; i < a.rgba.length; i++) if (i % 4 !== 3) m = Math.max(m, Math.abs(a.rgba[i] - b.rgba[i]));
  return m;
}

const renders = new Map<string, Render>();
async function render(c: string, backend: string, o: Record<string, unknown> = {}): Promise<Render> {
  const key = JSON.stringify([c, backend, o]);
  let r = renders.get(key);
  if (!r) {
    r = await call<Render>(page, 'webgpuRender', c, backend, { size: c === 'cd' || c.endsWith('-physical') ? 64 : 48, ...o });
    assert.deepEqual(r.errors, []);
    renders.set(key, r);
  }
  return r;
}
const ENV = { environment: true };
/** glTF film against WebGL: about 3× the measured. */
const LIMIT_GLTF = 0.045; // measured 1.5e-2

test('a zero-thickness film on the node material is three.js\'s MeshPhysicalNodeMaterial (both backends)', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const film = await render('film-zero', backend, ENV), plain = await render('film-zero', backend, { ...ENV, material: 'plain' });
    const d = maxAbs(film, plain);
    console.log(`# zero film vs MeshPhysicalNodeMaterial, ${backend}: max |Δrgb| ${d.toExponential(2)}`);
    assert.ok(d <= 1e-6, `max |Δrgb| ${d}`); // measured 0 on both
  }
});

/**
 * [case, options, limit on the WebGPU backend, limit on the WebGL2 fallback] of the mean ΔE2000
 * against StructuralPhysicalMaterial on WebGLRenderer: about 3× what SwiftShader measured
 * (WebGPU: 5.7e-2, 7.8e-2, 1.5e-2, 4.2e-4, 6.9e-8, 1.5e-2; fallback: 7.5e-7, 2.4e-6, 1.4e-6,
 * 4.1e-6, 8.9e-8, 1.6e-6). The WebGPU backend's differences sit at the spheres' grazing rim,
 * where a film's colour changes fastest with the angle (the flat disc: none); the footprint
 * filter is not the cause (the paper film without it measured the same).
 */
const AGAINST_WEBGL: Record<string, [string, Record<string, unknown>, number, number]> = {
  'physical film + environment': ['film', ENV, 0.15, 3e-6],
  'paper film': ['paper-film', {}, 0.2, 1e-5],
  multilayer: ['multilayer', {}, 0.05, 5e-6],
  'combined (Morpho)': ['combined', {}, 1.5e-3, 1e-5],
  'compact disc': ['cd', {}, 3e-7, 4e-7],
  'opal (physical shading: no domain tilt, as on WebGL)': ['opal', {}, 0.05, 5e-6],
};

test('node materials against StructuralPhysicalMaterial on WebGLRenderer, same scene; the two backends agree: mean ΔE2000', async () => {
  for (const [name, [c, o, limitGpu, limitFallback]] of Object.entries(AGAINST_WEBGL)) {
    const gl = await render(c, 'webgl', o), gpu = await render(c, 'webgpu', o), fallback = await render(c, 'webgpu-webgl', o);
    const eGpu = meanDeltaE(gpu, gl), eFallback = meanDeltaE(fallback, gl), eBackends = meanDeltaE(gpu, fallback);
    console.log(`# ${name}: mean ΔE2000 against WebGLRenderer ${eGpu.toExponential(2)} (WebGPU), ${eFallback.toExponential(2)} (WebGL2 fallback); between the backends ${eBackends.toExponential(2)}`);
    assert.ok(eGpu <= limitGpu, `${name} WebGPU: mean ΔE2000 ${eGpu}`);
    assert.ok(eFallback <= limitFallback, `${name} WebGL2 fallback: mean ΔE2000 ${eFallback}`);
    assert.ok(eBackends <= limitGpu, `${name} between the backends: mean ΔE2000 ${eBackends}`);
  }
});

test('the structure changes the picture, and two structures differ', async () => {
  const film = await render('film', 'webgpu', ENV), plain = await render('film', 'webgpu', { ...ENV, material: 'plain' });
  const other = await render('film-other', 'webgpu', ENV);
  const vsPlain = meanDeltaE(film, plain), vsOther = meanDeltaE(film, other);
  console.log(`# film vs plain ${vsPlain.toFixed(2)}, 500 nm vs 300 nm film ${vsOther.toFixed(2)} (mean ΔE2000)`);
  assert.ok(vsPlain >= 5, `film vs plain ${vsPlain}`);
  assert.ok(vsOther >= 4, `500 vs 300 nm ${vsOther}`);
});

test('two materials with one program draw their own structures (program cache key)', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const r = await call<{ pairChange: number; aloneChange: number; programs: number }>(page, 'webgpuTwoStructures', backend);
    console.log(`# two structures, ${backend}: left sphere's change on swapping the materials ${r.pairChange.toExponential(3)}, drawn alone ${r.aloneChange.toExponential(3)}`);
    assert.ok(r.aloneChange > 5e-3, `the two structures differ by ${r.aloneChange}`);
    assert.ok(Math.abs(r.pairChange - r.aloneChange) <= 0.02 * r.aloneChange, `swap ${r.pairChange} vs alone ${r.aloneChange}`);
  }
});

/**
 * structural-color/webgpu's factory materials (StructuralColorNodeMaterial) against
 * structural-color/three's (StructuralColorMaterial, the paper's shading) on WebGLRenderer, lights only: [case, limit on WebGPU, limit on the WebGL2 fallback], about 3×
 * the measured (WebGPU 8.1e-2, 3.3e-2, 8.3e-3; fallback 5.8e-6, 4.3e-5, 3.4e-6).
 */
const COLOR_AGAINST_WEBGL: Record<string, [string, number, number]> = {
  'paper film': ['paper-film', 0.25, 2e-5],
  'compact disc': ['cd', 0.1, 1.5e-4],
  opal: ['opal', 0.025, 1e-5],
};

test('the paper\'s shading: StructuralColorNodeMaterial against StructuralColorMaterial, mean ΔE2000', async () => {
  for (const [name, [c, limitGpu, limitFallback]] of Object.entries(COLOR_AGAINST_WEBGL)) {
    const o = { material: 'color' };
    // each entry's factory material; the opal's is transparent with opacity 0 on both (its colour
    // adds over what is behind, alpha 0): the pixels compared are those the physical node material covers on the same mesh
    const gl = await render(c, 'webgl', o), gpu = await render(c, 'webgpu', o), mask = await render(c, 'webgpu');
    const eGpu = meanDeltaE(gpu, gl, mask), eFallback = meanDeltaE(await render(c, 'webgpu-webgl', o), gl, mask);
    console.log(`# paper's shading, ${name}: mean ΔE2000 against WebGLRenderer ${eGpu.toExponential(2)} (WebGPU), ${eFallback.toExponential(2)} (WebGL2 fallback)`);
    assert.ok(eGpu <= limitGpu, `${name} WebGPU: ${eGpu}`);
    assert.ok(eFallback <= limitFallback, `${name} fallback: ${eFallback}`);
  }
});

/**
 * Physically based gratings (amplitudes 'physical': PHYSICAL_GRATING): [case, render options,
 * limit on WebGPU, limit on the WebGL2 fallback] of the mean ΔE2000 of each node material
 * against its WebGL material (StructuralPhysicalNodeMaterial against StructuralPhysicalMaterial,
 * StructuralColorNodeMaterial against StructuralColorMaterial) on the ring, with the sky as the
 * environment unless said. Limits about 3× the measured (WebGPU / fallback): physical shading
 * 1.8e-5 / 1.6e-5, 4.6e-5 / 4.5e-5, 2.7e-6 / 8.9e-7, 1.0e-5 / 5.5e-7 (both build the environment
 * orders' directions from three vectors taken to the environment's frame once, and the tables'
 * texel coordinates as the same multiply-adds, compiled apart: float rounding, largest on the
 * CD, whose order and haze tables are sharpest); the paper's shading 1.4e-2, 5.5e-5, 1.8e-2,
 * 3.9e-2 on both. The paper shading's environment differs most: the WebGL
 * material reads a single-level cube copy of the PMREM's sharpest level, the node material
 * three.js's PMREM at roughness 0. Both images with negative components as 0 (nonNegative).
 */
const GRATINGS_AGAINST_WEBGL: Record<string, [string, Record<string, unknown>, number, number]> = {
  'physical CD + environment': ['cd-physical', ENV, 5e-5, 5e-5],
  'physical CD, light only': ['cd-physical', {}, 1.4e-4, 1.4e-4],
  'physical DVD + environment': ['dvd-physical', ENV, 8e-6, 3e-6],
  'physical foil + environment': ['foil-physical', ENV, 3e-5, 2e-6],
  'paper shading: physical CD + environment': ['cd-physical', { ...ENV, material: 'color' }, 0.04, 0.04],
  'paper shading: physical CD, light only': ['cd-physical', { material: 'color' }, 1.6e-4, 1.6e-4],
  'paper shading: physical DVD + environment': ['dvd-physical', { ...ENV, material: 'color' }, 0.05, 0.05],
  'paper shading: physical foil + environment': ['foil-physical', { ...ENV, material: 'color' }, 0.1, 0.1],
};

test('physically based gratings: the node materials against the WebGL materials, same scene, mean ΔE2000', async () => {
  for (const [name, [c, o, limitGpu, limitFallback]] of Object.entries(GRATINGS_AGAINST_WEBGL)) {
    const gl = nonNegative(await render(c, 'webgl', o)), gpu = nonNegative(await render(c, 'webgpu', o)), fallback = nonNegative(await render(c, 'webgpu-webgl', o));
    const eGpu = meanDeltaE(gpu, gl), eFallback = meanDeltaE(fallback, gl);
    console.log(`# ${name}: mean ΔE2000 against WebGLRenderer ${eGpu.toExponential(2)} (WebGPU), ${eFallback.toExponential(2)} (WebGL2 fallback)`);
    assert.ok(eGpu <= limitGpu, `${name} WebGPU: mean ΔE2000 ${eGpu}`);
    assert.ok(eFallback <= limitFallback, `${name} WebGL2 fallback: mean ΔE2000 ${eFallback}`);
  }
});

/**
 * A render with its negative components set to 0: three.js's node materials clamp their output
 * at 0 (NodeMaterial's output, max(0)); the WebGL materials write a grating table's
 * out-of-gamut colours (a negative linear-sRGB component) as they are. A display shows 0 for both.
 */
function nonNegative(r: Render): Render {
  return { ...r, rgba: r.rgba.map((v, i) => (i % 4 === 3 ? v : Math.max(v, 0))) };
}

/** sRGB's white (D65, Y = 1): a grey has chroma 0. */
const WHITE_SRGB = linearSRGBToXYZ([1, 1, 1]);
/** CIELAB chroma C*ab of a linear-sRGB colour, white = linear sRGB (1, 1, 1). */
function chroma(c: number[]): number {
  const [, a, b] = xyzToLab(linearSRGBToXYZ(c), WHITE_SRGB);
  return Math.hypot(a, b);
}
/** The 99th percentile of the chroma of a render's covered pixels (negative components as 0, nonNegative). */
function p99Chroma(r: Render): number {
  const c = nonNegative(r);
  return percentile(covered(c, c).map((i) => chroma(rgb(c, i))), 99);
}

/**
 * The physical CD's streaks under the ring's point light (no environment: the sky is coloured):
 * p99 CIELAB chroma (white = sRGB's; linear, no tone mapping, so values above 1 give L* above
 * 100) of the disc's pixels, at least about 0.8× the measured (WebGPU = fallback = WebGLRenderer:
 * 180.9 physical shading, 259.8 the paper's); the plain aluminium ring (MeshPhysicalNodeMaterial,
 * white light on a white metal) for scale, measured 0.0, at most 1.
 */
const P99_CHROMA_MIN = { structure: 145, color: 210 } as const;

test('the physical CD shows its diffraction streaks on the node materials: p99 CIELAB chroma of the disc\'s pixels', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const plain = p99Chroma(await render('cd-physical', backend, { material: 'plain' }));
    console.log(`# plain ring, ${backend}: p99 chroma ${plain.toFixed(1)}`);
    assert.ok(plain <= 1, `plain ring ${backend}: p99 chroma ${plain}`);
  }
  for (const material of ['structure', 'color'] as const) {
    const o = { material };
    const gl = p99Chroma(await render('cd-physical', 'webgl', o));
    for (const backend of ['webgpu', 'webgpu-webgl']) {
      const p = p99Chroma(await render('cd-physical', backend, o));
      console.log(`# physical CD, ${material === 'color' ? 'StructuralColorNodeMaterial' : 'StructuralPhysicalNodeMaterial'}, ${backend}: p99 chroma ${p.toFixed(1)} (WebGLRenderer ${gl.toFixed(1)})`);
      assert.ok(p >= P99_CHROMA_MIN[material], `${material} ${backend}: p99 chroma ${p}`);
    }
  }
});

test('the living film\'s GPU thickness (a WebGLRenderTarget) is refused by the node materials: ParameterError naming the structure', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const r = await call<{ atBind: string; atDraw: string; afterwards: string }>(page, 'webgpuLivingFilm', backend);
    console.log(`# living film, ${backend}: ${JSON.stringify(r)}`);
    for (const m of [r.atBind, r.atDraw]) assert.match(m, /^ParameterError: structure: .*LivingFilmSimulation/);
    assert.equal(r.afterwards, '', 'a plain film draws after the refusal');
  }
});

/**
 * LivingFilmNodeSimulation (WebGPURenderer) against LivingFilmSimulation (WebGLRenderer) at 30 s,
 * 64² cube faces, texel by texel: max and mean |Δh| (nm) and the global textures' max |Δ| at the
 * same (u, v), about 3× the measured (both backends: 1.2e-4 nm, 4.3e-7 nm, 1.2e-7: float
 * rounding); the film moved by a mean |h(30 s) − h(0)| of 42 nm (at least 10).
 */
const LIVING_THICKNESS_LIMIT = { maxNm: 4e-4, meanNm: 1.5e-6, global: 4e-7 } as const;

test('the living film on WebGPURenderer: LivingFilmNodeSimulation\'s thickness against LivingFilmSimulation\'s at 30 s (nm)', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl'] as const) {
    const r = await call<{ maxDiffNm: number; meanDiffNm: number; meanNm: number; meanChangeNm: number; maxDirDiff: number; maxGlobalDiff: number }>(page, 'webgpuLivingFilmThickness', backend, 30);
    console.log(`# living film thickness at 30 s, ${backend}: max |Δh| ${r.maxDiffNm.toExponential(2)} nm, mean |Δh| ${r.meanDiffNm.toExponential(2)} nm (mean h ${r.meanNm.toFixed(1)} nm, mean |h(30 s) − h(0)| ${r.meanChangeNm.toFixed(2)} nm); global texture max |Δ| ${r.maxGlobalDiff.toExponential(2)}`);
    assert.equal(r.maxDirDiff, 0);
    assert.ok(r.maxDiffNm <= LIVING_THICKNESS_LIMIT.maxNm, `${backend}: max |Δh| ${r.maxDiffNm} nm`);
    assert.ok(r.meanDiffNm <= LIVING_THICKNESS_LIMIT.meanNm, `${backend}: mean |Δh| ${r.meanDiffNm} nm`);
    assert.ok(r.maxGlobalDiff <= LIVING_THICKNESS_LIMIT.global, `${backend}: global texture max |Δ| ${r.maxGlobalDiff}`);
    assert.ok(r.meanChangeNm >= 10, `the film moved by ${r.meanChangeNm} nm`);
  }
});

/**
 * The bubble with the living film at 30 s (the paper film, its global texture the simulation's),
 * lights only: StructuralColorNodeMaterial with LivingFilmNodeSimulation against
 * StructuralColorMaterial with LivingFilmSimulation, mean ΔE2000: [footprint filter on (the
 * factory's), off] × [WebGPU, WebGL2 fallback], about 3× the measured (on: 6.6e-1, 1.2e-5; off:
 * 6.7e-6, 1.2e-5). The WebGPU backend's difference is the footprint filter's at
 * the sphere's grazing rim (its screen-space derivatives of the film's thickness; the interior
 * measures 0): without the filter it vanishes.
 */
const LIVING_BUBBLE_LIMIT = { on: { webgpu: 2, 'webgpu-webgl': 4e-5 }, off: { webgpu: 2e-5, 'webgpu-webgl': 4e-5 } } as const;

test('the living film bubble on StructuralColorNodeMaterial against StructuralColorMaterial: mean ΔE2000', async () => {
  for (const filter of ['on', 'off'] as const) {
    const o = { material: 'color', livingFilmTimeS: 30, ...(filter === 'off' ? { filterOpd: false } : {}) };
    const gl = await render('paper-film', 'webgl', o), glStart = await render('paper-film', 'webgl', { ...o, livingFilmTimeS: 0 });
    const e: Record<string, number> = {};
    for (const backend of ['webgpu', 'webgpu-webgl'] as const) e[backend] = meanDeltaE(await render('paper-film', backend, o), gl);
    console.log(`# living film bubble at 30 s, footprint filter ${filter}: mean ΔE2000 against WebGLRenderer ${e.webgpu.toExponential(2)} (WebGPU), ${e['webgpu-webgl'].toExponential(2)} (WebGL2 fallback); the film at 0 s against 30 s on WebGL ${meanDeltaE(glStart, gl).toFixed(2)}`);
    for (const backend of ['webgpu', 'webgpu-webgl'] as const) assert.ok(e[backend] <= LIVING_BUBBLE_LIMIT[filter][backend], `filter ${filter}, ${backend}: mean ΔE2000 ${e[backend]}`);
  }
});

test('a slider move (structureStrength, thickness range) rebuilds nothing', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const r = await call<{ programs: number[]; meanChange: number; errors: string[] }>(page, 'webgpuSliderMove', backend);
    console.log(`# slider ${backend}: programs ${r.programs.join(' → ')}, mean |Δrgb| of the move ${r.meanChange.toFixed(4)}`);
    assert.ok(r.programs[0] > 0);
    assert.deepEqual(r.programs, [r.programs[0], r.programs[0], r.programs[0]]);
    assert.ok(r.meanChange > 1e-3, `the move changed the picture by ${r.meanChange}`);
  }
});

test('a structure\'s define-level switch (its footprint filter off) rebuilds the program on the next frame', async () => {
  for (const backend of ['webgpu', 'webgpu-webgl']) {
    const r = await call<{ before: number; changeFrame: number; nextFrame: number }>(page, 'webgpuSwitchChange', backend);
    console.log(`# switch ${backend}: mean |Δrgb| against a fresh unfiltered material before ${r.before.toExponential(2)}, on the frame of the change ${r.changeFrame.toExponential(2)}, on the next ${r.nextFrame.toExponential(2)}`);
    assert.ok(r.before >= 4e-4, `the filter changes the picture by ${r.before}`); // measured 1.3e-3 (WebGPU), 1.2e-3 (fallback)
    assert.ok(r.nextFrame <= 1e-6, `after the rebuild: ${r.nextFrame}`); // measured 0
  }
});

test('without float32-filterable the tables are filtered by hand: the same picture', async () => {
  const hidden = await openPage();
  try {
    assert.equal(await call<boolean>(hidden, 'hideFloat32Filterable'), true);
    assert.equal(await call<boolean>(hidden, 'webgpuFloat32Filterable'), false);
    // limits about 3× the measured 7.8e-2, 7.2e-8 and (the physical CD, light only, negative components as 0) 4.6e-5: the same as with the GPU's filter (SwiftShader filters floats exactly)
    for (const [c, limit] of [['paper-film', 0.2], ['cd', 3e-7], ['cd-physical', 1.4e-4]] as const) {
      const size = c === 'paper-film' ? 48 : 64;
      const manual = nonNegative(await call<Render>(hidden, 'webgpuRender', c, 'webgpu', { size }));
      const e = meanDeltaE(manual, c === 'cd-physical' ? nonNegative(await render(c, 'webgl')) : await render(c, 'webgl'));
      const eFiltered = meanDeltaE(manual, await render(c, 'webgpu'));
      console.log(`# ${c}, filtered by hand vs WebGLRenderer: mean ΔE2000 ${e.toExponential(2)} (vs the GPU's filter ${eFiltered.toExponential(2)})`);
      assert.ok(e <= limit, `${c}: ${e}`);
      assert.ok(eFiltered <= 1e-6, `${c} by hand vs the GPU's filter: ${eFiltered}`); // measured 0
    }
  } finally {
    await hidden.close();
  }
});

/**
 * The living film without float32-filterable (half-float cube targets, h as the sum of two half
 * floats): max and mean |Δh| (nm) and the global textures' max |Δ| at 30 s against
 * LivingFilmSimulation, about 3× the measured 3.4e-2 nm, 1.3e-4 nm, 2.0e-5.
 */
const LIVING_HALF_FLOAT_LIMIT = { maxNm: 0.1, meanNm: 4e-4, global: 6e-5 } as const;

test('without float32-filterable the living film steps in half float: its thickness against LivingFilmSimulation\'s at 30 s (nm)', async () => {
  const hidden = await openPage();
  try {
    assert.equal(await call<boolean>(hidden, 'hideFloat32Filterable'), true);
    const r = await call<{ maxDiffNm: number; meanDiffNm: number; meanNm: number; maxGlobalDiff: number }>(hidden, 'webgpuLivingFilmThickness', 'webgpu', 30);
    console.log(`# living film thickness at 30 s in half float (WebGPU): max |Δh| ${r.maxDiffNm.toExponential(2)} nm, mean |Δh| ${r.meanDiffNm.toExponential(2)} nm (mean h ${r.meanNm.toFixed(1)} nm); global texture max |Δ| ${r.maxGlobalDiff.toExponential(2)}`);
    assert.ok(r.maxDiffNm <= LIVING_HALF_FLOAT_LIMIT.maxNm, `max |Δh| ${r.maxDiffNm} nm`);
    assert.ok(r.meanDiffNm <= LIVING_HALF_FLOAT_LIMIT.meanNm, `mean |Δh| ${r.meanDiffNm} nm`);
    assert.ok(r.maxGlobalDiff <= LIVING_HALF_FLOAT_LIMIT.global, `global texture max |Δ| ${r.maxGlobalDiff}`);
  } finally {
    await hidden.close();
  }
});

test('glTF: a KHR_materials_iridescence film through StructuralColorNodeGLTFPlugin draws as through StructuralColorGLTFPlugin on WebGL', async () => {
  const gl = await call<Render & { materialType: string }>(page, 'webgpuGltf', 'webgl');
  const gpu = await call<Render & { materialType: string }>(page, 'webgpuGltf', 'webgpu');
  const plain = await render('film', 'webgpu', { material: 'plain' });
  assert.equal(gpu.materialType, 'MeshPhysicalNodeMaterial');
  const e = meanDeltaE(gpu, gl), ePlain = meanDeltaE(gpu, plain);
  console.log(`# glTF film: mean ΔE2000 against the WebGL plugin's ${e.toExponential(2)}, against the plain base ${ePlain.toFixed(2)}`);
  assert.ok(e <= LIMIT_GLTF, `against WebGL ${e}`);
  assert.ok(ePlain >= 0.8, `the film shows: ${ePlain}`); // measured 1.68 (an n 1.3 film on an n 1.5 base: faint)
});

test('bad options: ParameterError naming the option', async () => {
  const r = await call<Record<string, string>>(page, 'webgpuBadParameters');
  for (const [name, message] of Object.entries(r)) {
    assert.match(message, /^ParameterError: /, `${name}: ${message || 'nothing thrown'}`);
    assert.ok(message.includes(name === 'spectral' ? 'structure' : name), `${name}: ${message}`);
  }
});

test('no console errors on either page', () => {
  assert.deepEqual(pageErrors, []);
});
