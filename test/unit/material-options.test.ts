// Option checks of the material factories that run without a GPU (construction builds data and
// shader strings only): values the random material fuzz (test/browser/material-fuzz.test.ts)
// found accepted silently or refused under another name.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  createDielectricMirrorMaterial, createHolographicFoilMaterial, createJewelBeetleMaterial, createMorphoWingMaterial, createOilSlickMaterial,
  createPhysicalFilmMaterial, createPhysicalFilmTransmissionMaterial, createPhysicalMultilayerMaterial, createThinFilmMaterial, StructuralPhysicalMaterial, toDataTexture3D,
  setPhysicalFilmIndices, setPhysicalFilmThickness, setPhysicalMultilayerStack,
} from '../../src/three/index.js';
import { ATLAS_FULL_LEVELS, ParameterError, buildFresnelFilmReflectanceTexture, footprintLevelAtlasShelves } from '../../src/core/index.js';
import * as THREE from 'three';

const refuses = (fn: () => unknown, parameter: string) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && e.parameter === parameter, parameter);

test('side and transparent are checked, not handed to three.js as they are', () => {
  refuses(() => createThinFilmMaterial({ side: 7 as never }), 'side');
  refuses(() => createThinFilmMaterial({ transparent: {} as never }), 'transparent');
  const m = createThinFilmMaterial({ side: 2, transparent: true });
  assert.equal(m.side, 2);
  assert.equal(m.transparent, true);
  m.dispose();
});

test('the physical multilayer passes opacity and transparent through (the presets give them)', () => {
  refuses(() => createDielectricMirrorMaterial({ opacity: -1e-6 }), 'opacity');
  const m = createDielectricMirrorMaterial({ opacity: 0.5, transparent: true });
  assert.equal(m.opacity, 0.5);
  assert.equal(m.transparent, true);
  m.dispose();
  const s = createPhysicalMultilayerMaterial({ stack: { layers: [{ n: 1.5, thicknessNm: 100 }], repeat: 1, nSubstrate: 1.52 }, opacity: 0.25 });
  assert.equal(s.opacity, 0.25);
  s.dispose();
});

test("the presets' whole-number options are refused under their own names", () => {
  refuses(() => createMorphoWingMaterial({ ridgeWaves: Infinity }), 'ridgeWaves');
  refuses(() => createMorphoWingMaterial({ ridgeWaves: 65 }), 'ridgeWaves');
  refuses(() => createHolographicFoilMaterial({ amplitudes: 'paper', grooveWaves: 0.999999 }), 'grooveWaves');
  refuses(() => createJewelBeetleMaterial({ periods: 2.5 }), 'periods');
  refuses(() => createJewelBeetleMaterial({ amplitudes: 'paper', periods: 33 }), 'periods');
  // an option of the other amplitude model is ignored, but a bad value is still refused
  refuses(() => createOilSlickMaterial({ waves: 1.5 }), 'waves');
  refuses(() => createOilSlickMaterial({ mode: 'bogus' as never }), 'mode');
  refuses(() => createJewelBeetleMaterial({ mode: 'bogus' as never }), 'mode');
});

test('a multilayer without a layer array is refused naming stack.layers', () => {
  refuses(() => createPhysicalMultilayerMaterial({ stack: { layers: null, repeat: 1, nSubstrate: 1.52 } as never }), 'stack.layers');
  refuses(() => createPhysicalMultilayerMaterial({ stack: { layers: [], repeat: 1, nSubstrate: 1.52 } }), 'stack.layers');
  refuses(() => createPhysicalMultilayerMaterial({ stack: 'bragg' as never }), 'stack');
});

