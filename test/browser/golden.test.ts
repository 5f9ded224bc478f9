/**
 * Golden images of every scene (SCENE_NAMES) (128², test/golden/<scene>.png) and determinism across
 * two browser launches. SwiftShader's output is bit-identical from run to run on one machine;
 * the comparison allows 0.1 % of channel values to differ by more than 2 (another CPU's
 * SwiftShader). To regenerate after an intended change of the pictures:
 *   UPDATE_GOLDEN=1 node --import tsx --test test/browser/golden.test.ts
 * (a missing golden fails the test unless UPDATE_GOLDEN=1).
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, decodePng, encodePng, session, type Image } from './helpers.js';

import { SCENE_NAMES } from '../../src/apps/harness/protocol.js';
const GOLDEN_DIR = fileURLToPath(new URL('../golden/', import.meta.url));
let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

async function render(on: HarnessSession, req: Record<string, unknown>): Promise<Image> {
  const r = await call<{ pngBase64: string; errors: string[] }>(on, 'render', req);
  assert.deepEqual(r.errors, [], 'no shader or WebGL error');
  assert.deepEqual(on.pageErrors, [], 'no page error');
  return decodePng(r.pngBase64);
}

for (const scene of SCENE_NAMES) {
  test(`golden image: ${scene} (128²)`, async () => {
    const img = await render(s, { scene, width: 128, height: 128 });
    const file = `${GOLDEN_DIR}${scene}.png`;
    if (process.env.UPDATE_GOLDEN === '1') {
      mkdirSync(GOLDEN_DIR, { recursive: true });
      writeFileSync(file, encodePng(img));
      return;
    }
    assert.ok(existsSync(file), `golden ${file} missing: run with UPDATE_GOLDEN=1 to create it`);
    const gold = decodePng(readFileSync(file).toString('base64'));
    assert.equal(gold.width, img.width); assert.equal(gold.height, img.height);
    let maxDiff = 0, off = 0, lit = 0;
    for (let i = 0; i < img.data.length; i++) {
      const d = Math.abs(img.data[i] - gold.data[i]);
      if (d > maxDiff) maxDiff = d;
      if (d > 2) off++;
      if (i % 4 !== 3 && gold.data[i] > 8) lit++;
    }
    console.log(`# ${scene} vs golden: max channel diff ${maxDiff}, ${off} channels off by > 2`);
    assert.ok(lit > 1000, `${scene}'s golden is not blank (${lit} lit channel values)`);
    assert.ok(off <= img.data.length * 0.001, `${off} channel values differ by more than 2`);
  });
}

test('render is deterministic across two browser launches (per-vertex CD and the physical jewel beetle)', async () => {
  const second = await session();
  try {
    for (const req of [{ scene: 'cd', width: 64, height: 64, params: { shading: 'per-vertex' } }, { scene: 'jewel-beetle', width: 64, height: 64 }]) {
      const a = await render(s, req), b = await render(second, req);
      assert.deepEqual(a.data, b.data, `${req.scene}: the second launch draws the same pixels`);
    }
  } finally {
    await second.close();
  }
});
