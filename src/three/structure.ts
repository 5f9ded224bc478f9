/**
 * Structure: one structure's state, apart from any material that draws it (paper Fig. 3's data):
 * one or two components, each a pair of micro OPD tables (paper Fig. 4/6b/9) with a scale (film
 * thickness or grating pitch, nm), an axis (tangent or bitangent) and a number of waves m; an
 * optional global texture (Fig. 6a) scaling them; the reflectance texture R(Δ, m) or R(Δ, cosθi)
 * (Fig. 7) with its footprint levels; an optional intensity texture (eq. 12); the light spectrum
 * and light path; the direction U (tangent, uv or circular).
 *
 * It holds the GPU copies of those tables and their caches, the `uniforms` (Record<name,
 * {value}>) the GLSL chunks read (uOpd0/1, uOpdInMeta0, uScale0, uWaves0, uReflectance,
 * uReflectanceMeta, uReflectancePrefiltered, uReflectancePrefiltered3D, uPrefilterMeta, and a
 * physical table's change from its bare base uReflectanceChange, uReflectanceChangePrefiltered,
 * uReflectanceChangePrefiltered3D (readsReflectanceChange), uGlobalMap, uIntensity…, uLightRatio,
 * uStructureCenter/Axis/Rotation…) and the `defines`
 * (Record<name, string | number>) that switch the chunks' features from the data:
 * NUM_COMPONENTS, SPECTRAL_SAMPLES, OPD_FORMULA0/1, SPECTRAL_REFERENCE, USE_GLOBAL_MAP,
 * USE_INTENSITY, INTENSITY_FORMULA, ISOTROPIC_STRUCTURE, PHYSICAL_AMPLITUDES, FILTER_OPD,
 * TRANSMISSION_PASS, DOMAIN_TILT, FOOTPRINT_LEVEL_ATLAS. `version` counts the changes of `defines`: a material that
 * binds the structure compares it before a draw and recompiles on a change. Uniform changes
 * never recompile: every material reads the same uniform objects.
 *
 * Renderer-independent: three.js is imported for its types only. The GPU objects (DataTexture,
 * Data3DTexture, Vector3…) are created with the three.js namespace the first binding material
 * gives (`attach`): 'three' for StructuralColorMaterial and StructuralPhysicalMaterial,
 * 'three/webgpu' for the node materials (both export the same classes).
 *
 * Ownership: a material that made its structure from options (either entry's factories, `new
 * StructuralColorMaterial(options)`) owns it and disposes it in its own `dispose()`; a structure
 * given to a material (`{ structure }`) is the caller's, and the material never disposes it.
 * `dispose()` frees the GPU textures only: the structure stays usable (three.js re-uploads a
 * disposed texture on its next draw), so disposing a structure that another material still
 * draws breaks nothing.
 *
 * Parameters are validated properties (ParameterError naming the property and its range;
 * nothing changes on an error). A structure made by a factory also carries the factory's own
 * parameters (`thicknessMaxNm`, `nFilm`, `stack`, `trackPitchNm`…), see StructureModel; reading
 * one the structure does not have gives undefined, setting it throws ParameterError.
 */
import type * as THREE from 'three';
import {
  buildFootprintLevelAtlas, buildPrefilteredReflectanceTexture, reflectanceChangeFromBare, firstFilterFootprintNm, fitsFootprintLevelAtlas, footprintLevelAtlasShelves, prefilterLevelCount, type PrefilterLayout, buildThinFilmOpdTables, intensityFormula, microOpdFormula, type MicroOpdFormula,
  checkBoolean, checkChoice, checkInteger, checkNumber, parseIlluminant, ParameterError,
  AMPLITUDE_MODELS, COLOR_MODES, LIGHT_PATHS, STRUCTURE_AXES, STRUCTURE_DIRECTIONS,
  type AmplitudeModel, type ColorMode, type LightPath, type StructureAxis, type StructureDirection, type MicroOpdTables, type TextureData,
} from '../core/index.js';
import { globalMapFrom, globalMapFromTexture, microOpdTablesFrom, textureImageReady, type MicroOpdTablesInput } from './texture-input.js';
import { cropReflectanceRows } from './reflectance-rows.js';
import { acquireShared, rekeyShared, releaseShared, sharedRefs } from './gpu-texture-pool.js';
import {
  constantTexture, dataTexture3DOf, dataTextureOf, illuminantRatioOf, illuminantWhite, lazyDataTexture, lazyDataTexture3D, setLazyTexels, isIsotropic, opdTableMeta, packedOpdTexture, sharedReflectanceFor, spectralWeightsTexture, type ThreeRuntime,
} from './structure-textures.js';

export type { ThreeRuntime };
export { STRUCTURE_AXES, STRUCTURE_DIRECTIONS, type StructureAxis, type StructureDirection };
/** Builds (or returns from a cache) the reflectance texture for a light spectrum name. Must be cheap on repeat calls. */
export type ReflectanceSource = (illuminant: string) => TextureData;

/** One structure component: Δ = scaleNm · (global value if useGlobalMap) · (table_in(L) + table_out(E)). */
export interface StructureComponent {
  /** The micro OPD tables: the core's TextureData pair, or two THREE.Textures (channels: texture-input.ts microOpdTableFromTexture). */
  tables: MicroOpdTablesInput;
  /** Film thickness for global value 1, or grating pitch, nm, in (0, 100000]. */
  scaleNm: number;
  /** Which surface direction is the structure's U (paper Fig. 2). */
  axis: StructureAxis;
  /** Interfering equal waves m, integer in [1, rows of the reflectance texture]. */
  waves: number;
  /** Multiply the scale by the global texture (a film's thickness distribution). */
  useGlobalMap: boolean;
}

/** The single-slit highlight (paper eq. 12) along one component's axis. */
export interface IntensitySpec {
  texture: TextureData;
  /** Slit width a, nm, in (0, 100000]. */
  slitWidthNm: number;
  /** Index of the component whose D·U the slit argument uses (0 or 1). */
  component: number;
}

/** A 3-vector: a THREE.Vector3 or anything with finite x, y, z. */
export interface Vector3Like { x: number; y: number; z: number }

/**
 * A structure's named parameter (e.g. a film's thicknessMaxNm): get and set through the
 * structure's generic setters (setScale, globalMap, setTables, setReflectanceSource), which
 * validate and update in place. `set` validates everything before it changes anything.
 */
export interface StructureParameter {
  get(s: Structure): unknown;
  set(s: Structure, value: unknown): void;
}

/**
 * What a factory knows about its structure: its kind ('thin-film', 'physical-film',
 * 'physical-multilayer', 'compact-disc'…), its named parameters, and their state (plain data;
 * a clone of the structure gets a shallow copy).
 */
export interface StructureModel {
  readonly kind: string;
  readonly parameters: Readonly<Record<string, StructureParameter>>;
  readonly state: Record<string, unknown>;
}

/**
 * Options of a Structure. Every one has a default, so `new Structure()` is a soap film: n 1.33,
 * 1400 nm, m = 2, no global texture.
 */
export interface StructureOptions {
  /** One or two structure components (two multiply, e.g. a CD's tracks × pits). @default a 1400 nm soap film */
  components?: StructureComponent[];
  /**
   * The global texture: R = the factor the scale of components with useGlobalMap is multiplied
   * by (a film's thickness / scaleNm), ≥ 0. TextureData or a THREE.Texture (DataTexture or an
   * image; read on the CPU for the OPD range check — an image still loading is read when it
   * arrives, and drawn as no map until then). @default null (factor 1)
   */
  globalMap?: TextureData | THREE.Texture | null;
  /** A fixed reflectance texture (then lightPath must be 'paper'). @default undefined (reflectanceSource is used) */
  reflectance?: TextureData;
  /** Reflectance textures per light spectrum. @default the paper's R(Δ, m), cached per light */
  reflectanceSource?: ReflectanceSource;
  /** The amplitude model the reflectance texture holds: 'paper' (rows m) or 'physical' (rows cosθi ∈ [0, 1]). @default 'paper' */
  amplitudes?: AmplitudeModel;
  /** How the light's spectrum enters: 'paper' (texture under E × light RGB) or 'exact' (a texture per light). @default 'paper' */
  lightPath?: LightPath;
  /** Anti-aliasing: the mean of R over the pixel's Δ footprint, from the running-integral texture. @default true */
  filterOpd?: boolean;
  /** Transmission pass: the reflectance texture holds 1 − R (see createPhysicalFilmTransmissionMaterial). @default false */
  transmissionPass?: boolean;
  /** The single-slit highlight (paper eq. 12), or null. @default null */
  intensity?: IntensitySpec | null;
  /** Light spectrum: E | D65 | A | F11 | blackbody:<K>, K in [500, 100000]. @default 'E' */
  illuminant?: string;
  /** 'lookup' (the reflectance texture) or 'spectral' (R(λ) integrated per pixel; paper amplitudes only). @default 'lookup' */
  mode?: ColorMode;
  /** Wavelengths of the spectral reference, integer [2, 471]. @default 81 (380–780 nm every 5 nm) */
  spectralSamples?: number;
  /**
   * Crystal domains: the global texture's G and B channels are the components along the surface
   * frame (T, B) of a tilted structure normal (opal). Needs a globalMap. @default false
   */
  domainTilt?: boolean;
  /** Where U comes from (see StructureDirection). @default 'tangent' */
  structureDirection?: StructureDirection;
  /** 'circular': the centre, object space. @default (0, 0, 0) */
  structureCenter?: Vector3Like;
  /** 'circular': the axis, object space (normalised). @default (0, 0, 1) */
  structureAxis?: Vector3Like;
  /** 'uv': rotation of U from the uv tangent, rad, counter-clockwise, [−2π, 2π]. @default 0 */
  structureRotation?: number;
  /** A factory's named parameters (see StructureModel). @default none */
  model?: StructureModel | null;
  /** The three.js namespace to create GPU objects with now ('three' or 'three/webgpu'). @default the first binding material's */
  three?: ThreeRuntime;
}

