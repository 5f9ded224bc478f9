/**
 * Micro OPD tables (paper §3.1, Fig. 4, Fig. 6b, Fig. 9): the part of the OPD that one
 * direction D (the light L or the eye E) fixes, indexed by u = D·N ∈ [0, 1] and
 * v = D·U ∈ [−1, 1] (N normal, U the structure's tangent), without the global scale (film
 * thickness or pitch), normalised to [0, 1]:
 *   texel = (Δ/scale − offset) / range,   so   Δ = scale · (offset + range · texel),
 * with offset and range in the descriptor's meta (`opdPerNmOffset`, `opdPerNmRange`).
 * Channel G is 1 where the direction couples into the structure and 0 where it does not
 * (total internal reflection at a film): there the point reflects as a single wave.
 *
 * Texels outside the unit disc (u² + v² > 1) are not directions; they hold the value of the
 * formula continued there, so bilinear lookups at the rim stay smooth.
 */
import { checkInteger, checkNumber } from '../errors.js';
import { checkIndex, thinFilmOpdInPerNm, thinFilmOpdOutPerNm } from '../optics/thin-film.js';
import { gratingOpdPerNm } from '../optics/grating.js';
import { textureFingerprint, type TextureData } from './texture-data.js';

export interface MicroOpdTables {
  readonly opdIn: TextureData;
  readonly opdOut: TextureData;
}

export interface MicroTableSize {
  /** Samples along D·N (default 128, 2 … 4096). */
  cosSamples?: number;
  /** Samples along D·U (default 128, 2 … 4096). */
  tangentSamples?: number;
}

function size(s: MicroTableSize): { w: number; h: number } {
  return { w: checkInteger('cosSamples', s.cosSamples ?? 128, 2, 4096), h: checkInteger('tangentSamples', s.tangentSamples ?? 128, 2, 4096) };
}

/** Fills a table from f(D·N, D·U) → Δ/scale (NaN = does not couple) and normalises it. */
function tabulate(name: string, description: string, direction: 'L' | 'E', w: number, h: number, f: (dn: number, du: number) => number, meta: Record<string, unknown>): TextureData {
  const raw = new Float64Array(w * h);
  let lo = Infinity, hi = -Infinity;
  for (let j = 0; j < h; j++) {
    const du = -1 + (2 * j) / (h - 1);
    for (let i = 0; i < w; i++) {
      const v = f(i / (w - 1), du);
      raw[j * w + i] = v;
      if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    }
  }
  if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
  const range = hi > lo ? hi - lo : 1;
  const data = new Float32Array(w * h * 4);
  for (let k = 0; k < w * h; k++) {
    const v = raw[k];
    const ok = Number.isFinite(v);
    data[4 * k] = ok ? (v - lo) / range : 0;
    data[4 * k + 1] = ok ? 1 : 0;
    data[4 * k + 3] = 1;
  }
  return {
    name, description, width: w, height: h, data,
    uAxis: { quantity: `${direction}·N`, unit: '1', min: 0, max: 1, samples: w, label: `${direction}·N` },
    vAxis: { quantity: `${direction}·U`, unit: '1', min: -1, max: 1, samples: h, label: `${direction}·U` },
    channels: ['opd_normalised', 'couples', 'unused', 'unused'],
    meta: { ...meta, opdPerNmOffset: lo, opdPerNmRange: range, opd: 'Δ = scale_nm · (opdPerNmOffset + opdPerNmRange · R)' },
  };
}

/**
 * Thin-film tables: Δin/d (eq. 9) over (L·N, L·U) and Δout/d (eq. 10) over (E·N, E·U), for a
 * film of index nFilm in a medium nOutside (both in (0, 10]). The scale is the film thickness
 * in nm (global texture). sinθ = √(1 − (D·N)²): a film is isotropic, so D·U does not enter.
 */
export function buildThinFilmOpdTables(nFilm: number, nOutside = 1, s: MicroTableSize = {}): MicroOpdTables {
  checkIndex('nFilm', nFilm);
  checkIndex('nOutside', nOutside);
  const { w, h } = size(s);
  const sinOf = (dn: number) => Math.sqrt(Math.max(0, 1 - dn * dn));
  const meta = { structure: 'thin-film', nFilm, nOutside, scale: 'film thickness d in nm (global texture)' };
  return registerFormula({ kind: 'thin-film', nFilm, nOutside }, {
    opdIn: tabulate('thin-film-opd-in', 'Δin/d of a thin film, paper eq. 9, normalised', 'L', w, h, (dn) => thinFilmOpdInPerNm(sinOf(dn), nFilm, nOutside), { ...meta, equation: 'paper eq. 9' }),
    opdOut: tabulate('thin-film-opd-out', 'Δout/d of a thin film, paper eq. 10, normalised', 'E', w, h, (dn) => thinFilmOpdOutPerNm(sinOf(dn), nFilm, nOutside), { ...meta, equation: 'paper eq. 10' }),
  });
}

