// Loading a `textures` folder back (core texture-folder.ts, node/texture-folder-reader.ts):
// the unedited folder gives back the exact textures, the EXR is used without the .f32, and a
// malformed or mismatched folder gets an error naming the file and what is wrong.
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { buildThinFilmOpdTables, buildThicknessMap, buildReflectanceTexture, loadTextureFolder, textureFolderFiles, TextureFolderError } from '../../src/core/index.js';
import { readTextureFolder } from '../../src/apps/node/texture-folder-reader.js';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', maxBuffer: 64 << 20 });
const base = mkdtempSync(join(tmpdir(), 'sc-texfolder-'));
const folder = join(base, 'textures');
test.before(() => { const r = run('textures', '--out', folder); assert.equal(r.status, 0, r.stderr); });
test.after(() => rmSync(base, { recursive: true, force: true }));

/** A copy of the written folder, changed by `edit` (file name → bytes, or null to delete). */
function variant(edit: (dir: string) => void): string {
  const dir = mkdtempSync(join(base, 'v-'));
  for (const f of readdirSync(folder)) copyFileSync(join(folder, f), join(dir, f));
  edit(dir);
  return dir;
}
const manifestOf = (dir: string) => JSON.parse(readFileSync(join(dir, 'manifest.json'), 'utf8'));
const writeManifest = (dir: string, m: unknown) => writeFileSync(join(dir, 'manifest.json'), JSON.stringify(m));

async function rejects(dir: string, file: RegExp, what: RegExp): Promise<void> {
  await assert.rejects(readTextureFolder(dir), (e: unknown) => {
    assert.ok(e instanceof TextureFolderError, String(e));
    assert.match(e.file, file);
    assert.match(e.message, what);
    return true;
  });
}

test('the unedited folder loads back the exact textures, each in its slot, from the .f32', async () => {
  const f = await readTextureFolder(folder);
  assert.deepEqual(f.textures.map((t) => t.slot), ['reflectance', 'micro-opd', 'micro-opd', 'micro-opd', 'micro-opd', 'intensity', 'global', 'global', 'global']);
  assert.ok(f.textures.every((t) => t.source.endsWith('.f32')));
  assert.deepEqual(f.microTables['thin-film'].opdIn.data, buildThinFilmOpdTables(1.33, 1).opdIn.data);
  assert.deepEqual(f.global['thickness-drainage'].data, buildThicknessMap('drainage').data);
  assert.deepEqual(f.reflectance!.data, buildReflectanceTexture().data);
  assert.equal(f.microTables['thin-film'].opdOut.meta.opdPerNmRange, buildThinFilmOpdTables(1.33, 1).opdOut.meta.opdPerNmRange);
  // the hand-on format (manifest + .f32 only) round-trips
  const again = await loadTextureFolder(textureFolderFiles(f.textures.map((t) => t.texture)));
  assert.deepEqual(again.microTables['grating'].opdOut.data, f.microTables['grating'].opdOut.data);
});

