/**
 * Human-readable PNG previews of the textures, in the manner of the paper's Fig. 6, 7 and 9:
 * the texture drawn over labelled axes, with a colour bar for scalar tables. Previews are for
 * people; the float data (EXR / raw float32) is what engines read.
 */
import { linearSRGBTo8Bit } from '../../core/index.js';
import type { TextureData } from '../../core/index.js';
import { Raster } from './raster.js';

const INK = [20, 20, 20];
const GRID = [120, 120, 120];

/** Ticks at 1, 2 or 5 × 10^k covering [min, max]. */
export function niceTicks(min: number, max: number, target = 6): number[] {
  if (!(max > min)) return [min];
  const raw = (max - min) / target;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((f) => f * p).find((s) => s >= raw) ?? 10 * p;
  const ticks: number[] = [];
  for (let t = Math.ceil(min / step - 1e-9) * step; t <= max + 1e-9 * step; t += step) ticks.push(Math.abs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

function fmt(v: number): string {
  if (Number.isInteger(v)) return String(v);
  return Number(v.toPrecision(3)).toString();
}

/** Approximation of the viridis colour map by 5 control points, linear in sRGB 8-bit. */
function viridis(t: number): number[] {
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  const x = Math.min(1, Math.max(0, t)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x)), f = x - i;
  return stops[i].map((a, k) => Math.round(a + (stops[i + 1][k] - a) * f));
}

export interface PreviewOptions {
  title: string;
  /** 'colour': the texels are linear sRGB. 'scalar': channel R through a colour map. */
  kind: 'colour' | 'scalar';
  /** For scalar tables: maps a texel value to the physical value printed on the colour bar. */
  scalarToValue?: (t: number) => number;
  scalarLabel?: string;
  /** Plot area size in pixels. */
  plotWidth?: number;
  plotHeight?: number;
  /** Draw channel R as a curve instead of an image (1-row textures). */
  curve?: boolean;
}

/** Draws a preview of `tex` and returns the raster. */
export function renderPreview(tex: TextureData, o: PreviewOptions): Raster {
  const pw = o.plotWidth ?? 600, ph = o.plotHeight ?? (o.curve ? 200 : 300);
  const left = 64, top = 30, bottom = 44, right = o.kind === 'scalar' && !o.curve ? 110 : 20;
  const img = new Raster(Math.max(left + pw + right, left + Raster.textWidth(o.title) + 10), top + ph + bottom);
  img.text(left, 8, o.title, INK);
  const { width: w, height: h } = tex;
  // Scalar range for the colour map: the stored values' own range.
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < w * h; k++) { const v = tex.data[4 * k]; if (v < lo) lo = v; if (v > hi) hi = v; }
  if (!(hi > lo)) hi = lo + 1;
  if (o.curve) {
    let prev: [number, number] | null = null;
    for (let x = 0; x < pw; x++) {
      const i = Math.min(w - 1, Math.round((x * (w - 1)) / (pw - 1)));
      const v = tex.data[4 * i];
      const y = top + ph - 1 - Math.round(((v - Math.min(0, lo)) / (Math.max(1, hi) - Math.min(0, lo))) * (ph - 1));
      if (prev) img.line(prev[0], prev[1], left + x, y, [200, 40, 40]);
      prev = [left + x, y];
    }
  } else {
    for (let py = 0; py < ph; py++) {
      // plot row 0 is the top: the v axis maximum
      const j0 = Math.floor(((ph - 1 - py) * h) / ph);
      for (let px = 0; px < pw; px++) {
        // box filter over the texels this pixel covers along u
        const i0 = Math.floor((px * w) / pw), i1 = Math.max(i0 + 1, Math.floor(((px + 1) * w) / pw));
        let r = 0, g = 0, b = 0;
        for (let i = i0; i < i1; i++) { const q = 4 * (j0 * w + i); r += tex.data[q]; g += tex.data[q + 1]; b += tex.data[q + 2]; }
        const n = i1 - i0;
        const rgb = o.kind === 'colour' ? linearSRGBTo8Bit([r / n, g / n, b / n]) : viridis((r / n - lo) / (hi - lo));
        img.setPixel(left + px, top + py, rgb);
      }
    }
  }
  // frame
  img.line(left - 1, top - 1, left + pw, top - 1, INK); img.line(left - 1, top + ph, left + pw, top + ph, INK);
  img.line(left - 1, top - 1, left - 1, top + ph, INK); img.line(left + pw, top - 1, left + pw, top + ph, INK);
  // u axis ticks
  const u = tex.uAxis;
  for (const t of niceTicks(u.min, u.max)) {
    const x = left + Math.round(((t - u.min) / (u.max - u.min)) * (pw - 1));
    img.line(x, top + ph, x, top + ph + 4, INK);
    const s = fmt(t);
    img.text(x - Math.floor(Raster.textWidth(s) / 2), top + ph + 6, s, INK);
  }
  img.text(left + Math.floor((pw - Raster.textWidth(u.label)) / 2), top + ph + 24, u.label, INK);
  // v axis ticks (or the curve's value axis)
  const v = o.curve ? { min: Math.min(0, lo), max: Math.max(1, hi), label: o.scalarLabel ?? 'value', samples: 2 } : tex.vAxis;
  const vTicks = !o.curve && tex.vAxis.quantity === 'waves' ? [1, ...niceTicks(1, v.max).filter((t) => t > 1)] : niceTicks(v.min, v.max);
  for (const t of vTicks) {
    let y: number;
    if (!o.curve && tex.vAxis.quantity === 'waves') {
      // rows are whole m: the tick sits at the row's centre
      const row = t - v.min;
      y = top + ph - 1 - Math.round(((row + 0.5) * ph) / h);
    } else y = top + ph - 1 - Math.round(((t - v.min) / (v.max - v.min)) * (ph - 1));
    img.line(left - 5, y, left - 1, y, INK);
    const s = fmt(t);
    img.text(left - 7 - Raster.textWidth(s), y - 6, s, INK);
  }
  img.textVertical(6, top + Math.floor((ph + Raster.textWidth(v.label)) / 2), v.label, INK);
  if (o.curve) {
    for (const t of niceTicks(v.min, v.max)) {
      const y = top + ph - 1 - Math.round(((t - v.min) / (v.max - v.min)) * (ph - 1));
      for (let x = left; x < left + pw; x += 4) img.setPixel(x, y, GRID);
    }
  }
  // colour bar for scalar images, labelled in physical units
  if (o.kind === 'scalar' && !o.curve) {
    const bx = left + pw + 14, bw = 14;
    for (let py = 0; py < ph; py++) img.fillRect(bx, top + py, bw, 1, viridis(1 - py / (ph - 1)));
    const toValue = o.scalarToValue ?? ((t: number) => t);
    const vLo = toValue(lo), vHi = toValue(hi);
    for (const t of niceTicks(Math.min(vLo, vHi), Math.max(vLo, vHi), 5)) {
      const y = top + ph - 1 - Math.round(((t - vLo) / (vHi - vLo)) * (ph - 1));
      img.line(bx + bw, y, bx + bw + 3, y, INK);
      img.text(bx + bw + 5, y - 6, fmt(t), INK);
    }
    if (o.scalarLabel) img.textVertical(bx + bw + 50, top + Math.floor((ph + Raster.textWidth(o.scalarLabel)) / 2), o.scalarLabel, INK);
  }
  return img;
}
