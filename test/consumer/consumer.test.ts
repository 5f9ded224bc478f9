/**
 * The package as a user meets it: `npm pack` (dist/ built by `npm test` first), the tarball
 * installed with three into a fresh temporary project holding examples/three-app,
 * examples/node-spectrum and examples/typescript, then:
 * - Node imports `structural-color` and computes a spectrum;
 * - the installed CLI runs `spectrum`; `render` without playwright-core says in one line what
 *   to install, and with it renders a PNG on the installed package's harness page, which reads
 *   the app's own three.js (with the oldest three.js of the peer range, it loads that one);
 * - tsc type-checks a consumer file against the shipped declarations;
 * - the three.js app is bundled by esbuild, vite, webpack 5 and rollup, and loaded unbundled
 *   through an import map; each renders a bubble in headless Chromium with coloured pixels,
 *   several hues, a working clone() and no console errors.
 * Bundlers and types come from the npm cache the repository's own install filled (the versions
 * in its package-lock), so the test reaches no registry on a machine that ran `npm ci`.
 */
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser } from 'playwright-core';
import { PNG } from 'pngjs';
import { launchBrowser, startStaticServer, type StaticServer } from '../../src/apps/node/browser.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const EXAMPLES = join(ROOT, 'examples');
const version = (name: string) => JSON.parse(readFileSync(join(ROOT, 'node_modules', name, 'package.json'), 'utf8')).version as string;
const run = (cmd: string, args: string[], cwd: string, env: Record<string, string> = {}) =>
  spawnSync(cmd, args, { cwd, encoding: 'utf8', env: { ...process.env, ...env, npm_config_loglevel: 'error' }, timeout: 300_000 });

let dir = '';
let app = '';
let tarball = '';
let browser: Browser | null = null;
let server: StaticServer | null = null;

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'structural-color-consumer-'));
  const pack = run('npm', ['pack', '--ignore-scripts', '--pack-destination', dir, '--json'], ROOT);
  assert.equal(pack.status, 0, pack.stderr);
  const info = JSON.parse(pack.stdout)[0] as { filename: string; size: number; unpackedSize: number; entryCount: number };
  tarball = join(dir, info.filename);
  console.log(`# tarball ${info.filename}: ${(info.size / 1024).toFixed(0)} KiB packed, ${(info.unpackedSize / 1024).toFixed(0)} KiB unpacked, ${info.entryCount} files`);
  app = join(dir, 'app');
  cpSync(join(EXAMPLES, 'three-app'), app, { recursive: true });
  cpSync(join(EXAMPLES, 'node-spectrum'), join(app, 'node-spectrum'), { recursive: true });
  cpSync(join(EXAMPLES, 'typescript'), join(app, 'typescript'), { recursive: true });
  const deps = ['three', '@types/three', 'esbuild', 'vite', 'webpack', 'rollup', '@rollup/plugin-node-resolve', 'typescript'].map((n) => `${n}@${version(n)}`);
  const install = run('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball, ...deps], app);
  assert.equal(install.status, 0, `npm install in ${app}: ${install.stderr}`);
  browser = await launchBrowser();
  server = await startStaticServer(app);
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test('the tarball ships dist/, bin/, README, LICENSE and types, and no sources, tests, viewer or three.js copy', () => {
  const list = run('tar', ['-tzf', tarball], dir).stdout.split('\n').filter(Boolean);
  for (const f of ['package/dist/core/index.js', 'package/dist/core/index.d.ts', 'package/dist/three/index.js', 'package/dist/three/index.d.ts', 'package/bin/structural-color.js', 'package/README.md', 'package/LICENSE', 'package/dist/web/harness/index.html']) {
    assert.ok(list.includes(f), `${f} in the tarball`);
  }
  for (const f of list) assert.ok(!/^package\/(src|test|examples|scripts|docs)\/|^package\/dist\/web\/(?!harness\/)/.test(f), `no ${f}`);
  // the harness page's scripts are the apps' code alone: three.js and the library are the installed files
  const pageBytes = list.filter((f) => f.startsWith('package/dist/web/harness/')).reduce((n, f) => n + statSync(join(app, 'node_modules', 'structural-color', f.slice('package/'.length))).size, 0);
  assert.ok(pageBytes < 120_000, `harness page ${pageBytes} B (measured 76 kB)`);
  // a lean package: no copy of three.js, no test-only code (above); its size, bounded by the
  // package's budget of 315 kB (docs/package.md; measured 314.8)
  const kB = statSync(tarball).size / 1000;
  assert.ok(kB <= 315, `tarball ${kB.toFixed(1)} kB (budget 315, measured 314.8)`);
  const pkg = JSON.parse(readFileSync(join(app, 'node_modules', 'structural-color', 'package.json'), 'utf8'));
  assert.ok(pkg.peerDependencies.three, 'three is a peer dependency');
  assert.equal(pkg.dependencies.three, undefined);
  assert.equal(pkg.dependencies['playwright-core'], undefined);
  assert.equal(pkg.dependencies['lil-gui'], undefined);
  // one three.js in the app: the package brings none of its own
  const nested = readdirSync(join(app, 'node_modules', 'structural-color')).includes('node_modules');
  assert.ok(!nested || !readdirSync(join(app, 'node_modules', 'structural-color', 'node_modules')).includes('three'));
});

test('Node imports structural-color and computes a spectrum', () => {
  const r = run(process.execPath, ['node-spectrum/spectrum.mjs'], app);
  assert.equal(r.status, 0, r.stderr);
  const out = JSON.parse(r.stdout);
  // Δ = 2 d √(n² − sin²θ) = 2 · 500 · √(1.33² − 0.25) = 1232.5 nm
  assert.ok(Math.abs(out.opdNm - 1000 * Math.sqrt(1.33 ** 2 - 0.25)) < 1e-6, `opd ${out.opdNm}`);
  assert.equal(out.samples, 471);
  assert.ok(out.xyz[1] > 0 && out.xyz[1] < 1, `Y ${out.xyz[1]}`);
  assert.equal(out.texture.opdMaxNm, 5000);
});

test('the installed CLI runs spectrum; render without playwright-core says what to install', () => {
  const r = run('npx', ['--no-install', 'structural-color', 'spectrum', '--thickness-nm', '300'], app);
  assert.equal(r.status, 0, r.stderr);
  const out = JSON.parse(r.stdout);
  assert.equal(out.thickness_nm, 300);
  assert.equal(out.reflectance.length, 471);
  const render = run('npx', ['--no-install', 'structural-color', 'render', '--scene', 'soap-bubble', '--out', join(dir, 'x.png')], app);
  assert.equal(render.status, 2, render.stderr);
  const lines = render.stderr.trim().split('\n');
  assert.equal(lines.length, 1, render.stderr);
  assert.match(lines[0], /npm install playwright-core/);
});

/** Renders the soap bubble with the CLI installed in `folder`; returns the PNG's size and coloured pixels. */
function renderFromInstalledCli(folder: string, out: string): { width: number; height: number; coloured: number } {
  const r = run('npx', ['--no-install', 'structural-color', 'render', '--scene', 'soap-bubble', '--width', '64', '--height', '64', '--out', out], folder);
  assert.equal(r.status, 0, r.stderr);
  const png = PNG.sync.read(readFileSync(out));
  let coloured = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.max(png.data[i], png.data[i + 1], png.data[i + 2]) - Math.min(png.data[i], png.data[i + 1], png.data[i + 2]) > 40) coloured++;
  }
  return { width: png.width, height: png.height, coloured };
}

