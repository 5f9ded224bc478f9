// The Structure object without a GPU (its GPU objects are three.js's CPU-side DataTextures until a
// renderer draws them): parameters as validated properties on the structure and the materials,
// shared uniforms, define versions, ownership, clone(), maps that are still loading.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import {
  createCompactDiscMaterial, createHolographicFoilMaterial, createPhysicalFilmMaterial, createPhysicalMultilayerMaterial, createThinFilmMaterial,
  setPhysicalFilmThickness, Structure, StructuralColorMaterial, StructuralPhysicalMaterial, STRUCTURE_PARAMETER_NAMES,
} from '../../src/three/index.js';
import { buildThicknessMap, buildThinFilmOpdTables, microOpdFormula, microOpdPerNm, ParameterError, type TextureData } from '../../src/core/index.js';

const refuses = (fn: () => unknown, parameter: string) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && e.parameter === parameter, parameter);
/** Counts 'dispose' events of every texture among a structure's uniforms. */
function disposals(s: Structure): () => number {
  let n = 0;
  for (const u of Object.values(s.uniforms)) if ((u.value as THREE.Texture)?.isTexture) (u.value as THREE.Texture).addEventListener('dispose', () => { n++; });
  return () => n;
}
/** A renderer stand-in for onBeforeRender (no GL context: the 3D limit and the environment are skipped). */
const noRenderer = {} as THREE.WebGLRenderer;

test("the structure's modules import three.js for types only (the WebGPU entry imports 'three/webgpu')", () => {
  for (const f of ['structure.ts', 'structure-textures.ts', 'texture-input.ts', 'structure-properties.ts', 'reflectance-rows.ts', 'gpu-texture-pool.ts']) {
    const src = readFileSync(new URL(`../../src/three/${f}`, import.meta.url), 'utf8');
    const runtime = src.split('\n').filter((l) => /^import\s+(?!type\b).*from\s+'three(\/[^']*)?'/.test(l));
    assert.deepEqual(runtime, [], `${f} imports three.js at run time`);
    for (const m of src.matchAll(/from '\.\/([^']+)\.js'/g)) assert.ok(['structure', 'structure-textures', 'texture-input', 'reflectance-rows', 'gpu-texture-pool'].includes(m[1]), `${f} imports ./${m[1]}.js`);
  }
});

test('a Structure made by hand needs a three.js namespace for its GPU state, and takes the first material\'s', () => {
  const s = new Structure();
  assert.throws(() => s.uniforms, /bind it to a material/);
  assert.equal(s.defines.NUM_COMPONENTS, 1);
  const m = new StructuralColorMaterial({ structure: s });
  assert.equal(s.three, THREE as unknown);
  assert.equal(m.ownsStructure, false);
  assert.equal(m.uniforms.uScale0.value, 1400);
  refuses(() => new StructuralColorMaterial({ structure: s, illuminant: 'A' }), 'illuminant');
  refuses(() => new StructuralPhysicalMaterial({ structure: {} as never }), 'structure');
  m.dispose(); s.dispose();
});

test("a film's thickness is a property: in place on every material drawing it, the same uniform objects, no define change", () => {
  const film = createThinFilmMaterial({ amplitudes: 'paper', thicknessMap: buildThicknessMap('drainage', { size: 16 }) });
  const s = film.structure;
  const physical = new StructuralPhysicalMaterial({ structure: s });
  assert.equal(s.kind, 'thin-film');
  const version = s.version, key = JSON.stringify(film.defines);
  s.thicknessMaxNm = 900;
  assert.equal(film.uniforms.uScale0.value, 900);
  assert.equal(s.uniforms.uScale0.value, 900);
  physical.onBeforeCompile({ uniforms: {}, vertexShader: '#include <common>\n#include <project_vertex>', fragmentShader: '#include <lights_physical_pars_fragment>\n#include <lights_fragment_begin>' } as never);
  assert.equal(physical.thicknessMaxNm, 900, 'mirrored on the physical material');
  film.thicknessMaxNm = 1100;
  assert.equal(s.thicknessMaxNm, 1100);
  assert.equal(s.version, version, 'no switch changed');
  film.onBeforeRender(noRenderer);
  assert.equal(JSON.stringify(film.defines), key, 'no recompile');
  refuses(() => { s.thicknessMaxNm = -1; }, 'thicknessMaxNm');
  refuses(() => { s.thicknessMinNm = 2000; }, 'thicknessMinNm');
  refuses(() => { physical.thicknessMaxNm = 1e7; }, 'thicknessMaxNm');
  assert.equal(s.thicknessMaxNm, 1100, 'nothing changed');
  s.nFilm = 1.45;
  assert.equal(s.components[0].tables.opdIn.meta.nFilm, 1.45);
  refuses(() => { s.nFilm = 0; }, 'nFilm');
  s.waves = 3;
  assert.equal(s.uniforms.uWaves0.value, 3);
  refuses(() => { s.waves = 0; }, 'waves');
  physical.dispose(); film.dispose();
});

