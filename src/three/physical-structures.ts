/**
 * Physical-amplitude structures, built as a Structure and the shading options of its material
 * (structure-build.ts; drawn by either entry's material, material-factories.ts,
 * src/webgpu/node-material-factories.ts): the same generic material, with a reflectance texture whose second axis is cosθi instead of m —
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
import type * as THREE from 'three';
import type { LightPath, StructuralColorMaterialOptions } from './structural-color-material.js';
import { maxMicroFactor, renamed, Structure, type ReflectanceSource, type StructureModel, type StructureParameter } from './structure.js';
import { isStructureInput, structureOf, type ShadingOptions, type StructureBuild, type StructureInput } from './structure-build.js';
import { globalMapFromTexture } from './texture-input.js';
import { TableCache } from './table-cache.js';

/** The material's own options a physical film passes through unchanged (see StructuralColorMaterialOptions). */
type PhysicalFilmMaterialOptions = Pick<StructuralColorMaterialOptions,
  'envMap' | 'envMapIntensity' | 'strength' | 'shininess' | 'opacity' | 'transparent' | 'side' | 'shading' | 'mirrorLights' | 'filterOpd' | 'unclipped'>;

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
  /**
   * Thickness map (t in the G channel, [0, 1]) or null for a uniform film of thicknessMaxNm:
   * TextureData or a THREE.Texture (read on the CPU; one still loading is read when its image
   * arrives, the film drawn uniform until then).
   */
  thicknessMap?: TextureData | THREE.Texture | null;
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

const filmTextures = new TableCache();
/**
 * A cached Fresnel film texture (~2–20 ms to build, once per film, light and quantity; the
 * tables in use and the most recent ones, table-cache.ts): the light-path switch and repeated materials never
 * rebuild it.
 */
export function physicalFilmTexture(o: { nFilm: number | DispersiveIndex; nOutside: number; nSubstrate: IndexOrMaterial; opdMaxNm: number; illuminant: string; quantity: TextureQuantity }): TextureData {
  const sub = checkIndexOrMaterial('nSubstrate', o.nSubstrate);
  const film = isDispersive(o.nFilm) ? checkIndexOrMaterial('nFilm', o.nFilm) : o.nFilm;
  const ill = parseIlluminant(o.illuminant, 'illuminant').name;
  const key = `${typeof film === 'number' ? film : indexLabel(film)}|${o.nOutside}|${indexLabel(sub)}|${o.opdMaxNm}|${ill}|${o.quantity}`;
  let t = filmTextures.get(key);
  if (!t) {
    t = filmTextures.set(key, buildFresnelFilmReflectanceTexture({ nFilm: film as number | DispersiveIndex, nOutside: o.nOutside, nSubstrate: sub, opdMaxNm: o.opdMaxNm, illuminant: ill, quantity: o.quantity }));
  }
  return t;
}

const filmOpdTables = new TableCache<MicroOpdTables>(8, 4 * 2 ** 20, (t) => t.opdIn.data.byteLength + t.opdOut.data.byteLength);
/**
 * A film's micro OPD tables (buildThinFilmOpdTables), built once per index pair while in use or
 * recent (table-cache.ts): a scene's many films of one index share them. A film's Δin and Δout
 * depend on D·N only (eq. 9, 10), so the tables take 2 samples along D·U, where the default
 * 128 would repeat each row 64 times: the same lookups (bilinear between equal rows), and each
 * material's check that its tables are unchanged (microOpdFormula) reads 1/64 of the texels.
 */
function thinFilmOpdTables(nFilm: number, nOutside: number): MicroOpdTables {
  const key = `${nFilm}|${nOutside}`;
  return filmOpdTables.get(key) ?? filmOpdTables.set(key, buildThinFilmOpdTables(nFilm, nOutside, { tangentSamples: 2 }));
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
  nOutside: number; nSubstrate: IndexOrMaterial; minNm: number; maxNm: number; opdMaxNm: number;
  /** d(t)/thicknessMaxNm as the global map, or null. */
  map: TextureData | null;
  /** The micro OPD tables of nFilm in nOutside. */
  tables: MicroOpdTables }

