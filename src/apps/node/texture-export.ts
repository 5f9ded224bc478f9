/**
 * Writes textures to disk: a PNG preview for people, float data for engines (OpenEXR float32
 * RGBA through three.js's EXRExporter, and raw little-endian float32 RGBA), and manifest.json
 * describing every texture's axes, ranges, units, size and OPD normalisation.
 *
 * Nothing is partially written: all files are encoded in memory, written into a staging folder
 * inside the output folder, and moved into place only when every write has succeeded.
 */
import { mkdirSync, mkdtempSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/examples/jsm/exporters/EXRExporter.js';
import type { TextureData } from '../../core/index.js';
import { UsageError } from './usage-error.js';
import { encodePng } from './png.js';
import { renderPreview, type PreviewOptions } from './preview.js';

export interface ExportItem {
  texture: TextureData;
  preview: PreviewOptions;
}

/** Float32 RGBA texels as little-endian bytes (row 0 = v axis minimum). */
function float32Bytes(data: Float32Array): Buffer {
  const out = Buffer.alloc(data.length * 4);
  for (let i = 0; i < data.length; i++) out.writeFloatLE(data[i], 4 * i);
  return out;
}

async function exrBytes(tex: TextureData): Promise<Uint8Array> {
  const dt = new DataTexture(tex.data, tex.width, tex.height, RGBAFormat, FloatType);
  // compression 0 = NO_COMPRESSION: readable by every EXR reader.
  return new EXRExporter().parse(dt, { type: FloatType, compression: 0 } as never) as unknown as Promise<Uint8Array>;
}

function checkOutputDir(dir: string): boolean {
  let created = false;
  try {
    const st = statSync(dir, { throwIfNoEntry: false });
    if (st && !st.isDirectory()) throw new UsageError(`--out: ${JSON.stringify(dir)} exists and is not a directory; give a writable directory`);
    if (!st) { mkdirSync(dir, { recursive: true }); created = true; }
  } catch (err) {
    if (err instanceof UsageError) throw err;
    throw new UsageError(`--out: cannot create directory ${JSON.stringify(dir)} (${(err as NodeJS.ErrnoException).code ?? 'error'}); give a writable directory`);
  }
  return created;
}

/** Encodes every item, then writes them all to `dir` with manifest.json. Returns the file names. */
export async function exportTextures(dir: string, items: ExportItem[], extraManifest: Record<string, unknown> = {}): Promise<string[]> {
  // 1. encode everything in memory (errors here leave the disk untouched)
  const files: { name: string; bytes: Uint8Array }[] = [];
  const entries: Record<string, unknown>[] = [];
  for (const { texture: t, preview } of items) {
    const img = renderPreview(t, preview);
    files.push({ name: `${t.name}.png`, bytes: encodePng(img.width, img.height, img.data) });
    files.push({ name: `${t.name}.exr`, bytes: await exrBytes(t) });
    files.push({ name: `${t.name}.f32`, bytes: float32Bytes(t.data) });
    entries.push({
      name: t.name,
      description: t.description,
      files: { preview_png: `${t.name}.png`, exr: `${t.name}.exr`, raw_float32: `${t.name}.f32` },
      width: t.width,
      height: t.height,
      format: 'RGBA float32; raw file little-endian, row-major, row 0 = v axis minimum',
      channels: t.channels,
      u_axis: t.uAxis,
      v_axis: t.vAxis,
      meta: t.meta,
    });
  }
  const manifest = {
    generator: 'structural-color textures',
    sampling: 'texel i of an axis with n samples sits at min + i·(max−min)/(n−1): texel centres on the end points; GPU lookup u = ((x−min)/(max−min)·(n−1) + 0.5)/n',
    colour_space: 'linear sRGB (paper matrix, D65 primaries), unclipped; CIE Y of a perfect reflector = 1',
    ...extraManifest,
    textures: entries,
  };
  files.push({ name: 'manifest.json', bytes: Buffer.from(`${JSON.stringify(manifest, null, 2)}\n`) });

  // 2. write into a staging folder, then move into place
  const created = checkOutputDir(dir);
  let staging: string;
  try {
    staging = mkdtempSync(join(dir, '.structural-color-'));
  } catch (err) {
    if (created) rmSync(dir, { recursive: true, force: true });
    throw new UsageError(`--out: directory ${JSON.stringify(dir)} is not writable (${(err as NodeJS.ErrnoException).code ?? 'error'})`);
  }
  try {
    for (const f of files) writeFileSync(join(staging, f.name), f.bytes);
    for (const f of files) renameSync(join(staging, f.name), join(dir, f.name));
  } catch (err) {
    for (const f of files) rmSync(join(dir, f.name), { force: true });
    rmSync(staging, { recursive: true, force: true });
    if (created) rmSync(dir, { recursive: true, force: true });
    throw new UsageError(`--out: writing to ${JSON.stringify(dir)} failed (${(err as NodeJS.ErrnoException).code ?? (err as Error).message})`);
  }
  rmSync(staging, { recursive: true, force: true });
  return files.map((f) => f.name);
}