test("a paper film's thicknessMinNm maps t to mix(min, max, t)", () => {
  const map = buildThicknessMap('drainage', { size: 8 });
  const film = createThinFilmMaterial({ amplitudes: 'paper', thicknessMap: map });
  const s = film.structure;
  s.thicknessMaxNm = 1000;
  s.thicknessMinNm = 250;
  const t = map.data[4 * 10];
  assert.ok(Math.abs(s.globalMap!.data[4 * 10] * 1000 - (250 + 750 * t)) < 1e-3);
  s.thicknessMinNm = 0;
  assert.equal(s.globalMap, map, 'min 0: the map itself');
  film.dispose();
});

test('a physical film: indices, thickness range and map as properties; a thicker film grows the Δ axis unless opdMaxNm was given', () => {
  const m = createPhysicalFilmMaterial({ thicknessMaxNm: 400 });
  const s = m.structure;
  assert.equal(s.kind, 'physical-film');
  const r = m.uniforms.uReflectance.value as THREE.DataTexture;
  s.nSubstrate = 1.5;
  assert.equal(m.uniforms.uReflectance.value, r, 'an index change re-uploads into the same GPU texture');
  s.nFilm = 1.4;
  assert.equal(s.components[0].tables.opdIn.meta.nFilm, 1.4);
  refuses(() => { s.nFilm = 0.5; }, 'nFilm');
  s.thicknessMinNm = 100;
  assert.equal(s.globalMap, null, 'no map: a uniform film of thicknessMaxNm');
  const opdMax = s.reflectanceTexture.uAxis.max;
  s.thicknessMaxNm = 3000; // Δ up to ~8400 nm: beyond the default 5000 nm axis
  assert.ok(s.reflectanceTexture.uAxis.max > opdMax, 'the Δ axis grew');
  assert.equal(m.uniforms.uScale0.value, 3000);
  const fixed = createPhysicalFilmMaterial({ thicknessMaxNm: 400, opdMaxNm: 2000 });
  refuses(() => { fixed.structure.thicknessMaxNm = 3000; }, 'thicknessMaxNm');
  assert.equal(fixed.structure.thicknessMaxNm, 400);
  const map = buildThicknessMap('rings', { size: 8 });
  fixed.structure.thicknessMap = map;
  assert.equal(fixed.structure.thicknessMap, map);
  assert.ok('USE_GLOBAL_MAP' in fixed.structure.defines);
  setPhysicalFilmThickness([fixed.structure], null, 0, 300);
  assert.equal(fixed.structure.thicknessMaxNm, 300);
  assert.ok(!('USE_GLOBAL_MAP' in fixed.structure.defines));
  m.dispose(); fixed.dispose();
});