/** A film's options, checked (ParameterError naming the option); the map as TextureData (its G channel is t). */
function checkFilm(o: Omit<PhysicalFilmOptions, 'thicknessMap'> & { thicknessMap?: TextureData | null }): CheckedFilm {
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
  const t = thinFilmOpdTables(nFilm, nOutside);
  const factor = maxMicroFactor(t.opdIn) + maxMicroFactor(t.opdOut);
  const opdMaxNm = checkNumber('opdMaxNm', o.opdMaxNm ?? Math.max(DEFAULT_FRESNEL_OPD_MAX_NM, Math.ceil(factor * maxNm)), { min: 0, max: 1e6, minExclusive: true, unit: 'nm' });
  const map = o.thicknessMap ?? null;
  if (map !== null && !(map && map.data instanceof Float32Array)) throw new ParameterError('thicknessMap', 'must be a TextureData, a THREE.Texture or null');
  return { nFilm, film, nOutside, nSubstrate, minNm, maxNm, opdMaxNm, map: map ? physicalThicknessMap(map, minNm, maxNm) : null, tables: t };
}

function filmSource(c: CheckedFilm, quantity: TextureQuantity): ReflectanceSource {
  return (illuminant) => physicalFilmTexture({ nFilm: c.film, nOutside: c.nOutside, nSubstrate: c.nSubstrate, opdMaxNm: c.opdMaxNm, illuminant, quantity });
}

/** A physical film's model state (Structure.model.state): its options as given, the map as data and as given. */
interface PhysicalFilmState {
  [key: string]: unknown;
  nFilm: number | DispersiveIndex; nOutside: number; nSubstrate: IndexOrMaterial;
  thicknessMinNm: number; thicknessMaxNm: number;
  /** The Δmax given as an option (kept), or undefined (recomputed from the thickest film). */
  opdMaxNm: number | undefined;
  /** The Δmax of the current reflectance texture. */
  opdMaxNmInUse: number;
  quantity: TextureQuantity;
  /** The thickness map's texels (G = t), or null. */
  map: TextureData | null;
  /** The map as given (a THREE.Texture is watched, see Structure.update). */
  mapInput: TextureData | THREE.Texture | null;
}

/** What a change of a physical film's parameters sets (each one given replaces the film's). */
type PhysicalFilmChange = Partial<Pick<PhysicalFilmState, 'nFilm' | 'nOutside' | 'nSubstrate' | 'thicknessMinNm' | 'thicknessMaxNm' | 'map'>>;

/**
 * Validates a change of a physical film's parameters against its structure (the new Δ must fit
 * the film's texture: a Δmax given as opdMaxNm is kept, else it grows with the film) and
 * returns the function that applies it, or throws ParameterError (named `name`), changing nothing.
 */
function planPhysicalFilm(s: Structure, change: PhysicalFilmChange, name: string): () => void {
  const st = s.model!.state as PhysicalFilmState;
  const next = { ...st, ...change };
  const c = checkFilm({
    nFilm: next.nFilm, nOutside: next.nOutside, nSubstrate: next.nSubstrate, thicknessMinNm: next.thicknessMinNm, thicknessMaxNm: next.thicknessMaxNm,
    opdMaxNm: next.opdMaxNm, thicknessMap: next.map,
  });
  const indices = change.nFilm !== undefined || change.nOutside !== undefined || change.nSubstrate !== undefined;
  const newSource = indices || c.opdMaxNm !== st.opdMaxNmInUse;
  const source = newSource ? filmSource(c, st.quantity) : s.reflectanceSource!;
  const texture = source(s.lightPath === 'exact' ? s.illuminant : 'E');
  try { s.checkScale(0, c.maxNm, c.map, c.tables, texture); } catch (e) {
    if (!(e instanceof ParameterError)) throw e;
    throw new ParameterError(name, `gives a film whose Δ does not fit the structure's opdMaxNm ${c.opdMaxNm} nm (${e.message}); make the structure with a larger opdMaxNm`);
  }
  const f = s.components[0].tables;
  const sameTables = f.opdIn.meta.nFilm === c.nFilm && f.opdIn.meta.nOutside === c.nOutside;
  return () => {
    s.batch(() => {
      if (!sameTables) s.setTables(0, c.tables);
      if (newSource) s.setReflectanceSource(source);
      if (c.map !== s.globalMap) s.setGlobalData(c.map);
      if (s.components[0].scaleNm !== c.maxNm) s.setScale(0, c.maxNm);
    });
    Object.assign(st, change, { opdMaxNmInUse: c.opdMaxNm });
  };
}

