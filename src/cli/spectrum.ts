/**
 * `structural-color spectrum`: one structure at one geometry, as JSON — the reflectance
 * spectrum on the 360–830 nm grid, its OPD, XYZ (paper eq. 1–4) and unclipped linear sRGB.
 *
 * `--amplitudes paper` (default) is the paper's model of m equal waves; `--amplitudes fresnel`
 * is the physical mode: the exact Airy sum for a thin film (thin-film-airy.ts) or the
 * transfer-matrix method for `--structure multilayer` (multilayer.ts), s and p averaged, with a
 * substrate `--n-substrate` (real or complex, `0.96+6.69i`). `--n-substrate` without an explicit
 * `--amplitudes` selects fresnel (the paper mode has no substrate) and says so on stderr. The
 * physical mode is specular (θout = θin). `--structure multilayer --layers n:nm,n:nm,… --repeat
 * N` is a periodic stack; in paper mode it is m = N equal waves whose OPD is that of one period.
 *
 * Indices (`--n-film`, `--n-substrate`, each `--layers` n) may also be catalogue material names
 * (dispersion.ts MATERIAL_NAMES: water, sio2, tio2, aluminium, …): the physical mode then uses
 * N(λ) at every wavelength; the paper mode, which has one OPD, uses N(550 nm). The JSON reports
 * a material index as {material, at_550nm: {re, im}}.
 */
import type { Command } from 'commander';
import { checkAngleDeg, checkChoice, checkInteger, checkNumber } from '../core/errors.js';
import { parseIlluminant } from '../core/illuminants.js';
import { spectrumToXYZ, xyzToLinearSRGB } from '../core/colorimetry.js';
import { equalWavesSpectrum, MAX_WAVES } from '../core/interference.js';
import { checkIndex, thinFilmOpd, thinFilmIsTotallyReflected } from '../core/thin-film.js';
import { gratingOpd } from '../core/grating.js';
import { SAMPLE_COUNT, WAVELENGTHS_NM } from '../core/spectral-grid.js';
import { ParameterError } from '../core/errors.js';
import { type Complex } from '../core/complex.js';
import { DISPERSION_REFERENCE_WAVELENGTH_NM, isDispersive, isMaterialName, material, MATERIAL_NAMES, parseIndexOrMaterial, type DispersiveIndex } from '../core/dispersion.js';
import { airyFilmOpdNm, airyFilmSpectra, type AiryFilm } from '../core/thin-film-airy.js';
import { checkStack, MAX_REPEAT, MAX_LAYERS, LAYER_THICKNESS_MAX_NM, multilayerPeriodOpdNm, multilayerSpectra, stackAngle, stackGridPathDifferenceNm, type Layer, type MultilayerStack } from '../core/multilayer.js';
import { checkGridPathDifference, GRID_PATH_DIFFERENCE_MAX_NM } from '../core/grid-convergence.js';
import { totallyReflectingInterfaces } from '../core/total-internal-reflection.js';
import { action, parseNumberOption } from './errors.js';

export const STRUCTURES = ['thin-film', 'grating', 'multilayer'] as const;
export const AMPLITUDES = ['paper', 'fresnel'] as const;

/**
 * Parses `--layers` text `n:thicknessNm,n:thicknessNm,…` (n real, complex `n+κi` or a material
 * name, thickness in nm, [0, 1e6]); 1 … MAX_LAYERS layers, listed from the outside medium down.
 */
export function parseLayers(parameter: string, text: string | undefined): Layer[] {
  const format = `a comma-separated list of n:thickness_nm (e.g. 1.56:80,1.0:120 or tio2:58.5,sio2:94.2; n real, n+κi or a material name (${MATERIAL_NAMES.join(', ')}), thickness 0 … ${LAYER_THICKNESS_MAX_NM} nm, 1 … ${MAX_LAYERS} layers)`;
  if (text === undefined || text.trim() === '') throw new ParameterError(parameter, `is required with --structure multilayer: ${format}`);
  const items = text.split(',');
  if (items.length > MAX_LAYERS) throw new ParameterError(parameter, `must be ${format}, got ${items.length} layers`);
  return items.map((raw, i) => {
    const item = raw.trim();
    const colon = item.lastIndexOf(':');
    if (colon <= 0 || colon === item.length - 1) throw new ParameterError(parameter, `layer ${i + 1} ${JSON.stringify(raw)} must be n:thickness_nm; the list must be ${format}`);
    const n = parseIndexOrMaterial(`${parameter} (layer ${i + 1} index)`, item.slice(0, colon));
    const tParam = `${parameter} (layer ${i + 1} thickness)`;
    const thicknessNm = checkNumber(tParam, parseNumberOption(tParam, item.slice(colon + 1)), { min: 0, max: LAYER_THICKNESS_MAX_NM, unit: 'nm' });
    return { n, thicknessNm };
  });
}

