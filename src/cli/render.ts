/**
 * `structural-color render`: renders one of the viewer's scenes (RENDER_SCENES: the paper's
 * bubbles and CD, DVD, Blu-ray, Morpho wing, jewel beetle, dielectric mirror, oil slick,
 * anodised titanium) in headless Chromium with the viewer's own scene code and writes a PNG.
 */
import type { Command } from 'commander';
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import { PNG } from 'pngjs';
import { checkChoice, checkInteger, checkNumber, ParameterError } from '../core/errors.js';
import { parseIlluminant } from '../core/illuminants.js';
import { THICKNESS_MAP_NAMES } from '../core/thickness-maps.js';
import { openHarness, type HarnessSession } from '../node/browser.js';
import { action, parseNumberOption, UsageError } from './errors.js';

// kept in step with src/render/scenes/common.ts SCENE_NAMES (that module imports three.js, which the CLI does not load)
export const RENDER_SCENES = ['soap-bubble', 'star-bubble', 'cd', 'dvd', 'bluray', 'morpho-wing', 'jewel-beetle', 'dielectric-mirror', 'oil-slick', 'anodised-titanium'] as const;
/** Scenes without a thickness (the discs). */
const DISC_SCENES: readonly string[] = ['cd', 'dvd', 'bluray'];
/** Scenes whose thickness comes from a map. */
const MAP_SCENES: readonly string[] = ['soap-bubble', 'star-bubble', 'oil-slick', 'anodised-titanium'];
export const SHADINGS = ['per-pixel', 'per-vertex'] as const;

export interface RenderOptions {
  scene: string;
  out: string;
  width?: string;
  height?: string;
  thicknessMap?: string;
  illuminant?: string;
  cameraAzimuthDeg?: string;
  cameraElevationDeg?: string;
  shading?: string;
  thicknessScale?: string;
}

/** What the page's render() takes (src/render/harness.ts RenderRequest). */
export interface PageRenderRequest {
  scene: string;
  width: number;
  height: number;
  params: Record<string, unknown>;
  thicknessGrey?: { width: number; height: number; data: number[]; source: string };
  cameraAzimuthDeg?: number;
  cameraElevationDeg?: number;
}

/** Grey levels in [0, 1] of a PNG (mean of R, G, B of the encoded values; row 0 = top). */
export function readGreyPng(file: string): { width: number; height: number; data: number[]; source: string } {
  if (!existsSync(file)) throw new UsageError(`--thickness-map: no such file ${file} (or use one of ${THICKNESS_MAP_NAMES.join(', ')})`);
  let png: PNG;
  try { png = PNG.sync.read(readFileSync(file)); } catch (e) { throw new UsageError(`--thickness-map: ${file} is not a readable PNG (${(e as Error).message})`); }
  const data = new Array<number>(png.width * png.height);
  for (let i = 0; i < data.length; i++) data[i] = (png.data[4 * i] + png.data[4 * i + 1] + png.data[4 * i + 2]) / (3 * 255);
  return { width: png.width, height: png.height, data, source: file };
}

