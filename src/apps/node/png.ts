/**
 * PNG in and out. Reading a user's greyscale map goes through the one core reader
 * (core/png-greyscale.ts: 8- or 16-bit grey, RGB(A) and palette reduced to the Rec. 709 luma of
 * the stored values, alpha ignored, hostile files refused with the file and the field);
 * writing uses pngjs.
 */
import { readFileSync, statSync } from 'node:fs';
import { PNG } from 'pngjs';
import { ParameterError } from '../../core/index.js';
import { decodeGreyscalePng, type GreyscaleImage } from '../../core/index.js';
import { thicknessMapFromGrey, type ThicknessMapOptions } from '../../core/index.js';
import type { TextureData } from '../../core/index.js';
import { UsageError } from './usage-error.js';

/** Largest PNG file read, bytes (a 4096² 16-bit RGBA image stored uncompressed is 134 MB). */
export const PNG_FILE_MAX_BYTES = 256 * 1024 * 1024;

/** Reads and decodes a greyscale PNG file (core/png-greyscale.ts); errors name `parameter` and the file. */
export function readGreyscalePngFile(path: string, parameter: string): GreyscaleImage {
  let bytes: Buffer;
  try {
    const size = statSync(path).size;
    if (size > PNG_FILE_MAX_BYTES) throw new ParameterError(parameter, `${JSON.stringify(path)}: file size: ${size} bytes exceeds ${PNG_FILE_MAX_BYTES}`);
    bytes = readFileSync(path);
  } catch (err) {
    if (err instanceof ParameterError) throw err;
    throw new UsageError(`${parameter}: cannot read ${JSON.stringify(path)} (${(err as NodeJS.ErrnoException).code ?? 'error'}); give a readable PNG file`);
  }
  return decodeGreyscalePng(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength), path, parameter);
}

/** Loads a PNG as a thickness map (TextureData, v = 0 at the bottom row of the image). */
export function readThicknessMapPng(path: string, parameter = '--thickness-map', options: ThicknessMapOptions = {}): TextureData {
  const img = readGreyscalePngFile(path, parameter);
  return thicknessMapFromGrey(img.width, img.height, img.grey, path, { thicknessMaxNm: options.thicknessMaxNm });
}

/** Encodes 8-bit RGBA pixels (row 0 at the top) as PNG bytes. */
export function encodePng(width: number, height: number, rgba: Uint8Array): Buffer {
  const png = new PNG({ width, height });
  png.data = Buffer.from(rgba.buffer, rgba.byteOffset, rgba.byteLength);
  return PNG.sync.write(png);
}
