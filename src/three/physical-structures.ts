/**
 * Physical-amplitude structures as StructuralColorMaterial data: the same
 * generic material, with a reflectance texture whose second axis is cosθi instead of m —
 * R(Δ, cosθi) from the core's exact Airy sum (Fresnel amplitudes at both interfaces, s and p
 * averaged, phase shifts, every multiple reflection, any substrate). The OPD is the paper's own
 * (Δ = 2 n_f d cosθ_f = d · (micro_in + micro_out) at the mirror angle), so the shader differs
 * from the paper's mode only in the row coordinate (the PHYSICAL_AMPLITUDES define).
 *
 * Thickness follows glTF KHR_materials_iridescence: d = mix(thicknessMinNm, thicknessMaxNm, t)
 * with t the thickness map's G channel (the core's procedural maps hold t in R, G and B alike);
 * without a map, d = thicknessMaxNm.
 */
import {
  buildConstantOpdTables, buildMultilayerReflectanceTexture, type MultilayerStack,
  buildFresnelFilmReflectanceTexture, buildThinFilmOpdTables, checkIndexOrMaterial, checkStack, checkNumber, indexAtReference, indexLabel, isDispersive, parseIlluminant,
  DEFAULT_FRESNEL_OPD_MAX_NM, DISPERSION_REFERENCE_WAVELENGTH_NM, ParameterError, type DispersiveIndex, type IndexOrMaterial, type MicroOpdTables, type TextureData, type TextureQuantity,
} from '../core/index.js';
import { maxMicroFactor, StructuralColorMaterial, type LightPath, type ReflectanceSource, type StructuralColorMaterialOptions } from './structural-color-material.js';

/** The material's own options a physical film passes through unchanged (see StructuralColorMaterialOptions). */
type PhysicalFilmMaterialOptions = Pick<StructuralColorMaterialOptions,
  'envMap' | 'envIntensity' | 'strength' | 'shininess' | 'opacity' | 'transparent' | 'side' | 'shading' | 'mirrorLights' | 'filterOpd' | 'unclipped'>;

export interface PhysicalFilmOptions extends PhysicalFilmMaterialOptions {
  /**
   * Film index: real, [nOutside, 10] (default 1.33, soap water), or a dispersive material
   * (core dispersion.ts, e.g. material('tio2')), transparent at 550 nm with n(550) ≥ nOutside:
   * the micro tables and the texture's Δ axis use n(550 nm), the texture's spectrum n(λ).
   */
  nFilm?: number | DispersiveIndex;
  /** Outside medium, real, (0, 10] (default 1, air). */
  nOutside?: number;
  /** Substrate: a number, {re, im} (n + iκ, κ ≥ 0) or a dispersive material (default 1: air, a free film / bubble). */
  nSubstrate?: IndexOrMaterial;
  /** Thickness map (t in the G channel, [0, 1]) or null for a uniform film of thicknessMaxNm. */
  thicknessMap?: TextureData | null;
  /** Thickness at t = 0, nm, [0, thicknessMaxNm] (default 0). */
  thicknessMinNm?: number;
  /** Thickness at t = 1 (and without a map), nm, (0, 100000] (default 400, glTF's default maximum). */
  thicknessMaxNm?: number;
  /** Light spectrum: E | D65 | A | F11 | blackbody:<K> (default D65). */
  illuminant?: string;
  /** 'exact' (default: the texture built under the light) or 'paper' (under E × light RGB). */
  lightPath?: LightPath;
  /** Largest Δ of the texture, nm (default max(5000, thicknessMaxNm × the film's largest in + out micro factor)). */
  opdMaxNm?: number;
}

/**
 * Physical textures kept per page (film and multilayer tables each): a dragged index or
 * thickness slider makes a new table per step, so the caches keep the latest ones only.
 */
const PHYSICAL_TEXTURE_CACHE = 8;
/** Caches t under key, dropping the oldest entry beyond PHYSICAL_TEXTURE_CACHE. */
function cacheTexture(cache: Map<string, TextureData>, key: string, t: TextureData): TextureData {
  if (cache.size >= PHYSICAL_TEXTURE_CACHE) cache.delete(cache.keys().next().value as string);
  cache.set(key, t);
  return t;
}

const filmTextures = new Map<string, TextureData>();
/**
 * A cached Fresnel film texture (~2–20 ms to build, once per film, light and quantity; the
 * latest PHYSICAL_TEXTURE_CACHE per page): the light-path switch and repeated materials never
 * rebuild it.
 */
