/**
 * A renderer whose MAX_TEXTURE_SIZE (4096 here) is below the paper reflectance table's 6144 Δ
 * samples: a wider DataTexture cannot be uploaded (three.js warns and the structure draws
 * black), so the materials read the same table built with 4096 samples
 * (fitReflectanceToRenderer, src/three/gpu-textures.ts). A page with the limit set before its
 * renderer draws the client-bench rows that read the paper table close to a page without it.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, session } from './helpers.js';

interface RowPixels { rows: Array<{ name: string; pixels: number[] }>; errors: string[] }

/** Rows whose structures read the paper table R(Δ, m): films, the CD, through both materials, and the exact light path. */
const ROWS = ['film paper, per-light OPD', 'film paper, exact light', 'cd', 'physical shading: film paper', 'physical shading: cd'];

/** About 3× the measured 1/255 and 6.5e-4/255 (the CD; the others less). */
const MAX_DIFF = 3, MEAN_DIFF = 2e-3;

let full: HarnessSession, limited: HarnessSession;
before(async () => {
  [full, limited] = await Promise.all([session(), session()]);
  assert.equal(await call<boolean>(limited, 'limitMaxTextureSize', 4096), true); // before the page's first renderer
});
after(async () => { await full?.close(); await limited?.close(); });

test('MAX_TEXTURE_SIZE 4096: the paper reflectance table is built with 4096 Δ samples, and the pictures barely change', async (t) => {
  const wFull = await call<Record<string, number>>(full, 'clientRowReflectanceWidths', ROWS);
  const wLimited = await call<Record<string, number>>(limited, 'clientRowReflectanceWidths', ROWS);
  const a = await call<RowPixels>(full, 'clientRowPixels', ROWS, 64);
  const b = await call<RowPixels>(limited, 'clientRowPixels', ROWS, 64);
  assert.deepEqual([a.errors, b.errors], [[], []]);
  for (let k = 0; k < ROWS.length; k++) {
    assert.equal(wFull[ROWS[k]], 6144, `${ROWS[k]}: the default table`);
    assert.equal(wLimited[ROWS[k]], 4096, `${ROWS[k]}: the table fitted to the limit`);
    const pa = a.rows[k].pixels, pb = b.rows[k].pixels;
    let maxDiff = 0, sumDiff = 0;
    for (let i = 0; i < pa.length; i++) { if (i % 4 === 3) continue; const d = Math.abs(pa[i] - pb[i]); maxDiff = Math.max(maxDiff, d); sumDiff += d; }
    const meanDiff = sumDiff / (pa.length * 0.75);
    t.diagnostic(`${ROWS[k]}: width ${wFull[ROWS[k]]} → ${wLimited[ROWS[k]]}; max |Δ| ${maxDiff}/255, mean |Δ| ${meanDiff.toExponential(2)}/255`);
    assert.ok(maxDiff <= MAX_DIFF && meanDiff <= MEAN_DIFF, `${ROWS[k]}: max ${maxDiff}/255, mean ${meanDiff}/255`);
  }
  assert.deepEqual([full.pageErrors, limited.pageErrors], [[], []]);
});

test('MAX_TEXTURE_SIZE 4096: a reflectance source of the user\'s own that is too wide is kept, with one console error naming the widths', async () => {
  const r = await call<{ errors: string[]; width: number }>(limited, 'ownTooWideReflectance');
  assert.equal(r.width, 6144);
  assert.equal(r.errors.length, 1, r.errors.join('\n'));
  assert.match(r.errors[0], /6144 texels wide.*MAX_TEXTURE_SIZE of 4096/);
});