/** Validates the options and builds the page request (exported for tests). */
export function renderRequest(o: RenderOptions): PageRenderRequest {
  const scene = checkChoice('--scene', o.scene, RENDER_SCENES);
  if (!o.out) throw new ParameterError('--out', 'is required (a .png file name)');
  if (!/\.png$/i.test(o.out)) throw new ParameterError('--out', `must end in .png, got ${JSON.stringify(o.out)}`);
  const width = checkInteger('--width', parseNumberOption('--width', o.width) ?? 512, 16, 4096);
  const height = checkInteger('--height', parseNumberOption('--height', o.height) ?? 512, 16, 4096);
  const params: Record<string, unknown> = {};
  if (o.illuminant !== undefined) params.illuminant = parseIlluminant(o.illuminant, '--illuminant').name;
  if (o.shading !== undefined) params.shading = checkChoice('--shading', o.shading, SHADINGS);
  const ts = parseNumberOption('--thickness-scale', o.thicknessScale);
  if (ts !== undefined) {
    if (DISC_SCENES.includes(scene)) throw new ParameterError('--thickness-scale', `applies to the films and multilayers, not to ${scene}`);
    params.thicknessScale = checkNumber('--thickness-scale', ts, { min: 0, max: 50, minExclusive: true });
  }
  const req: PageRenderRequest = { scene, width, height, params };
  if (o.thicknessMap !== undefined && !MAP_SCENES.includes(scene)) throw new ParameterError('--thickness-map', `applies to ${MAP_SCENES.join(', ')}, not to ${scene}`);
  if (o.thicknessMap !== undefined) {
    if ((THICKNESS_MAP_NAMES as readonly string[]).includes(o.thicknessMap)) params.thicknessMap = o.thicknessMap;
    else if (/\.png$/i.test(o.thicknessMap)) req.thicknessGrey = readGreyPng(o.thicknessMap);
    else throw new ParameterError('--thickness-map', `must be one of ${THICKNESS_MAP_NAMES.join(', ')} or a .png file, got ${JSON.stringify(o.thicknessMap)}`);
  }
  const az = parseNumberOption('--camera-azimuth-deg', o.cameraAzimuthDeg);
  if (az !== undefined) req.cameraAzimuthDeg = checkNumber('--camera-azimuth-deg', az, { min: -3600, max: 3600, unit: '°' });
  const el = parseNumberOption('--camera-elevation-deg', o.cameraElevationDeg);
  if (el !== undefined) req.cameraElevationDeg = checkNumber('--camera-elevation-deg', el, { min: -89, max: 89, unit: '°' });
  return req;
}

/** Opens the harness; a missing browser or page build is the user's to fix: a UsageError. */
export async function openHarnessForCli(): Promise<HarnessSession> {
  try {
    return await openHarness();
  } catch (e) {
    const msg = (e as Error).message ?? String(e);
    if (/not found/.test(msg)) throw new UsageError(msg);
    throw e;
  }
}

/** Renders in an open harness session; returns the PNG bytes. Throws on a WebGL/shader error. */
export async function renderInSession(session: HarnessSession, req: PageRenderRequest): Promise<Buffer> {
  const res = await session.page.evaluate((r) => (window as unknown as { structuralColor: { render(r: unknown): { pngBase64: string; errors: string[] } } }).structuralColor.render(r), req as unknown as Record<string, unknown>);
  const errors = [...res.errors, ...session.pageErrors];
  if (errors.length) throw new Error(`rendering failed: ${errors.join('; ')}`);
  return Buffer.from(res.pngBase64, 'base64');
}

export function registerRender(program: Command): void {
  program
    .command('render')
    .description('Render a scene of the viewer (headless Chromium, software WebGL2) to a PNG')
    .requiredOption('--scene <name>', RENDER_SCENES.join(' | '))
    .requiredOption('--out <file.png>', 'output PNG')
    .option('--width <px>', 'image width, 16 … 4096 (default 512)')
    .option('--height <px>', 'image height, 16 … 4096 (default 512)')
    .option('--thickness-map <name|file.png>', `bubble thickness distribution: ${THICKNESS_MAP_NAMES.join(' | ')} (default drainage) or a grey PNG (grey 0–1 → 0–1400 nm × thickness scale)`)
    .option('--thickness-scale <s>', 'multiplier of the map\'s 0–1400 nm, (0, 50] (default 0.6: 0–840 nm, the vivid low orders)')
    .option('--illuminant <name>', 'light spectrum: E | D65 | A | F11 | blackbody:<kelvin> (default D65)')
    .option('--camera-azimuth-deg <deg>', 'camera azimuth about the vertical, degrees (default 0)')
    .option('--camera-elevation-deg <deg>', 'camera elevation, degrees, −89 … 89 (default 8 for bubbles, 40 for the CD)')
    .option('--shading <mode>', 'per-pixel | per-vertex OPD (default per-pixel)')
    .action(action(async (opts: RenderOptions) => {
      const req = renderRequest(opts);
      const session = await openHarnessForCli();
      try {
        const png = await renderInSession(session, req);
        writeFileSync(opts.out, png);
        process.stderr.write(`wrote ${opts.out} (${req.width}×${req.height}, ${req.scene})\n`);
      } finally {
        await session.close();
      }
    }));
}