/** A film thickness map given as TextureData, a THREE.Texture (loaded, or watched until it loads) or null: sets it on a film structure through `apply`. */
export function setFilmThicknessMap(s: Structure, input: unknown, apply: (s: Structure, map: TextureData | null) => void): void {
  const st = s.model!.state;
  const tex = input as THREE.Texture | null;
  if (tex && tex.isTexture) {
    const ready = !!(tex.image && (tex.image as { width?: number }).width && (tex.image as { height?: number }).height);
    apply(s, ready ? globalMapFromTexture(tex, 'thicknessMap') : null);
    s.watchMap(tex, 'thicknessMap', apply, ready ? tex.version : -1);
  } else {
    if (input !== null && !(input && (input as TextureData).data instanceof Float32Array)) throw new ParameterError('thicknessMap', 'must be a TextureData, a THREE.Texture or null');
    apply(s, input as TextureData | null);
    s.unwatchMap();
  }
  st.mapInput = input as TextureData | THREE.Texture | null;
}

const physicalFilmMap = (s: Structure, map: TextureData | null): void => planPhysicalFilm(s, { map }, 'thicknessMap')();
const filmState = (s: Structure) => s.model!.state as PhysicalFilmState;
/** A physical film's parameter: read from the model state, set through planPhysicalFilm. */
const filmParameter = (key: 'nFilm' | 'nOutside' | 'nSubstrate' | 'thicknessMinNm' | 'thicknessMaxNm'): StructureParameter => ({
  get: (s) => filmState(s)[key],
  set: (s, v) => planPhysicalFilm(s, { [key]: v }, key)(),
});
const PHYSICAL_FILM_PARAMETERS: Record<string, StructureParameter> = {
  nFilm: filmParameter('nFilm'), nOutside: filmParameter('nOutside'), nSubstrate: filmParameter('nSubstrate'),
  thicknessMinNm: filmParameter('thicknessMinNm'), thicknessMaxNm: filmParameter('thicknessMaxNm'),
  thicknessMap: { get: (s) => filmState(s).mapInput, set: (s, v) => setFilmThicknessMap(s, v, physicalFilmMap) },
};

function filmStructure(o: PhysicalFilmOptions, quantity: TextureQuantity): Structure {
  const input = o.thicknessMap ?? null;
  const tex = input as THREE.Texture | null;
  const data = tex && tex.isTexture ? null : (input as TextureData | null);
  const c = checkFilm({ ...o, thicknessMap: data });
  const state: PhysicalFilmState = {
    nFilm: c.film, nOutside: c.nOutside, nSubstrate: c.nSubstrate, thicknessMinNm: c.minNm, thicknessMaxNm: c.maxNm,
    opdMaxNm: o.opdMaxNm, opdMaxNmInUse: c.opdMaxNm, quantity, map: data, mapInput: input,
  };
  const model: StructureModel = { kind: quantity === 'transmittance' ? 'physical-film-transmission' : 'physical-film', parameters: PHYSICAL_FILM_PARAMETERS, state };
  const s = new Structure({
    components: [{ tables: c.tables, scaleNm: c.maxNm, axis: 'tangent', waves: 1, useGlobalMap: true }],
    globalMap: c.map,
    reflectanceSource: filmSource(c, quantity),
    amplitudes: 'physical',
    lightPath: o.lightPath ?? 'exact',
    illuminant: o.illuminant ?? 'D65',
    filterOpd: o.filterOpd,
    transmissionPass: quantity === 'transmittance',
    model,
  });
  if (tex && tex.isTexture) setFilmThicknessMap(s, tex, physicalFilmMap);
  return s;
}

