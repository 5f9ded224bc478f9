/**
 * `structural-color spectrum`: one structure at one geometry, as JSON — the reflectance
 * spectrum on the 360–830 nm grid, its OPD, XYZ (paper eq. 1–4) and unclipped linear sRGB.
 */
import type { Command } from 'commander';
import { checkAngleDeg, checkChoice, checkInteger, checkNumber } from '../core/errors.js';
import { parseIlluminant } from '../core/illuminants.js';
import { spectrumToXYZ, xyzToLinearSRGB } from '../core/colorimetry.js';
import { equalWavesSpectrum, MAX_WAVES } from '../core/interference.js';
import { checkIndex, thinFilmOpd, thinFilmIsTotallyReflected } from '../core/thin-film.js';
import { gratingOpd } from '../core/grating.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from '../core/spectral-grid.js';
import { action, parseNumberOption } from './errors.js';

export const STRUCTURES = ['thin-film', 'grating'] as const;

interface SpectrumOptions {
  structure: string;
  thicknessNm?: string;
  nFilm?: string;
  nOutside?: string;
  pitchNm?: string;
  thetaInDeg?: string;
  thetaOutDeg?: string;
  waves?: string;
  illuminant: string;
}

/** Computes the `spectrum` JSON object from raw option strings (exported for tests). */
export function computeSpectrum(o: SpectrumOptions): Record<string, unknown> {
  const structure = checkChoice('--structure', o.structure, STRUCTURES);
  const illuminant = parseIlluminant(o.illuminant, '--illuminant');
  const thetaInDeg = parseNumberOption('--theta-in-deg', o.thetaInDeg) ?? 0;
  const thetaIn = checkAngleDeg('--theta-in-deg', thetaInDeg);
  let opdNm: number;
  let waves: number;
  let reflectance: Float64Array;
  const geometry: Record<string, unknown> = { theta_in_deg: thetaInDeg };
  if (structure === 'thin-film') {
    const thickness = checkNumber('--thickness-nm', parseNumberOption('--thickness-nm', o.thicknessNm) ?? 500, { min: 0, max: 100000, unit: 'nm' });
    const nFilm = checkIndex('--n-film', parseNumberOption('--n-film', o.nFilm) ?? 1.33);
    const nOutside = checkIndex('--n-outside', parseNumberOption('--n-outside', o.nOutside) ?? 1);
    const thetaOutDeg = parseNumberOption('--theta-out-deg', o.thetaOutDeg) ?? thetaInDeg;
    const thetaOut = checkAngleDeg('--theta-out-deg', thetaOutDeg);
    waves = checkInteger('--waves', parseNumberOption('--waves', o.waves) ?? 2, 1, MAX_WAVES);
    const tir = thinFilmIsTotallyReflected(Math.sin(thetaIn), nFilm, nOutside) || thinFilmIsTotallyReflected(Math.sin(thetaOut), nFilm, nOutside);
    // Under total internal reflection no wave enters the film: a single wave, R = 1.
    opdNm = tir ? 0 : thinFilmOpd(thickness, thetaIn, thetaOut, nFilm, nOutside);
    reflectance = equalWavesSpectrum(opdNm, tir ? 1 : waves);
    Object.assign(geometry, { theta_out_deg: thetaOutDeg, thickness_nm: thickness, n_film: nFilm, n_outside: nOutside, total_internal_reflection: tir });
  } else {
    const pitch = checkNumber('--pitch-nm', parseNumberOption('--pitch-nm', o.pitchNm) ?? 1600, { min: 0, max: 1e6, minExclusive: true, unit: 'nm' });
    const thetaOutDeg = parseNumberOption('--theta-out-deg', o.thetaOutDeg) ?? -thetaInDeg;
    const thetaOut = checkAngleDeg('--theta-out-deg', thetaOutDeg);
    waves = checkInteger('--waves', parseNumberOption('--waves', o.waves) ?? 8, 1, MAX_WAVES);
    opdNm = gratingOpd(pitch, thetaIn, thetaOut);
    reflectance = equalWavesSpectrum(opdNm, waves);
    Object.assign(geometry, { theta_out_deg: thetaOutDeg, pitch_nm: pitch });
  }
  const xyz = spectrumToXYZ(reflectance, illuminant);
  return {
    structure,
    illuminant: illuminant.name,
    waves,
    ...geometry,
    opd_nm: opdNm,
    wavelength_nm: Array.from(WAVELENGTHS_NM),
    reflectance: Array.from(reflectance),
    xyz,
    linear_srgb: xyzToLinearSRGB(xyz),
    samples: SAMPLE_COUNT,
  };
}

export function registerSpectrum(program: Command): void {
  program
    .command('spectrum')
    .description('Reflectance spectrum, OPD, XYZ and linear sRGB of one structure at one geometry, as JSON')
    .option('--structure <name>', 'thin-film | grating', 'thin-film')
    .option('--thickness-nm <nm>', 'film thickness d, nm, 0 … 100000 (thin film; default 500)')
    .option('--n-film <n>', 'film refractive index, (0, 10] (default 1.33, soap water)')
    .option('--n-outside <n>', 'index of the surrounding medium, (0, 10] (default 1, air)')
    .option('--pitch-nm <nm>', 'grating pitch d, nm, (0, 1e6] (grating; default 1600, a CD track)')
    .option('--theta-in-deg <deg>', 'angle of incidence, degrees, (−90, 90) (default 0)')
    .option('--theta-out-deg <deg>', 'exit angle, degrees, (−90, 90); thin film: default θin; grating: signed, default −θin (specular)')
    .option('--waves <m>', `number of interfering equal waves m, 1 … ${MAX_WAVES} (default 2 for a film, 8 for a grating)`)
    .option('--illuminant <name>', 'E | D65 | A | F11 | blackbody:<kelvin> (500 … 100000)', 'E')
    .action(action((opts: SpectrumOptions) => {
      process.stdout.write(`${JSON.stringify(computeSpectrum(opts), null, 2)}\n`);
    }));
}