export function physicalFilmTexture(o: { nFilm: number | DispersiveIndex; nOutside: number; nSubstrate: IndexOrMaterial; opdMaxNm: number; illuminant: string; quantity: TextureQuantity }): TextureData {
  const sub = checkIndexOrMaterial('nSubstrate', o.nSubstrate);
  const film = isDispersive(o.nFilm) ? checkIndexOrMaterial('nFilm', o.nFilm) : o.nFilm;
  const ill = parseIlluminant(o.illuminant, 'illuminant').name;
  const key = `${typeof film === 'number' ? film : indexLabel(film)}|${o.nOutside}|${indexLabel(sub)}|${o.opdMaxNm}|${ill}|${o.quantity}`;
  let t = filmTextures.get(key);
  if (!t) {
    t = cacheTexture(filmTextures, key, buildFresnelFilmReflectanceTexture({ nFilm: film as number | DispersiveIndex, nOutside: o.nOutside, nSubstrate: sub, opdMaxNm: o.opdMaxNm, illuminant: ill, quantity: o.quantity }));
  }
  return t;
}

/** d(t)/thicknessMax = mix(min, max, t)/max as a global map (R channel), from the source map's G channel. */
export function physicalThicknessMap(map: TextureData, minNm: number, maxNm: number): TextureData {
  const data = new Float32Array(map.width * map.height * 4);
  const a = minNm / maxNm;
  for (let i = 0; i < map.width * map.height; i++) {
    const t = Math.min(1, Math.max(0, map.data[4 * i + 1]));
    const v = a + (1 - a) * t;
    data[4 * i] = v; data[4 * i + 1] = v; data[4 * i + 2] = v; data[4 * i + 3] = 1;
  }
  return { ...map, name: `${map.name}-thickness`, data, meta: { ...map.meta, thicknessMinNm: minNm, thicknessMaxNm: maxNm, value: 'd / thicknessMaxNm' } };
}

interface CheckedFilm {
  /** The film's index at 550 nm (the micro tables' and the texture's Δ axis). */
  nFilm: number;
  /** The film as given (its n(λ) enters the texture). */
  film: number | DispersiveIndex;
  nOutside: number; nSubstrate: IndexOrMaterial; minNm: number; maxNm: number; opdMaxNm: number; map: TextureData | null;
  /** The micro OPD tables of nFilm in nOutside. */
  tables: MicroOpdTables }

function checkFilm(o: PhysicalFilmOptions): CheckedFilm {
  const nOutside = checkNumber('nOutside', o.nOutside ?? 1, { min: 0, max: 10, minExclusive: true });
  let film: number | DispersiveIndex, nFilm: number;
  if (isDispersive(o.nFilm)) {
    film = checkIndexOrMaterial('nFilm', o.nFilm) as DispersiveIndex;
    const ref = indexAtReference(film);
    if (ref.im !== 0) throw new ParameterError('nFilm', `must be transparent at ${DISPERSION_REFERENCE_WAVELENGTH_NM} nm (the Δ axis is defined there); ${film.name} has κ = ${ref.im}`);
    nFilm = checkNumber('nFilm', ref.re, { min: nOutside, max: 10 });
  } else film = nFilm = checkNumber('nFilm', o.nFilm ?? 1.33, { min: nOutside, max: 10 });
  const nSubstrate = checkIndexOrMaterial('nSubstrate', o.nSubstrate ?? 1);
  const maxNm = checkNumber('thicknessMaxNm', o.thicknessMaxNm ?? 400, { min: 0, max: 100000, minExclusive: true, unit: 'nm' });
  const minNm = checkNumber('thicknessMinNm', o.thicknessMinNm ?? 0, { min: 0, max: maxNm, unit: 'nm' });
  // every (L, E) pair's Δ must fit: the bound is the sum of the largest in and out factors
  const t = buildThinFilmOpdTables(nFilm, nOutside);
  const factor = maxMicroFactor(t.opdIn) + maxMicroFactor(t.opdOut);
  const opdMaxNm = checkNumber('opdMaxNm', o.opdMaxNm ?? Math.max(DEFAULT_FRESNEL_OPD_MAX_NM, Math.ceil(factor * maxNm)), { min: 0, max: 1e6, minExclusive: true, unit: 'nm' });
  const map = o.thicknessMap ?? null;
  if (map !== null && !(map && map.data instanceof Float32Array)) throw new ParameterError('thicknessMap', 'must be a TextureData or null');
  return { nFilm, film, nOutside, nSubstrate, minNm, maxNm, opdMaxNm, map: map ? physicalThicknessMap(map, minNm, maxNm) : null, tables: t };
}