/** The shading options a physical film or multilayer passes to its material. */
function physicalShading(o: PhysicalFilmMaterialOptions): ShadingOptions {
  return {
    shading: o.shading, envMap: o.envMap, envMapIntensity: o.envMapIntensity, strength: o.strength, shininess: o.shininess,
    opacity: o.opacity, transparent: o.transparent, side: o.side, mirrorLights: o.mirrorLights, unclipped: o.unclipped,
  };
}

function filmBuild(o: PhysicalFilmOptions, quantity: TextureQuantity): StructureBuild {
  return { structure: filmStructure(o, quantity), shading: physicalShading(o) };
}

/**
 * A thin film with physical amplitudes: reflection R(Δ, cosθi) of the film on
 * its substrate. Stable signature (the glTF KHR_materials_iridescence loader uses it).
 * Throws ParameterError on a bad option (nFilm < nOutside, thickness out of range, …).
 * The structure (kind 'physical-film'), whose parameters nFilm, nOutside, nSubstrate,
 * thicknessMinNm, thicknessMaxNm and thicknessMap are settable properties (in place, no
 * recompile), and its material's shading options.
 */
export function buildPhysicalFilmStructure(options: PhysicalFilmOptions = {}): StructureBuild {
  return filmBuild(options, 'reflectance');
}

/**
 * The film's transmission pass: the structure of a material that multiplies what is behind by
 * the colour of 1 − R (the light a non-absorbing film lets through, at the eye's angle). Draw
 * it on the same geometry before the reflection (lower renderOrder); on a two-sided bubble
 * both faces tint, as light crossing a bubble passes two films. Meaningful for a transparent
 * substrate. WebGLRenderer only (the node materials refuse a transmission pass).
 */
export function buildPhysicalFilmTransmissionStructure(options: PhysicalFilmOptions = {}): StructureBuild {
  return filmBuild({ ...options, envMap: null }, 'transmittance');
}

/** The film structures of materials or structures given to a setter (ParameterError naming materials[i] for another kind). */
function filmStructures(materials: readonly StructureInput[], kinds: readonly string[], what: string): Structure[] {
  if (!Array.isArray(materials)) throw new ParameterError('materials', `must be an array of ${what}`);
  return materials.map((m, i) => {
    const s = isStructureInput(m) ? structureOf(m) : null;
    if (!s || !kinds.includes(s.kind)) throw new ParameterError(`materials[${i}]`, `must be ${what}`);
    return s;
  });
}
const FILM_KINDS = ['physical-film', 'physical-film-transmission'];
const FILM_WHAT = 'a physical film material or structure (createPhysicalFilmMaterial, createPhysicalFilmTransmissionMaterial or a clone of one)';

/**
 * Sets a physical film's thickness range (d = mix(min, max, t)) and map on its material(s) or
 * structure(s), validated first (on a ParameterError nothing changes). A thin wrapper of the
 * structure's thicknessMap, thicknessMinNm and thicknessMaxNm.
 */
export function setPhysicalFilmThickness(materials: StructureInput[], map: TextureData | null, minNm: number, maxNm: number): void {
  const structures = filmStructures(materials, FILM_KINDS, FILM_WHAT);
  const plans = structures.map((s) => planPhysicalFilm(s, { map, thicknessMinNm: minNm, thicknessMaxNm: maxNm }, 'thicknessMaxNm'));
  plans.forEach((apply, i) => { apply(); const st = filmState(structures[i]); st.mapInput = map; structures[i].unwatchMap(); });
}

