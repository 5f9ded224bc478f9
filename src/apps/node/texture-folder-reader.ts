/**
 * Node side of loading a texture folder back (core texture-folder.ts): reads the directory's
 * files into memory and decodes EXR (three.js's EXRLoader, float32) and PNG (pngjs). Only the
 * files the manifest names are read, plus manifest.json.
 */
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { FloatType } from 'three';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import { loadTextureFolder, TextureFolderError, type DecodedImage, type TextureFolder, type TextureFolderDecoders } from '../../core/index.js';

/** EXR → RGBA float32 (three.js EXRLoader; row 0 = the first scanline, as `textures` writes it). */
export function decodeExr(bytes: Uint8Array): DecodedImage {
  const loader = new EXRLoader();
  loader.setDataType(FloatType);
  const buf = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  const r = loader.parse(buf) as unknown as { width: number; height: number; data: Float32Array };
  return { width: r.width, height: r.height, channels: r.data.length / (r.width * r.height), data: r.data };
}

/** PNG → RGBA 8- or 16-bit values (pngjs), top row first. */
export function decodePng(bytes: Uint8Array): DecodedImage {
  const png = PNG.sync.read(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength), { skipRescale: true } as never);
  const deep = (png as unknown as { depth?: number }).depth === 16 || png.data.length === png.width * png.height * 8;
  const data = deep ? new Uint16Array(png.data.buffer.slice(png.data.byteOffset, png.data.byteOffset + png.data.byteLength)) : new Uint8Array(png.data);
  return { width: png.width, height: png.height, channels: 4, data, maxValue: deep ? 65535 : 255, topRowFirst: true };
}

export const NODE_DECODERS: TextureFolderDecoders = { exr: decodeExr, png: decodePng };

/** Reads a folder written by `textures` (or edited since) and loads it; TextureFolderError names the file. */
export async function readTextureFolder(dir: string): Promise<TextureFolder> {
  if (!existsSync(dir) || !statSync(dir).isDirectory()) throw new TextureFolderError(dir, 'is not a directory (give the folder `structural-color textures --out` wrote)');
  const manifestPath = join(dir, 'manifest.json');
  if (!existsSync(manifestPath)) throw new TextureFolderError(manifestPath, 'missing: a texture folder must hold the manifest.json written by `structural-color textures`');
  const files = new Map<string, Uint8Array>();
  const present = new Set(readdirSync(dir));
  files.set('manifest.json', readFileSync(manifestPath));
  // only the files the manifest lists (a quick pre-parse; the core validates the manifest itself)
  let listed: string[] = [];
  try {
    const m = JSON.parse(files.get('manifest.json')!.toString()) as { textures?: { files?: Record<string, unknown> }[] };
    listed = (m.textures ?? []).flatMap((t) => Object.values(t?.files ?? {})).filter((f): f is string => typeof f === 'string' && /^[\w.-]+$/.test(f));
  } catch { /* the core reports the bad JSON */ }
  for (const f of listed) if (present.has(f)) files.set(f, readFileSync(join(dir, f)));
  return loadTextureFolder(files, NODE_DECODERS);
}