test('a multilayer stack, a disc\'s pitches and waves, a grating\'s pitch; a parameter a structure lacks reads undefined and is refused by name', () => {
  const stack = { nOutside: 1, layers: [{ n: 1.55, thicknessNm: 90 }, { n: 1.68, thicknessNm: 78 }], repeat: 6, nSubstrate: 1.55 };
  const ml = createPhysicalMultilayerMaterial({ stack });
  const gpu = ml.uniforms.uReflectance.value;
  ml.structure.stack = { ...stack, repeat: 8 };
  assert.equal(ml.uniforms.uReflectance.value, gpu);
  assert.equal((ml.structure.stack as typeof stack).repeat, 8);
  refuses(() => { ml.structure.stack = { ...stack, layers: [{ n: 1.5, thicknessNm: -1 }] }; }, 'stack.layers[0].thicknessNm');
  ml.structure.thicknessScale = 1.5;
  assert.equal(ml.uniforms.uScale0.value, 1.5);
  refuses(() => { ml.structure.thicknessScale = 3; }, 'thicknessScale');
  const cd = createCompactDiscMaterial({ amplitudes: 'paper' });
  cd.structure.trackPitchNm = 1500; cd.structure.pitWaves = 4;
  assert.equal(cd.uniforms.uScale0.value, 1500);
  assert.equal(cd.uniforms.uWaves1.value, 4);
  assert.equal(cd.trackPitchNm, 1500);
  refuses(() => { cd.structure.pitPitchNm = 0; }, 'pitPitchNm');
  refuses(() => { cd.structure.trackWaves = 1000; }, 'trackWaves');
  assert.equal(cd.structure.nFilm, undefined);
  refuses(() => { cd.structure.nFilm = 1.4; }, 'nFilm');
  const foil = createHolographicFoilMaterial({ amplitudes: 'paper' });
  foil.structure.pitchNm = 1200;
  assert.equal(foil.uniforms.uScale0.value, 1200);
  refuses(() => { foil.structure.pitchNm = -5; }, 'pitchNm');
  for (const m of [ml, cd, foil]) m.dispose();
});

test("no mirrored parameter name is one of MeshPhysicalMaterial's, and three.js's thicknessMap stays the transmission thickness", () => {
  const plain = new THREE.MeshPhysicalMaterial() as unknown as Record<string, unknown>;
  const own = ['structure', 'structureStrength', 'structureStrengthMap', 'structureDirection', 'structureRotation', 'structureDirectionMap', 'structureCenter', 'structureAxis', 'perLightOpd', 'structureLobe', 'illuminant', 'lightPath', 'filterOpd', 'filmThicknessMap'];
  for (const name of [...STRUCTURE_PARAMETER_NAMES.filter((n) => n !== 'thicknessMap'), ...own]) assert.ok(!(name in plain), `${name} is MeshPhysicalMaterial's`);
  const film = createPhysicalFilmMaterial();
  const m = new StructuralPhysicalMaterial({ structure: film, thicknessMaxNm: 350, thickness: 2 });
  assert.equal(m.thickness, 2, "three.js's transmission thickness");
  assert.equal(film.structure.thicknessMaxNm, 350, 'the film');
  const map = buildThicknessMap('rings', { size: 8 });
  m.filmThicknessMap = map;
  assert.equal(m.thicknessMap, null);
  assert.equal(film.structure.thicknessMap, map);
  m.dispose(); film.dispose();
});

test('a switch on a shared structure bumps its version; each material recompiles on its next frame', () => {
  const film = createPhysicalFilmMaterial();
  const a = new StructuralPhysicalMaterial({ structure: film.structure }), b = new StructuralPhysicalMaterial({ structure: film.structure });
  a.onBeforeRender(noRenderer); b.onBeforeRender(noRenderer); film.onBeforeRender(noRenderer);
  const v = [a.version, b.version, film.version], sv = film.structure.version;
  film.structure.filterOpd = false;
  assert.equal(film.structure.version, sv + 1);
  a.onBeforeRender(noRenderer); b.onBeforeRender(noRenderer); film.onBeforeRender(noRenderer);
  assert.deepEqual([a.version, b.version, film.version], v.map((x) => x + 1));
  assert.ok(!('FILTER_OPD' in a.defines!) && !('FILTER_OPD' in film.defines));
  a.onBeforeRender(noRenderer);
  assert.equal(a.version, v[0] + 1, 'no change, no recompile');
  a.dispose(); b.dispose(); film.dispose();
});