/** A physical film's indices (see PhysicalFilmOptions): each one given replaces the material's. */
export interface PhysicalFilmIndices {
  nFilm?: number | DispersiveIndex;
  nOutside?: number;
  nSubstrate?: IndexOrMaterial;
}

/**
 * Changes a physical film's indices in place, on its material(s) or structure(s) from
 * createPhysicalFilmMaterial or createPhysicalFilmTransmissionMaterial (or their clones): the
 * film texture R(Δ, cosθi) (~2 ms, a dispersive one ~17 ms) and its footprint levels (~5 ms)
 * are rebuilt and re-uploaded into the same GPU textures, and with nFilm or nOutside the micro
 * OPD tables (~1.5 ms). No new material, no recompile: what a slider drag needs. The ranges
 * are createPhysicalFilmMaterial's (nFilm ≥ nOutside, …); a Δmax the material was built with
 * (opdMaxNm) must still hold the thickest film's Δ, else the default Δmax is recomputed.
 * Everything is validated first: on a ParameterError nothing changes. A thin wrapper of the
 * structure's nFilm, nOutside and nSubstrate; only the structures given change (a clone's is
 * its own).
 */
export function setPhysicalFilmIndices(materials: StructureInput[], indices: PhysicalFilmIndices): void {
  if (indices === null || typeof indices !== 'object') throw new ParameterError('indices', 'must be an object { nFilm?, nOutside?, nSubstrate? }');
  const structures = filmStructures(materials, FILM_KINDS, FILM_WHAT);
  const change = definedIndices(indices);
  const name = indices.nFilm !== undefined ? 'nFilm' : indices.nOutside !== undefined ? 'nOutside' : 'nSubstrate';
  const plans = structures.map((s) => planPhysicalFilm(s, change, name));
  for (const apply of plans) apply();
}

/** The indices given (an undefined one keeps the material's). */
function definedIndices(x: PhysicalFilmIndices): PhysicalFilmChange {
  const out: PhysicalFilmChange = {};
  if (x.nFilm !== undefined) out.nFilm = x.nFilm;
  if (x.nOutside !== undefined) out.nOutside = x.nOutside;
  if (x.nSubstrate !== undefined) out.nSubstrate = x.nSubstrate;
  return out;
}

/** The material's own options a physical multilayer passes through unchanged (see StructuralColorMaterialOptions). */
type PhysicalMultilayerMaterialOptions = Pick<StructuralColorMaterialOptions,
  'envMap' | 'envMapIntensity' | 'strength' | 'shininess' | 'opacity' | 'transparent' | 'side' | 'shading' | 'mirrorLights' | 'unclipped'>;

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

const multilayerTextures = new TableCache();
/** The stack's R(s, cosθi) by the transfer-matrix method, cached per stack and light (table-cache.ts; ~30 ms to build, a dispersive stack about the same: docs/table-builds.md). */
export function physicalMultilayerTexture(stack: MultilayerStack, illuminant: string): TextureData {
  const ill = parseIlluminant(illuminant, 'illuminant').name;
  // a dispersive index is keyed by its (catalogue) name
  const key = `${JSON.stringify(stack, (_k, v) => (isDispersive(v) ? `material:${v.name}` : v))}|${ill}`;
  let t = multilayerTextures.get(key);
  if (!t) {
    t = multilayerTextures.set(key, buildMultilayerReflectanceTexture({ stack, scaleMax: MULTILAYER_SCALE_MAX, scaleSamples: MULTILAYER_SCALE_SAMPLES, cosSamples: MULTILAYER_COS_SAMPLES, illuminant: ill }));
  }
  return t;
}