/** What a physical film material's reflectance source was made from (its options without the map, and the quantity). */
interface FilmSourceRecord { options: PhysicalFilmOptions; quantity: TextureQuantity }
/** Keyed by the source function, which a material's clone() and copy() share. */
const filmSources = new WeakMap<ReflectanceSource, FilmSourceRecord>();

function filmSource(c: CheckedFilm, options: PhysicalFilmOptions, quantity: TextureQuantity): ReflectanceSource {
  const source: ReflectanceSource = (illuminant) => physicalFilmTexture({ nFilm: c.film, nOutside: c.nOutside, nSubstrate: c.nSubstrate, opdMaxNm: c.opdMaxNm, illuminant, quantity });
  filmSources.set(source, { options: { nFilm: options.nFilm, nOutside: options.nOutside, nSubstrate: options.nSubstrate, thicknessMinNm: options.thicknessMinNm, thicknessMaxNm: options.thicknessMaxNm, opdMaxNm: options.opdMaxNm }, quantity });
  return source;
}

function filmMaterial(o: PhysicalFilmOptions, quantity: TextureQuantity): StructuralColorMaterial {
  const c = checkFilm(o);
  return new StructuralColorMaterial({
    components: [{ tables: c.tables, scaleNm: c.maxNm, axis: 'tangent', waves: 1, useGlobalMap: true }],
    globalMap: c.map,
    reflectanceSource: filmSource(c, o, quantity),
    amplitudes: 'physical',
    lightPath: o.lightPath ?? 'exact',
    illuminant: o.illuminant ?? 'D65',
    shading: o.shading, envMap: o.envMap, envIntensity: o.envIntensity, strength: o.strength, shininess: o.shininess,
    opacity: o.opacity, transparent: o.transparent, side: o.side, mirrorLights: o.mirrorLights, filterOpd: o.filterOpd, unclipped: o.unclipped,
    transmissionPass: quantity === 'transmittance',
  });
}

/**
 * A thin film with physical amplitudes: reflection R(Δ, cosθi) of the film on
 * its substrate. Stable signature (the glTF KHR_materials_iridescence loader uses it).
 * Throws ParameterError on a bad option (nFilm < nOutside, thickness out of range, …).
 */
export function createPhysicalFilmMaterial(options: PhysicalFilmOptions = {}): StructuralColorMaterial {
  return filmMaterial(options, 'reflectance');
}

/**
 * The film's transmission pass: a material that multiplies what is behind by the colour of
 * 1 − R (the light a non-absorbing film lets through, at the eye's angle). Draw it on the same
 * geometry before the reflection (lower renderOrder); on a two-sided bubble both faces tint,
 * as light crossing a bubble passes two films. Meaningful for a transparent substrate.
 */
export function createPhysicalFilmTransmissionMaterial(options: PhysicalFilmOptions = {}): StructuralColorMaterial {
  return filmMaterial({ ...options, envMap: null }, 'transmittance');
}

/** Sets a physical film's thickness range (d = mix(min, max, t)) on its material(s), validated first. */
export function setPhysicalFilmThickness(materials: StructuralColorMaterial[], map: TextureData | null, minNm: number, maxNm: number): void {
  const c = checkFilm({ thicknessMap: map, thicknessMinNm: minNm, thicknessMaxNm: maxNm, opdMaxNm: 1e6 });
  for (const m of materials) {
    m.globalMap = c.map; m.setScale(0, c.maxNm);
    // setPhysicalFilmIndices starts from the film's current thickness
    const record = m.reflectanceSource ? filmSources.get(m.reflectanceSource) : undefined;
    if (record) { record.options.thicknessMinNm = c.minNm; record.options.thicknessMaxNm = c.maxNm; }
  }
}

/** A physical film's indices (see PhysicalFilmOptions): each one given replaces the material's. */
export interface PhysicalFilmIndices {
  nFilm?: number | DispersiveIndex;
  nOutside?: number;
  nSubstrate?: IndexOrMaterial;
}

