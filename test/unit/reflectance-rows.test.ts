// The per-material crop of R(Δ, m): the rows a structure's components read, in component order,
// bit-equal to the full texture's rows, and their running integral equal to the full integral's.
import test from 'node:test';
import assert from 'node:assert/strict';
import { buildReflectanceIntegralTexture, buildReflectanceTexture, ParameterError } from '../../src/core/index.js';
import { cropReflectanceRows } from '../../src/three/reflectance-rows.js';

const full = buildReflectanceTexture({ illuminant: 'E', opdSamples: 512, maxWaves: 16 });

test('cropReflectanceRows: row k is row m_k − 1 of the full texture, in the order given; the crop\'s integral is the full integral\'s rows', () => {
  const waves = [12, 3];
  const crop = cropReflectanceRows(full, waves);
  assert.equal(crop.width, full.width);
  assert.equal(crop.height, 2);
  assert.deepEqual(crop.uAxis, full.uAxis);
  const w4 = full.width * 4;
  waves.forEach((m, k) => assert.deepEqual(crop.data.subarray(k * w4, (k + 1) * w4), full.data.subarray((m - 1) * w4, m * w4), `row ${k} (m = ${m})`));
  // different rows really differ (a crop of the wrong row would be caught)
  assert.notDeepEqual(crop.data.subarray(0, w4), crop.data.subarray(w4, 2 * w4));
  const fullIntegral = buildReflectanceIntegralTexture(full), cropIntegral = buildReflectanceIntegralTexture(crop);
  waves.forEach((m, k) => assert.deepEqual(cropIntegral.data.subarray(k * w4, (k + 1) * w4), fullIntegral.data.subarray((m - 1) * w4, m * w4)));
});

test('cropReflectanceRows: m outside [1, rows] or not whole, and a texture without a waves axis, are ParameterErrors', () => {
  for (const m of [0, 17, 2.5]) {
    assert.throws(() => cropReflectanceRows(full, [m]), (e: unknown) => e instanceof ParameterError && e.parameter === 'waves' && /\[1, 16\]/.test(e.message), `m = ${m}`);
  }
  const physical = { ...full, vAxis: { ...full.vAxis, quantity: 'cos_theta_i' } };
  assert.throws(() => cropReflectanceRows(physical, [1]), (e: unknown) => e instanceof ParameterError && e.parameter === 'reflectance');
});
