/**
 * The viewer's texture drop targets (src/viewer/texture-drop.ts): a zone per slot; choosing a
 * `textures` folder's files in the micro-OPD zone replaces the bubble's micro tables, a bad
 * file is reported naming the file, and the frame keeps rendering without page errors.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, rmSync, writeFileSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, startStaticServer, type StaticServer } from '../../src/apps/node/browser.js';
import type { Browser, Page } from 'playwright-core';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
const base = mkdtempSync(join(tmpdir(), 'sc-viewer-tex-'));
const folder = join(base, 'textures');
let server: StaticServer, browser: Browser, page: Page;
const errors: string[] = [];
before(async () => {
  const r = spawnSync(process.execPath, [BIN, 'textures', '--out', folder], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  server = await startStaticServer();
  browser = await launchBrowser();
  page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.setDefaultTimeout(120_000);
  await page.goto(`${server.url}viewer/index.html`);
  await page.waitForFunction(() => /soap-bubble/.test(document.getElementById('status')?.textContent ?? ''));
});
after(async () => { await browser?.close(); await server?.close(); rmSync(base, { recursive: true, force: true }); });

test('viewer: a drop target per texture slot; loading a folder\'s micro tables replaces the bubble\'s, a bad file is named', async () => {
  const slots = await page.$$eval('.texture-slot', (els) => els.map((e) => (e as HTMLElement).dataset.slot));
  assert.deepEqual(slots, ['reflectance', 'micro-opd', 'intensity', 'global']);
  const input = page.locator('.texture-slot[data-slot="micro-opd"] input[type=file]');
  await input.setInputFiles(['manifest.json', 'thin-film-opd-in.f32', 'thin-film-opd-out.f32', 'grating-opd-in.f32', 'grating-opd-out.f32', 'reflectance.f32', 'intensity.f32', 'thickness-drainage.f32', 'thickness-swirl.f32', 'thickness-rings.f32'].map((f) => join(folder, f)));
  await page.waitForFunction(() => /^micro OPD tables: /.test(document.getElementById('status')?.textContent ?? ''));
  assert.match(await page.textContent('#status') ?? '', /thin-film-opd-in\/out → material 0 component 0/);
  assert.doesNotMatch(await page.getAttribute('#status', 'class') ?? '', /error/);
  // a truncated table: the error names the file
  const bad = mkdtempSync(join(base, 'bad-'));
  for (const f of readdirSync(folder)) copyFileSync(join(folder, f), join(bad, f));
  writeFileSync(join(bad, 'thin-film-opd-out.f32'), Buffer.alloc(64));
  await input.setInputFiles(readdirSync(bad).filter((f) => !f.endsWith('.png') && !f.endsWith('.exr')).map((f) => join(bad, f)));
  await page.waitForFunction(() => /thin-film-opd-out\.f32: is 64 bytes/.test(document.getElementById('status')?.textContent ?? ''));
  assert.match(await page.getAttribute('#status', 'class') ?? '', /error/);
  await page.waitForTimeout(300);
  assert.deepEqual(errors, []);
});

test('viewer: the living film plays (time advances, frames keep coming, no error) and pauses', async () => {
  const id = async (label: string) => page.$$eval('.lil-gui .lil-name', (els, l) => els.find((e) => e.textContent === l)?.id ?? null, label);
  const living = await id('living film'), play = await id('play');
  assert.ok(living && play, 'panel has the living film and play toggles');
  await page.check(`input[aria-labelledby="${living}"]`);
  await page.check(`input[aria-labelledby="${play}"]`);
  const timeInput = `input[aria-labelledby="${await id('time (s)')}"]`;
  await page.waitForFunction((sel) => Number((document.querySelector(sel) as HTMLInputElement)?.value) > 5, timeInput);
  await page.uncheck(`input[aria-labelledby="${play}"]`);
  const paused = Number(await page.inputValue(timeInput));
  await page.waitForTimeout(1500);
  assert.equal(Number(await page.inputValue(timeInput)), paused, 'paused: the time stays');
  assert.doesNotMatch(await page.getAttribute('#status', 'class') ?? '', /error/);
  assert.deepEqual(errors, []);
});