/**
 * Changes a physical film's indices in place, on its material(s) from createPhysicalFilmMaterial
 * or createPhysicalFilmTransmissionMaterial (or their clones): the film texture R(Δ, cosθi)
 * (~2 ms, a dispersive one ~17 ms) and its footprint levels (~15 ms) are rebuilt and
 * re-uploaded into the same GPU textures, and with nFilm or nOutside the micro OPD tables
 * (~1.5 ms). No new material, no recompile: what a slider drag needs. The ranges are
 * createPhysicalFilmMaterial's (nFilm ≥ nOutside, …); a Δmax the material was built with
 * (opdMaxNm) must still hold the thickest film's Δ, else the default Δmax is recomputed.
 * Everything is validated first: on a ParameterError no material changes. Only the materials
 * given change (a clone that is not given keeps its indices).
 */
export function setPhysicalFilmIndices(materials: StructuralColorMaterial[], indices: PhysicalFilmIndices): void {
  if (!Array.isArray(materials)) throw new ParameterError('materials', 'must be an array of physical film materials');
  if (indices === null || typeof indices !== 'object') throw new ParameterError('indices', 'must be an object { nFilm?, nOutside?, nSubstrate? }');
  const plans = materials.map((m, i) => {
    const record = m instanceof StructuralColorMaterial && m.reflectanceSource ? filmSources.get(m.reflectanceSource) : undefined;
    if (!record) throw new ParameterError(`materials[${i}]`, 'must be a physical film material (createPhysicalFilmMaterial, createPhysicalFilmTransmissionMaterial or a clone of one)');
    const options: PhysicalFilmOptions = { ...record.options, ...definedIndices(indices), thicknessMap: null };
    const c = checkFilm(options);
    const source = filmSource(c, options, record.quantity);
    const texture = source(m.lightPath === 'exact' ? m.illuminant : 'E');
    // the material's own scale and map (setPhysicalFilmThickness may have changed them) must fit the new Δmax
    try { m.checkScale(0, m.components[0].scaleNm, m.globalMap, c.tables, texture); } catch (e) {
      if (!(e instanceof ParameterError)) throw e;
      throw new ParameterError(indices.nFilm !== undefined ? 'nFilm' : 'nOutside', `gives a film whose Δ does not fit the material's opdMaxNm ${c.opdMaxNm} nm (${e.message}); make the material with a larger opdMaxNm`);
    }
    return { m, c, source };
  });
  for (const { m, c, source } of plans) {
    const f = m.components[0].tables;
    const sameTables = f.opdIn.meta.nFilm === c.nFilm && f.opdIn.meta.nOutside === c.nOutside;
    m.batch(() => { if (!sameTables) m.setTables(0, c.tables); m.setReflectanceSource(source); });
  }
}

/** The indices given (an undefined one keeps the material's). */
function definedIndices(x: PhysicalFilmIndices): PhysicalFilmIndices {
  const out: PhysicalFilmIndices = {};
  if (x.nFilm !== undefined) out.nFilm = x.nFilm;
  if (x.nOutside !== undefined) out.nOutside = x.nOutside;
  if (x.nSubstrate !== undefined) out.nSubstrate = x.nSubstrate;
  return out;
}

/** The material's own options a physical multilayer passes through unchanged (see StructuralColorMaterialOptions). */
type PhysicalMultilayerMaterialOptions = Pick<StructuralColorMaterialOptions,
  'envMap' | 'envIntensity' | 'strength' | 'shininess' | 'opacity' | 'transparent' | 'side' | 'shading' | 'mirrorLights' | 'unclipped'>;

export interface PhysicalMultilayerOptions extends PhysicalMultilayerMaterialOptions {
  /** The stack: one period of layers, repeat, substrate, outside medium (see core multilayer.ts). */
  stack: MultilayerStack;
  /** Every layer's thickness × s, (0, 2] (default 1: the stack as given). */
  thicknessScale?: number;
  /** Light spectrum: E | D65 | A | F11 | blackbody:<K> (default D65). */
  illuminant?: string;
  /** 'exact' (default: the table built under the light) or 'paper' (under E × light RGB). */
  lightPath?: LightPath;
}

/** Largest thickness scale s of the multilayer tables, and their size (s = 1 falls on a texel). */
export const MULTILAYER_SCALE_MAX = 2;
const MULTILAYER_SCALE_SAMPLES = 129;
const MULTILAYER_COS_SAMPLES = 128;