test("a physical film's footprint levels: the packed atlas in 2D, the full level-major stack as a 3D texture (Δ × cosθi row × level), each built on its first read, level 0 the table itself in both; a paper film has no 3D levels", () => {
  const m = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, envMap: null });
  const t = m.uniforms.uReflectancePrefiltered3D.value as THREE.Data3DTexture;
  const atlas = m.uniforms.uReflectancePrefiltered.value as THREE.DataTexture;
  const table = m.reflectanceTexture, meta = m.uniforms.uPrefilterMeta.value as THREE.Vector4, levels = meta.x;
  assert.equal(t.isData3DTexture, true);
  assert.deepEqual([t.image.width, t.image.height, t.image.depth], [table.width, table.height, levels]);
  // the atlas: 20 levels on 9 shelves of the table's rows (uPrefilterMeta.w), the table's width
  assert.deepEqual([levels, meta.w], [20, footprintLevelAtlasShelves(20)]);
  assert.deepEqual([atlas.image.width, atlas.image.height], [table.width, meta.w * table.height]);
  assert.ok('FOOTPRINT_LEVEL_ATLAS' in m.defines, 'atlas define');
  // both wait for their first read (three.js's upload, when a shader samples them): the 3D view's
  // texels are then the full stack, the 2D texture's the atlas
  assert.equal(typeof Object.getOwnPropertyDescriptor(t.image, 'data')?.get, 'function');
  assert.equal(typeof Object.getOwnPropertyDescriptor(atlas.image, 'data')?.get, 'function');
  const stack = t.image.data as unknown as Float32Array;
  assert.equal(stack.length, table.data.length * levels);
  assert.equal(t.image.data, stack, 'built once');
  // level 0 is the table, texel for texel, in both (the shader reads the bare base there)
  assert.deepEqual(stack.subarray(0, table.data.length), table.data);
  assert.deepEqual((atlas.image.data as Float32Array).subarray(0, table.data.length), table.data);
  // the atlas's full-resolution levels are the stack's, texel for texel
  assert.deepEqual((atlas.image.data as Float32Array).subarray(0, table.data.length * ATLAS_FULL_LEVELS), stack.subarray(0, table.data.length * ATLAS_FULL_LEVELS));
  assert.ok('PREFILTERED_3D' in m.defines && 'FILTER_OPD' in m.defines && m.structure.footprintLevelsFit3D(2048), 'filtered: 3D');
  m.filterOpd = false;
  assert.ok(!('PREFILTERED_3D' in m.defines) && !('FOOTPRINT_LEVEL_ATLAS' in m.defines) && !m.structure.footprintLevelsFit3D(2048), `unfiltered: ${JSON.stringify(m.defines)}`);
  m.dispose();
  // a table whose Δ width is not a power of two: the 2D stack and its 3D view share texels
  const odd = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, envMap: null });
  odd.structure.setReflectanceSource((illuminant) => buildFresnelFilmReflectanceTexture({ nFilm: 1.5, nSubstrate: 1.33, opdSamples: 1000, illuminant }));
  const oddLevels = odd.uniforms.uPrefilterMeta.value.x;
  assert.ok(!('FOOTPRINT_LEVEL_ATLAS' in odd.structure.defines) && 'FILTER_OPD' in odd.structure.defines, 'odd width: no atlas');
  assert.equal((odd.uniforms.uReflectancePrefiltered3D.value as THREE.Data3DTexture).image.data, (odd.uniforms.uReflectancePrefiltered.value as THREE.DataTexture).image.data);
  assert.equal(odd.uniforms.uPrefilterMeta.value.w, oddLevels);
  odd.dispose();
  const paper = createThinFilmMaterial({ amplitudes: 'paper', envMap: null });
  assert.equal(paper.uniforms.uReflectancePrefiltered3D.value, null);
  assert.ok(!('PREFILTERED_3D' in paper.defines) && !paper.structure.footprintLevelsFit3D(2048));
  paper.dispose();
});

test('toDataTexture3D: the rows regrouped as slices, the same array, and a depth that does not divide the rows refused', () => {
  const data = new Float32Array(3 * 4 * 4).map((_v, i) => i);
  const tex = { name: 't', width: 3, height: 4, data, uAxis: { quantity: 'opd_nm', min: 0, max: 1 }, vAxis: { quantity: 'cos_theta_i', min: 0, max: 1 }, meta: {} } as never;
  const t = toDataTexture3D(tex, 2);
  assert.deepEqual([t.image.width, t.image.height, t.image.depth], [3, 2, 2]);
  assert.equal(t.image.data, data);
  refuses(() => toDataTexture3D(tex, 3), 'depth');
  refuses(() => toDataTexture3D(tex, 0), 'depth');
});

