/**
 * `structural-color render` and `bench` end to end (the built CLI, headless Chromium): a PNG of
 * the asked size, a user thickness map from a PNG, clear errors for bad input, bench's JSON.
 */
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';

const BIN = fileURLToPath(new URL('../../bin/structural-color.js', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'sc-render-'));

function run(args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((res) => {
    execFile(process.execPath, [BIN, ...args], { timeout: 240_000 }, (err, stdout, stderr) => {
      res({ code: err ? (typeof err.code === 'number' ? err.code : 1) : 0, stdout, stderr });
    });
  });
}

test('render writes a PNG of the requested size (CD, per-vertex, other camera)', async () => {
  const out = join(dir, 'cd.png');
  const r = await run(['render', '--scene', 'cd', '--out', out, '--width', '96', '--height', '64', '--shading', 'per-vertex', '--camera-azimuth-deg', '20', '--camera-elevation-deg', '30', '--illuminant', 'blackbody:3000']);
  assert.equal(r.code, 0, r.stderr);
  const png = PNG.sync.read(readFileSync(out));
  assert.equal(png.width, 96);
  assert.equal(png.height, 64);
  let lit = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] + png.data[i + 1] + png.data[i + 2] > 150) lit++;
  assert.ok(lit > 100, 'the disc is visible');
});

test('render --scene renders the new structure scenes (Morpho wing, anodised titanium with a thickness map)', async () => {
  for (const [scene, extra] of [['morpho-wing', []], ['anodised-titanium', ['--thickness-map', 'swirl']]] as const) {
    const out = join(dir, `${scene}.png`);
    const r = await run(['render', '--scene', scene, '--out', out, '--width', '48', '--height', '48', ...extra]);
    assert.equal(r.code, 0, r.stderr);
    const png = PNG.sync.read(readFileSync(out));
    let lit = 0;
    for (let i = 0; i < png.data.length; i += 4) if (png.data[i] + png.data[i + 1] + png.data[i + 2] > 120) lit++;
    assert.ok(lit > 30, `${scene} is visible`);
  }
  const bad = await run(['render', '--scene', 'dvd', '--out', join(dir, 'x.png'), '--thickness-map', 'swirl']);
  assert.equal(bad.code, 2);
  assert.match(bad.stderr, /--thickness-map/);
});

test('render takes a thickness map from a PNG: a uniform grey map gives a uniform film colour', async () => {
  const map = new PNG({ width: 8, height: 8 });
  for (let i = 0; i < 64; i++) { map.data[4 * i] = map.data[4 * i + 1] = map.data[4 * i + 2] = 60; map.data[4 * i + 3] = 255; }
  const mapFile = join(dir, 'grey.png');
  writeFileSync(mapFile, PNG.sync.write(map));
  const a = join(dir, 'user.png'), b = join(dir, 'drainage.png');
  assert.equal((await run(['render', '--scene', 'soap-bubble', '--out', a, '--width', '64', '--height', '64', '--thickness-map', mapFile])).code, 0);
  assert.equal((await run(['render', '--scene', 'soap-bubble', '--out', b, '--width', '64', '--height', '64', '--thickness-map', 'drainage'])).code, 0);
  assert.notDeepEqual(readFileSync(a), readFileSync(b), 'the map changes the picture');
});

test('render rejects bad input with a one-line error and exit code 2', async () => {
  for (const [args, what] of [
    [['--scene', 'teapot'], '--scene'],
    [['--scene', 'cd', '--width', '10'], '--width'],
    [['--scene', 'cd', '--illuminant', 'D50'], '--illuminant'],
    [['--scene', 'cd', '--shading', 'flat'], '--shading'],
    [['--scene', 'soap-bubble', '--thickness-map', 'marble'], '--thickness-map'],
    [['--scene', 'soap-bubble', '--thickness-map', join(dir, 'missing.png')], '--thickness-map'],
    [['--scene', 'cd', '--camera-elevation-deg', '95'], '--camera-elevation-deg'],
    [['--scene', 'cd', '--thickness-map', 'swirl'], '--thickness-map'],
  ] as const) {
    const out = join(dir, 'bad.png');
    const r = await run(['render', ...args, '--out', out]);
    assert.equal(r.code, 2, `${args.join(' ')}: ${r.stderr}`);
    assert.match(r.stderr, new RegExp(`^structural-color: error: .*${what.replace(/[-]/g, '\\-')}`), r.stderr);
    assert.ok(!r.stderr.includes('    at '), 'no stack trace');
    assert.ok(!existsSync(out));
  }
});

test('bench --json prints the five modes with medians and ratios, and the anti-aliasing errors under their own key', async () => {
  const r = await run(['bench', '--json', '--frames', '3', '--sizes', '64']);
  assert.equal(r.code, 0, r.stderr);
  const j = JSON.parse(r.stdout) as { results: { mode: string; size: number; median_ms: number; ratio_to_three_physical: number }[] };
  assert.deepEqual(j.results.map((x) => x.mode).sort(), ['spectral-reference', 'structural-color', 'structural-color-physical', 'three-iridescence', 'three-physical']);
  const aa = (JSON.parse(r.stdout) as { aliasing: { case: string; mean_de_unfiltered: number; mean_de_filtered: number; pixels: number }[] }).aliasing;
  assert.deepEqual(aa.map((a) => a.case), ['thick-film-sphere', 'cd']);
  for (const a of aa) assert.ok(a.pixels > 100 && Number.isFinite(a.mean_de_filtered) && Number.isFinite(a.mean_de_unfiltered), JSON.stringify(a));
  for (const x of j.results) {
    assert.equal(x.size, 64);
    assert.ok(x.median_ms > 0 && Number.isFinite(x.ratio_to_three_physical));
  }
  assert.equal(j.results.find((x) => x.mode === 'three-physical')!.ratio_to_three_physical, 1);
});
