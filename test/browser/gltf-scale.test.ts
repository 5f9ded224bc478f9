/**
 * A glTF asset with many structured materials (343 KHR_materials_iridescence spheres, 49 film and
 * base pairs; src/apps/harness/gltf-scale-bench.ts) costs what its distinct structures cost, not
 * what its materials do: the plugin's shader programs and GPU textures are bounded by the
 * distinct tables, next to three.js's own loader on the same asset, and so is the GPU memory
 * they allocate. (Load times are the bench's, `bench --only gltf`; a test does not time.)
 */
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { session } from './helpers.js';
import type { FreshMemoryCost, GltfScaleRow } from '../../src/apps/harness/gltf-scale-bench.js';

const s = await session();
after(() => s.close());

test('343 iridescent materials: programs, textures and GPU bytes bounded by the distinct structures, no console error', async (t) => {
  const r = await s.page.evaluate(() => (window as unknown as { structuralColor: { runGltfScaleBench(o: unknown): Promise<{ asset: { materials: number; distinct_pairs: number }; rows: GltfScaleRow[]; fresh_memory: FreshMemoryCost }> } }).structuralColor.runGltfScaleBench({ size: 64, rounds: 1 }));
  const three = r.rows.find((x) => x.loader === 'three')!, ours = r.rows.find((x) => x.loader === 'structural-color')!;
  const mib = (b: number) => (b / 2 ** 20).toFixed(1);
  t.diagnostic(`three: ${three.programs} programs, ${three.textures} textures, ${mib(three.texture_bytes)} MiB; structural-color: ${ours.programs} programs, ${ours.textures} textures, ${mib(ours.texture_bytes)} MiB, ${ours.tables} tables (${r.asset.materials} materials, ${r.asset.distinct_pairs} film/base pairs)`);
  assert.equal(ours.materials, 343);
  assert.ok(ours.programs <= three.programs + 4, `programs: ${ours.programs} against three.js's ${three.programs}`);
  // per distinct film/base pair one GPU texture, its footprint levels (level 0 is the table
  // itself: the table has no copy of its own), plus one micro OPD texture per film index (7) and
  // the render target. Measured 57.
  assert.ok(ours.textures <= r.asset.distinct_pairs + 8, `textures: ${ours.textures} for ${r.asset.distinct_pairs} distinct pairs`);
  // one film table per pair, uploaded once as its footprint levels packed in the atlas (20 levels
  // of 1024 × 32 RGBA float on 9 shelves, 4.5 MiB; the films' lookups read no 3D view), plus one
  // micro OPD texture per film index (128 × 2: 4 KiB). Measured 220.8 MiB; the full level stack instead
  // of the atlas would make 491.8, both of them 712, a table per material past 1500.
  assert.equal(ours.tables, r.asset.distinct_pairs);
  assert.ok(ours.texture_bytes <= 235 * 2 ** 20, `GPU texture bytes: ${mib(ours.texture_bytes)} MiB for ${r.asset.distinct_pairs} distinct pairs`);
  // the load's time inside WebGL's upload and program calls: a part of the total, and ours
  // (222 MiB of levels) spends more in uploads than three.js's (one 0.25 MiB target)
  for (const x of [three, ours]) {
    assert.ok(x.upload_ms >= 0 && x.program_ms >= 0 && x.upload_ms + x.program_ms <= x.total_ms, `${x.loader}: upload ${x.upload_ms} ms, programs ${x.program_ms} ms of ${x.total_ms} ms`);
  }
  assert.ok(ours.upload_ms > 10 * three.upload_ms, `upload: ${ours.upload_ms.toFixed(1)} ms against three.js's ${three.upload_ms.toFixed(1)} ms`);
  // what fresh memory costs here, for one table's levels: four positive times, and writing an
  // array again is not slower than writing it new (its pages are already there)
  const f = r.fresh_memory;
  t.diagnostic(`fresh memory per ${f.mib} MiB: write new ${f.write_new_ms.toFixed(1)} ms, again ${f.write_again_ms.toFixed(1)} ms; upload new ${f.upload_new_ms.toFixed(1)} ms, again ${f.upload_again_ms.toFixed(1)} ms`);
  assert.equal(f.mib, 10);
  for (const v of [f.write_new_ms, f.write_again_ms, f.upload_new_ms, f.upload_again_ms]) assert.ok(Number.isFinite(v) && v > 0, JSON.stringify(f));
  assert.ok(f.write_again_ms <= f.write_new_ms * 1.5, JSON.stringify(f));
  assert.deepEqual([...three.errors, ...ours.errors, ...s.pageErrors], []);
});
