/**
 * The start-up section of `bench`: the viewer page's load to its first frame (its own marks,
 * src/viewer/viewer.ts), the `render` command's wall clock from spawn to its PNG, and the
 * harness page's share of it (startupProfile, src/render/startup-bench.ts: context + PMREM,
 * scene textures, shader compilation, first frame), each in a fresh browser page.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, openHarness, PACKAGE_ROOT, startStaticServer, VIEWER_PAGE } from '../node/browser.js';

export interface StartupRow { what: string; ms: number }

const r1 = (v: number) => Math.round(v * 10) / 10;

export async function benchStartup(scene = 'soap-bubble', size = 512): Promise<StartupRow[]> {
  const rows: StartupRow[] = [];
  // the viewer: page load (navigation start) → first frame drawn and read back
  const server = await startStaticServer();
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    await page.setViewportSize({ width: size, height: size });
    await page.goto(`${server.url}${VIEWER_PAGE}`);
    await page.waitForFunction(() => (window as unknown as { structuralColorStartup?: { secondFrameMs?: number } }).structuralColorStartup?.secondFrameMs !== undefined, undefined, { timeout: 240_000 });
    const s = await page.evaluate(() => (window as unknown as { structuralColorStartup: Record<string, number> }).structuralColorStartup);
    rows.push({ what: 'viewer: page load → first frame', ms: r1(s.firstFrame) });
    rows.push({ what: 'viewer:   scripts loaded (navigation → viewer script)', ms: r1(s.scriptStart) });
    rows.push({ what: 'viewer:   render context + RoomEnvironment PMREM', ms: r1(s.contextReady - s.scriptStart) });
    rows.push({ what: 'viewer:   first scene (textures, materials)', ms: r1(s.sceneBuildMs) });
    rows.push({ what: 'viewer:   first frame incl. shader compilation', ms: r1(s.firstFrame - s.contextReady - s.sceneBuildMs) });
    rows.push({ what: 'viewer:   a later frame, for comparison', ms: r1(s.secondFrameMs) });
  } finally {
    await browser.close();
    await server.close();
  }
  // render: the command's wall clock, spawn → PNG written
  const dir = mkdtempSync(join(tmpdir(), 'sc-bench-'));
  try {
    const out = join(dir, 'out.png');
    const t0 = performance.now();
    const res = spawnSync(process.execPath, [join(PACKAGE_ROOT, 'dist', 'apps', 'cli', 'main.js'), 'render', '--scene', scene, '--width', String(size), '--height', String(size), '--out', out], { encoding: 'utf8' });
    const ms = performance.now() - t0;
    if (res.status !== 0 || !statSync(out, { throwIfNoEntry: false })) throw new Error(`render failed: ${res.stderr}`);
    rows.push({ what: `render --scene ${scene} ${size}²: command → PNG`, ms: r1(ms) });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  // the harness page's part of it, in a fresh page
  const session = await openHarness();
  try {
    const p = await session.page.evaluate((o) => (window as unknown as { structuralColor: { startupProfile(o: unknown): Record<string, number> } }).structuralColor.startupProfile(o), { scene, size });
    rows.push({ what: 'render:   render context + RoomEnvironment PMREM', ms: r1(p.context_pmrem_ms) });
    rows.push({ what: 'render:   scene textures and materials', ms: r1(p.scene_textures_ms) });
    rows.push({ what: 'render:   shader compilation', ms: r1(p.shader_compile_ms) });
    rows.push({ what: 'render:   first frame', ms: r1(p.first_frame_ms) });
    rows.push({ what: 'render:   a later frame, for comparison', ms: r1(p.second_frame_ms) });
  } finally {
    await session.close();
  }
  return rows;
}