test("through three.js's physical shading, a physical film reads its 3D footprint levels when each light looks up its own colour, the 2D stack when the lights share the mirror value", () => {
  const film = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, envMap: null });
  const perLight = new StructuralPhysicalMaterial({ structure: film, perLightOpd: true });
  const shared = new StructuralPhysicalMaterial({ structure: film });
  assert.ok('PREFILTERED_3D' in perLight.defines! && 'STRUCTURE_PER_LIGHT' in perLight.defines!);
  assert.ok(!('PREFILTERED_3D' in shared.defines!) && 'FILTER_OPD' in shared.defines!);
  perLight.dispose(); shared.dispose(); film.dispose();
});

test('setPhysicalFilmIndices: the texture and tables of the new indices, in the same GPU textures, the micro tables kept for a substrate change', () => {
  const o = { thicknessMap: null, thicknessMaxNm: 500, illuminant: 'D65' } as const;
  const m = createPhysicalFilmMaterial({ ...o, nFilm: 1.33, nSubstrate: 1.5 });
  const gpu = [m.uniforms.uReflectance.value, m.uniforms.uReflectancePrefiltered.value, m.uniforms.uReflectancePrefiltered3D.value];
  const versions = gpu.map((t: THREE.Texture) => t.version);
  const defines = JSON.stringify(m.defines);
  setPhysicalFilmIndices([m], { nFilm: 1.45, nSubstrate: 2.1 });
  // made after the change: a material of the new film finds its table, and shares its GPU copies (gpu-texture-pool.ts)
  const want = createPhysicalFilmMaterial({ ...o, nFilm: 1.45, nSubstrate: 2.1 });
  assert.equal(m.reflectanceTexture, want.reflectanceTexture, 'the cached texture of the new film');
  assert.equal(want.uniforms.uReflectance.value, m.uniforms.uReflectance.value, 'one GPU copy for both');
  assert.deepEqual(Array.from(m.uniforms.uOpdFormula0.value.toArray()), [1.45, 1]);
  assert.equal(m.components[0].tables.opdIn.meta.nFilm, 1.45);
  gpu.forEach((t: THREE.Texture, i) => {
    assert.equal([m.uniforms.uReflectance.value, m.uniforms.uReflectancePrefiltered.value, m.uniforms.uReflectancePrefiltered3D.value][i], t, 'the same GPU texture');
    assert.ok(t.version > versions[i], 'its new texels are uploaded');
  });
  assert.deepEqual(m.uniforms.uReflectancePrefiltered3D.value.image.data, want.uniforms.uReflectancePrefiltered3D.value.image.data);
  assert.equal(JSON.stringify(m.defines), defines, 'no recompile');
  const tables = m.components[0].tables;
  setPhysicalFilmIndices([m], { nSubstrate: 1.5 });
  assert.equal(m.components[0].tables, tables, 'a substrate change keeps the micro tables');
  assert.equal(m.reflectanceTexture.meta.nFilm, 1.45);
  // a clone shares the source until its own change
  const c = m.clone();
  const shown = m.uniforms.uReflectance.value.image.data;
  setPhysicalFilmIndices([c], { nFilm: 1.6 });
  assert.equal(c.components[0].tables.opdIn.meta.nFilm, 1.6);
  assert.equal(m.uniforms.uReflectance.value.image.data, shown, 'the GPU copy both showed is not refilled by one of them');
  assert.notEqual(c.uniforms.uReflectance.value, m.uniforms.uReflectance.value);
  assert.equal(m.components[0].tables.opdIn.meta.nFilm, 1.45);
  for (const x of [m, want, c]) x.dispose();
});

test('setPhysicalFilmIndices keeps the quantity and the thickness a transmission pass was given, and refuses bad input naming it, changing nothing', () => {
  const t = createPhysicalFilmTransmissionMaterial({ thicknessMap: null, thicknessMaxNm: 500, nFilm: 1.33, opdMaxNm: 2000 });
  setPhysicalFilmThickness([t], null, 0, 550);
  setPhysicalFilmIndices([t], { nFilm: 1.4 });
  assert.equal(t.reflectanceTexture.meta.quantity, 'transmittance');
  assert.equal(t.components[0].scaleNm, 550);
  const before = t.reflectanceTexture;
  refuses(() => setPhysicalFilmIndices([t], { nFilm: 0.9 }), 'nFilm'); // below nOutside 1
  refuses(() => setPhysicalFilmIndices([t], { nSubstrate: { re: 1.5, im: -1 } }), 'nSubstrate');
  // opdMaxNm 2000 was given: a 550 nm film of n 2.5 needs Δ up to ~2900 nm
  refuses(() => setPhysicalFilmIndices([t], { nFilm: 2.5 }), 'nFilm');
  refuses(() => setPhysicalFilmIndices([createThinFilmMaterial({ amplitudes: 'paper' })], { nFilm: 1.4 }), 'materials[0]');
  refuses(() => setPhysicalFilmIndices([t, createThinFilmMaterial({ amplitudes: 'paper' })], { nFilm: 1.5 }), 'materials[1]');
  assert.equal(t.reflectanceTexture, before, 'nothing changed');
  assert.equal(t.components[0].tables.opdIn.meta.nFilm, 1.4);
  t.dispose();
});

