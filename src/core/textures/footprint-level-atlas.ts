/**
 * Footprint levels packed into an atlas: the box means of a physical-amplitude reflectance table
 * R(Δ, cosθi) (buildPrefilteredReflectanceTexture) with each wide level sampled at fewer Δ
 * points than the table, so a film's levels take about a third of the bytes of the full stack.
 *
 * A level of width w varies along Δ no faster than a box of width w allows, so it needs samples
 * only every w / 4 or so. Levels 0 … F − 1 (F = ATLAS_FULL_LEVELS) keep the table's n samples,
 * level 0 being the table itself. From level F on the levels go in pairs; pair p = 1, 2, …
 * (levels F + 2(p − 1) and F + 2p − 1) has n / 2^p samples over the same Δ range [0, Δmax]. Its
 * narrower level is 2^(p + 2) texels wide, so the spacing, 2^p texels, is a quarter of the
 * width. The atlas is n texels wide and made of shelves of `rows` texel rows each:
 * - shelf l holds level l < F;
 * - shelf F holds pair 1, side by side;
 * - shelf F + 1 holds every later pair, at x = n − 4 · n / 2^p.
 *
 * Each level is a horizontal run of texels, and a lookup's coordinate stays on its texel
 * centres, so the GPU's bilinear filter never blends two levels. The shader reads a level where
 * footprintLevelAtlasPlacement puts it (reflectance-lookup.glsl).
 * Approximation (labelled): on a wide level, the linear blend between its samples, a quarter of
 * the level's width apart. test/unit/footprint-level-atlas.test.ts measures the lookup against
 * the exact box mean.
 */
import { ParameterError } from '../errors.js';
import type { TextureData } from './texture-data.js';
import { prefilterLevelWidthNm, prefilteredLevelTexels } from './reflectance-prefilter.js';

/** Levels the atlas keeps at the table's full Δ resolution (level 0, the table, included). */
export const ATLAS_FULL_LEVELS = 7;

/** Where level `level` of an atlas of width `width` (texels) lies: its first column, its sample count along Δ, its shelf. */
export interface AtlasPlacement {
  /** The level's first column (texels from the atlas's left edge). */
  offset: number;
  /** Its samples along Δ, spread evenly over [0, Δmax]: the table's width, or width / 2^p for pair p. */
  samples: number;
  /** Its shelf: the block of the table's rows (texel rows shelf · rows … shelf · rows + rows − 1). */
  shelf: number;
}

/** Placement of a level in the atlas (see the module comment). level: whole number ≥ 0; width: the table's Δ samples. */
export function footprintLevelAtlasPlacement(level: number, width: number): AtlasPlacement {
  if (level < ATLAS_FULL_LEVELS) return { offset: 0, samples: width, shelf: level };
  const p = Math.floor((level - ATLAS_FULL_LEVELS) / 2) + 1;
  const samples = width >> p;
  const second = (level - ATLAS_FULL_LEVELS) % 2;
  return { offset: (p === 1 ? 0 : width - 4 * samples) + second * samples, samples, shelf: ATLAS_FULL_LEVELS + (p === 1 ? 0 : 1) };
}

/** The atlas's shelves (row blocks of the table's height) for `levels` levels. */
export function footprintLevelAtlasShelves(levels: number): number {
  return levels <= ATLAS_FULL_LEVELS ? levels : ATLAS_FULL_LEVELS + (levels > ATLAS_FULL_LEVELS + 2 ? 2 : 1);
}

/**
 * Whether a table of `width` Δ samples and `levels` levels fits the atlas: the width a power of
 * two (every pair's samples a whole number) and the last pair at least 2 samples.
 */
export function fitsFootprintLevelAtlas(width: number, levels: number): boolean {
  if (!Number.isInteger(width) || width < 2 || (width & (width - 1)) !== 0) return false;
  return levels <= ATLAS_FULL_LEVELS || footprintLevelAtlasPlacement(levels - 1, width).samples >= 2;
}

