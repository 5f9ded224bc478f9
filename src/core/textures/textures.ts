/**
 * The default texture set of the paper's Fig. 3 for one structure, built in one call.
 */
import { buildIntensityTexture } from './intensity-texture.js';
import { buildGratingOpdTables, buildThinFilmOpdTables, type MicroOpdTables } from './micro-opd-texture.js';
import { buildReflectanceTexture, type ReflectanceTextureOptions } from './reflectance-texture.js';
import { buildThicknessMap, THICKNESS_MAP_NAMES } from './thickness-maps.js';
import type { TextureData } from './texture-data.js';

export interface DefaultTextureSet {
  reflectance: TextureData;
  thinFilm: MicroOpdTables;
  grating: MicroOpdTables;
  intensity: TextureData;
  thickness: TextureData[];
}

/**
 * Every default texture: R(Δ, m) under E, thin-film tables for a soap film (n_f 1.33 in air),
 * grating tables, the sinc² table and the three procedural thickness maps.
 */
export function buildDefaultTextures(options: { nFilm?: number; nOutside?: number; reflectance?: ReflectanceTextureOptions } = {}): DefaultTextureSet {
  return {
    reflectance: buildReflectanceTexture(options.reflectance),
    thinFilm: buildThinFilmOpdTables(options.nFilm ?? 1.33, options.nOutside ?? 1),
    grating: buildGratingOpdTables(),
    intensity: buildIntensityTexture(),
    thickness: THICKNESS_MAP_NAMES.map((n) => buildThicknessMap(n)),
  };
}

/** The textures a slider rebuilds (everything but the reflectance texture), for timing. */
export function buildLiveTextures(nFilm = 1.33, nOutside = 1): { thinFilm: MicroOpdTables; grating: MicroOpdTables; intensity: TextureData } {
  return { thinFilm: buildThinFilmOpdTables(nFilm, nOutside), grating: buildGratingOpdTables(), intensity: buildIntensityTexture() };
}