/**
 * A multilayer (Bragg stack, beetle cuticle) with physical amplitudes: the
 * transfer-matrix table R(s, cosθi) sampled by the generic material. The micro tables are
 * direction-independent (Δ = scale · (½ + ½) = s): the angle enters through the table's cosθi
 * rows (N·E for the environment, L·H for lights), as for the physical film.
 * Throws ParameterError on a bad stack or scale. The structure (kind 'physical-multilayer'),
 * whose stack and thicknessScale are settable properties, and its material's shading options.
 */
export function buildPhysicalMultilayerStructure(o: PhysicalMultilayerOptions): StructureBuild {
  if (!o || !o.stack || typeof o.stack !== 'object') throw new ParameterError('stack', 'must be a multilayer stack {layers: [{n, thicknessNm}, …], repeat, nSubstrate, nOutside}');
  const s = checkNumber('thicknessScale', o.thicknessScale ?? 1, { min: 0, max: MULTILAYER_SCALE_MAX, minExclusive: true });
  checkMultilayerStack(o.stack); // validates the stack before a material exists (its table is built for the chosen light only)
  const structure = new Structure({
    components: [{ tables: buildConstantOpdTables(0.5, 0.5), scaleNm: s, axis: 'tangent', waves: 1, useGlobalMap: false }],
    reflectanceSource: multilayerSource(o.stack),
    amplitudes: 'physical',
    lightPath: o.lightPath ?? 'exact',
    illuminant: o.illuminant ?? 'D65',
    model: { kind: 'physical-multilayer', parameters: MULTILAYER_PARAMETERS, state: { stack: o.stack } },
  });
  return { structure, shading: physicalShading(o) };
}

/** A stack checked (ParameterError naming stack.…). */
function checkMultilayerStack(stack: MultilayerStack): void {
  if (!stack || typeof stack !== 'object') throw new ParameterError('stack', 'must be a multilayer stack {layers: [{n, thicknessNm}, …], repeat, nSubstrate, nOutside}');
  if (!Array.isArray(stack.layers)) throw new ParameterError('stack.layers', `must be an array of layers {n, thicknessNm}, got ${String(stack.layers)}`);
  checkStack(stack, 'stack.');
}

function multilayerSource(stack: MultilayerStack): ReflectanceSource {
  return (illuminant) => physicalMultilayerTexture(stack, illuminant);
}

/** A physical multilayer's parameters: the stack (its table rebuilt in place) and every layer's thickness scale s, (0, 2]. */
const MULTILAYER_PARAMETERS: Record<string, StructureParameter> = {
  stack: {
    get: (s) => s.model!.state.stack,
    set: (s, v) => {
      checkMultilayerStack(v as MultilayerStack);
      s.setReflectanceSource(multilayerSource(v as MultilayerStack));
      s.model!.state.stack = v;
    },
  },
  thicknessScale: {
    get: (s) => s.components[0].scaleNm,
    set: (s, v) => { checkNumber('thicknessScale', v, { min: 0, max: MULTILAYER_SCALE_MAX, minExclusive: true }); s.setScaleAs('thicknessScale', 0, v); },
  },
};

/**
 * Changes a physical multilayer's stack in place (a layer's thickness or index, the repeat
 * count, the substrate), on materials or structures from createPhysicalMultilayerMaterial (the
 * presets built on it included) or their clones: the table R(s, cosθi) for the structure's
 * light (~30 ms, a dispersive stack about the same) is rebuilt and re-uploaded into the same GPU
 * texture. No new material, no recompile: what a slider drag needs. The stack is validated
 * first (ParameterError naming stack.…, and nothing changes). The thickness scale s stays.
 * A thin wrapper of the structure's `stack`.
 */
export function setPhysicalMultilayerStack(materials: StructureInput[], stack: MultilayerStack): void {
  if (!Array.isArray(materials)) throw new ParameterError('materials', 'must be an array of physical multilayer materials');
  checkMultilayerStack(stack);
  const structures = filmStructures(materials, ['physical-multilayer'], 'a physical multilayer material or structure (createPhysicalMultilayerMaterial or a clone of one)');
  for (const s of structures) s.stack = stack;
}