test('without the .f32 the .exr is read (same texels); a preview PNG is refused as not the texture', async () => {
  const exrOnly = variant((d) => rmSync(join(d, 'thin-film-opd-in.f32')));
  const f = await readTextureFolder(exrOnly);
  const t = f.textures.find((x) => x.texture.name === 'thin-film-opd-in')!;
  assert.equal(t.source, 'thin-film-opd-in.exr');
  assert.deepEqual(t.texture.data, buildThinFilmOpdTables(1.33, 1).opdIn.data);
  const pngOnly = variant((d) => { rmSync(join(d, 'thin-film-opd-in.f32')); rmSync(join(d, 'thin-film-opd-in.exr')); });
  await rejects(pngOnly, /^thin-film-opd-in\.png$/, /is \d+×\d+, the manifest says 128×128 \(a texture preview is a plot/);
  // a data-sized PNG is read (8-bit / 255, top row = v max)
  const dataPng = variant((d) => {
    rmSync(join(d, 'thickness-rings.f32')); rmSync(join(d, 'thickness-rings.exr'));
    const png = new PNG({ width: 256, height: 256 });
    for (let i = 0; i < 256 * 256; i++) { const y = Math.floor(i / 256); png.data.set([255 - y, 255 - y, 255 - y, 255], 4 * i); }
    writeFileSync(join(d, 'thickness-rings.png'), PNG.sync.write(png));
  });
  const g = (await readTextureFolder(dataPng)).global['thickness-rings'];
  assert.equal(g.data[0], 0, 'row 0 (v min) is the PNG\'s bottom row');
  assert.equal(g.data[4 * 255 * 256], 1, 'the last row (v max) is the PNG\'s top row');
});

test('malformed or mismatched folders: the error names the file and what is wrong', async () => {
  await rejects(variant((d) => writeFileSync(join(d, 'thin-film-opd-in.f32'), readFileSync(join(d, 'thin-film-opd-in.f32')).subarray(0, 1000))),
    /^thin-film-opd-in\.f32$/, /is 1000 bytes, expected 262144 \(128 × 128 RGBA float32\)/);
  await rejects(variant((d) => writeFileSync(join(d, 'manifest.json'), '{"textures": [')), /^manifest\.json$/, /is not valid JSON/);
  await rejects(variant((d) => rmSync(join(d, 'manifest.json'))), /manifest\.json$/, /missing/);
  await rejects(variant((d) => { const m = manifestOf(d); m.textures[1].width = 64; writeManifest(d, m); }),
    /^manifest\.json \(texture thin-film-opd-in\)$/, /u_axis\.samples must equal the texture's size 64, got 128/);
  await rejects(variant((d) => { const m = manifestOf(d); delete m.textures[2].meta.opdPerNmRange; writeManifest(d, m); }),
    /texture thin-film-opd-out/, /meta\.opdPerNmRange must be a finite number/);
  await rejects(variant((d) => { const m = manifestOf(d); m.textures[3].channels = ['r', 'g']; writeManifest(d, m); }),
    /texture grating-opd-in/, /channels must be 4 strings/);
  await rejects(variant((d) => { const b = readFileSync(join(d, 'thin-film-opd-out.f32')); b.writeFloatLE(NaN, 16 * 5); writeFileSync(join(d, 'thin-film-opd-out.f32'), b); }),
    /^thin-film-opd-out\.f32$/, /texel \(5, 0\) channel R is NaN, must be finite/);
  await rejects(variant((d) => { const b = readFileSync(join(d, 'grating-opd-in.f32')); b.writeFloatLE(3, 16 * 7 + 4); writeFileSync(join(d, 'grating-opd-in.f32'), b); }),
    /^grating-opd-in\.f32$/, /texel \(7, 0\) channel G \(couples\) is 3, must be in \[0, 1\]/);
  await rejects(variant((d) => { const b = readFileSync(join(d, 'thickness-swirl.f32')); b.writeFloatLE(-0.5, 0); writeFileSync(join(d, 'thickness-swirl.f32'), b); }),
    /^thickness-swirl\.f32$/, /channel R \(global value\) is -0\.5, must be ≥ 0/);
  await rejects(variant((d) => { const m = manifestOf(d); m.textures = m.textures.filter((t: { name: string }) => t.name !== 'grating-opd-out'); writeManifest(d, m); }),
    /texture grating-opd-out/, /grating-opd-in has no partner/);
  await rejects(variant((d) => { rmSync(join(d, 'intensity.f32')); rmSync(join(d, 'intensity.exr')); rmSync(join(d, 'intensity.png')); }),
    /^intensity\.f32$/, /missing: texture intensity has none of its files/);
  await rejects(variant((d) => { writeFileSync(join(d, 'thickness-rings.exr'), 'not an exr'); rmSync(join(d, 'thickness-rings.f32')); }),
    /^thickness-rings\.exr$/, /is not a readable EXR/);
});

test('render --textures with a bad folder: exit 2, one line naming the file and the problem, no browser needed', () => {
  const bad = variant((d) => writeFileSync(join(d, 'thin-film-opd-in.f32'), Buffer.alloc(12)));
  const out = join(base, 'x.png');
  const r = run('render', '--scene', 'soap-bubble', '--textures', bad, '--out', out);
  assert.equal(r.status, 2, r.stderr);
  assert.equal(r.stderr.trim().split('\n').length, 1);
  assert.match(r.stderr, /--textures: .*thin-film-opd-in\.f32: is 12 bytes, expected 262144/);
  const none = run('render', '--scene', 'soap-bubble', '--textures', join(base, 'nope'), '--out', out);
  assert.equal(none.status, 2);
  assert.match(none.stderr, /--textures: .*nope: is not a directory/);
});