function complexJson(n: Complex): { re: number; im: number } {
  return { re: n.re, im: n.im };
}

/** JSON of a material index: its name and N(550 nm). */
function materialJson(n: DispersiveIndex): { material: string; at_550nm: { re: number; im: number } } {
  return { material: n.name, at_550nm: complexJson(n.at(DISPERSION_REFERENCE_WAVELENGTH_NM)) };
}

/** JSON of an index as before for constants (a number when real, else {re, im}), materialJson for a material. */
function indexJson(n: Complex | DispersiveIndex, realAsNumber: boolean): unknown {
  if (isDispersive(n)) return materialJson(n);
  return realAsNumber && n.im === 0 ? n.re : complexJson(n);
}

/**
 * Paper-mode film index: a real number (0, 10], or a material name, whose N(550 nm) must then
 * be real (the equal-wave model has one OPD, so one index: approximation for a dispersive film).
 */
function parsePaperFilmIndex(parameter: string, text: string | undefined): { n: number; json: unknown } {
  if (text !== undefined && isMaterialName(text)) {
    const m = material(text, parameter);
    const v = m.at(DISPERSION_REFERENCE_WAVELENGTH_NM);
    if (v.im !== 0) throw new ParameterError(parameter, `${m.name} absorbs (κ = ${v.im} at ${DISPERSION_REFERENCE_WAVELENGTH_NM} nm); an absorbing film needs --amplitudes fresnel`);
    return { n: checkIndex(parameter, v.re), json: materialJson(m) };
  }
  const n = checkIndex(parameter, parseNumberOption(parameter, text) ?? 1.33);
  return { n, json: n };
}

/** The given option names (camelCase keys of SpectrumOptions) that are not allowed here. */
function rejectOptions(o: SpectrumOptions, keys: readonly (keyof SpectrumOptions)[], why: string): void {
  for (const k of keys) {
    if (o[k] !== undefined) {
      const flag = `--${String(k).replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}`;
      throw new ParameterError(flag, why);
    }
  }
}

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
  amplitudes?: string;
  nSubstrate?: string;
  layers?: string;
  repeat?: string;
}

/** The stderr note printed when --n-substrate selects the fresnel mode. */
export const SUBSTRATE_SELECTS_FRESNEL_NOTE = 'structural-color: note: --n-substrate selects --amplitudes fresnel (the paper mode has equal amplitudes, so no substrate)';

/**
 * Computes the `spectrum` JSON object from raw option strings (exported for tests). Without
 * an explicit --amplitudes, --n-substrate selects fresnel and `note` receives one line saying
 * so (default: written to stderr).
 */
