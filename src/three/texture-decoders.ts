/**
 * Image decoders for loading texture folders in the browser (core texture-folder.ts): OpenEXR
 * through three.js's EXRLoader (float32 RGBA, rows as `textures` writes them), PNG through the
 * browser's own decoder (createImageBitmap + a 2D canvas: 8-bit RGBA, top row first, no colour
 * conversion).
 */
import * as THREE from 'three';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import type { DecodedImage, TextureFolderDecoders } from '../core/index.js';

export function decodeExrBrowser(bytes: Uint8Array): DecodedImage {
  const loader = new EXRLoader();
  loader.setDataType(THREE.FloatType);
  const r = loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer) as unknown as { width: number; height: number; data: Float32Array };
  return { width: r.width, height: r.height, channels: r.data.length / (r.width * r.height), data: r.data };
}

export async function decodePngBrowser(bytes: Uint8Array): Promise<DecodedImage> {
  const bmp = await createImageBitmap(new Blob([bytes as BlobPart], { type: 'image/png' }), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const canvas = document.createElement('canvas');
  canvas.width = bmp.width; canvas.height = bmp.height;
  const g = canvas.getContext('2d')!;
  g.drawImage(bmp, 0, 0);
  const px = g.getImageData(0, 0, bmp.width, bmp.height).data;
  return { width: bmp.width, height: bmp.height, channels: 4, data: new Uint8Array(px.buffer.slice(0)), maxValue: 255, topRowFirst: true };
}

export const BROWSER_DECODERS: TextureFolderDecoders = { exr: decodeExrBrowser, png: decodePngBrowser };
