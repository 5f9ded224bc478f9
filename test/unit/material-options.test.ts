// Option checks of the material factories that run without a GPU (construction builds data and
// shader strings only): values the random material fuzz (test/browser/material-fuzz.test.ts)
// found accepted silently or refused under another name.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  createDielectricMirrorMaterial, createHolographicFoilMaterial, createJewelBeetleMaterial, createMorphoWingMaterial, createOilSlickMaterial,
  createPhysicalFilmMaterial, createPhysicalMultilayerMaterial, createThinFilmMaterial, StructuralPhysicalMaterial, toDataTexture3D,
} from '../../src/three/index.js';
import { ParameterError } from '../../src/core/index.js';
import type * as THREE from 'three';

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
  refuses(() => createHolographicFoilMaterial({ grooveWaves: 0.999999 }), 'grooveWaves');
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

test("a physical film's footprint levels are also a 3D texture (Δ × level × cosθi row) of the 2D stack's own texels, read with PREFILTERED_3D; a paper film has none", () => {
  const m = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, envMap: null });
  const t = m.uniforms.uReflectancePrefiltered3D.value as THREE.Data3DTexture;
  const stack = m.uniforms.uReflectancePrefiltered.value as THREE.DataTexture;
  const table = m.reflectanceTexture, levels = m.uniforms.uPrefilterMeta.value.x;
  assert.equal(t.isData3DTexture, true);
  assert.deepEqual([t.image.width, t.image.height, t.image.depth], [table.width, levels, table.height]);
  assert.deepEqual([stack.image.width, stack.image.height], [table.width, levels * table.height]);
  assert.equal(t.image.data, stack.image.data);
  assert.ok('PREFILTERED_3D' in m.defines && 'FILTER_OPD' in m.defines && m.footprintLevelsFit3D);
  m.filterOpd = false;
  assert.ok(!('PREFILTERED_3D' in m.defines) && !m.footprintLevelsFit3D);
  m.dispose();
  const paper = createThinFilmMaterial({ envMap: null });
  assert.equal(paper.uniforms.uReflectancePrefiltered3D.value, null);
  assert.ok(!('PREFILTERED_3D' in paper.defines) && !paper.footprintLevelsFit3D);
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