const multilayerTextures = new Map<string, TextureData>();
/** The stack's R(s, cosθi) by the transfer-matrix method, cached per stack and light (the latest PHYSICAL_TEXTURE_CACHE; ~30 ms to build, a dispersive stack ~0.5 s). */
export function physicalMultilayerTexture(stack: MultilayerStack, illuminant: string): TextureData {
  const ill = parseIlluminant(illuminant, 'illuminant').name;
  // a dispersive index is keyed by its (catalogue) name
  const key = `${JSON.stringify(stack, (_k, v) => (isDispersive(v) ? `material:${v.name}` : v))}|${ill}`;
  let t = multilayerTextures.get(key);
  if (!t) {
    t = cacheTexture(multilayerTextures, key, buildMultilayerReflectanceTexture({ stack, scaleMax: MULTILAYER_SCALE_MAX, scaleSamples: MULTILAYER_SCALE_SAMPLES, cosSamples: MULTILAYER_COS_SAMPLES, illuminant: ill }));
  }
  return t;
}

/**
 * A multilayer (Bragg stack, beetle cuticle) with physical amplitudes: the
 * transfer-matrix table R(s, cosθi) sampled by the generic material. The micro tables are
 * direction-independent (Δ = scale · (½ + ½) = s): the angle enters through the table's cosθi
 * rows (N·E for the environment, L·H for lights), as for the physical film.
 * Throws ParameterError on a bad stack or scale.
 */
export function createPhysicalMultilayerMaterial(o: PhysicalMultilayerOptions): StructuralColorMaterial {
  if (!o || !o.stack || typeof o.stack !== 'object') throw new ParameterError('stack', 'must be a multilayer stack {layers: [{n, thicknessNm}, …], repeat, nSubstrate, nOutside}');
  if (!Array.isArray(o.stack.layers)) throw new ParameterError('stack.layers', `must be an array of layers {n, thicknessNm}, got ${String(o.stack.layers)}`);
  const s = checkNumber('thicknessScale', o.thicknessScale ?? 1, { min: 0, max: MULTILAYER_SCALE_MAX, minExclusive: true });
  checkStack(o.stack, 'stack.'); // validates the stack before a material exists (its table is built for the chosen light only)
  return new StructuralColorMaterial({
    components: [{ tables: buildConstantOpdTables(0.5, 0.5), scaleNm: s, axis: 'tangent', waves: 1, useGlobalMap: false }],
    reflectanceSource: multilayerSource(o.stack),
    amplitudes: 'physical',
    lightPath: o.lightPath ?? 'exact',
    illuminant: o.illuminant ?? 'D65',
    shading: o.shading, envMap: o.envMap, envIntensity: o.envIntensity, strength: o.strength, shininess: o.shininess,
    opacity: o.opacity, transparent: o.transparent, side: o.side, mirrorLights: o.mirrorLights, unclipped: o.unclipped,
  });
}

/** The reflectance sources of physical multilayer materials (a material's clone() and copy() share its source). */
const multilayerSources = new WeakSet<ReflectanceSource>();

function multilayerSource(stack: MultilayerStack): ReflectanceSource {
  const source: ReflectanceSource = (illuminant) => physicalMultilayerTexture(stack, illuminant);
  multilayerSources.add(source);
  return source;
}

/**
 * Changes a physical multilayer's stack in place (a layer's thickness or index, the repeat
 * count, the substrate), on materials from createPhysicalMultilayerMaterial (the presets built
 * on it included) or their clones: the table R(s, cosθi) for the material's light (~30 ms, a
 * dispersive stack ~0.5 s) is rebuilt and re-uploaded into the same GPU texture. No new
 * material, no recompile: what a slider drag needs. The stack is validated first (ParameterError
 * naming stack.…, and no material changes). The thickness scale s stays the material's.
 */
export function setPhysicalMultilayerStack(materials: StructuralColorMaterial[], stack: MultilayerStack): void {
  if (!Array.isArray(materials)) throw new ParameterError('materials', 'must be an array of physical multilayer materials');
  if (!stack || typeof stack !== 'object') throw new ParameterError('stack', 'must be a multilayer stack {layers: [{n, thicknessNm}, …], repeat, nSubstrate, nOutside}');
  if (!Array.isArray(stack.layers)) throw new ParameterError('stack.layers', `must be an array of layers {n, thicknessNm}, got ${String(stack.layers)}`);
  checkStack(stack, 'stack.');
  materials.forEach((m, i) => {
    if (!(m instanceof StructuralColorMaterial && m.reflectanceSource && multilayerSources.has(m.reflectanceSource))) {
      throw new ParameterError(`materials[${i}]`, 'must be a physical multilayer material (createPhysicalMultilayerMaterial or a clone of one)');
    }
  });
  const source = multilayerSource(stack);
  for (const m of materials) m.setReflectanceSource(source);
}
