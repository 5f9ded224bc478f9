// Hostile glTF assets given to `render --gltf`: exit 2 within 5 s, one line naming --gltf, the
// file and the field, nothing written, the browser never started.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { hostileGltf } from '../unit/gltf-fixtures.js';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;

test('render --gltf refuses hostile assets: exit 2, one line with file and field, nothing written', () => {
  const dir = mkdtempSync(join(tmpdir(), 'sc-hostile-gltf-'));
  const pick = new Set(['not glTF', 'truncated .glb', 'absurd accessor count', 'missing buffer', 'iridescence IOR out of range', 'huge texture', 'buffer outside the folder', 'network image']);
  let n = 0;
  for (const [what, bytes, ext, field] of hostileGltf().filter(([w]) => pick.has(w))) {
    const file = join(dir, `asset-${n}.${ext}`), out = join(dir, `out-${n++}.png`);
    writeFileSync(file, bytes);
    const t0 = Date.now();
    const r = spawnSync(process.execPath, [BIN, 'render', '--gltf', file, '--out', out], { encoding: 'utf8', timeout: 20000 });
    const ms = Date.now() - t0;
    assert.equal(r.status, 2, `${what}: ${r.stderr}`);
    assert.ok(ms < 5000, `${what}: ${ms} ms`);
    const lines = r.stderr.trim().split('\n');
    assert.equal(lines.length, 1, r.stderr);
    assert.ok(lines[0].startsWith('structural-color: error: --gltf: ') && lines[0].includes(file), lines[0]);
    assert.match(lines[0], field, what);
    assert.equal(existsSync(out), false, `${what}: wrote ${out}`);
  }
});
