/**
 * The viewer page (the vite build of src/viewer/index.html, what `npm start` serves): it opens
 * on the soap bubble, draws frames (the FPS readout counts them), has the parameter panel, and
 * switching scene and parameters from the panel raises no error.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startStaticServer, type StaticServer } from '../../src/apps/node/browser.js';
import type { Browser, Page } from 'playwright-core';
import { PNG } from 'pngjs';

let server: StaticServer, browser: Browser, page: Page;
const errors: string[] = [];
before(async () => {
  server = await startStaticServer();
  browser = await launchBrowser();
  page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.setDefaultTimeout(120_000);
  await page.goto(`${server.url}viewer/index.html`);
});
after(async () => { await browser?.close(); await server?.close(); });

test('viewer opens on the soap bubble, renders frames and shows the panel', async () => {
  await page.waitForFunction(() => /\d+(\.\d)? fps/.test(document.getElementById('fps')?.textContent ?? ''));
  assert.match(await page.textContent('#status') ?? '', /soap-bubble/);
  const labels = await page.$$eval('.lil-gui .lil-name', (els) => els.map((e) => e.textContent));
  for (const name of ['scene', 'thickness map', 'thickness scale', 'n_film', 'track pitch (nm)', 'waves m', 'light spectrum', 'OPD', 'screenshot (PNG)']) {
    assert.ok(labels.includes(name), `panel has "${name}"`);
  }
  assert.deepEqual(errors, []);
});

test('viewer: switching scene, light and shading from the panel raises no error', async () => {
  const select = async (label: string, value: string) => {
    const id = await page.$$eval('.lil-gui .lil-name', (els, l) => els.find((e) => e.textContent === l)?.id ?? null, label);
    assert.ok(id, `panel has "${label}"`);
    await page.selectOption(`select[aria-labelledby="${id}"]`, value, { timeout: 20_000 });
  };
  await select('light spectrum', 'A');
  await select('OPD', 'per-vertex');
  await select('thickness map', 'rings');
  await select('scene', 'cd');
  await page.waitForFunction(() => /^cd/.test(document.getElementById('status')?.textContent ?? ''));
  await select('scene', 'star-bubble');
  await page.waitForFunction(() => /^star-bubble/.test(document.getElementById('status')?.textContent ?? ''));
  await page.waitForTimeout(500);
  assert.deepEqual(errors, []);
  assert.doesNotMatch(await page.getAttribute('#status', 'class') ?? '', /error/);
});

test('viewer: physical amplitudes, the exact light path, the D65 | F11 split view and the new scenes raise no error', async () => {
  const idOf = (label: string) => page.$$eval('.lil-gui .lil-name', (els, l) => els.find((e) => e.textContent === l)?.id ?? null, label);
  const select = async (label: string, value: string) => {
    const id = await idOf(label);
    assert.ok(id, `panel has "${label}"`);
    await page.selectOption(`select[aria-labelledby="${id}"]`, value, { timeout: 20_000 });
  };
  await select('scene', 'soap-bubble');
  await page.waitForFunction(() => /^soap-bubble/.test(document.getElementById('status')?.textContent ?? ''));
  await select('amplitudes (films, multilayers)', 'physical');
  await select('light path', 'exact');
  // the status reports both choices only once they are applied (it read "paper path, amplitudes paper" before)
  await page.waitForFunction(() => /^soap-bubble.*\(exact path\), amplitudes physical/.test(document.getElementById('status')?.textContent ?? ''));
  const split = await idOf('split: D65 | F11');
  assert.ok(split, 'panel has the split-view toggle');
  // the split view changes the picture (left half D65, right half F11, instead of one light):
  // the change must exceed the frame-to-frame change before the click several times over
  const shot = async () => PNG.sync.read(await page.locator('canvas').first().screenshot());
  const meanDiff = (a: PNG, b: PNG) => { let d = 0; for (let i = 0; i < a.data.length; i++) d += Math.abs(a.data[i] - b.data[i]); return d / a.data.length; };
  await page.waitForTimeout(1000);
  const before1 = await shot();
  await page.waitForTimeout(500);
  const before2 = await shot();
  await page.check(`input[aria-labelledby="${split}"]`);
  await page.waitForTimeout(1500);
  const afterSplit = await shot();
  const still = meanDiff(before1, before2), change = meanDiff(before2, afterSplit);
  console.log(`# split view: mean channel change ${change.toFixed(3)}, between frames before ${still.toFixed(3)}`);
  assert.ok(change > 3 * still + 0.5, `the split view changes the picture (${change} vs ${still})`);
  for (const scene of ['morpho-wing', 'holographic-foil', 'oil-slick', 'dvd']) {
    await select('scene', scene);
    await page.waitForFunction((n) => (document.getElementById('status')?.textContent ?? '').startsWith(n), scene);
  }
  await page.uncheck(`input[aria-labelledby="${split}"]`);
  // the opal: its body switches between black and white opal
  await select('scene', 'opal');
  await page.waitForFunction(() => (document.getElementById('status')?.textContent ?? '').startsWith('opal'));
  await select('body', 'white');
  await page.waitForTimeout(300);
  // the jewel beetle opens in the physical mode and switches to the paper's equal waves and back
  await select('scene', 'jewel-beetle');
  await page.waitForFunction(() => /^jewel-beetle.*amplitudes physical/.test(document.getElementById('status')?.textContent ?? ''));
  await select('amplitudes (films, multilayers)', 'paper');
  await page.waitForFunction(() => /^jewel-beetle.*amplitudes paper/.test(document.getElementById('status')?.textContent ?? ''));
  await select('amplitudes (films, multilayers)', 'physical');
  await page.waitForFunction(() => /^jewel-beetle.*amplitudes physical/.test(document.getElementById('status')?.textContent ?? ''));
  await page.waitForTimeout(300);
  assert.deepEqual(errors, []);
  assert.doesNotMatch(await page.getAttribute('#status', 'class') ?? '', /error/);
});
