/**
 * Global textures (paper §3.1, Fig. 6a, Fig. 12): the film thickness over the surface,
 * normalised to [0, 1] of thicknessMaxNm (default 1400 nm, the paper's range). Channel R holds
 * the normalised thickness t; d = t · thicknessMaxNm (the renderer multiplies by its uniform).
 * Texture coordinates: u across, v up (v = 1 at the top of a three.js sphere).
 *
 * The distributions are procedural approximations of what soap films show, not solutions of
 * the drainage equations:
 * - drainage: gravity thins the top; t grows like √(depth) from a thin (black-film) cap,
 *   with weak horizontal waves (a Mysels-style vertical film profile, approximated);
 * - swirl: turbulent marbling, domain-warped value noise (deterministic);
 * - rings: concentric interference rings around the top pole, as on a bubble seen from above.
 */
import { checkChoice, checkInteger, checkNumber, ParameterError } from '../errors.js';
import type { TextureData } from './texture-data.js';

export const THICKNESS_MAX_NM = 1400;
export const THICKNESS_MAP_NAMES = ['drainage', 'swirl', 'rings'] as const;
export type ThicknessMapName = (typeof THICKNESS_MAP_NAMES)[number];

function wrap(name: string, description: string, w: number, h: number, t: Float32Array, thicknessMaxNm: number, extra: Record<string, unknown> = {}): TextureData {
  const data = new Float32Array(w * h * 4);
  for (let k = 0; k < w * h; k++) { data[4 * k] = t[k]; data[4 * k + 1] = t[k]; data[4 * k + 2] = t[k]; data[4 * k + 3] = 1; }
  return {
    name: `thickness-${name}`, description, width: w, height: h, data,
    uAxis: { quantity: 'u', unit: '1', min: 0, max: 1, samples: w, label: 'surface u' },
    vAxis: { quantity: 'v', unit: '1', min: 0, max: 1, samples: h, label: 'surface v' },
    channels: ['thickness_normalised', 'thickness_normalised', 'thickness_normalised', 'unused'],
    meta: { thicknessMaxNm, thickness: 'd_nm = thicknessMaxNm · R', ...extra },
  };
}

/** Deterministic lattice hash in [0, 1) (integer arithmetic, same on every platform). */
function hash2(ix: number, iy: number, seed: number): number {
  let hh = (Math.imul(ix, 374761393) + Math.imul(iy, 668265263) + Math.imul(seed, 982451653)) | 0;
  hh = Math.imul(hh ^ (hh >>> 13), 1274126177);
  hh ^= hh >>> 16;
  return (hh >>> 0) / 4294967296;
}

/** Smooth value noise, periodic with period `period` lattice cells along x (seamless in u). */
function valueNoise(x: number, y: number, period: number, seed: number): number {
  const ix = Math.floor(x), iy = Math.floor(y);
  const fx = x - ix, fy = y - iy;
  const sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const px = ((ix % period) + period) % period, qx = (px + 1) % period;
  const a = hash2(px, iy, seed), b = hash2(qx, iy, seed), c = hash2(px, iy + 1, seed), d = hash2(qx, iy + 1, seed);
  return (a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy;
}

function fbm(x: number, y: number, period: number, seed: number, octaves: number): number {
  let sum = 0, amp = 0.5, norm = 0;
  for (let o = 0; o < octaves; o++) {
    sum += amp * valueNoise(x, y, period, seed + o);
    norm += amp; amp *= 0.5; x *= 2; y *= 2; period *= 2;
  }
  return sum / norm;
}

export interface ThicknessMapOptions {
  /** Texels along u and v (default 256, 2 … 4096). */
  size?: number;
  /** Thickness that t = 1 stands for, nm (default 1400). */
  thicknessMaxNm?: number;
}

/** Builds one of the procedural thickness distributions (THICKNESS_MAP_NAMES). */
export function buildThicknessMap(name: ThicknessMapName, options: ThicknessMapOptions = {}): TextureData {
  checkChoice('thicknessMap', name, THICKNESS_MAP_NAMES);
  const n = checkInteger('size', options.size ?? 256, 2, 4096);
  const thicknessMaxNm = checkNumber('thicknessMaxNm', options.thicknessMaxNm ?? THICKNESS_MAX_NM, { min: 0, max: 100000, minExclusive: true, unit: 'nm' });
  const t = new Float32Array(n * n);
  for (let j = 0; j < n; j++) {
    const v = j / (n - 1);
    for (let i = 0; i < n; i++) {
      const u = i / (n - 1);
      let value: number;
      if (name === 'drainage') {
        // depth below the top pole, 0 … 1; √depth profile from a 20 nm cap to ~1 (bottom)
        const depth = 1 - v;
        const wave = 0.04 * Math.sin(2 * Math.PI * (3 * u + 2 * depth)) * Math.sqrt(depth);
        value = 0.015 + 0.95 * Math.sqrt(depth) + wave;
      } else if (name === 'swirl') {
        const x = u * 4, y = v * 4;
        const wx = fbm(x, y, 4, 11, 4), wy = fbm(x + 5.2, y + 1.3, 4, 23, 4);
        value = 0.1 + 0.8 * fbm(x + 3 * wx, y + 3 * wy, 4, 37, 5);
        value = 0.5 + (value - 0.5) * 1.6;
      } else {
        // rings around the top pole: distance from the pole is 1 − v on a sphere
        const r = 1 - v;
        value = 0.5 + 0.35 * Math.cos(2 * Math.PI * 6 * r * r) + 0.1 * (r - 0.5);
      }
      t[j * n + i] = Math.min(1, Math.max(0, value));
    }
  }
  const descriptions: Record<ThicknessMapName, string> = {
    drainage: 'Gravity drainage: thin at the top, sqrt(depth) profile (approximation)',
    swirl: 'Swirling turbulence: domain-warped noise (approximation)',
    rings: 'Concentric rings around the top pole',
  };
  return wrap(name, descriptions[name], n, n, t, thicknessMaxNm, { distribution: name });
}

/**
 * A user's thickness map from grey levels in [0, 1] (row 0 = top of the image, as PNG stores
 * it; flipped here so row 0 is v = 0). Values outside [0, 1] or non-finite are rejected.
 */
export function thicknessMapFromGrey(width: number, height: number, grey: ArrayLike<number>, source: string, options: { thicknessMaxNm?: number } = {}): TextureData {
  checkInteger('width', width, 1, 16384);
  checkInteger('height', height, 1, 16384);
  if (grey.length !== width * height) throw new ParameterError('grey', `must have width·height = ${width * height} values, got ${grey.length}`);
  const thicknessMaxNm = checkNumber('thicknessMaxNm', options.thicknessMaxNm ?? THICKNESS_MAX_NM, { min: 0, max: 100000, minExclusive: true, unit: 'nm' });
  const t = new Float32Array(width * height);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const g = grey[(height - 1 - j) * width + i];
      if (!(g >= 0 && g <= 1)) throw new ParameterError('grey', `values must be in [0, 1], got ${g} at (${i}, ${height - 1 - j})`);
      t[j * width + i] = g;
    }
  }
  return wrap('user', `User thickness map from ${source}`, width, height, t, thicknessMaxNm, { distribution: 'user', source });
}
