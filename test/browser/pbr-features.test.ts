/**
 * Every MeshPhysicalMaterial feature through StructuralPhysicalMaterial (a sphere, 64², float
 * read-back): map, normalMap, roughnessMap, metalness, clearcoat, transmission, alphaMap, aoMap,
 * emissive, envMapIntensity, vertex colours, fog, clipping planes, logarithmic depth, BatchedMesh,
 * InstancedMesh, morph targets, SkinnedMesh, shadows. With a zero-thickness physical film (a
 * thickness map of zeros) our render equals three.js's MeshPhysicalMaterial pixel for pixel
 * (the structure enters as its change over the bare base); with a 400 nm film it differs.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, session } from './helpers.js';

let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

test('every MeshPhysicalMaterial feature: zero-thickness film = three.js exactly, a 400 nm film changes the render', async (t) => {
  const features = await s.page.evaluate(() => (window as any).structuralColor.PBR_FEATURES as string[]);
  assert.equal(features.length, 20);
  for (const f of features) {
    const r = await call<{ maxZeroDiff: number; meanFilmDiff: number; covered: number; errors: string[] }>(s, 'pbrFeature', f);
    t.diagnostic(`${f}: max |Δ| at zero thickness ${r.maxZeroDiff}, mean |Δ| with the film ${r.meanFilmDiff.toFixed(4)}, ${r.covered} px`);
    assert.deepEqual(r.errors, [], `${f}: no shader or WebGL errors`);
    assert.ok(r.covered > 500, `${f}: the object is drawn (${r.covered} px)`);
    // measured 0 for every feature
    assert.ok(r.maxZeroDiff <= 1e-6, `${f}: zero-thickness film against three.js, max |Δ| ${r.maxZeroDiff}`);
    // measured 0.0024 (logarithmic depth: its own renderer, no environment) to 0.028
    assert.ok(r.meanFilmDiff >= 0.001, `${f}: the film changes the render by ${r.meanFilmDiff}`);
  }
  assert.deepEqual(s.pageErrors, []);
});

test('every structure goes through the physical shading: films (both amplitude models, both light paths, spectral), discs, multilayers, combined structures', async (t) => {
  const r = await call<Array<{ name: string; errors: string[]; meanDiff: number }>>(s, 'pbrEveryStructure');
  assert.equal(r.length, 13);
  for (const x of r) {
    t.diagnostic(`${x.name}: mean |Δrgb| against plain MeshPhysicalMaterial ${x.meanDiff.toFixed(4)}`);
    assert.deepEqual(x.errors, [], `${x.name}: no shader or WebGL errors`);
    // measured 0.022 (oil slick, a film on water) to 0.70 (discs, on a white metal base)
    assert.ok(x.meanDiff > 0.01, `${x.name}: the structure shows (${x.meanDiff})`);
  }
});

test('a film and a multilayer through physical shading: reading R − R_bare from one table draws as reading R and R_bare', async (t) => {
  const r = await call<{ cases: Array<{ name: string; change: boolean; maxDiff: number; meanDiff: number; meanStructure: number | null }>; errors: string[] }>(s, 'pbrReflectanceChange', 96);
  assert.deepEqual(r.errors, []);
  for (const c of r.cases) {
    t.diagnostic(`${c.name}: max |Δrgb| ${c.maxDiff.toExponential(2)}, mean ${c.meanDiff.toExponential(2)}${c.meanStructure === null ? '' : `; the film against its bare base: mean ${c.meanStructure.toFixed(4)}`}`);
    assert.ok(c.change, `${c.name}: the shipped shader reads the change`);
    // the two are different programs: where they agree to the last bit they could be one
    assert.ok(c.maxDiff > 0, `${c.name}: the two shaders drew the same pixels`);
  }
  const [mirror, perLight, beetle] = r.cases;
  assert.ok(mirror.meanStructure! > 0.01 && perLight.meanStructure! > 0.01, 'the film shows');
  // measured: the films max 0.0235, mean 8.3e-6, both ways of lighting; the jewel beetle max
  // 1.9e-6, mean 7.0e-9. The films' few large differences are at grazing pixels whose footprint
  // box reaches past Δmax, where the change fades to the bare base and R's levels fell to half
  // (core reflectance-change.ts; the clamp order there differs by at most 1e-3 for this film)
  for (const c of [mirror, perLight]) {
    assert.ok(c.meanDiff < 3e-5, `${c.name}: mean |Δrgb| ${c.meanDiff} against the film's ${c.meanStructure}`);
    assert.ok(c.maxDiff < 0.06, `${c.name}: max |Δrgb| ${c.maxDiff}`);
  }
  assert.ok(beetle.meanDiff < 3e-8 && beetle.maxDiff < 5e-6, `jewel beetle: max ${beetle.maxDiff}, mean ${beetle.meanDiff}`);
});

test("a physical film's footprint levels: the packed atlas draws as the full stack does, through physical shading", async (t) => {
  const r = await call<{ maxDiff: number; meanDiff: number; meanFilm: number; atlas: boolean[]; errors: string[] }>(s, 'pbrFilmLevelLayouts', 96);
  t.diagnostic(`atlas against the full stack: max |Δrgb| ${r.maxDiff.toFixed(4)}, mean ${r.meanDiff.toExponential(2)}; the film against its bare base: mean ${r.meanFilm.toFixed(4)}`);
  assert.deepEqual(r.errors, []);
  // the 1024-sample table reads the atlas, the 1023-sample one the full stack
  assert.deepEqual(r.atlas, [true, false]);
  assert.ok(r.meanFilm > 0.01, `the film shows: mean |Δrgb| ${r.meanFilm} against the bare base`);
  // measured: max 0.0028, mean 1.0e-5 (the film against its bare base: 0.017); the 1023-sample
  // table's own Δ step differs by 0.1 %, part of it
  assert.ok(r.meanDiff < 3e-5, `mean |Δrgb| ${r.meanDiff} between the layouts, against the film's ${r.meanFilm}`);
  assert.ok(r.maxDiff < 0.008, `max |Δrgb| ${r.maxDiff}`);
});