const MAX_SCALE_NM = 100000;
/** The OPD_FORMULA define of each formula (componentTexel in glsl/component-texel.glsl): tables the core built and nobody changed are evaluated in the shader instead of fetched. */
const OPD_FORMULA_DEFINE: Record<MicroOpdFormula['kind'], number> = { 'thin-film': 1, grating: 2, constant: 3 };
/** Formulas whose tables never vary along D·U (microOpdFormula kinds). */
const ISOTROPIC_FORMULAS: readonly string[] = ['thin-film', 'constant'];
/** GPU copies of reflectance textures a structure keeps (light and table switches are free within it). */
const REFLECTANCE_GPU_CACHE = 4;

/** A component with its tables as the core's TextureData. */
interface CheckedComponent extends StructureComponent { tables: MicroOpdTables }

function checkComponent(c: StructureComponent, i: number, maxWaves: number): CheckedComponent {
  if (!c) throw new ParameterError(`components[${i}]`, 'must be a structure component {tables, scaleNm, axis, waves, useGlobalMap}');
  const tables = microOpdTablesFrom(c.tables, `components[${i}].tables`);
  checkNumber(`components[${i}].scaleNm`, c.scaleNm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
  checkChoice(`components[${i}].axis`, c.axis, STRUCTURE_AXES);
  checkInteger(`components[${i}].waves`, c.waves, 1, maxWaves);
  checkBoolean(`components[${i}].useGlobalMap`, c.useGlobalMap);
  return { ...c, tables };
}

/** The structure `new Structure()` holds: a soap film (n 1.33 in air), 1400 nm at global value 1, m = 2. */
function defaultComponents(): StructureComponent[] {
  return [{ tables: buildThinFilmOpdTables(1.33, 1), scaleNm: 1400, axis: 'tangent', waves: 2, useGlobalMap: true }];
}

const factorCache = new WeakMap<TextureData, number>();
/** Largest |Δ/scale| of a micro OPD table over the texels where the direction couples (nm of OPD per nm of scale). */
export function maxMicroFactor(t: TextureData): number {
  let f = factorCache.get(t);
  if (f === undefined) {
    const off = Number(t.meta.opdPerNmOffset), range = Number(t.meta.opdPerNmRange);
    f = 0;
    for (let i = 0; i < t.width * t.height; i++) if (t.data[4 * i + 1] >= 0.5) f = Math.max(f, Math.abs(off + range * t.data[4 * i]));
    factorCache.set(t, f);
  }
  return f;
}
const mapMaxCache = new WeakMap<TextureData, number>();
/** Largest value of a global map's R channel (the factor it can multiply a scale by). */
function mapMax(t: TextureData): number {
  let m = mapMaxCache.get(t);
  if (m === undefined) { m = 0; for (let i = 0; i < t.width * t.height; i++) m = Math.max(m, t.data[4 * i]); mapMaxCache.set(t, m); }
  return m;
}
const prefilteredCache = { 'row-major': new WeakMap<TextureData, TextureData>(), 'level-major': new WeakMap<TextureData, TextureData>() };
/** Footprint levels exist for an OPD axis from 0 (every reflectance texture the renderer builds). */
function hasFootprintLevels(t: TextureData): boolean {
  return t.uAxis.quantity === 'opd_nm' && t.uAxis.min === 0;
}
/**
 * A reflectance table's GPU copies: the table, its footprint levels in 2D (r itself when it has
 * none; a physical table's packed atlas where it fits, else the level-major stack), and a
 * physical table's full level-major stack as a 3D texture (the 2D stack's texels; beside an
 * atlas, the atlas and the stack are each built on their first upload).
 */
interface ReflectanceGpu {
  r: THREE.DataTexture; f: THREE.DataTexture; f3: THREE.Data3DTexture | null;
  /**
   * A physical table's change from its bare base (core reflectance-change.ts), read by three.js's
   * physical shading in place of r, f and f3 (each built on its first upload): c0 the table, c and
   * c3 its footprint levels as f's and f3's.
   */
  c0: THREE.DataTexture | null; c: THREE.DataTexture | null; c3: THREE.Data3DTexture | null;
}
/** Whether a cached GPU copy can take a table's new texels in place (the same 2D levels' size, a 3D view for a physical table). */
function sameLayout(g: ReflectanceGpu, flat: { width: number; height: number } | null, physical: boolean): boolean {
  if (flat === null) return g.f === g.r;
  return g.f !== g.r && g.f.image.width === flat.width && g.f.image.height === flat.height && (g.f3 !== null) === physical;
}
function disposeGpu(g: ReflectanceGpu): void {
  g.r.dispose();
  g.f.dispose();
  g.f3?.dispose();
  g.c0?.dispose();
  g.c?.dispose();
  g.c3?.dispose();
}
/** The pool variant of a table's GPU copies (gpu-texture-pool.ts): no levels, 2D levels, or 2D and 3D levels. */
function reflectanceVariant(levels: boolean, physical: boolean): string {
  return !levels ? 'reflectance' : physical ? 'reflectance+levels2D+3D' : 'reflectance+levels2D';
}
const variantOf = (g: ReflectanceGpu): string => reflectanceVariant(g.f !== g.r, g.f3 !== null);
/**
 * The pool key of a component's packed micro OPD texture: the core's own tables of a formula
 * (microOpdFormula) by the formula's parameters, size and axes, so every film of one index shares
 * one texture however many times its tables were built; any other tables by identity.
 */
function opdPoolKey(tables: MicroOpdTables, f: MicroOpdFormula | null): object | string {
  if (!f) return tables;
  const a = tables.opdIn, b = tables.opdOut;
  return `opd:${JSON.stringify(f)}:${a.width}x${a.height}:${a.uAxis.min},${a.uAxis.max},${a.vAxis.min},${a.vAxis.max}:${a.meta.opdPerNmOffset},${a.meta.opdPerNmRange},${b.meta.opdPerNmOffset},${b.meta.opdPerNmRange}`;
}
/** A table's footprint levels: every row's first width (2 texels, nm) and the level count. */
function footprintLevelsOf(t: TextureData): { w1: number; levels: number } {
  const w1 = firstFilterFootprintNm((t.uAxis.max - t.uAxis.min) / (t.width - 1));
  return { w1, levels: prefilterLevelCount(t.uAxis.max, w1) };
}
/**
 * The footprint levels of a reflectance table whose rows are not the paper's waves, every row's
 * first width 2 texels. A physical-amplitude table R(Δ, cosθi) is stacked level-major (the shader
 * reads it so, reflectance-lookup.glsl): one bilinear fetch blends two cosθi rows of a level, and
 * level 0 is the table itself, where the shader reads the bare base (bare-reflectance.glsl)
 * without a copy of the table on the GPU. Any other such table row-major.
 */
function prefilteredOf(t: TextureData, physical: boolean): TextureData {
  const layout: PrefilterLayout = physical ? 'level-major' : 'row-major';
  let p = prefilteredCache[layout].get(t);
  if (!p) {
    const { w1, levels } = footprintLevelsOf(t);
    p = buildPrefilteredReflectanceTexture(t, new Array<number>(t.height).fill(w1), levels, layout);
    prefilteredCache[layout].set(t, p);
  }
  return p;
}
/** Whether a physical-amplitude table's first column is its bare base (core reflectanceChangeFromBare: Δ or the thickness scale from 0). */
function hasBareBase(t: TextureData): boolean {
  return (t.uAxis.quantity === 'opd_nm' || t.uAxis.quantity === 'thickness_scale') && t.uAxis.min === 0 && t.vAxis.quantity === 'cos_theta_i';
}
const changeCache = new WeakMap<TextureData, TextureData>();
/** A physical-amplitude table's change from its bare base (core reflectanceChangeFromBare), cached per table. */
function changeOf(t: TextureData): TextureData {
  let c = changeCache.get(t);
  if (!c) { c = reflectanceChangeFromBare(t); changeCache.set(t, c); }
  return c;
}
const atlasCache = new WeakMap<TextureData, TextureData>();
/** Whether a physical-amplitude table's 2D footprint levels are the packed atlas (core footprint-level-atlas.ts): a power-of-two Δ width. */
function usesLevelAtlas(t: TextureData): boolean {
  return hasFootprintLevels(t) && fitsFootprintLevelAtlas(t.width, footprintLevelsOf(t).levels);
}
/** A physical-amplitude table's footprint levels packed into the atlas (level 0, the table, included), cached per table. */
function levelAtlasOf(t: TextureData): TextureData {
  let a = atlasCache.get(t);
  if (!a) {
    const { w1, levels } = footprintLevelsOf(t);
    a = buildFootprintLevelAtlas(t, w1, levels);
    atlasCache.set(t, a);
  }
  return a;
}
function checkVector(name: string, v: unknown, nonZero: boolean): Vector3Like {
  const x = v as Vector3Like;
  if (!x || typeof x !== 'object' || ![x.x, x.y, x.z].every(Number.isFinite) || (nonZero && x.x * x.x + x.y * x.y + x.z * x.z === 0)) {
    throw new ParameterError(name, `must be a ${nonZero ? 'non-zero ' : ''}THREE.Vector3 with finite components (object space)`);
  }
  return x;
}
/** Every uniform a structure holds (the names the GLSL chunks read). */
export const STRUCTURE_UNIFORM_NAMES: readonly string[] = [
  'uLightRatio', 'uWhiteInv', 'uReflectance', 'uReflectanceMeta', 'uReflectancePrefiltered', 'uReflectancePrefiltered3D', 'uPrefilterMeta',
  // a physical table's change from its bare base, read in place of uReflectance, uReflectancePrefiltered(3D) (REFLECTANCE_CHANGE)
  'uReflectanceChange', 'uReflectanceChangePrefiltered', 'uReflectanceChangePrefiltered3D',
  'uSpectralWeights', 'uGlobalMap', 'uIntensity', 'uIntensityMeta', 'uIntensityComponent', 'uStructureCenter', 'uStructureAxis', 'uStructureRotation',
  ...[0, 1].flatMap((i) => [`uOpd${i}`, `uOpdFormula${i}`, `uOpdInMeta${i}`, `uOpdOutMeta${i}`, `uScale${i}`, `uAxis${i}`, `uWaves${i}`, `uGlobal${i}`]),
  // a physically based grating's (physical-grating.ts; glsl/physical-grating-uniforms.glsl)
  'uGratingOrders', 'uGratingZero', 'uGratingBands', 'uGratingBandNm', 'uGratingOrdersMeta', 'uGratingPitchNm', 'uGratingRoughness', 'uGratingAxis',
];

/**
 * Whether three.js's physical shading of a structure reads the change from its bare base (core
 * reflectance-change.ts; define REFLECTANCE_CHANGE): a physical-amplitude table whose first
 * column is the bare base (`s.uniforms.uReflectanceChange` set: Δ or the thickness scale from
 * 0), one component, no slit intensity, drawn as a change to three.js's Fresnel (not the
 * structure's own lobe). Its lookups then read uReflectanceChange, uReflectanceChangePrefiltered
 * and uReflectanceChangePrefiltered3D in place of uReflectance, uReflectancePrefiltered and
 * uReflectancePrefiltered3D (changeUniformName), and it fetches no bare base. Two components or
 * an intensity multiply reflectances, which a difference does not carry.
 */
export function readsReflectanceChange(s: Structure, ownLobe: boolean): boolean {
  const d = s.defines;
  return !ownLobe && 'PHYSICAL_AMPLITUDES' in d && Number(d.NUM_COMPONENTS ?? 1) === 1 && !('USE_INTENSITY' in d) && !('SPECTRAL_REFERENCE' in d)
    && !('PHYSICAL_GRATING' in d) && s.uniforms.uReflectanceChange.value !== null;
}
const CHANGE_UNIFORMS: Readonly<Record<string, string>> = {
  uReflectance: 'uReflectanceChange', uReflectancePrefiltered: 'uReflectanceChangePrefiltered', uReflectancePrefiltered3D: 'uReflectanceChangePrefiltered3D',
};
/** The uniforms a material reads the change from the bare base by (readsReflectanceChange): its name for each of the structure's tables. */
export const REFLECTANCE_CHANGE_UNIFORMS: readonly string[] = Object.keys(CHANGE_UNIFORMS);
/** The structure uniform a material binds under `name` when it reads the change from the bare base. */
export function changeUniformName(name: string): string {
  return CHANGE_UNIFORMS[name] ?? name;
}

/**
 * A physically based grating a structure draws (physical-grating.ts): its colour tables (core
 * grating-order-texture.ts: the orders' prefiltered colours, the zero order's, the environment's
 * bands), their axes, the pitch, the roughness (α = roughness²) and which surface axis is the
 * grating vector (0 tangent, 1 bitangent). Immutable data; the structure holds it as given.
 */
export interface PhysicalGratingState {
  surface: unknown;
  grooveAcross: 'tangent' | 'bitangent';
  orders: TextureData; zero: TextureData; bands: TextureData;
  bandNm: readonly [number, number, number];
  ordersMeta: readonly [number, number, number, number];
  pitchNm: number;
  roughness: number;
}

/** A THREE.Texture given as a map whose texels are read when its image arrives or changes (see Structure.update). */
interface WatchedMap { texture: THREE.Texture; version: number; parameter: string; apply: (s: Structure, data: TextureData | null) => void }

/** The names of the factories' parameters a Structure exposes as properties (see StructureModel). */
export const STRUCTURE_PARAMETER_NAMES = [
  'thicknessMap', 'thicknessMinNm', 'thicknessMaxNm', 'thicknessScale', 'nFilm', 'nOutside', 'nSubstrate', 'stack',
  'pitchNm', 'trackPitchNm', 'pitPitchNm', 'waves', 'trackWaves', 'pitWaves',
] as const;
export type StructureParameterName = typeof STRUCTURE_PARAMETER_NAMES[number];

export class Structure {
  readonly isStructure = true;
  private static nextId = 0;
  /** A number unique to this structure (a material's program key may name it). */
  readonly id = Structure.nextId++;
  /** Counts the changes of `defines` (a binding material recompiles when it differs from the one it compiled with). */
  version = 0;
  private _model: StructureModel | null;
  private _components!: CheckedComponent[];
  /** Per component: the OPD_FORMULA define (0: read the micro table; see microOpdFormula). */
  private _formulas: number[] = [0, 0];
  /** Per component: the formula its tables sample (microOpdFormula, one pass over the texels: taken with the define). */
  private _formulaOf: (MicroOpdFormula | null)[] = [null, null];
  /** The intensity texture is the core's own single-slit table, unchanged (intensityFormula): the shader evaluates sin²x / x². */
  private _intensityFormula = false;
  private _globalMap: TextureData | null;
  private _reflectance!: TextureData;
  private _intensity: IntensitySpec | null;
  private _illuminant: string;
  private _mode!: ColorMode;
  private _spectralSamples: number;
  private _owned = new Map<string, THREE.Texture>();
  private _physicalGrating: PhysicalGratingState | null = null;
  /** Pooled GPU textures this structure holds, by slot (gpu-texture-pool.ts): shared with other structures of the same data. */
  private _held = new Map<string, { key: object | string; variant: string; value: THREE.Texture }>();
  private _source: ReflectanceSource | null;
  private _fixedReflectance: TextureData | null;
  private _amplitudes: AmplitudeModel;
  private _lightPath: LightPath;
  private _filterOpd: boolean;
  private _transmission: boolean;
  private _domainTilt: boolean;
  /** A GPU texture bound as the global texture instead of _globalMap's data (not owned). */
  private _gpuGlobal: THREE.Texture | null = null;
  private _direction: StructureDirection = 'tangent';
  private _center: Vector3Like = { x: 0, y: 0, z: 0 };
  private _axisVector: Vector3Like = { x: 0, y: 0, z: 1 };
  private _rotation = 0;
  private _watched: WatchedMap | null = null;
  /** GPU copies of the reflectance (and integral) textures, per TextureData: switching the light back is free. */
  private _reflectanceGpu = new Map<TextureData, ReflectanceGpu>();
  /** Cached GPU copies of a replaced source's textures: the first to be re-uploaded in place. */
  private _retiredGpu = new Set<TextureData>();
  private _batch = false;
  private _dropWithoutDispose = false;
  private _three: ThreeRuntime | null = null;
  private _uniforms: Record<string, { value: unknown }> | null = null;
  private _defines: Record<string, string | number> = {};
  private _defineKey = '';

  constructor(options: StructureOptions = {}) {
    if (options === null || typeof options !== 'object') throw new ParameterError('options', 'must be an object of StructureOptions');
    const o = { ...options, components: options.components ?? defaultComponents() };
    if (!Array.isArray(o.components) || o.components.length < 1 || o.components.length > 2) throw new ParameterError('components', 'must be an array of 1 or 2 structure components');
    this._model = o.model ?? null;
    this._amplitudes = checkChoice('amplitudes', o.amplitudes ?? 'paper', AMPLITUDE_MODELS);
    this._lightPath = checkChoice('lightPath', o.lightPath ?? 'paper', LIGHT_PATHS);
    if (o.reflectance && o.reflectanceSource) throw new ParameterError('reflectance', 'give either reflectance or reflectanceSource, not both');
    if (o.reflectance && this._lightPath === 'exact') throw new ParameterError('lightPath', "'exact' needs a reflectanceSource (a fixed reflectance texture has one light)");
    this._fixedReflectance = o.reflectance ?? null;
    this._source = o.reflectance ? null : (o.reflectanceSource ?? sharedReflectanceFor);
    this._filterOpd = o.filterOpd === undefined ? true : checkBoolean('filterOpd', o.filterOpd);
    this._transmission = o.transmissionPass === undefined ? false : checkBoolean('transmissionPass', o.transmissionPass);
    this._illuminant = parseIlluminant(o.illuminant ?? 'E').name;
    this._reflectance = this.reflectanceData(this._lightPath, this._illuminant);
    // the physical mode's rows are cosθi, not waves: m is unused there (any whole m ≥ 1 is accepted)
    const maxWaves = this._amplitudes === 'paper' ? this._reflectance.height : 256;
    this._components = o.components.map((c, i) => checkComponent(c, i, maxWaves));
    this._components.forEach((_c, i) => this.updateFormula(i));
    this._domainTilt = o.domainTilt === undefined ? false : checkBoolean('domainTilt', o.domainTilt);
    this._globalMap = null;
    const map = o.globalMap ?? null;
    if ((map as THREE.Texture | null)?.isTexture) {
      const tex = map as THREE.Texture;
      if (!textureImageReady(tex) && this._domainTilt) throw new ParameterError('domainTilt', 'needs a globalMap whose texels are known (its G, B channels hold the tilted normals): give a loaded texture or TextureData');
      if (textureImageReady(tex)) this._globalMap = globalMapFromTexture(tex, 'globalMap');
      this.watchMap(tex, 'globalMap', setGlobal, textureImageReady(tex) ? tex.version : -1);
    } else this._globalMap = globalMapFrom(map, 'globalMap');
    if (this._domainTilt && !this._globalMap) throw new ParameterError('domainTilt', 'needs a globalMap (its G, B channels hold the tilted normals)');
    this._intensity = o.intensity ?? null;
    if (this._intensity) this.checkIntensity(this._intensity);
    this.updateIntensityFormula();
    this._components.forEach((c, i) => this.checkFits(i, c.scaleNm, c.useGlobalMap ? this._globalMap : null, c.tables));
    this._mode = this.checkMode(o.mode ?? 'lookup');
    this._spectralSamples = checkInteger('spectralSamples', o.spectralSamples ?? 81, 2, 471);
    if (o.structureDirection !== undefined) this._direction = checkChoice('structureDirection', o.structureDirection, STRUCTURE_DIRECTIONS);
    if (o.structureCenter !== undefined) { const v = checkVector('structureCenter', o.structureCenter, false); this._center = { x: v.x, y: v.y, z: v.z }; }
    if (o.structureAxis !== undefined) { const v = checkVector('structureAxis', o.structureAxis, true), l = Math.hypot(v.x, v.y, v.z); this._axisVector = { x: v.x / l, y: v.y / l, z: v.z / l }; }
    if (o.structureRotation !== undefined) this._rotation = checkNumber('structureRotation', o.structureRotation, { min: -2 * Math.PI, max: 2 * Math.PI, unit: 'rad' });
    this.applyDefines();
    if (o.three) this.attach(o.three);
  }

  // ---- binding ------------------------------------------------------------------------------

  /**
   * Gives the structure the three.js namespace to create its GPU objects with ('three' or
   * 'three/webgpu'; the first call wins, later ones are no-ops) and creates them. Called by
   * every material that binds the structure.
   */
  attach(three: ThreeRuntime): this {
    if (this._three) return this;
    if (!three || typeof three.DataTexture !== 'function' || typeof three.Vector3 !== 'function') throw new ParameterError('three', "must be the three.js namespace (import * as THREE from 'three' or 'three/webgpu')");
    this._three = three;
    const T = three;
    const u: Record<string, { value: unknown }> = {
      uLightRatio: { value: new T.Vector3(1, 1, 1) },
      uWhiteInv: { value: new T.Vector3(1, 1, 1) },
      uReflectance: { value: null },
      uReflectanceMeta: { value: new T.Vector4() },
      uReflectancePrefiltered: { value: null },
      uReflectancePrefiltered3D: { value: null },
      uReflectanceChange: { value: null },
      uReflectanceChangePrefiltered: { value: null },
      uReflectanceChangePrefiltered3D: { value: null },
      uPrefilterMeta: { value: new T.Vector4() },
      uSpectralWeights: { value: null },
      uGlobalMap: { value: null },
      uIntensity: { value: null },
      uIntensityMeta: { value: new T.Vector4() },
      uIntensityComponent: { value: 0 },
      uStructureCenter: { value: new T.Vector3(this._center.x, this._center.y, this._center.z) },
      uStructureAxis: { value: new T.Vector3(this._axisVector.x, this._axisVector.y, this._axisVector.z) },
      uStructureRotation: { value: this._rotation },
      uGratingOrders: { value: null }, uGratingZero: { value: null }, uGratingBands: { value: null },
      uGratingBandNm: { value: new T.Vector3() }, uGratingOrdersMeta: { value: new T.Vector4() },
      uGratingPitchNm: { value: 1 }, uGratingRoughness: { value: 0.1 }, uGratingAxis: { value: 1 },
    };
    for (let i = 0; i < 2; i++) {
      Object.assign(u, {
        [`uOpd${i}`]: { value: null }, [`uOpdFormula${i}`]: { value: new T.Vector2() },
        [`uOpdInMeta${i}`]: { value: new T.Vector4() }, [`uOpdOutMeta${i}`]: { value: new T.Vector4() },
        [`uScale${i}`]: { value: 1 }, [`uAxis${i}`]: { value: 0 }, [`uWaves${i}`]: { value: 1 }, [`uGlobal${i}`]: { value: 0 },
      });
    }
    this._uniforms = u;
    this.rebuildAll();
    return this;
  }

  /** The three.js namespace the GPU objects are made with, or null before the first material binds the structure. */
  get three(): ThreeRuntime | null { return this._three; }

  /**
   * The uniforms the GLSL chunks (and the node materials' adapter) read, Record<name, {value}>;
   * the same objects for every material that binds the structure. Needs the three.js namespace
   * (a binding material, or options.three).
   */
  get uniforms(): Record<string, { value: any }> {
    if (!this._uniforms) throw new Error("Structure: its GPU state does not exist yet: bind it to a material, or give options.three (import * as THREE from 'three')");
    return this._uniforms;
  }

  /** The switches the data sets (see the module comment); replaced by a new object when they change (and `version` counts up). */
  get defines(): Readonly<Record<string, string | number>> { return this._defines; }

  /**
   * Reads a THREE.Texture map whose image has arrived or changed since the last call (see
   * globalMap and the films' thicknessMap). Materials call it before every draw; a map whose
   * values are out of range is reported with console.error (the ParameterError's message) and
   * the structure draws as without it.
   */
  update(): void {
    const w = this._watched;
    if (!w || w.texture.version === w.version || !textureImageReady(w.texture)) return;
    w.version = w.texture.version;
    let data: TextureData;
    try {
      data = globalMapFromTexture(w.texture, w.parameter);
      w.apply(this, data);
    } catch (e) {
      if (!(e instanceof ParameterError)) throw e;
      console.error(`structural-color: ${e.message} (drawn without the map)`);
      try { w.apply(this, null); } catch { /* without a map the structure was valid before */ }
      this._watched = w;
    }
  }

  /**
   * Keeps `texture` as the map of `parameter`: its texels are applied through `apply` when its
   * image arrives (Structure.update), and again whenever its version changes.
   */
  watchMap(texture: THREE.Texture, parameter: string, apply: (s: Structure, data: TextureData | null) => void, version = -1): void {
    this._watched = { texture, version, parameter, apply };
  }
  /** Stops reading a watched THREE.Texture map (a new map was set). */
  unwatchMap(): void { this._watched = null; }
  /** The THREE.Texture map still being watched (loading, or read on change), or null. */
  get watchedMap(): THREE.Texture | null { return this._watched?.texture ?? null; }

  // ---- textures -------------------------------------------------------------------------

  private own(key: string, tex: THREE.Texture | null): THREE.Texture | null {
    const old = this._owned.get(key);
    // After a context loss the old GPU objects died with the context: forget them (disposing
    // would delete handles of the lost context, a WebGL INVALID_OPERATION).
    if (old && old !== tex && !this._dropWithoutDispose) old.dispose();
    if (tex) this._owned.set(key, tex); else this._owned.delete(key);
    return tex;
  }

  /** Holds the pooled texture of (key, variant) in a slot, releasing what the slot held before. */
  private holdShared<V extends THREE.Texture>(slot: string, key: object | string, variant: string, make: () => V): V {
    const T = this._three!;
    this.own(slot, null);
    const prev = this._held.get(slot);
    if (prev && prev.key === key && prev.variant === variant) return prev.value as V;
    const value = acquireShared(T, key, variant, make, (t) => t.dispose());
    this._held.set(slot, { key, variant, value });
    if (prev) releaseShared(T, prev.key, prev.variant, this._dropWithoutDispose);
    return value;
  }

  /** Lets go of a slot's pooled texture, if any. */
  private releaseHeld(slot: string): void {
    const prev = this._held.get(slot);
    if (!prev) return;
    this._held.delete(slot);
    releaseShared(this._three!, prev.key, prev.variant, this._dropWithoutDispose);
  }

  /** Lets go of one table's pooled GPU copies. */
  private releaseReflectance(t: TextureData): void {
    const g = this._reflectanceGpu.get(t);
    this._reflectanceGpu.delete(t);
    this._retiredGpu.delete(t);
    if (g && this._three) releaseShared(this._three, t, variantOf(g), this._dropWithoutDispose);
  }

  /**
   * (Re)creates every GPU texture from the plain data, disposing the old ones. Called on
   * attach and after a WebGL context restore (the GPU copies are gone then).
   */
  rebuildTextures(options: { afterContextLoss?: boolean } = {}): void {
    this._dropWithoutDispose = options.afterContextLoss === true;
    try { this.rebuildAll(); } finally { this._dropWithoutDispose = false; }
  }

  private rebuildAll(): void {
    if (!this._three) return;
    this._components.forEach((_c, i) => this.uploadComponent(i));
    // after a context loss every cached GPU copy is dead: forget them (no dispose, see own())
    for (const t of [...this._reflectanceGpu.keys()]) this.releaseReflectance(t);
    this._retiredGpu.clear();
    this.bindReflectance();
    this.uploadGlobal();
    if (this._intensity) this.uploadIntensity(); else this.own('intensity', null);
    this.uploadPhysicalGrating();
    this.uploadLight();
  }

  /** Binds the global texture: the GPU one, else the map's texels (re-uploaded in place when the size holds), else a constant 1. */
  private uploadGlobal(): void {
    const T = this._three, u = this._uniforms;
    if (!T || !u) return;
    if (this._gpuGlobal) { this.own('global', null); this.releaseHeld('global'); u.uGlobalMap.value = this._gpuGlobal; return; }
    // no map: the global factor 1, one 1×1 texture shared by every such structure
    if (!this._globalMap) { u.uGlobalMap.value = this.holdShared('global', 'constant:1', 'rgba', () => constantTexture(T, 1)); return; }
    this.releaseHeld('global');
    const fresh = dataTextureOf(T, this._globalMap, T.LinearFilter, T.RepeatWrapping, this._domainTilt ? 4 : 1);
    const old = this._owned.get('global') as THREE.DataTexture | undefined;
    if (old && !this._dropWithoutDispose && old.image.width === fresh.image.width && old.image.height === fresh.image.height && old.format === fresh.format) {
      // a slider drag (thickness range): new texels into the same GPU texture
      old.image.data = fresh.image.data; old.name = fresh.name; old.needsUpdate = true;
      u.uGlobalMap.value = old;
    } else u.uGlobalMap.value = this.own('global', fresh);
  }

  private updateFormula(i: number): void {
    const f = microOpdFormula(this._components[i].tables);
    this._formulaOf[i] = f;
    this._formulas[i] = f ? OPD_FORMULA_DEFINE[f.kind] : 0;
  }

  private uploadComponent(i: number): void {
    const T = this._three, u = this._uniforms;
    if (!T || !u) return;
    const c = this._components[i];
    const f = this._formulaOf[i];
    u[`uOpd${i}`].value = this.holdShared(`opd${i}`, opdPoolKey(c.tables, f), 'packed', () => packedOpdTexture(T, c.tables));
    u[`uOpdInMeta${i}`].value = new T.Vector4(...opdTableMeta(c.tables.opdIn));
    u[`uOpdOutMeta${i}`].value = new T.Vector4(...opdTableMeta(c.tables.opdOut));
    const v = u[`uOpdFormula${i}`].value as THREE.Vector2;
    if (f?.kind === 'thin-film') v.set(f.nFilm, f.nOutside);
    else if (f?.kind === 'constant') v.set(f.opdPerNmIn, f.opdPerNmOut);
    u[`uScale${i}`].value = c.scaleNm;
    u[`uAxis${i}`].value = c.axis === 'bitangent' ? 1 : 0;
    u[`uWaves${i}`].value = c.waves;
    u[`uGlobal${i}`].value = c.useGlobalMap ? 1 : 0;
  }

  private updateIntensityFormula(): void {
    this._intensityFormula = this._intensity !== null && intensityFormula(this._intensity.texture) !== null;
  }

  private uploadIntensity(): void {
    const T = this._three, u = this._uniforms;
    if (!T || !u) return;
    const s = this._intensity!;
    u.uIntensity.value = this.own('intensity', dataTextureOf(T, s.texture, T.LinearFilter, T.ClampToEdgeWrapping, 1));
    (u.uIntensityMeta.value as THREE.Vector4).set(s.texture.uAxis.max, s.texture.width, s.slitWidthNm, Number(s.texture.meta.lambdaRefNm ?? 550));
    u.uIntensityComponent.value = s.component;
  }

  /** The reflectance texture for a light path and light (the fixed one, or the source's: E for 'paper'). */
  private reflectanceData(path: LightPath, illuminant: string): TextureData {
    if (this._fixedReflectance) return this._fixedReflectance;
    return this._source!(path === 'exact' ? illuminant : 'E');
  }

  /** Binds the current reflectance texture and its footprint levels (GPU copies cached per texture). */
  private bindReflectance(): void {
    const T = this._three, u = this._uniforms;
    if (!T || !u) return;
    const t = this._reflectance;
    if (t.vAxis.quantity === 'waves' && t.uAxis.quantity === 'opd_nm' && t.uAxis.min === 0) { this.bindReflectanceRows(); return; }
    let g = this._reflectanceGpu.get(t);
    const filtered = hasFootprintLevels(t);
    const physical = this._amplitudes === 'physical';
    // the 2D levels: a physical table's atlas where it fits, else the full stack; a physical
    // table's 3D view holds the full level-major stack. Beside an atlas both are built when
    // three.js first uploads them (a shader reads them), each for its own readers.
    const atlas = filtered && physical && usesLevelAtlas(t);
    const p = filtered && !atlas ? prefilteredOf(t, physical) : null;
    const levels = filtered ? footprintLevelsOf(t).levels : 0;
    const flat = atlas ? { width: t.width, height: t.height * footprintLevelAtlasShelves(levels) } : p;
    const atlasTexels = () => levelAtlasOf(t).data;
    const stack3D = () => prefilteredOf(t, true).data;
    const change = () => changeOf(t).data;
    const change2D = () => (atlas ? levelAtlasOf(changeOf(t)) : prefilteredOf(changeOf(t), true)).data;
    const change3D = () => prefilteredOf(changeOf(t), true).data;
    const variant = reflectanceVariant(flat !== null, flat !== null && physical);
    if (g) this._retiredGpu.delete(t);
    // another structure already shows this table: share its GPU copies
    if (!g && sharedRefs(T, t, variant) > 0) {
      g = acquireShared<ReflectanceGpu>(T, t, variant, () => { throw new Error('unreachable: the entry exists'); }, disposeGpu);
      this._reflectanceGpu.set(t, g);
    }
    if (!g && (this._reflectanceGpu.size >= REFLECTANCE_GPU_CACHE || this._retiredGpu.size > 0)) {
      // A slider drag (light, film, substrate): re-upload a copy of the same size in place
      // (same GPU texture, new texels) instead of allocating one more: a replaced source's
      // first, else the oldest; only a copy no other structure shows (the pool moves it to t).
      const order = [...this._retiredGpu, ...this._reflectanceGpu.keys()];
      for (const old of order) {
        const copy = this._reflectanceGpu.get(old);
        if (!copy || old === t) continue;
        if (!this._retiredGpu.has(old) && this._reflectanceGpu.size < REFLECTANCE_GPU_CACHE) break;
        if (old.width !== t.width || old.height !== t.height || !sameLayout(copy, flat, physical)) continue;
        if (!rekeyShared(T, old, t, variant)) continue;
        this._reflectanceGpu.delete(old);
        this._retiredGpu.delete(old);
        copy.r.image.data = t.data; copy.r.needsUpdate = true;
        if (atlas) {
          setLazyTexels(copy.f, atlasTexels);
          if (copy.f3) setLazyTexels(copy.f3, stack3D);
        } else if (p) {
          copy.f.image.data = p.data; copy.f.needsUpdate = true;
          if (copy.f3) { copy.f3.image.data = p.data; copy.f3.needsUpdate = true; }
        }
        if (copy.c0) setLazyTexels(copy.c0, change);
        if (copy.c) setLazyTexels(copy.c, change2D);
        if (copy.c3) setLazyTexels(copy.c3, change3D);
        g = copy;
        this._reflectanceGpu.set(t, g);
        break;
      }
    }
    if (!g) {
      // a texture reaches the GPU only if a shader reads it
      g = acquireShared<ReflectanceGpu>(T, t, variant, () => {
        const r = dataTextureOf(T, t);
        const f = atlas ? lazyDataTexture(T, t.width, flat!.height, `${t.name}-level-atlas`, atlasTexels) : p === null ? r : dataTextureOf(T, p);
        const f3 = atlas ? lazyDataTexture3D(T, t.width, t.height, levels, `${t.name}-prefiltered`, stack3D) : p === null || !physical ? null : dataTexture3DOf(T, p, levels);
        const changes = physical && hasBareBase(t), changeLevels = changes && flat !== null;
        const c0 = changes ? lazyDataTexture(T, t.width, t.height, `${t.name}-change`, change) : null;
        const c = changeLevels ? lazyDataTexture(T, t.width, flat!.height, `${t.name}-change-levels`, change2D) : null;
        const c3 = changeLevels ? lazyDataTexture3D(T, t.width, t.height, levels, `${t.name}-change-prefiltered`, change3D) : null;
        return { r, f, f3, c0, c, c3 };
      }, disposeGpu);
      this._reflectanceGpu.set(t, g);
    }
    // bounded: the oldest copies beyond the cache (e.g. of another size) are let go
    for (const old of [...this._reflectanceGpu.keys()]) {
      if (this._reflectanceGpu.size <= REFLECTANCE_GPU_CACHE + this._retiredGpu.size) break;
      if (old !== t) this.releaseReflectance(old);
    }
    u.uReflectance.value = g.r;
    u.uReflectancePrefiltered.value = g.f;
    u.uReflectancePrefiltered3D.value = g.f3;
    u.uReflectanceChange.value = g.c0;
    u.uReflectanceChangePrefiltered.value = g.c;
    u.uReflectanceChangePrefiltered3D.value = g.c3;
    (u.uReflectanceMeta.value as THREE.Vector4).set(t.uAxis.max, t.width, t.height, 1 / t.uAxis.max);
    if (flat) {
      // w: the 2D levels' row blocks of `rows` texel rows (the atlas's shelves, or one per level)
      const { w1 } = footprintLevelsOf(t);
      (u.uPrefilterMeta.value as THREE.Vector4).set(levels, w1, w1, atlas ? footprintLevelAtlasShelves(levels) : levels);
    }
  }

  /**
   * Paper amplitudes: binds only the components' rows m of R(Δ, m) (row k + 1 = component k,
   * see cropReflectanceRows) and their footprint levels, re-uploaded in place (same GPU
   * textures) when the waves or the light change: two rows take a few milliseconds.
   */
  private bindReflectanceRows(): void {
    const T = this._three!, u = this._uniforms!;
    const t = this._reflectance;
    const waves = this._components.map((c) => c.waves);
    const rows = cropReflectanceRows(t, waves);
    const stepNm = (t.uAxis.max - t.uAxis.min) / (t.width - 1);
    const w1 = waves.map((m) => firstFilterFootprintNm(stepNm, m));
    const levels = prefilterLevelCount(t.uAxis.max, Math.min(...w1));
    const prefiltered = buildPrefilteredReflectanceTexture(rows, w1, levels);
    const r = this._owned.get('rowsR') as THREE.DataTexture | undefined, f = this._owned.get('rowsF') as THREE.DataTexture | undefined;
    if (r && f && r.image.width === rows.width && r.image.height === rows.height && f.image.height === prefiltered.height) {
      r.image.data = rows.data; r.needsUpdate = true;
      f.image.data = prefiltered.data; f.needsUpdate = true;
    } else {
      this.own('rowsR', dataTextureOf(T, rows));
      this.own('rowsF', dataTextureOf(T, prefiltered));
    }
    u.uReflectance.value = this._owned.get('rowsR');
    u.uReflectancePrefiltered.value = this._owned.get('rowsF');
    u.uReflectancePrefiltered3D.value = null;
    u.uReflectanceChange.value = null;
    u.uReflectanceChangePrefiltered.value = null;
    u.uReflectanceChangePrefiltered3D.value = null;
    (u.uReflectanceMeta.value as THREE.Vector4).set(t.uAxis.max, rows.width, rows.height, 1 / t.uAxis.max);
    (u.uPrefilterMeta.value as THREE.Vector4).set(levels, w1[0], w1[1] ?? w1[0], 0);
  }

  private uploadLight(): void {
    const exact = this._lightPath === 'exact';
    const next = this.reflectanceData(this._lightPath, this._illuminant);
    if (next !== this._reflectance) { this._reflectance = next; this.bindReflectance(); }
    const T = this._three, u = this._uniforms;
    if (!T || !u) return;
    // exact: the texture already holds the light (tint 1, white-balanced to the light's white like the spectral reference)
    u.uLightRatio.value = exact ? new T.Vector3(1, 1, 1) : new T.Vector3(...illuminantRatioOf(this._illuminant));
    const white = illuminantWhite(this._mode === 'spectral' || exact ? this._illuminant : 'E');
    u.uWhiteInv.value = new T.Vector3(1 / white[0], 1 / white[1], 1 / white[2]);
    u.uSpectralWeights.value = this._mode === 'spectral' ? this.own('spectral', spectralWeightsTexture(T, this._illuminant, this._spectralSamples)) : this.own('spectral', null);
  }

  // ---- checks -------------------------------------------------------------------------------

  /**
   * Applies several changes that are only valid together (e.g. new tables and a new scale, a new
   * map and a new scale): the OPD-range check is skipped inside fn and run on the final state.
   * Validate first (checkScale) so that this final check cannot fail.
   */
  batch(fn: () => void): void {
    if (this._batch) { fn(); return; }
    this._batch = true;
    try { fn(); } finally { this._batch = false; }
    this.checkAllFit(this._reflectance);
  }

  /**
   * Δ must stay inside the reflectance texture (no silent clamp in the shader): scale × largest
   * (in + out) micro factor × largest global value ≤ the texture's Δmax.
   */
  private checkFits(i: number, scaleNm: number, map: TextureData | null, tables: MicroOpdTables, reflectance: TextureData = this._reflectance): void {
    if (!reflectance) return; // during construction, before the reflectance texture exists
    if (this._batch) return;
    const factor = maxMicroFactor(tables.opdIn) + maxMicroFactor(tables.opdOut);
    const g = map ? mapMax(map) : 1;
    const opdMax = reflectance.uAxis.max;
    if (scaleNm * factor * g > opdMax * (1 + 1e-9)) {
      const allowed = opdMax / (factor * g);
      throw new ParameterError(`components[${i}].scaleNm`, `must be at most ${allowed.toFixed(1)} nm: the largest OPD ${(scaleNm * factor * g).toFixed(0)} nm (scale × largest micro factor ${factor.toFixed(3)}${map ? ` × global map max ${g.toFixed(3)}` : ''}) exceeds the reflectance texture's Δmax ${opdMax} nm, got ${scaleNm}`);
    }
  }

  private checkAllFit(t: TextureData): void {
    this._components.forEach((c, i) => this.checkFits(i, c.scaleNm, c.useGlobalMap ? this._globalMap : null, c.tables, t));
  }

  /** A colour mode valid for this structure: 'spectral' (the equal-wave reference) needs a waves-axis texture. */
  private checkMode(m: ColorMode): ColorMode {
    const v = checkChoice('mode', m, COLOR_MODES);
    if (v === 'spectral' && this._amplitudes === 'physical') throw new ParameterError('mode', "'spectral' (the equal-wave reference) is not available for a structure in the physical amplitude model");
    return v;
  }

  private checkIntensity(s: IntensitySpec): void {
    if (!s.texture) throw new ParameterError('intensity.texture', 'must be an intensity TextureData');
    checkNumber('intensity.slitWidthNm', s.slitWidthNm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    checkInteger('intensity.component', s.component, 0, this._components.length - 1);
  }

  private applyDefines(): void {
    const d: Record<string, string | number> = {
      NUM_COMPONENTS: this._components.length, SPECTRAL_SAMPLES: this._spectralSamples,
      OPD_FORMULA0: this._formulas[0] ?? 0, OPD_FORMULA1: this._components.length > 1 ? this._formulas[1] ?? 0 : 0,
    };
    const flags: Record<string, boolean> = {
      SPECTRAL_REFERENCE: this._mode === 'spectral',
      USE_GLOBAL_MAP: this._globalMap !== null,
      USE_INTENSITY: this._intensity !== null,
      INTENSITY_FORMULA: this._intensity !== null && this._intensityFormula,
      // a film's or a constant's own tables (microOpdFormula) do not vary along D·U by construction
      ISOTROPIC_STRUCTURE: this._components.every((c, i) => ISOTROPIC_FORMULAS.includes(this._formulaOf[i]?.kind ?? '') || (isIsotropic(c.tables.opdIn) && isIsotropic(c.tables.opdOut))),
      PHYSICAL_AMPLITUDES: this._amplitudes === 'physical',
      FILTER_OPD: this._filterOpd && hasFootprintLevels(this._reflectance),
      FOOTPRINT_LEVEL_ATLAS: this._filterOpd && this._amplitudes === 'physical' && usesLevelAtlas(this._reflectance),
      TRANSMISSION_PASS: this._transmission,
      PHYSICAL_GRATING: this._physicalGrating !== null,
      DOMAIN_TILT: this._domainTilt,
    };
    for (const [k, on] of Object.entries(flags)) if (on) d[k] = '';
    const key = JSON.stringify(d);
    if (key === this._defineKey) return;
    this._defineKey = key;
    this._defines = d;
    this.version++;
  }

  /**
   * Whether this structure's physical-amplitude table has footprint levels (the filter on) that
   * fit one 3D texture of at most `max3DTextureSize` texels per axis (a renderer's
   * MAX_3D_TEXTURE_SIZE): then `uReflectancePrefiltered3D` holds them and a shader may read them
   * with one trilinear fetch per lookup (PREFILTERED_3D). Used by the materials.
   */
  footprintLevelsFit3D(max3DTextureSize: number): boolean {
    const t = this._reflectance;
    if (!t || this._amplitudes !== 'physical' || !this._filterOpd || !hasFootprintLevels(t)) return false;
    return Math.max(t.width, footprintLevelsOf(t).levels, t.height) <= max3DTextureSize;
  }

  // ---- parameters (uniforms: no recompilation) --------------------------------------------

  /** What made the structure ('thin-film', 'physical-film', 'physical-multilayer', 'compact-disc'…; 'generic' for components given by hand). */
  get kind(): string { return this._model?.kind ?? 'generic'; }
  /** The factory's named parameters and their state (see StructureModel), or null. */
  get model(): StructureModel | null { return this._model; }

  /** The structure components (tables as the core's TextureData). */
  get components(): readonly Readonly<StructureComponent & { tables: MicroOpdTables }>[] { return this._components; }

  /** Scale of component i (film thickness for global value 1, or pitch), nm, (0, 100000]. */
  setScale(i: number, nm: number): void {
    this.checkScale(i, nm);
    this._components[i].scaleNm = nm;
    if (this._uniforms) this._uniforms[`uScale${i}`].value = nm;
  }

  /**
   * Throws the ParameterError setScale(i, nm) would throw (with the given global map, tables and
   * reflectance texture, default the current ones) without changing anything: lets a caller
   * validate a whole parameter set first.
   */
  checkScale(i: number, nm: number, map: TextureData | null = this._globalMap, tables?: MicroOpdTables, reflectance?: TextureData): void {
    checkInteger('component', i, 0, this._components.length - 1);
    checkNumber(`components[${i}].scaleNm`, nm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    const c = this._components[i];
    this.checkFits(i, nm, c.useGlobalMap ? map : null, tables ?? c.tables, reflectance);
  }

  /** Waves m of component i, integer in [1, rows of the reflectance texture] (paper amplitudes; any whole m ≤ 256 in the physical model, where it is unused). */
  setWaves(i: number, m: number): void {
    checkInteger('component', i, 0, this._components.length - 1);
    checkInteger(`components[${i}].waves`, m, 1, this._amplitudes === 'paper' ? this._reflectance.height : 256);
    if (this._components[i].waves === m) return;
    this._components[i].waves = m;
    if (this._uniforms) this._uniforms[`uWaves${i}`].value = m;
    if (this._amplitudes === 'paper') this.bindReflectance();
  }

  /** Replaces component i's micro OPD tables (e.g. after an n_film change; TextureData or THREE.Textures); disposes the old textures. */
  setTables(i: number, input: MicroOpdTablesInput): void {
    checkInteger('component', i, 0, this._components.length - 1);
    const tables = microOpdTablesFrom(input, 'tables');
    const c = this._components[i];
    this.checkFits(i, c.scaleNm, c.useGlobalMap ? this._globalMap : null, tables);
    this._components[i].tables = tables;
    this.updateFormula(i);
    this.uploadComponent(i);
    this.applyDefines();
  }

  /**
   * The global texture (thickness distribution) or null; on ↔ off changes the defines, a swap
   * does not. A THREE.Texture whose image is still loading is kept and read when it arrives
   * (drawn as no map until then; a bad range then is reported by console.error).
   */
  get globalMap(): TextureData | null { return this._globalMap; }
  set globalMap(input: TextureData | THREE.Texture | null) {
    if ((input as THREE.Texture | null)?.isTexture) {
      const tex = input as THREE.Texture;
      if (!textureImageReady(tex)) {
        if (this._domainTilt) throw new ParameterError('globalMap', 'a domainTilt structure needs a map whose texels are known (a loaded texture or TextureData)');
        this.setGlobalData(null);
        this.watchMap(tex, 'globalMap', setGlobal);
        return;
      }
      this.setGlobalData(globalMapFromTexture(tex, 'globalMap'));
      this.watchMap(tex, 'globalMap', setGlobal, tex.version);
      return;
    }
    this.setGlobalData(globalMapFrom(input, 'globalMap'));
    this.unwatchMap();
  }

  /** Sets the global texture's data (null: none), validated first; the watched map, if any, stays. */
  setGlobalData(map: TextureData | null): void {
    if (map === null && this._domainTilt) throw new ParameterError('globalMap', 'a domainTilt structure needs a global map (its G, B channels hold the tilted normals)');
    this._components.forEach((c, i) => { if (c.useGlobalMap) this.checkFits(i, c.scaleNm, map, c.tables); });
    this._globalMap = map;
    this._gpuGlobal = null;
    this.uploadGlobal();
    this.applyDefines();
  }

  /**
   * Binds a GPU texture (e.g. a simulation's render target; R = global value) as the global
   * texture, declaring its largest value maxValue for the OPD-range check, [0, 1000]; the
   * texture is not owned (not disposed here). `name` labels the stand-in TextureData that
   * `globalMap` then returns (meta.thicknessMaxNm = thicknessMaxNm when given). Setting
   * `globalMap` unbinds it. ParameterError if the largest OPD would not fit.
   */
  setGlobalGpuTexture(tex: THREE.Texture, maxValue: number, name = 'gpu-global', thicknessMaxNm?: number): void {
    if (!tex || !(tex as THREE.Texture).isTexture) throw new ParameterError('globalTexture', 'must be a three.js texture');
    checkNumber('maxValue', maxValue, { min: 0, max: 1000 });
    const standIn: TextureData = {
      name, description: 'a GPU texture bound as the global texture', width: 1, height: 1, data: new Float32Array([maxValue, maxValue, maxValue, 1]),
      uAxis: { quantity: 'u', unit: '1', min: 0, max: 1, samples: 1, label: 'u' }, vAxis: { quantity: 'v', unit: '1', min: 0, max: 1, samples: 1, label: 'v' },
      channels: ['global_value', 'unused', 'unused', 'unused'], meta: thicknessMaxNm === undefined ? { gpu: true } : { gpu: true, thicknessMaxNm },
    };
    this._components.forEach((c, i) => { if (c.useGlobalMap) this.checkFits(i, c.scaleNm, standIn, c.tables); });
    this.unwatchMap();
    this._globalMap = standIn;
    this._gpuGlobal = tex;
    this.uploadGlobal();
    this.applyDefines();
  }

  /** The GPU texture bound by setGlobalGpuTexture, or null. */
  get globalGpuTexture(): THREE.Texture | null { return this._gpuGlobal; }

  /** Slit width a of the intensity highlight, nm, (0, 100000]; NaN without an intensity texture. */
  get slitWidthNm(): number { return this._intensity ? this._intensity.slitWidthNm : NaN; }
  set slitWidthNm(nm: number) {
    if (!this._intensity) throw new ParameterError('slitWidthNm', 'this structure has no intensity texture');
    checkNumber('slitWidthNm', nm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    this._intensity.slitWidthNm = nm;
    if (this._uniforms) (this._uniforms.uIntensityMeta.value as THREE.Vector4).z = nm;
  }

  /** Light spectrum for every light: E | D65 | A | F11 | blackbody:<K>, K in [500, 100000]. A uniform (and, in spectral mode, an 81×1 texture). */
  get illuminant(): string { return this._illuminant; }
  set illuminant(name: string) {
    const n = parseIlluminant(name, 'illuminant').name;
    if (this._lightPath === 'exact') this.checkAllFit(this.reflectanceData('exact', n));
    this._illuminant = n;
    this.uploadLight();
    this.applyDefines();
  }

  /** 'paper' (texture under E × light RGB) or 'exact' (texture under the light's spectrum, built once per light and cached). */
  get lightPath(): LightPath { return this._lightPath; }
  set lightPath(p: LightPath) {
    const v = checkChoice('lightPath', p, LIGHT_PATHS);
    if (v === 'exact' && this._fixedReflectance) throw new ParameterError('lightPath', "'exact' needs a reflectanceSource (a fixed reflectance texture has one light)");
    this.checkAllFit(this.reflectanceData(v, this._illuminant));
    this._lightPath = v;
    this.uploadLight();
    this.applyDefines();
  }

  /** The amplitude model: 'paper' (texture rows are m) or 'physical' (rows are cosθi). Fixed at construction. */
  get amplitudes(): AmplitudeModel { return this._amplitudes; }
  /** Whether the reflectance texture holds 1 − R (a film's transmission pass). Fixed at construction. */
  get transmissionPass(): boolean { return this._transmission; }
  /** Whether the global map's G, B channels tilt the normal (crystal domains). Fixed at construction. */
  get domainTilt(): boolean { return this._domainTilt; }
  /** Wavelengths of the spectral reference. Fixed at construction. */
  get spectralSamples(): number { return this._spectralSamples; }

  /** Footprint filtering of the lookup along Δ (a define: switching recompiles). */
  get filterOpd(): boolean { return this._filterOpd; }
  set filterOpd(on: boolean) {
    this._filterOpd = checkBoolean('filterOpd', on);
    this.applyDefines();
  }

  /** 'lookup' (the paper's reflectance texture) or 'spectral' (per-pixel integration, the reference; a define). */
  get mode(): ColorMode { return this._mode; }
  set mode(m: ColorMode) {
    this._mode = this.checkMode(m);
    this.uploadLight();
    this.applyDefines();
  }

  /**
   * Replaces the reflectance texture by a fixed one (e.g. loaded from a texture folder), or
   * null to return to the structure's own source. A fixed texture has one light, so it needs
   * lightPath 'paper'; its rows must be of the structure's kind (waves or cosθi), hold every
   * component's m, and its Δmax must hold the largest OPD. ParameterError otherwise, and
   * nothing changes.
   */
  setReflectanceTexture(t: TextureData | null): void {
    if (t === null) {
      if (!this._source) throw new ParameterError('reflectance', 'this structure was built with a fixed reflectance texture: there is no source to return to');
      this.checkAllFit(this._source(this._lightPath === 'exact' ? this._illuminant : 'E'));
      this._fixedReflectance = null;
    } else {
      if (!t || !(t.data instanceof Float32Array)) throw new ParameterError('reflectance', 'must be a reflectance TextureData or null');
      if (this._lightPath === 'exact') throw new ParameterError('lightPath', "a fixed reflectance texture has one light: set lightPath 'paper' first");
      const rowsAreWaves = t.vAxis.quantity === 'waves';
      if (rowsAreWaves !== (this._amplitudes === 'paper')) throw new ParameterError('reflectance', `rows must be ${this._amplitudes === 'paper' ? 'waves m' : 'cosθi'} for this structure, got ${t.vAxis.quantity}`);
      if (rowsAreWaves) this._components.forEach((c, i) => { if (c.waves > t.height) throw new ParameterError('reflectance', `has ${t.height} rows, component ${i} uses m = ${c.waves}`); });
      this.checkAllFit(t);
      this._fixedReflectance = t;
    }
    this.uploadLight();
    this.applyDefines();
  }

  /** The function that gives the reflectance texture for a light (null for a structure built with a fixed `reflectance`). */
  get reflectanceSource(): ReflectanceSource | null { return this._source; }

  /**
   * Replaces the reflectance source: the function (illuminant name → TextureData) that gives
   * the texture for a light ('E' on the paper light path), e.g. a physical film's R(Δ, cosθi)
   * after an index change. The new texture is re-uploaded into the GPU textures of the old
   * source's where their size matches: no new GPU allocation, no recompile. ParameterError, and
   * nothing changes, if the structure shows a fixed reflectance texture, or the new texture's
   * rows are of the other kind (waves or cosθi) or its Δmax does not hold the largest OPD
   * (inside batch(), that check runs at the batch's end).
   */
  setReflectanceSource(source: ReflectanceSource): void {
    if (typeof source !== 'function') throw new ParameterError('reflectanceSource', 'must be a function (illuminant name) => reflectance TextureData');
    if (this._fixedReflectance) throw new ParameterError('reflectanceSource', 'this structure shows a fixed reflectance texture: setReflectanceTexture(null) first');
    const t = source(this._lightPath === 'exact' ? this._illuminant : 'E');
    if (!t || !(t.data instanceof Float32Array)) throw new ParameterError('reflectanceSource', 'must return a reflectance TextureData');
    const rowsAreWaves = t.vAxis.quantity === 'waves';
    if (rowsAreWaves !== (this._amplitudes === 'paper')) throw new ParameterError('reflectanceSource', `must give rows of ${this._amplitudes === 'paper' ? 'waves m' : 'cosθi'} for this structure, got ${t.vAxis.quantity}`);
    if (rowsAreWaves) this._components.forEach((c, i) => { if (c.waves > t.height) throw new ParameterError('reflectanceSource', `gives ${t.height} rows, component ${i} uses m = ${c.waves}`); });
    this.checkAllFit(t);
    // every cached copy may take the new texels, the bound one first: it is on the GPU (a copy
    // cached for another light may never have been drawn, and would be allocated on upload)
    const retired = new Set<TextureData>();
    if (this._reflectanceGpu.has(this._reflectance)) retired.add(this._reflectance);
    for (const old of [...this._retiredGpu, ...this._reflectanceGpu.keys()]) retired.add(old);
    retired.delete(t);
    this._retiredGpu = retired;
    this._source = source;
    this.uploadLight();
    this.applyDefines();
  }

  /** Replaces the intensity (sinc²) texture; ParameterError if the structure has no intensity term. */
  setIntensityTexture(t: TextureData): void {
    if (!this._intensity) throw new ParameterError('intensity', 'this structure has no intensity texture');
    if (!t || !(t.data instanceof Float32Array)) throw new ParameterError('intensity.texture', 'must be an intensity TextureData');
    this._intensity = { ...this._intensity, texture: t };
    this.updateIntensityFormula();
    this.uploadIntensity();
    this.applyDefines();
  }

  /** The intensity texture in use, or null. */
  get intensityTexture(): TextureData | null { return this._intensity ? this._intensity.texture : null; }

  /** The reflectance texture in use (plain data). */
  get reflectanceTexture(): TextureData { return this._reflectance; }

  /** Where U comes from: 'tangent', 'uv' or 'circular' (the materials' define: switching recompiles them). */
  get structureDirection(): StructureDirection { return this._direction; }
  set structureDirection(d: StructureDirection) {
    const v = checkChoice('structureDirection', d, STRUCTURE_DIRECTIONS);
    if (v === this._direction) return;
    this._direction = v;
    this.version++;
  }

  /** 'circular' direction: the centre, object space (the uniform's own Vector3 once bound). */
  get structureCenter(): Vector3Like { return (this._uniforms?.uStructureCenter.value as THREE.Vector3) ?? { ...this._center }; }
  set structureCenter(v: Vector3Like) {
    const c = checkVector('structureCenter', v, false);
    this._center = { x: c.x, y: c.y, z: c.z };
    if (this._uniforms) (this._uniforms.uStructureCenter.value as THREE.Vector3).set(c.x, c.y, c.z);
  }

  /** 'circular' direction: the axis, object space (normalised here). */
  get structureAxis(): Vector3Like { return (this._uniforms?.uStructureAxis.value as THREE.Vector3) ?? { ...this._axisVector }; }
  set structureAxis(v: Vector3Like) {
    const a = checkVector('structureAxis', v, true), l = Math.hypot(a.x, a.y, a.z);
    this._axisVector = { x: a.x / l, y: a.y / l, z: a.z / l };
    if (this._uniforms) (this._uniforms.uStructureAxis.value as THREE.Vector3).set(a.x / l, a.y / l, a.z / l);
  }

  /** 'uv' direction: rotation from the uv tangent, rad, [−2π, 2π]. */
  get structureRotation(): number { return this._rotation; }
  set structureRotation(rad: number) {
    this._rotation = checkNumber('structureRotation', rad, { min: -2 * Math.PI, max: 2 * Math.PI, unit: 'rad' });
    if (this._uniforms) this._uniforms.uStructureRotation.value = this._rotation;
  }

  // ---- lifetime ----------------------------------------------------------------------------

  /**
   * The options that rebuild this structure as it is now. The data (tables, maps, reflectance
   * source) is shared, not copied: it is immutable plain data; the model's state is copied.
   */
  toOptions(): StructureOptions {
    const c = this._center, a = this._axisVector;
    return {
      components: this._components.map((x) => ({ ...x })),
      globalMap: this._globalMap,
      ...(this._fixedReflectance ? { reflectance: this._fixedReflectance } : { reflectanceSource: this._source! }),
      amplitudes: this._amplitudes, lightPath: this._lightPath, filterOpd: this._filterOpd, transmissionPass: this._transmission,
      intensity: this._intensity ? { ...this._intensity } : null,
      illuminant: this._illuminant, mode: this._mode, spectralSamples: this._spectralSamples, domainTilt: this._domainTilt,
      structureDirection: this._direction, structureCenter: { ...c }, structureAxis: { ...a }, structureRotation: this._rotation,
      model: this._model ? { kind: this._model.kind, parameters: this._model.parameters, state: { ...this._model.state } } : null,
      ...(this._three ? { three: this._three } : {}),
    };
  }

  /** The physically based grating this structure draws (PHYSICAL_GRATING), or null. */
  get physicalGrating(): PhysicalGratingState | null { return this._physicalGrating; }

  /**
   * Makes this structure draw a physically based grating (or, null, its components again): the
   * tables bound (shared GPU copies), the define PHYSICAL_GRATING set (materials recompile once).
   */
  setPhysicalGrating(g: PhysicalGratingState | null): void {
    if (g !== null) this._physicalGrating = { ...g, roughness: checkNumber('roughness', g.roughness, { min: 0.02, max: 1 }) };
    else this._physicalGrating = null;
    this.uploadPhysicalGrating();
    this.applyDefines();
  }

  private uploadPhysicalGrating(): void {
    const T = this._three, u = this._uniforms, g = this._physicalGrating;
    if (!T || !u) return;
    if (!g) { for (const slot of ['gratingOrders', 'gratingZero', 'gratingBands']) this.releaseHeld(slot); return; }
    u.uGratingOrders.value = this.holdShared('gratingOrders', g.orders, 'table', () => dataTextureOf(T, g.orders));
    u.uGratingZero.value = this.holdShared('gratingZero', g.zero, 'table', () => dataTextureOf(T, g.zero));
    u.uGratingBands.value = this.holdShared('gratingBands', g.bands, 'table', () => dataTextureOf(T, g.bands));
    (u.uGratingBandNm.value as THREE.Vector3).set(...g.bandNm);
    (u.uGratingOrdersMeta.value as THREE.Vector4).set(...g.ordersMeta);
    u.uGratingPitchNm.value = g.pitchNm;
    u.uGratingRoughness.value = g.roughness;
    u.uGratingAxis.value = g.grooveAcross === 'bitangent' ? 1 : 0;
  }

  /** An independent copy: its own GPU textures and uniforms, the same plain data, the same bound GPU global texture. */
  clone(): Structure {
    const s = new Structure(this.toOptions());
    if (this._physicalGrating) s.setPhysicalGrating({ ...this._physicalGrating, roughness: this._uniforms ? Number(this._uniforms.uGratingRoughness.value) : this._physicalGrating.roughness });
    if (this._gpuGlobal) {
      const g = this._globalMap!;
      s.setGlobalGpuTexture(this._gpuGlobal, g.data[0], g.name, g.meta.thicknessMaxNm as number | undefined);
    }
    if (this._watched) s._watched = { ...this._watched };
    return s;
  }

  /**
   * Frees the GPU textures this structure made (tables, reflectance copies, global map; not a
   * GPU texture bound by setGlobalGpuTexture, nor a THREE.Texture given as a map). The
   * structure stays usable: drawn again, its textures are uploaded again.
   */
  dispose(): void {
    for (const t of this._owned.values()) t.dispose();
    // pooled copies: this structure lets go of them (freed with their last holder); drawn again, it binds them anew
    if (this._three) {
      for (const t of [...this._reflectanceGpu.keys()]) this.releaseReflectance(t);
      for (const slot of [...this._held.keys()]) this.releaseHeld(slot);
    }
  }

  // ---- a factory's named parameters (see StructureModel) -----------------------------------

  /** A factory's parameter: undefined where the structure has none. */
  getParameter(name: StructureParameterName): unknown {
    const p = this._model?.parameters[name];
    if (p) return p.get(this);
    if (name === 'pitchNm' && this.singleGrating()) return this._components[0].scaleNm;
    if (name === 'waves' && this._components.length === 1) return this._components[0].waves;
    return undefined;
  }

  /** Sets a factory's parameter, validated; ParameterError naming it where the structure has none. */
  setParameter(name: StructureParameterName, value: unknown): void {
    const p = this._model?.parameters[name];
    if (p) { p.set(this, value); return; }
    if (name === 'pitchNm' && this.singleGrating()) { this.setScaleAs('pitchNm', 0, value); return; }
    if (name === 'waves' && this._components.length === 1) { this.setWavesAs('waves', 0, value); return; }
    throw new ParameterError(name, `this structure (${this.kind}) has no ${name}`);
  }

  /** setScale under a parameter's own name (its ParameterError names `name`). */
  setScaleAs(name: string, i: number, nm: unknown): void {
    checkNumber(name, nm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    try { this.setScale(i, nm as number); } catch (e) { throw renamed(e, name); }
  }

  /** setWaves under a parameter's own name. */
  setWavesAs(name: string, i: number, m: unknown): void {
    try { this.setWaves(i, m as number); } catch (e) { throw renamed(e, name); }
  }

  private singleGrating(): boolean {
    return this._components.length === 1 && microOpdFormula(this._components[0].tables)?.kind === 'grating';
  }
}

/** The generic global map's watch (Structure.globalMap set to a THREE.Texture). */
function setGlobal(s: Structure, data: TextureData | null): void { s.setGlobalData(data); }

/** A ParameterError re-issued under another parameter's name (other errors unchanged). */
export function renamed(e: unknown, name: string): unknown {
  if (!(e instanceof ParameterError) || e.parameter === name) return e;
  return new ParameterError(name, e.message.slice(e.parameter.length + 2));
}

// The factories' parameters as properties: `structure.thicknessMaxNm = 350` is
// `structure.setParameter('thicknessMaxNm', 350)` (React Three Fiber's pierced props set them so).
export interface Structure {
  /** Film thickness map (t in [0, 1]: TextureData or a THREE.Texture, also while it loads), or null for a uniform film. Films. */
  thicknessMap: TextureData | THREE.Texture | null | undefined;
  /** Film thickness at t = 0, nm, [0, thicknessMaxNm]. Films. */
  thicknessMinNm: number | undefined;
  /** Film thickness at t = 1 (and without a map), nm, (0, 100000] (the OPD must fit the reflectance texture). Films. */
  thicknessMaxNm: number | undefined;
  /** Thickness multiplier: a paper film's (0, 50] of its map's thicknessMaxNm, a multilayer's every layer (0, 2]. */
  thicknessScale: number | undefined;
  /** Film index: real, [nOutside, 10], or (physical films) a dispersive material. Films. */
  nFilm: unknown;
  /** Index outside, real, (0, 10]. Films. */
  nOutside: number | undefined;
  /** Substrate: a number, {re, im} or a dispersive material. Physical films. */
  nSubstrate: unknown;
  /** The layer stack (core MultilayerStack). Physical multilayers. */
  stack: unknown;
  /** Grating pitch, nm, (0, 100000]. A structure of one grating (foil, Morpho ridges). */
  pitchNm: number | undefined;
  /** Track pitch of a disc, nm, (0, 100000]. Discs. */
  trackPitchNm: number | undefined;
  /** Pit pitch of a disc, nm, (0, 100000]. Discs. */
  pitPitchNm: number | undefined;
  /** Interfering waves m of a one-component structure, integer [1, the reflectance texture's rows]. */
  waves: number | undefined;
  /** Waves of a disc's track grating, integer [1, 32]. Discs. */
  trackWaves: number | undefined;
  /** Waves of a disc's pit grating, integer [1, 32]. Discs. */
  pitWaves: number | undefined;
}
for (const name of STRUCTURE_PARAMETER_NAMES) {
  Object.defineProperty(Structure.prototype, name, {
    get(this: Structure) { return this.getParameter(name); },
    set(this: Structure, v: unknown) { this.setParameter(name, v); },
    enumerable: false, configurable: true,
  });
}