test('with playwright-core installed, the installed CLI renders a PNG', () => {
  const install = run('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts', `playwright-core@${version('playwright-core')}`], app);
  assert.equal(install.status, 0, `npm install playwright-core: ${install.stderr}`);
  const png = renderFromInstalledCli(app, join(dir, 'bubble.png'));
  console.log(`# render from the installed package: ${JSON.stringify(png)}`);
  assert.equal(png.width, 64);
  assert.equal(png.height, 64);
  // measured: 1929 of 4096 pixels coloured (the same frame as from the repository)
  assert.ok(png.coloured > 600, `coloured pixels ${png.coloured}`);
});

test('tsc type-checks a consumer file against the shipped types', () => {
  const r = run(join(app, 'node_modules', '.bin', 'tsc'), ['-p', 'typescript'], app);
  assert.equal(r.status, 0, r.stdout + r.stderr);
  // and the types are not vacuous: a wrong option is an error
  writeFileSync(join(app, 'typescript', 'wrong.ts'), "import { createThinFilmMaterial } from 'structural-color/three';\ncreateThinFilmMaterial({ nFilm: 'soap' });\n");
  const bad = run(join(app, 'node_modules', '.bin', 'tsc'), ['--noEmit', '--strict', '--module', 'NodeNext', '--moduleResolution', 'NodeNext', '--types', '', '--lib', 'ES2022,DOM', 'typescript/wrong.ts'], app);
  assert.notEqual(bad.status, 0);
  assert.match(bad.stdout, /wrong\.ts\(2,\d+\): error TS2322/);
});

