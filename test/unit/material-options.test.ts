// Option checks of the material factories that run without a GPU (construction builds data and
// shader strings only): values the random material fuzz (test/browser/material-fuzz.test.ts)
// found accepted silently or refused under another name.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  createDielectricMirrorMaterial, createHolographicFoilMaterial, createJewelBeetleMaterial, createMorphoWingMaterial, createOilSlickMaterial,
  createPhysicalMultilayerMaterial, createThinFilmMaterial,
} from '../../src/three/index.js';
import { ParameterError } from '../../src/core/index.js';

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
