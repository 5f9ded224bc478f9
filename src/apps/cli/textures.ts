/**
 * `structural-color textures --out DIR`: every texture of the paper's Fig. 3 as a PNG preview,
 * OpenEXR and raw float32, with manifest.json (see src/node/texture-export.ts).
 */
import type { Command } from 'commander';
import { checkInteger, checkNumber } from '../../core/index.js';
import { parseIlluminant } from '../../core/index.js';
import { buildIntensityTexture } from '../../core/index.js';
import { buildGratingOpdTables, buildThinFilmOpdTables, microOpdPerNm } from '../../core/index.js';
import { buildReflectanceTexture, DEFAULT_MAX_WAVES, DEFAULT_OPD_MAX_NM, DEFAULT_OPD_SAMPLES } from '../../core/index.js';
import { buildThicknessMap, THICKNESS_MAP_NAMES } from '../../core/index.js';
import { checkIndex } from '../../core/index.js';
import type { TextureData } from '../../core/index.js';
import { readThicknessMapPng } from '../node/png.js';
import { exportTextures, type ExportItem } from '../node/texture-export.js';
import { action, parseNumberOption } from './errors.js';

interface TexturesOptions {
  out: string;
  thicknessMap?: string;
  nFilm?: string;
  nOutside?: string;
  illuminant: string;
  maxWaves?: string;
  opdMaxNm?: string;
  opdSamples?: string;
}

function microItem(t: TextureData, title: string, label: string): ExportItem {
  return { texture: t, preview: { title, kind: 'scalar', scalarToValue: (v) => microOpdPerNm(t, v), scalarLabel: label, plotWidth: 300, plotHeight: 300 } };
}

function thicknessItem(t: TextureData): ExportItem {
  const maxNm = t.meta.thicknessMaxNm as number;
  return { texture: t, preview: { title: `Global texture: ${t.description}`, kind: 'scalar', scalarToValue: (v) => v * maxNm, scalarLabel: 'thickness d (nm)', plotWidth: 300, plotHeight: 300 } };
}

/** Builds the export list from raw option strings (validation happens before anything is built). */
export function textureItems(o: Omit<TexturesOptions, 'out'>): ExportItem[] {
  const nFilm = checkIndex('--n-film', parseNumberOption('--n-film', o.nFilm) ?? 1.33);
  const nOutside = checkIndex('--n-outside', parseNumberOption('--n-outside', o.nOutside) ?? 1);
  const illuminant = parseIlluminant(o.illuminant, '--illuminant');
  const maxWaves = checkInteger('--max-waves', parseNumberOption('--max-waves', o.maxWaves) ?? DEFAULT_MAX_WAVES, 1, 256);
  const opdMaxNm = checkNumber('--opd-max-nm', parseNumberOption('--opd-max-nm', o.opdMaxNm) ?? DEFAULT_OPD_MAX_NM, { min: 0, max: 1e6, minExclusive: true, unit: 'nm' });
  const opdSamples = checkInteger('--opd-samples', parseNumberOption('--opd-samples', o.opdSamples) ?? DEFAULT_OPD_SAMPLES, 2, 8192);
  const user = o.thicknessMap === undefined ? undefined : readThicknessMapPng(o.thicknessMap, '--thickness-map');
  const reflectance = buildReflectanceTexture({ opdMaxNm, maxWaves, opdSamples, illuminant });
  const film = buildThinFilmOpdTables(nFilm, nOutside);
  const grating = buildGratingOpdTables();
  const items: ExportItem[] = [
    { texture: reflectance, preview: { title: `Reflectance R(Δ, m), ${maxWaves} rows, illuminant ${illuminant.name} (paper Fig. 7)`, kind: 'colour', plotWidth: 800, plotHeight: Math.max(64, Math.min(512, maxWaves * 10)) } },
    microItem(film.opdIn, `Thin film Δin/d, n_f ${nFilm}, n_a ${nOutside} (eq. 9)`, 'Δin / d'),
    microItem(film.opdOut, `Thin film Δout/d, n_f ${nFilm}, n_a ${nOutside} (eq. 10)`, 'Δout / d'),
    microItem(grating.opdIn, 'Grating Δin/d = L·τ (eq. 11, Fig. 9)', 'Δin / d'),
    microItem(grating.opdOut, 'Grating Δout/d = E·τ (eq. 11, Fig. 9)', 'Δout / d'),
    { texture: buildIntensityTexture(), preview: { title: 'Intensity sin²x/x², x = πu (eq. 12)', kind: 'scalar', curve: true, scalarLabel: 'intensity' } },
    ...THICKNESS_MAP_NAMES.map((n) => thicknessItem(buildThicknessMap(n))),
  ];
  if (user) items.push(thicknessItem(user));
  return items;
}

export function registerTextures(program: Command): void {
  program
    .command('textures')
    .description('Write every texture (reflectance, micro OPD tables, intensity, thickness maps) as PNG previews, EXR and raw float32, with manifest.json')
    .requiredOption('--out <dir>', 'output directory (created if missing)')
    .option('--thickness-map <file.png>', 'also convert a greyscale PNG into a thickness map (grey 0…1 → 0…1400 nm)')
    .option('--n-film <n>', 'film index for the thin-film tables, (0, 10] (default 1.33)')
    .option('--n-outside <n>', 'outside index for the thin-film tables, (0, 10] (default 1)')
    .option('--illuminant <name>', 'light of the reflectance texture: E | D65 | A | F11 | blackbody:<kelvin>', 'E')
    .option('--max-waves <m>', `rows m = 1 … M of the reflectance texture, 1 … 256 (default ${DEFAULT_MAX_WAVES})`)
    .option('--opd-max-nm <nm>', `largest OPD of the reflectance texture, (0, 1e6] nm (default ${DEFAULT_OPD_MAX_NM})`)
    .option('--opd-samples <n>', `texels along the OPD, 2 … 8192 (default ${DEFAULT_OPD_SAMPLES})`)
    .action(action(async (opts: TexturesOptions) => {
      const items = textureItems(opts);
      const names = await exportTextures(opts.out, items);
      process.stdout.write(`wrote ${names.length} files to ${opts.out}\n`);
    }));
}
