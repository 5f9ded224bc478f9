/**
 * PNG in and out (pngjs). Reading a user's thickness map: 8- or 16-bit greyscale, or colour
 * reduced to its Rec. 709 luma of the stored (encoded) values, alpha ignored; the grey level
 * 0…1 is the normalised thickness directly (no transfer function: a thickness is not a colour).
 */
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { thicknessMapFromGrey, type ThicknessMapOptions } from '../../core/index.js';
import type { TextureData } from '../../core/index.js';
import { UsageError } from './usage-error.js';

/** Loads a PNG as a thickness map (TextureData, v = 0 at the bottom row of the image). */
export function readThicknessMapPng(path: string, parameter = '--thickness-map', options: ThicknessMapOptions = {}): TextureData {
  let bytes: Buffer;
  try {
    bytes = readFileSync(path);
  } catch (err) {
    throw new UsageError(`${parameter}: cannot read ${JSON.stringify(path)} (${(err as NodeJS.ErrnoException).code ?? 'error'}); give a readable PNG file`);
  }
  let png: PNG;
  try {
    png = PNG.sync.read(bytes, { skipRescale: true });
  } catch (err) {
    throw new UsageError(`${parameter}: ${JSON.stringify(path)} is not a readable PNG (${(err as Error).message})`);
  }
  const { width, height, data } = png;
  const max = data instanceof Uint16Array || (png as unknown as { depth: number }).depth === 16 ? 65535 : 255;
  const grey = new Float64Array(width * height);
  for (let k = 0; k < width * height; k++) {
    grey[k] = (0.2126 * data[4 * k] + 0.7152 * data[4 * k + 1] + 0.0722 * data[4 * k + 2]) / max;
    if (grey[k] > 1) grey[k] = 1; // rounding of the luma weights can exceed 1 by ~1e-16
  }
  return thicknessMapFromGrey(width, height, grey, path, { thicknessMaxNm: options.thicknessMaxNm });
}

/** Encodes 8-bit RGBA pixels (row 0 at the top) as PNG bytes. */
export function encodePng(width: number, height: number, rgba: Uint8Array): Buffer {
  const png = new PNG({ width, height });
  png.data = Buffer.from(rgba.buffer, rgba.byteOffset, rgba.byteLength);
  return PNG.sync.write(png);
}
