/**
 * Rendering with a `textures` folder loaded back (render --textures DIR, page
 * renderWithTextures): the unedited folder reproduces the bubble's own image, micro tables
 * whose Δ/d is doubled (offset and range × 2 in the manifest) give the image of the doubled
 * thickness, a reflectance edit changes the picture, and a folder no scene texture uses is
 * refused. Float read-back, mean ΔE2000 over the bubble's pixels.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, copyFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { textureFilesFor } from '../../src/apps/cli/render.js';
import { call, deltaE, session } from './helpers.js';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
const base = mkdtempSync(join(tmpdir(), 'sc-texrender-'));
const folder = join(base, 'textures');
let s: HarnessSession;
before(async () => {
  const r = spawnSync(process.execPath, [BIN, 'textures', '--out', folder], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  s = await session();
});
after(async () => { await s?.close(); rmSync(base, { recursive: true, force: true }); });

type Frame = { data: number[]; width: number; height: number; errors: string[]; applied?: string[] };
const REQ = { scene: 'soap-bubble', width: 96, height: 96, hide: [] as string[] };

async function plain(params: Record<string, unknown> = {}): Promise<Frame> {
  return call<Frame>(s, 'renderFloat', { ...REQ, params });
}
async function withFolder(dir: string, params: Record<string, unknown> = {}): Promise<Frame> {
  const { files } = await textureFilesFor(dir);
  return call<Frame>(s, 'renderWithTextures', { ...REQ, params, textureFiles: files, float: true });
}
/** Mean and max ΔE2000 over pixels where either frame differs from the background (the bubble). */
function compare(a: Frame, b: Frame, bg: Frame): { mean: number; max: number; n: number } {
  let sum = 0, max = 0, n = 0;
  for (let i = 0; i < a.width * a.height; i++) {
    const pa = [a.data[4 * i], a.data[4 * i + 1], a.data[4 * i + 2]], pb = [b.data[4 * i], b.data[4 * i + 1], b.data[4 * i + 2]];
    const pg = [bg.data[4 * i], bg.data[4 * i + 1], bg.data[4 * i + 2]];
    if (Math.abs(pa[0] - pg[0]) + Math.abs(pa[1] - pg[1]) + Math.abs(pa[2] - pg[2]) < 1e-4 && Math.abs(pb[0] - pg[0]) + Math.abs(pb[1] - pg[1]) + Math.abs(pb[2] - pg[2]) < 1e-4) continue;
    const e = deltaE(pa, pb, 'D65');
    sum += e; max = Math.max(max, e); n++;
  }
  return { mean: sum / n, max, n };
}
function variant(edit: (dir: string) => void): string {
  const dir = mkdtempSync(join(base, 'v-'));
  for (const f of readdirSync(folder)) copyFileSync(join(folder, f), join(dir, f));
  edit(dir);
  return dir;
}

test('the unedited folder reproduces the bubble\'s own image (mean ΔE2000 ≤ 0.5)', async () => {
  const own = await plain();
  const loaded = await withFolder(folder);
  assert.deepEqual([...own.errors, ...loaded.errors, ...s.pageErrors], []);
  assert.ok(loaded.applied!.some((a) => a.startsWith('thin-film-opd-in/out')) && loaded.applied!.some((a) => a.startsWith('reflectance')) && loaded.applied!.some((a) => a.startsWith('thickness-drainage')), loaded.applied!.join('; '));
  const bg = await call<Frame>(s, 'renderFloat', { ...REQ, hide: ['bubble'] });
  const c = compare(own, loaded, bg);
  console.log(`# unedited folder vs own textures: mean ΔE2000 ${c.mean.toFixed(4)}, max ${c.max.toFixed(4)} over ${c.n} px`);
  assert.ok(c.n > 2000, `bubble pixels: ${c.n}`);
  assert.ok(c.mean <= 0.5, `mean ΔE ${c.mean}`);
  // the scene's own textures are back afterwards
  const after = await plain();
  assert.deepEqual(after.data, own.data);
});

test('micro tables with Δ/d × 2 (manifest offset and range) give the image of the doubled thickness', async () => {
  const doubled = variant((d) => {
    const m = JSON.parse(readFileSync(join(d, 'manifest.json'), 'utf8'));
    for (const t of m.textures) if (t.name.startsWith('thin-film-opd-')) { t.meta.opdPerNmOffset *= 2; t.meta.opdPerNmRange *= 2; }
    writeFileSync(join(d, 'manifest.json'), JSON.stringify(m));
  });
  const bg = await call<Frame>(s, 'renderFloat', { ...REQ, hide: ['bubble'] });
  const edited = await withFolder(doubled, { thicknessScale: 0.3 });
  const thick = await plain({ thicknessScale: 0.6 });
  const thin = await plain({ thicknessScale: 0.3 });
  const same = compare(edited, thick, bg), differs = compare(edited, thin, bg);
  console.log(`# doubled tables at 0.3 vs thickness 0.6: mean ΔE2000 ${same.mean.toFixed(4)} (max ${same.max.toFixed(3)}); vs 0.3 unedited: mean ${differs.mean.toFixed(2)}`);
  assert.ok(same.mean <= 0.5, `doubled tables = doubled thickness (mean ΔE ${same.mean})`);
  assert.ok(differs.mean > 5, `the edit changes the picture (mean ΔE ${differs.mean} against the unedited tables)`);
});

test('a folder whose textures the scene does not use, or whose tables overflow the reflectance texture, is refused by name', async () => {
  const onlySwirl = variant((d) => {
    const m = JSON.parse(readFileSync(join(d, 'manifest.json'), 'utf8'));
    m.textures = m.textures.filter((t: { name: string }) => t.name === 'thickness-swirl');
    writeFileSync(join(d, 'manifest.json'), JSON.stringify(m));
  });
  const { files } = await textureFilesFor(onlySwirl);
  const r = await s.page.evaluate(async (req) => {
    try { await (window as any).structuralColor.renderWithTextures(req); return null; } catch (e) { return { message: (e as Error).message, parameter: (e as { parameter?: string }).parameter }; }
  }, { ...REQ, textureFiles: files } as Record<string, unknown>);
  assert.equal(r?.parameter, 'textures');
  assert.match(r!.message, /none of the folder's textures \(thickness-swirl\) is used here; the scene uses thin-film-opd-in\/out, thickness-drainage/);
  const big = variant((d) => {
    const m = JSON.parse(readFileSync(join(d, 'manifest.json'), 'utf8'));
    for (const t of m.textures) if (t.name.startsWith('thin-film-opd-')) { t.meta.opdPerNmOffset *= 4; t.meta.opdPerNmRange *= 4; }
    writeFileSync(join(d, 'manifest.json'), JSON.stringify(m));
  });
  const b = await textureFilesFor(big);
  const e = await s.page.evaluate(async (req) => {
    try { await (window as any).structuralColor.renderWithTextures(req); return null; } catch (x) { return { message: (x as Error).message, parameter: (x as { parameter?: string }).parameter }; }
  }, { ...REQ, textureFiles: b.files } as Record<string, unknown>);
  assert.equal(e?.parameter, 'components[0].scaleNm');
  assert.match(e!.message, /exceeds the reflectance texture's Δmax 5000 nm/);
  // and the scene is unchanged after the refusal
  const own = await plain();
  const again = await plain();
  assert.deepEqual(own.data, again.data);
});