/**
 * Grating tables: Δ/d = D·τ (eq. 11, common sign dropped, see grating.ts) with τ = U, over
 * (D·N, D·U), normalised from [−1, 1]. The scale is the pitch in nm. Exact under bilinear lookup
 * (the function is linear in D·U).
 */
export function buildGratingOpdTables(s: MicroTableSize = {}): MicroOpdTables {
  const { w, h } = size(s);
  const meta = { structure: 'grating', scale: 'grating pitch d in nm', equation: 'paper eq. 11' };
  return registerFormula({ kind: 'grating' }, {
    opdIn: tabulate('grating-opd-in', 'Δin/d of a grating along U, paper eq. 11, normalised', 'L', w, h, (_dn, du) => gratingOpdPerNm(du), meta),
    opdOut: tabulate('grating-opd-out', 'Δout/d of a grating along U, paper eq. 11, normalised', 'E', w, h, (_dn, du) => gratingOpdPerNm(du), meta),
  });
}

/** Recovers Δ/scale from a normalised texel value (the inverse of the table's normalisation). */
export function microOpdPerNm(table: TextureData, texel: number): number {
  const offset = checkNumber('opdPerNmOffset', table.meta.opdPerNmOffset);
  const range = checkNumber('opdPerNmRange', table.meta.opdPerNmRange);
  return offset + range * texel;
}

/**
 * Direction-independent tables: Δ/scale = opdPerNmIn (light) + opdPerNmOut (eye) everywhere.
 * For structures whose reflectance texture is indexed by a structure scale instead of an OPD
 * (the multilayer table R(s, cosθi) of fresnel-texture.ts: the angle dependence is inside that
 * texture), so that Δ = scale · (in + out) carries s through the generic material unchanged.
 */
export function buildConstantOpdTables(opdPerNmIn: number, opdPerNmOut: number, s: MicroTableSize = { cosSamples: 2, tangentSamples: 2 }): MicroOpdTables {
  checkNumber('opdPerNmIn', opdPerNmIn);
  checkNumber('opdPerNmOut', opdPerNmOut);
  const { w, h } = size(s);
  const meta = { structure: 'constant', scale: 'structure scale (the reflectance texture’s u axis)' };
  return registerFormula({ kind: 'constant', opdPerNmIn, opdPerNmOut }, {
    opdIn: tabulate('constant-opd-in', 'Direction-independent Δin/scale', 'L', w, h, () => opdPerNmIn, meta),
    opdOut: tabulate('constant-opd-out', 'Direction-independent Δout/scale', 'E', w, h, () => opdPerNmOut, meta),
  });
}

/**
 * The closed form a pair of micro OPD tables samples, when the tables are this module's own
 * output and unchanged: a thin film (eq. 9, 10, with its indices), a grating (eq. 11: Δ/d = D·U
 * in and out) or a constant. A renderer may evaluate the formula instead of reading the table:
 * the same function without a texture fetch or the bilinear interpolation error.
 */
export type MicroOpdFormula =
  | { readonly kind: 'thin-film'; readonly nFilm: number; readonly nOutside: number }
  | { readonly kind: 'grating' }
  | { readonly kind: 'constant'; readonly opdPerNmIn: number; readonly opdPerNmOut: number };

/** Fingerprint of a table's texels and meta: edits in place after building change it. */
/** The texels a renderer reads (channels 0 and 1: the normalised Δ/scale and its coupling; 2 and 3 are unused) and the normalisation. */
const tableFingerprint = (t: TextureData) => textureFingerprint(t, ['opdPerNmOffset', 'opdPerNmRange'], 2);

const formulas = new WeakMap<TextureData, { formula: MicroOpdFormula; fingerprint: number }>();

function registerFormula(formula: MicroOpdFormula, tables: MicroOpdTables): MicroOpdTables {
  for (const t of [tables.opdIn, tables.opdOut]) formulas.set(t, { formula, fingerprint: tableFingerprint(t) });
  return tables;
}

/**
 * The formula behind tables built by buildThinFilmOpdTables, buildGratingOpdTables or
 * buildConstantOpdTables, or null for any other tables, including those edited in place since
 * (the channels a renderer reads, 0 and 1, or the meta), loaded from files or read from
 * textures. Cost: one pass over those channels.
 */
export function microOpdFormula(tables: MicroOpdTables): MicroOpdFormula | null {
  const a = formulas.get(tables.opdIn), b = formulas.get(tables.opdOut);
  if (!a || !b || a.formula !== b.formula) return null;
  if (tableFingerprint(tables.opdIn) !== a.fingerprint || tableFingerprint(tables.opdOut) !== b.fingerprint) return null;
  return a.formula;
}