test('ownership: a factory material disposes its structure; a given structure is never disposed by its materials; clone copies an owned one and shares a given one', () => {
  const cd = createCompactDiscMaterial({ amplitudes: 'paper' });
  assert.equal(cd.ownsStructure, true);
  const freed = disposals(cd.structure);
  const k = cd.clone();
  assert.notEqual(k.structure, cd.structure, 'an owned structure is copied');
  k.structure.trackPitchNm = 1400;
  assert.equal(cd.structure.trackPitchNm, 1600);
  k.dispose();
  assert.equal(freed(), 0, "the clone's dispose frees its own copy only");
  cd.dispose();
  assert.ok(freed() >= 3, `the factory material's dispose frees its structure's textures (${freed()})`);

  const s = createPhysicalFilmMaterial().structure;
  const sFreed = disposals(s);
  const a = new StructuralPhysicalMaterial({ structure: s }), b = new StructuralPhysicalMaterial({ structure: s });
  const c = new StructuralColorMaterial({ structure: s });
  const ac = a.clone() as StructuralPhysicalMaterial, cc = c.clone();
  assert.equal(ac.structure, s, 'a clone shares a given structure');
  assert.equal(cc.structure, s);
  for (const m of [a, ac, c, cc]) m.dispose();
  assert.equal(sFreed(), 0, 'a given structure outlives its materials');
  assert.equal(b.structure, s);
  b.dispose(); s.dispose();
  assert.ok(sFreed() >= 3);

  // an inline factory material given to a physical material (React Three Fiber's structure={createCompactDiscMaterial()})
  const inline = createCompactDiscMaterial();
  const inlineFreed = disposals(inline.structure);
  const p = new StructuralPhysicalMaterial({ structure: inline });
  assert.equal(p.ownsStructure, true);
  const pc = p.clone() as StructuralPhysicalMaterial;
  assert.equal(pc.structure, inline.structure, "a physical material's clone shares the structure, as three.js's clone shares maps");
  assert.equal(pc.ownsStructure, true);
  p.dispose();
  assert.ok(inlineFreed() >= 3, 'disposed with the physical material');
});

test('a THREE.Texture map still loading is accepted, drawn as no map, read when it arrives; a bad range then is a console.error, not a throw', () => {
  const tex = new THREE.DataTexture();
  (tex as { image: unknown }).image = null; // TextureLoader's texture before its image arrives
  const film = createThinFilmMaterial({ amplitudes: 'paper', thicknessMap: tex });
  const s = film.structure;
  assert.ok(!('USE_GLOBAL_MAP' in s.defines), 'drawn without the map meanwhile');
  assert.equal(s.thicknessMap, tex);
  film.onBeforeRender(noRenderer);
  assert.ok(!('USE_GLOBAL_MAP' in film.defines));
  // the image arrives
  const data = new Float32Array(4 * 4 * 4).map((_v, i) => (i % 4 === 3 ? 1 : 0.5));
  (tex as { image: unknown }).image = { data, width: 4, height: 4 };
  tex.needsUpdate = true;
  film.onBeforeRender(noRenderer);
  assert.ok('USE_GLOBAL_MAP' in film.defines, 'read on the next frame');
  assert.equal(s.globalMap!.width, 4);
  // a new image with values beyond the reflectance texture's range
  const errors: unknown[] = [];
  const original = console.error;
  console.error = (...a: unknown[]) => { errors.push(a.join(' ')); };
  try {
    (tex as { image: unknown }).image = { data: new Float32Array(4 * 4 * 4).fill(1000), width: 4, height: 4 };
    tex.needsUpdate = true;
    film.onBeforeRender(noRenderer);
  } finally { console.error = original; }
  assert.equal(errors.length, 1);
  assert.match(String(errors[0]), /thicknessMap: must be at most [\d.]+ nm/);
  assert.ok(!('USE_GLOBAL_MAP' in film.defines), 'drawn as without the map');
  film.dispose();

  // the generic global map, and a physical film's thickness map
  const g = new THREE.Texture();
  const m = new StructuralColorMaterial({ globalMap: g });
  assert.equal(m.globalMap, null);
  const pf = createPhysicalFilmMaterial({ thicknessMap: g as never });
  assert.ok(!('USE_GLOBAL_MAP' in pf.structure.defines));
  m.dispose(); pf.dispose();
});

test('scene.environment: the material binds it where it has no envMap (USE_ENV), and its own envMap first', () => {
  const m = createThinFilmMaterial();
  assert.ok(!('USE_ENV' in m.defines));
  assert.equal(m.envMap, null);
  // without a GL context onBeforeRender binds nothing (the cube copy needs the renderer); the
  // browser test three-api.test.ts draws it
  m.onBeforeRender(noRenderer, new THREE.Scene());
  assert.ok(!('USE_ENV' in m.defines));
  m.dispose();
});

