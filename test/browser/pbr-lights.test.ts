/**
 * StructuralPhysicalMaterial hands every light its own structure term (structural-light-table.glsl:
 * the terms are computed before three.js's light loops and picked by each loop's index). Under a
 * spot, two point and a directional light, the render with all four equals the sum of the four
 * single-light renders, for the paper-model CD (its own lobe per light), the physically based CD
 * (its orders per light) and a per-light physical film (its F per light).
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, session } from './helpers.js';

let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

test('physical shading: four lights of three kinds add up, each with its own structure term', async (t) => {
  const r = await call<{ cases: Array<{ name: string; maxSumDiff: number; maxValue: number; lightsDiffer: number }>; errors: string[] }>(s, 'pbrLightsAddUp', 64);
  assert.deepEqual(r.errors, []);
  assert.equal(r.cases.length, 3);
  for (const c of r.cases) {
    t.diagnostic(`${c.name}: max |all − Σ singles| ${c.maxSumDiff.toExponential(2)} of max ${c.maxValue.toFixed(3)}; the two point lights differ by up to ${c.lightsDiffer.toFixed(3)}`);
    assert.ok(c.maxValue > 0.05, `${c.name}: lit (${c.maxValue})`);
    assert.ok(c.lightsDiffer > 0.01, `${c.name}: the two point lights draw differently (${c.lightsDiffer})`);
    // float rounding of a sum in another order: measured 1.0e-7, 1.1e-7 and 1.8e-7 of the largest value
    assert.ok(c.maxSumDiff <= 5e-7 * c.maxValue, `${c.name}: the four lights together differ from their sum by ${c.maxSumDiff} (of ${c.maxValue})`);
  }
  assert.deepEqual(s.pageErrors, []);
});