async function openApp(path: string): Promise<{ result: Record<string, unknown>; errors: string[] }> {
  const page = await browser!.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`${m.type()}: ${m.text()}`); });
  try {
    await page.goto(`${server!.url}${path}`);
    await page.waitForFunction(() => (window as unknown as { structuralColorExample?: unknown }).structuralColorExample !== undefined || document.title === 'failed', null, { timeout: 120_000 }).catch(() => {});
    const result = await page.evaluate(() => (window as unknown as { structuralColorExample?: Record<string, unknown> }).structuralColorExample ?? null);
    assert.ok(result, `${path}: the app did not finish (${errors.join(' | ')})`);
    return { result, errors };
  } finally {
    await page.close();
  }
}

function assertBubble(name: string, r: { result: Record<string, unknown>; errors: string[] }): void {
  console.log(`# ${name}: ${JSON.stringify(r.result)}`);
  assert.deepEqual(r.errors, [], `${name}: console errors`);
  // measured (the physical film, examples/three-app unbundled from the sources, 128²): 10 hue bins, 4717 of 6282 lit pixels coloured (the paper's film there: 12, 3709 of 7527)
  assert.ok((r.result.lit as number) > 3000, `${name}: lit pixels ${r.result.lit}`);
  assert.ok((r.result.coloured as number) > 800, `${name}: coloured pixels ${r.result.coloured}`);
  assert.ok((r.result.hueBins as number) >= 4, `${name}: hue bins ${r.result.hueBins}`);
  assert.equal(r.result.cloneOk, true);
  // lit by scene.environment alone (a PMREM atlas before three.js r187, a cube from r187): measured 8605 of 16384
  assert.ok((r.result.environmentLit as number) > 4000, `${name}: pixels lit by the environment ${r.result.environmentLit}`);
  if (Number(r.result.threeRevision) >= 186) {
    // a 300–500 nm film on three.js's physical shading under the environment: measured 8608 lit, 168 coloured
    assert.equal(r.result.physicalError, null, `${name}: ${r.result.physicalError}`);
    assert.ok((r.result.physicalLit as number) > 4000, `${name}: physical film lit pixels ${r.result.physicalLit}`);
    assert.ok((r.result.physicalColoured as number) > 60, `${name}: physical film coloured pixels ${r.result.physicalColoured}`);
  } else {
    assert.match(String(r.result.physicalError), /needs three\.js r186 or later/, `${name}: StructuralPhysicalMaterial on three.js r${r.result.threeRevision}`);
  }
}

for (const bundler of ['esbuild', 'webpack', 'rollup'] as const) {
  test(`an app bundled by ${bundler} renders a bubble`, async () => {
    const b = run('npm', ['run', '--silent', `build:${bundler}`], app);
    assert.equal(b.status, 0, b.stdout + b.stderr);
    assertBubble(bundler, await openApp(`bundle.html?bundle=dist-${bundler}/main.js`));
  });
}

test('an app bundled by vite renders a bubble', async () => {
  const b = run('npm', ['run', '--silent', 'build:vite'], app);
  assert.equal(b.status, 0, b.stdout + b.stderr);
  assertBubble('vite', await openApp('dist-vite/index.html'));
});

test('a page with an import map and no bundler renders a bubble', async () => {
  assertBubble('import map', await openApp('import-map.html'));
});

test('the oldest three.js of the peer range (0.180.0) renders the same app, and the installed CLI\'s page loads it', async () => {
  const old = join(dir, 'app-three-0.180');
  cpSync(join(EXAMPLES, 'three-app'), old, { recursive: true });
  const install = run('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball, 'three@0.180.0', `esbuild@${version('esbuild')}`, `playwright-core@${version('playwright-core')}`], old);
  assert.equal(install.status, 0, `npm install three@0.180.0: ${install.stderr}`);
  const b = run('npm', ['run', '--silent', 'build:esbuild'], old);
  assert.equal(b.status, 0, b.stdout + b.stderr);
  const oldServer = await startStaticServer(old);
  const saved = server;
  try {
    server = oldServer;
    const r = await openApp('bundle.html?bundle=dist-esbuild/main.js');
    assert.equal(r.result.threeRevision, '180');
    assertBubble('three 0.180', r);
  } finally {
    server = saved;
    await oldServer.close();
  }
  // the installed CLI's harness page loads this app's three.js r180, not a copy of its own
  const installedBrowser = join(old, 'node_modules', 'structural-color', 'dist', 'apps', 'node', 'browser.js');
  const { openHarness } = await import(installedBrowser) as typeof import('../../src/apps/node/browser.js');
  const session = await openHarness();
  try {
    const revision = await session.page.evaluate(async () => (await import('three' as string)).REVISION as string);
    assert.equal(revision, '180');
    assert.deepEqual(session.pageErrors, []);
  } finally {
    await session.close();
  }
});