export function computeSpectrum(o: SpectrumOptions, note: (line: string) => void = (line) => { process.stderr.write(`${line}\n`); }): Record<string, unknown> {
  const structure = checkChoice('--structure', o.structure, STRUCTURES);
  if (structure !== 'multilayer') rejectOptions(o, ['layers', 'repeat'], 'is only used with --structure multilayer');
  if (o.amplitudes === undefined && o.nSubstrate !== undefined) {
    if (structure === 'grating') throw new ParameterError('--n-substrate', 'is not used with --structure grating (the grating has the paper mode only, equal amplitudes, no substrate)');
    const result = computePhysicalOrMultilayer(structure, 'fresnel', o);
    note(SUBSTRATE_SELECTS_FRESNEL_NOTE); // only once the fresnel result exists: an error is then the only line
    return result;
  }
  const amplitudes = checkChoice('--amplitudes', o.amplitudes ?? 'paper', AMPLITUDES);
  if (amplitudes === 'paper') rejectOptions(o, ['nSubstrate'], 'is only used with --amplitudes fresnel (the paper mode has equal amplitudes, so no substrate); drop --amplitudes paper or --n-substrate');
  if (structure === 'multilayer' || amplitudes === 'fresnel') return computePhysicalOrMultilayer(structure, amplitudes, o);
  const illuminant = parseIlluminant(o.illuminant, '--illuminant');
  const thetaInDeg = parseNumberOption('--theta-in-deg', o.thetaInDeg) ?? 0;
  const thetaIn = checkAngleDeg('--theta-in-deg', thetaInDeg);
  let opdNm: number;
  let waves: number;
  let reflectance: Float64Array;
  const geometry: Record<string, unknown> = { theta_in_deg: thetaInDeg };
  if (structure === 'thin-film') {
    rejectOptions(o, ['pitchNm'], 'is only used with --structure grating');
    const thickness = checkNumber('--thickness-nm', parseNumberOption('--thickness-nm', o.thicknessNm) ?? 500, { min: 0, max: 100000, unit: 'nm' });
    const film = parsePaperFilmIndex('--n-film', o.nFilm);
    const nFilm = film.n;
    const nOutside = checkIndex('--n-outside', parseNumberOption('--n-outside', o.nOutside) ?? 1);
    const thetaOutDeg = parseNumberOption('--theta-out-deg', o.thetaOutDeg) ?? thetaInDeg;
    const thetaOut = checkAngleDeg('--theta-out-deg', thetaOutDeg);
    waves = checkInteger('--waves', parseNumberOption('--waves', o.waves) ?? 2, 1, MAX_WAVES);
    const tir = thinFilmIsTotallyReflected(Math.sin(thetaIn), nFilm, nOutside) || thinFilmIsTotallyReflected(Math.sin(thetaOut), nFilm, nOutside);
    // Under total internal reflection no wave enters the film: a single wave, R = 1.
    opdNm = tir ? 0 : thinFilmOpd(thickness, thetaIn, thetaOut, nFilm, nOutside);
    if (opdNm > 0) checkGridPathDifference('--thickness-nm', (waves - 1) * opdNm, (GRID_PATH_DIFFERENCE_MAX_NM * thickness) / ((waves - 1) * opdNm), ' nm', waves > 2 ? `(m − 1) Δ of the ${waves} equal waves` : 'Δ of the film');
    reflectance = equalWavesSpectrum(opdNm, tir ? 1 : waves);
    Object.assign(geometry, { theta_out_deg: thetaOutDeg, thickness_nm: thickness, n_film: film.json, n_outside: nOutside, total_internal_reflection: tir });
  } else {
    rejectOptions(o, ['nOutside', 'nFilm', 'thicknessNm'], 'is not used with --structure grating (its OPD d (sinθi + sinθo) has no index or thickness)');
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

/** --amplitudes fresnel (thin film, multilayer) and --structure multilayer (both modes). */
function computePhysicalOrMultilayer(structure: (typeof STRUCTURES)[number], amplitudes: (typeof AMPLITUDES)[number], o: SpectrumOptions): Record<string, unknown> {
  if (structure === 'grating') throw new ParameterError('--amplitudes', 'fresnel applies to --structure thin-film and multilayer; a grating has the paper mode only (choose --amplitudes paper)');
  const illuminant = parseIlluminant(o.illuminant ?? 'E', '--illuminant');
  const thetaInDeg = parseNumberOption('--theta-in-deg', o.thetaInDeg) ?? 0;
  const thetaIn = checkAngleDeg('--theta-in-deg', thetaInDeg);
  const thetaOutDeg = parseNumberOption('--theta-out-deg', o.thetaOutDeg) ?? thetaInDeg;
  checkAngleDeg('--theta-out-deg', thetaOutDeg);
  const mode = amplitudes === 'fresnel' ? 'the physical (fresnel) mode' : 'a multilayer';
  if (thetaOutDeg !== thetaInDeg) throw new ParameterError('--theta-out-deg', `${mode} is specular: must equal --theta-in-deg (${thetaInDeg}), got ${thetaOutDeg}`);
  const cosThetaI = Math.cos(thetaIn);
  const nOutside = checkIndex('--n-outside', parseNumberOption('--n-outside', o.nOutside) ?? 1);
  const nSubstrate = o.nSubstrate === undefined ? { re: 1, im: 0 } : parseIndexOrMaterial('--n-substrate', o.nSubstrate);
  const geometry: Record<string, unknown> = { theta_in_deg: thetaInDeg, theta_out_deg: thetaOutDeg };
  let reflectance: Float64Array;
  let opdNm: number;
  let waves: number | null = null;
  const extra: Record<string, unknown> = {};
  if (structure === 'thin-film') {
    rejectOptions(o, ['pitchNm'], 'is only used with --structure grating');
    rejectOptions(o, ['waves'], 'is not used with --amplitudes fresnel (the Airy sum adds every multiple reflection)');
    const thickness = checkNumber('--thickness-nm', parseNumberOption('--thickness-nm', o.thicknessNm) ?? 500, { min: 0, max: 100000, unit: 'nm' });
    const nFilm = parseIndexOrMaterial('--n-film', o.nFilm ?? '1.33');
    const film = { nOutside, nFilm, nSubstrate, thicknessNm: thickness };
    const spectra = withCliName('thicknessNm', '--thickness-nm', () => airyFilmSpectra(film, cosThetaI));
    reflectance = spectra.reflectance;
    // A dispersive film: Δ (and whether it totally reflects) at 550 nm.
    opdNm = airyFilmOpdNm(film, cosThetaI);
    const tirAt = totallyReflectingInterfaces('outside', nOutside, [{ name: 'film', n: at550(nFilm) }, { name: 'substrate', n: at550(nSubstrate) }], Math.sin(Math.abs(thetaIn)));
    Object.assign(geometry, { thickness_nm: thickness, n_film: indexJson(nFilm, true), n_outside: nOutside, n_substrate: indexJson(nSubstrate, false), total_internal_reflection: tirAt.length > 0, total_internal_reflection_at: tirAt });
    Object.assign(extra, { reflectance_s: Array.from(spectra.reflectanceS), reflectance_p: Array.from(spectra.reflectanceP), transmittance: Array.from(spectra.transmittance) });
  } else {
    rejectOptions(o, ['thicknessNm', 'nFilm', 'pitchNm'], 'is not used with --structure multilayer (give the layers with --layers n:thickness_nm,…)');
    const layers = parseLayers('--layers', o.layers);
    const repeat = checkInteger('--repeat', parseNumberOption('--repeat', o.repeat) ?? 1, 1, MAX_REPEAT);
    const stack = { nOutside, layers, repeat, nSubstrate };
    opdNm = multilayerPeriodOpdNm(stack, cosThetaI);
    if (amplitudes === 'fresnel') {
      rejectOptions(o, ['waves'], 'is not used with --amplitudes fresnel (the transfer-matrix method adds every multiple reflection)');
      checkStackPathForGrid(stack, cosThetaI);
      const spectra = multilayerSpectra(stack, cosThetaI);
      reflectance = spectra.reflectance;
      const tirAt = totallyReflectingInterfaces('outside', nOutside, [...layers.map((l, i) => ({ name: `layer ${i + 1}`, n: at550(l.n) })), { name: 'substrate', n: at550(nSubstrate) }], Math.sin(Math.abs(thetaIn)));
      Object.assign(extra, { total_internal_reflection: tirAt.length > 0, total_internal_reflection_at: tirAt });
      Object.assign(extra, { reflectance_s: Array.from(spectra.reflectanceS), reflectance_p: Array.from(spectra.reflectanceP), transmittance: Array.from(spectra.transmittance) });
    } else {
      if (o.waves === undefined && repeat > MAX_WAVES) throw new ParameterError('--repeat', `in paper mode is the number of equal waves m, so it must be an integer in [1, ${MAX_WAVES}] (or give --waves), got ${repeat}`);
      waves = checkInteger('--waves', parseNumberOption('--waves', o.waves) ?? repeat, 1, MAX_WAVES);
      if (waves > 1 && Math.abs(opdNm) > 0) checkGridPathDifference('--layers', (waves - 1) * Math.abs(opdNm), GRID_PATH_DIFFERENCE_MAX_NM / ((waves - 1) * Math.abs(opdNm)), ' × the given thicknesses', `(m − 1) Δ of the ${waves} equal waves`);
      reflectance = equalWavesSpectrum(opdNm, waves);
    }
    Object.assign(geometry, {
      layers: layers.map((l) => ({ n: indexJson(typeof l.n === 'number' ? { re: l.n, im: 0 } : l.n, true), thickness_nm: l.thicknessNm })),
      repeat, n_outside: nOutside, n_substrate: indexJson(nSubstrate, false), period_opd_nm: opdNm,
    });
  }
  const xyz = spectrumToXYZ(reflectance, illuminant);
  return {
    structure,
    amplitudes,
    illuminant: illuminant.name,
    waves,
    ...geometry,
    opd_nm: opdNm,
    wavelength_nm: Array.from(WAVELENGTHS_NM),
    reflectance: Array.from(reflectance),
    ...extra,
    xyz,
    linear_srgb: xyzToLinearSRGB(xyz),
    samples: SAMPLE_COUNT,
  };
}

/** A constant index, or a material's N at 550 nm (for reports: the TIR flag). */
function at550(n: Complex | DispersiveIndex | number): Complex {
  if (typeof n === 'number') return { re: n, im: 0 };
  return isDispersive(n) ? n.at(DISPERSION_REFERENCE_WAVELENGTH_NM) : n;
}

/** Runs f, renaming a ParameterError for the API's `parameter` to the CLI option `flag`. */
function withCliName<T>(parameter: string, flag: string, f: () => T): T {
  try { return f(); } catch (e) {
    if (e instanceof ParameterError && e.parameter === parameter) throw new ParameterError(flag, e.message.slice(parameter.length + 2));
    throw e;
  }
}

/** multilayerSpectra's grid limit, reported with the CLI's option names. */
function checkStackPathForGrid(stack: MultilayerStack, cosThetaI: number): void {
  const s = checkStack(stack);
  const D = stackGridPathDifferenceNm(s, stackAngle(s, cosThetaI));
  checkGridPathDifference(s.repeat > 1 ? '--layers × --repeat' : '--layers', D, GRID_PATH_DIFFERENCE_MAX_NM / D, ' × the given thicknesses', 'D = repeat · Σ 2 Re(n_j cosθ_j) d_j');
}

export function registerSpectrum(program: Command): void {
  program
    .command('spectrum')
    .description('Reflectance spectrum, OPD, XYZ and linear sRGB of one structure at one geometry, as JSON')
    .option('--structure <name>', 'thin-film | grating | multilayer', 'thin-film')
    .option('--amplitudes <mode>', 'paper (m equal waves, the paper) | fresnel (exact Fresnel amplitudes, Airy sum / transfer matrices, s and p averaged; thin film and multilayer). Default paper, or fresnel when --n-substrate is given')
    .option('--n-substrate <n>', `substrate index below the film or stack: real or complex n+κi (e.g. 1.5, 0.96+6.69i; n in (0, 10], κ in [0, 10]) or a material (${MATERIAL_NAMES.join(', ')}; N(λ) per wavelength). Fresnel mode only, and selects it when --amplitudes is not given; default 1, air`)
    .option('--layers <list>', `multilayer period, n:thickness_nm,… from the outside down (e.g. 1.56:80,1.0:120 or tio2:58.5,sio2:94.2; n real, n+κi or a material), 1 … ${MAX_LAYERS} layers, thickness 0 … 1e6 nm`)
    .option('--repeat <N>', `number of periods of --layers, 1 … ${MAX_REPEAT} (default 1; paper mode: m = N waves)`)
    .option('--thickness-nm <nm>', 'film thickness d, nm, 0 … 100000 (thin film; default 500), and at most an optical path difference 2 n d cosθ of 100000 nm (37594 nm for n = 1.33 at 0°), beyond which the 1 nm grid aliases the fringes')
    .option('--n-film <n>', `film refractive index, (0, 10] (default 1.33, soap water), or a material (${MATERIAL_NAMES.join(', ')}); with --amplitudes fresnel also n+κi, κ in [0, 10], and a material's N(λ) per wavelength (paper mode: its n at 550 nm)`)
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