/**
 * The footprint levels of `reflectance` (u axis Δ from 0 nm, rows of any quantity, every row's
 * first width `firstFootprintNm` nm) packed into the atlas: width × rows · shelves RGBA texels.
 * Levels below ATLAS_FULL_LEVELS are buildPrefilteredReflectanceTexture's, texel for texel
 * (level-major); a wider level l at sample i holds the box mean R̄(Δᵢ, w_l) of the running
 * integral (linear between texels, odd in Δ, held beyond Δmax: the same box as the full stack's)
 * at Δᵢ = i · Δmax / (samples − 1), in double before the store.
 * levels: whole number in [2, 64]. ParameterError when the table does not fit
 * (fitsFootprintLevelAtlas) or a width is not positive.
 */
export function buildFootprintLevelAtlas(reflectance: TextureData, firstFootprintNm: number, levels: number): TextureData {
  const { width: n, height: h } = reflectance;
  if (!Number.isInteger(levels) || levels < 2 || levels > 64) throw new ParameterError('levels', `must be a whole number in [2, 64], got ${levels}`);
  if (!(firstFootprintNm > 0)) throw new ParameterError('firstFootprintNm', `must be a positive width in nm, got ${firstFootprintNm}`);
  if (!fitsFootprintLevelAtlas(n, levels)) throw new ParameterError('reflectance', `must have a power-of-two width with at least 2 samples on its widest level to pack ${levels} levels, got ${n}`);
  const full = Math.min(levels, ATLAS_FULL_LEVELS);
  const shelves = footprintLevelAtlasShelves(levels);
  // the full levels, level-major, are the atlas's first shelves: built in place, the rest after them
  const { data, integral } = prefilteredLevelTexels(reflectance, new Array<number>(h).fill(firstFootprintNm), Math.max(full, 2), 'level-major', shelves - Math.max(full, 2));
  if (levels > ATLAS_FULL_LEVELS) {
    const I = integral.data;
    const stepNm = (reflectance.uAxis.max - reflectance.uAxis.min) / (n - 1);
    const maxSamples = n >> 1;
    const iH = new Int32Array(maxSamples), iL = new Int32Array(maxSamples), fH = new Float64Array(maxSamples), fL = new Float64Array(maxSamples), sL = new Float64Array(maxSamples);
    for (let l = ATLAS_FULL_LEVELS; l < levels; l++) {
      const { offset, samples, shelf } = footprintLevelAtlasPlacement(l, n);
      const wNm = prefilterLevelWidthNm(firstFootprintNm, l), half = (0.5 * wNm) / stepNm, inv = 1 / wNm;
      const spacing = (n - 1) / (samples - 1);
      // I at x ± half texels, linear between texels: odd below 0, held beyond n − 1
      for (let i = 0; i < samples; i++) {
        const x = i * spacing;
        const hi = Math.min(x + half, n - 1), a = Math.min(Math.abs(x - half), n - 1);
        iH[i] = Math.min(Math.floor(hi), n - 2); fH[i] = hi - iH[i];
        iL[i] = Math.min(Math.floor(a), n - 2); fL[i] = a - iL[i];
        sL[i] = x - half < 0 ? -1 : 1;
      }
      for (let j = 0; j < h; j++) {
        const row = j * n * 4, out = ((shelf * h + j) * n + offset) * 4;
        for (let i = 0; i < samples; i++) {
          const h0 = row + iH[i] * 4, l0 = row + iL[i] * 4, o = out + i * 4, fh = fH[i], fl = fL[i], sl = sL[i];
          for (let c = 0; c < 4; c++) {
            const upper = I[h0 + c] + (I[h0 + 4 + c] - I[h0 + c]) * fh;
            const lower = sl * (I[l0 + c] + (I[l0 + 4 + c] - I[l0 + c]) * fl);
            data[o + c] = (upper - lower) * inv;
          }
        }
      }
    }
  }
  return {
    ...reflectance,
    name: `${reflectance.name}-level-atlas`,
    description: `${reflectance.name} box-filtered along Δ at ${levels} footprint levels, packed (levels ≥ ${ATLAS_FULL_LEVELS} at fewer Δ samples)`,
    height: h * shelves,
    data,
    vAxis: { quantity: 'row', unit: '1', min: 0, max: h * shelves - 1, samples: h * shelves, label: `shelf · ${h} + row j (footprintLevelAtlasPlacement)` },
    meta: { ...reflectance.meta, prefilteredOf: reflectance.name, levels, firstFootprintNm: String(firstFootprintNm), layout: 'atlas', atlasFullLevels: ATLAS_FULL_LEVELS, shelves },
  };
}