test('setReflectanceSource: a function giving textures of the material\'s row kind, refused otherwise', () => {
  const m = createPhysicalFilmMaterial({ thicknessMap: null, thicknessMaxNm: 300 });
  const paper = createThinFilmMaterial({ amplitudes: 'paper' });
  refuses(() => m.setReflectanceSource('film' as never), 'reflectanceSource');
  refuses(() => m.setReflectanceSource(paper.reflectanceSource!), 'reflectanceSource'); // rows m, not cosθi
  const fixed = createPhysicalFilmMaterial({ thicknessMap: null, thicknessMaxNm: 300 });
  fixed.lightPath = 'paper';
  fixed.setReflectanceTexture(fixed.reflectanceTexture);
  refuses(() => fixed.setReflectanceSource(m.reflectanceSource!), 'reflectanceSource');
  for (const x of [m, paper, fixed]) x.dispose();
});

test('setPhysicalMultilayerStack: the new stack\'s table in the same GPU texture, the scale kept; a bad stack or another material refused naming it, changing nothing', () => {
  const stack = { nOutside: 1, layers: [{ n: 1.55, thicknessNm: 90 }, { n: 1.68, thicknessNm: 78 }], repeat: 6, nSubstrate: 1.55 };
  const m = createPhysicalMultilayerMaterial({ stack, thicknessScale: 1.2, illuminant: 'D65' });
  const gpu = m.uniforms.uReflectance.value as THREE.Texture, version = gpu.version;
  const next = { ...stack, layers: [{ n: 1.55, thicknessNm: 100 }, stack.layers[1]] };
  setPhysicalMultilayerStack([m], next);
  const want = createPhysicalMultilayerMaterial({ stack: next, illuminant: 'D65' });
  assert.equal(m.reflectanceTexture, want.reflectanceTexture);
  assert.equal(m.uniforms.uReflectance.value, gpu, 'the same GPU texture');
  assert.ok(gpu.version > version, 'its new texels are uploaded');
  assert.equal(m.components[0].scaleNm, 1.2);
  const before = m.reflectanceTexture;
  refuses(() => setPhysicalMultilayerStack([m], { ...stack, layers: [{ n: 1.55, thicknessNm: -1 }] }), 'stack.layers[0].thicknessNm');
  refuses(() => setPhysicalMultilayerStack([m, createPhysicalFilmMaterial()], stack), 'materials[1]');
  assert.equal(m.reflectanceTexture, before, 'nothing changed');
  m.dispose(); want.dispose();
});

test("three.js's UniformsUtils.clone of a material's uniforms gives the structure's current values, and the material's read through to a new structure", () => {
  const m = createThinFilmMaterial({ thicknessMaxNm: 500 });
  const copy = THREE.UniformsUtils.clone(m.uniforms);
  const white = m.uniforms.uWhiteInv.value as THREE.Vector3;
  assert.deepEqual(Object.keys(copy.uWhiteInv), ['value']);
  assert.ok(white.isVector3 && (copy.uWhiteInv.value as THREE.Vector3).equals(white));
  assert.notEqual(copy.uWhiteInv.value, white, 'a clone, not the same vector');
  assert.equal(copy.uScale0.value, m.uniforms.uScale0.value);
  assert.ok((copy.uReflectance.value as THREE.Texture).isTexture);
  const other = createThinFilmMaterial({ thicknessMaxNm: 900 });
  assert.equal(copy.uScale0.value, 500);
  m.structure = other.structure;
  assert.equal(m.uniforms.uScale0.value, 900);
  assert.equal(copy.uScale0.value, 500, 'the clone holds values, not a view');
  m.dispose();
  other.dispose();
});
