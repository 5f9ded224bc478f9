// Hostile PNGs given to `textures --thickness-map` and `render --thickness-map`: exit 2 within
// 5 s, one line naming the option, the file and the field, nothing written. And both commands
// read a valid map (16-bit, palette, alpha) to the same grey levels through the one reader.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { hostile, makePng } from '../unit/png-fixtures.js';
import { readGreyPng } from '../../src/apps/cli/render.js';
import { readThicknessMapPng } from '../../src/apps/node/png.js';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
const run = (...args: string[]) => {
  const t0 = Date.now();
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 20000 });
  return { code: r.status, out: r.stdout, err: r.stderr, ms: Date.now() - t0 };
};

test('hostile PNGs: textures and render refuse each with exit 2, one line naming file and field, nothing written', () => {
  const dir = mkdtempSync(join(tmpdir(), 'sc-hostile-png-'));
  const pick = new Set(['not a PNG', 'truncated in IDAT', 'bad CRC', 'corrupt zlib, right CRC', '100000 × 100000 header', 'interlaced']);
  for (const [what, bytes, field] of hostile().filter(([w]) => pick.has(w))) {
    const file = join(dir, `${what.replace(/\W+/g, '-')}.png`);
    writeFileSync(file, bytes);
    const outDir = join(dir, `out-${readdirSync(dir).length}`), outPng = join(dir, `r-${readdirSync(dir).length}.png`);
    for (const r of [run('textures', '--out', outDir, '--thickness-map', file), run('render', '--scene', 'soap-bubble', '--out', outPng, '--thickness-map', file)]) {
      assert.equal(r.code, 2, `${what}: ${r.err}`);
      assert.ok(r.ms < 5000, `${what}: ${r.ms} ms`);
      const lines = r.err.trim().split('\n');
      assert.equal(lines.length, 1, r.err);
      assert.match(lines[0], /^structural-color: error: --thickness-map: /);
      assert.ok(lines[0].includes(file), lines[0]);
      assert.match(lines[0], field);
      assert.equal(r.out, '');
    }
    assert.ok(!existsSync(outDir) && !existsSync(outPng), `${what}: something was written`);
  }
});

test('render and textures read the same grey levels: 16-bit, palette and alpha maps', () => {
  const dir = mkdtempSync(join(tmpdir(), 'sc-png-same-'));
  const cases: [string, Buffer][] = [
    ['g16', makePng(3, 2, 16, 0, [0, 1000, 30000, 65535, 12345, 54321])],
    ['palette', makePng(3, 2, 4, 3, [0, 1, 2, 2, 1, 0], { plte: [[10, 20, 30], [200, 100, 50], [0, 255, 0]] })],
    ['rgba', makePng(2, 2, 8, 6, [255, 0, 0, 0, 0, 255, 0, 128, 0, 0, 255, 255, 90, 90, 90, 7])],
  ];
  for (const [name, bytes] of cases) {
    const file = join(dir, `${name}.png`);
    writeFileSync(file, bytes);
    const render = readGreyPng(file);
    const textures = readThicknessMapPng(file);
    // textures' map is flipped (v = 0 at the bottom): compare row by row
    for (let y = 0; y < render.height; y++) for (let x = 0; x < render.width; x++) {
      const g = render.data[y * render.width + x], t = textures.data[4 * ((render.height - 1 - y) * render.width + x)];
      assert.ok(Math.abs(g - t) < 1e-7, `${name} (${x}, ${y}): render ${g}, textures ${t}`);
    }
  }
  // 16-bit precision survives: 1000/65535 is not an 8-bit level
  assert.ok(Math.abs(readGreyPng(join(dir, 'g16.png')).data[1] - 1000 / 65535) < 1e-12);
});