test('TextureData maps and components given to a Structure keep their checks (named parameters)', () => {
  refuses(() => new Structure({ components: [] }), 'components');
  refuses(() => new Structure({ structureRotation: 10 }), 'structureRotation');
  refuses(() => new Structure({ structureAxis: { x: 0, y: 0, z: 0 } }), 'structureAxis');
  const s = new Structure({ structureDirection: 'circular', structureCenter: { x: 1, y: 2, z: 3 }, three: THREE });
  assert.deepEqual((s.structureCenter as THREE.Vector3).toArray(), [1, 2, 3]);
  const c = s.clone();
  assert.equal(c.structureDirection, 'circular');
  assert.notEqual(c.uniforms.uStructureCenter, s.uniforms.uStructureCenter);
  const map: TextureData = buildThicknessMap('rings', { size: 4 });
  s.globalMap = map;
  assert.equal(s.globalMap, map);
  s.dispose(); c.dispose();
});

test('React Three Fiber order: a parameter prop set before the structure prop is kept and given to the structure', () => {
  const m = new StructuralPhysicalMaterial();
  m.thicknessMaxNm = 320;
  m.structureDirection = 'circular';
  const film = createPhysicalFilmMaterial();
  m.structure = film.structure;
  assert.equal(film.structure.thicknessMaxNm, 320);
  assert.equal(film.structure.structureDirection, 'circular');
  refuses(() => { new StructuralColorMaterial().structure = null as never; }, 'structure');
  m.dispose(); film.dispose();
});

test('TableCache: a table in use stays findable beyond the recent ones; the recent ones are bounded', async () => {
  const { TableCache } = await import('../../src/three/table-cache.js');
  const make = (i: number) => ({ name: `t${i}`, width: 4, height: 4, data: new Float32Array(64), uAxis: { quantity: 'opd_nm', min: 0, max: 1, samples: 4 }, vAxis: { quantity: 'cos_theta_i', min: 0, max: 1, samples: 4 }, meta: {} }) as unknown as import('../../src/core/index.js').TextureData;
  const cache = new TableCache(2, 1e9);
  const held = cache.set('held', make(0));
  for (let i = 1; i <= 5; i++) cache.set(`k${i}`, make(i));
  assert.equal(cache.get('held'), held, 'the held table is found though 5 others came after it');
  assert.ok(cache.get('k5') && cache.get('k4'), 'the 2 most recent are found');
});

test('a physical film\'s micro OPD tables: 2 samples along D·U, the same Δ/d as the default 128-row build, formula recognised', () => {
  const m = createPhysicalFilmMaterial({ nFilm: 1.41, nSubstrate: 1.6 });
  const { tables } = m.structure.components[0];
  const full = buildThinFilmOpdTables(1.41, 1);
  assert.deepEqual(microOpdFormula(tables), { kind: 'thin-film', nFilm: 1.41, nOutside: 1 });
  for (const k of ['opdIn', 'opdOut'] as const) {
    const t = tables[k], f = full[k];
    assert.equal(t.height, 2, `${k}: rows along D·U`);
    assert.equal(t.width, f.width, `${k}: samples along D·N`);
    // every row of the full build is the same row (a film does not depend on D·U), and both rows of the short table hold it: Δ/d and the coupling (channel 1)
    let worst = 0;
    for (let j = 0; j < f.height; j += 9) {
      for (let i = 0; i < f.width; i++) {
        const want = microOpdPerNm(f, f.data[4 * (j * f.width + i)]);
        for (const row of [0, 1]) {
          const o = 4 * (row * t.width + i);
          worst = Math.max(worst, Math.abs(microOpdPerNm(t, t.data[o]) - want), Math.abs(t.data[o + 1] - f.data[4 * (j * f.width + i) + 1]));
        }
      }
    }
    // measured 0 (both builds evaluate eq. 9, 10 at the same D·N samples)
    assert.ok(worst <= 1e-6, `${k}: Δ/d differs by ${worst}`);
  }
  m.dispose();
});
