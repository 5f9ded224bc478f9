/**
 * The viewer's .glb/.gltf opener (src/apps/viewer/gltf-viewer.ts) runs the glTF pre-check
 * (src/three/gltf-check.ts) in the browser: every hostile asset (a URI to another file or the
 * network, a truncated .glb, absurd counts, a huge texture, out-of-range iridescence, …) is
 * refused with a status line naming the file and the field, the page requests nothing outside
 * its own server, and a valid asset still opens.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startStaticServer, type StaticServer } from '../../src/apps/node/browser.js';
import type { Browser, Page } from 'playwright-core';
import { hostileGltf, okGlbOf } from '../unit/gltf-fixtures.js';

let server: StaticServer, browser: Browser, page: Page;
const errors: string[] = [], outside: string[] = [];
before(async () => {
  server = await startStaticServer();
  browser = await launchBrowser();
  page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('request', (r) => { if (!r.url().startsWith(server.url) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) outside.push(r.url()); });
  page.setDefaultTimeout(60_000);
  await page.goto(`${server.url}viewer/index.html`);
  await page.waitForFunction(() => /soap-bubble/.test(document.getElementById('status')?.textContent ?? ''));
});
after(async () => { await browser?.close(); await server?.close(); });

const status = async () => ({ text: (await page.textContent('#status')) ?? '', cls: (await page.getAttribute('#status', 'class')) ?? '' });

test('viewer: hostile glTF assets are refused naming the file and the field; nothing is fetched; a valid .glb opens', async () => {
  const input = page.locator('input[type=file][accept*=".glb"]');
  const cases = hostileGltf();
  let n = 0;
  for (const [what, bytes, ext, field] of cases) {
    const name = `hostile-${n++}.${ext}`;
    await input.setInputFiles({ name, mimeType: ext === 'glb' ? 'model/gltf-binary' : 'model/gltf+json', buffer: bytes });
    await page.waitForFunction((nm) => (document.getElementById('status')?.textContent ?? '').includes(nm) && !/loading/.test(document.getElementById('status')?.textContent ?? ''), name);
    const s = await status();
    assert.match(s.cls, /error/, `${what}: ${s.text}`);
    assert.ok(s.text.startsWith(`file: "${name}": `), `${what}: ${s.text}`);
    assert.match(s.text, field, `${what}: ${s.text}`);
  }
  console.log(`# viewer refused ${cases.length} hostile assets, each naming the file and the field`);
  // a valid asset still opens (the check refuses what is hostile, not every asset)
  await input.setInputFiles({ name: 'triangle.glb', mimeType: 'model/gltf-binary', buffer: okGlbOf() });
  await page.waitForFunction(() => /^triangle\.glb: /.test(document.getElementById('status')?.textContent ?? ''));
  const ok = await status();
  assert.doesNotMatch(ok.cls, /error/, ok.text);
  await page.waitForTimeout(300);
  assert.deepEqual(outside, [], 'no request outside the page\'s server');
  assert.deepEqual(errors, []);
});
