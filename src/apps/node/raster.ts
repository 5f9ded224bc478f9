/**
 * A minimal 8-bit RGBA raster for texture previews: fill, pixel, line, bitmap text (X.Org
 * misc-fixed 6x13). Only what the previews need.
 */
import { FONT_GLYPHS, FONT_HEIGHT, FONT_WIDTH } from '../../data/bitmap-font-6x13.js';

export class Raster {
  readonly data: Uint8Array;
  constructor(readonly width: number, readonly height: number, background: readonly number[] = [255, 255, 255]) {
    this.data = new Uint8Array(width * height * 4);
    this.fillRect(0, 0, width, height, background);
  }

  setPixel(x: number, y: number, rgb: readonly number[]): void {
    if (x < 0 || y < 0 || x >= this.width || y >= this.height) return;
    const o = (y * this.width + x) * 4;
    this.data[o] = rgb[0]; this.data[o + 1] = rgb[1]; this.data[o + 2] = rgb[2]; this.data[o + 3] = 255;
  }

  fillRect(x: number, y: number, w: number, h: number, rgb: readonly number[]): void {
    for (let j = y; j < y + h; j++) for (let i = x; i < x + w; i++) this.setPixel(i, j, rgb);
  }

  /** Axis-aligned or diagonal line by Bresenham. */
  line(x0: number, y0: number, x1: number, y1: number, rgb: readonly number[]): void {
    const dx = Math.abs(x1 - x0), dy = -Math.abs(y1 - y0);
    const sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    let err = dx + dy;
    for (;;) {
      this.setPixel(x0, y0, rgb);
      if (x0 === x1 && y0 === y1) break;
      const e2 = 2 * err;
      if (e2 >= dy) { err += dy; x0 += sx; }
      if (e2 <= dx) { err += dx; y0 += sy; }
    }
  }

  /** Width in pixels of `text` in the bitmap font. */
  static textWidth(text: string): number {
    return [...text].length * FONT_WIDTH;
  }

  /** Draws text with its top-left corner at (x, y); unknown characters draw as '?'. */
  text(x: number, y: number, text: string, rgb: readonly number[] = [0, 0, 0]): void {
    let cx = x;
    for (const ch of text) {
      const rows = FONT_GLYPHS[ch] ?? FONT_GLYPHS['?'];
      for (let r = 0; r < FONT_HEIGHT; r++) for (let c = 0; c < FONT_WIDTH; c++) if ((rows[r] >> (FONT_WIDTH - 1 - c)) & 1) this.setPixel(cx + c, y + r, rgb);
      cx += FONT_WIDTH;
    }
  }

  /** Text rotated 90° counter-clockwise (reads bottom to top), its baseline-left at (x, y). */
  textVertical(x: number, y: number, text: string, rgb: readonly number[] = [0, 0, 0]): void {
    let cy = y;
    for (const ch of text) {
      const rows = FONT_GLYPHS[ch] ?? FONT_GLYPHS['?'];
      for (let r = 0; r < FONT_HEIGHT; r++) for (let c = 0; c < FONT_WIDTH; c++) if ((rows[r] >> (FONT_WIDTH - 1 - c)) & 1) this.setPixel(x + r, cy - c, rgb);
      cy -= FONT_WIDTH;
    }
  }
}
