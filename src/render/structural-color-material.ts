/**
 * StructuralColorMaterial: the paper's renderer (Saeki et al., Fig. 3) as a three.js
 * ShaderMaterial. It is generic: a structure is data — one or two components, each a pair of
 * micro OPD tables (paper Fig. 4/6b/9) with a scale (film thickness or grating pitch, nm), an axis
 * (tangent or bitangent) and a number of waves m; an optional global texture (Fig. 6a) scaling
 * them; the reflectance texture R(Δ, m) (Fig. 7); an optional intensity texture (eq. 12).
 *
 * Works in an ordinary three.js scene: directional and point lights (three.js's own light
 * uniforms, `lights: true`), an environment map (a PMREM cube texture; its light direction is the
 * eye mirrored about the normal), tone mapping and the output colour space (three.js's chunks),
 * transparency (premultiplied: the reflection adds over the background, which shows through
 * scaled by 1 − opacity).
 *
 * Continuous parameters are uniforms (scale, waves, strength, opacity, light spectrum…): setting
 * them never recompiles. Defines switch features only: PER_VERTEX_OPD, SPECTRAL_REFERENCE,
 * NUM_COMPONENTS, USE_GLOBAL_MAP, USE_INTENSITY, USE_ENV, UNCLIPPED_OUTPUT, MIRROR_LIGHTS and
 * ISOTROPIC_STRUCTURE (set from the data: no table varies along D·U, e.g. a film).
 * Invalid values throw ParameterError and leave the material unchanged.
 */
import * as THREE from 'three';
import { checkChoice, checkInteger, checkNumber, illuminantToLinearSRGB, parseIlluminant, ParameterError, type MicroOpdTables, type TextureData } from '../core/index.js';
import { assembleShader } from './shader-assembly.js';
import { constantTexture, illuminantRatio, opdTableMeta, packedOpdTexture, isIsotropic, sharedReflectanceData, spectralWeightsTexture, toDataTexture } from './gpu-textures.js';

export type ShadingMode = 'per-pixel' | 'per-vertex';
export type ColourMode = 'lookup' | 'spectral';
export type StructureAxis = 'tangent' | 'bitangent';
export const SHADING_MODES: readonly ShadingMode[] = ['per-pixel', 'per-vertex'];
export const COLOUR_MODES: readonly ColourMode[] = ['lookup', 'spectral'];
export const STRUCTURE_AXES: readonly StructureAxis[] = ['tangent', 'bitangent'];

/** One structure component: Δ = scaleNm · (global value if useGlobalMap) · (table_in(L) + table_out(E)). */
export interface StructureComponent {
  tables: MicroOpdTables;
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

export interface StructuralColorMaterialOptions {
  components: StructureComponent[];
  globalMap?: TextureData | null;
  reflectance?: TextureData;
  intensity?: IntensitySpec | null;
  /** Light spectrum: E | D65 | A | F11 | blackbody:<K> (default E). */
  illuminant?: string;
  shading?: ShadingMode;
  mode?: ColourMode;
  /** Wavelengths of the spectral reference, 2 … 471 (default 81 = 380–780 nm every 5 nm). */
  spectralSamples?: number;
  envMap?: THREE.Texture | null;
  envIntensity?: number;
  strength?: number;
  /** Light lobe exponent (0 = N·L). */
  shininess?: number;
  opacity?: number;
  transparent?: boolean;
  side?: THREE.Side;
  /**
   * Lights use the mirror direction's OPD (one lookup per pixel instead of one per light): an
   * approximation for mirror-like structures with a narrow light lobe (films). Default false.
   */
  mirrorLights?: boolean;
  /** Skip the gamut step and output raw linear sRGB (for float read-back tests). */
  unclipped?: boolean;
}

const MAX_SCALE_NM = 100000;

function checkComponent(c: StructureComponent, i: number, maxWaves: number): void {
  if (!c || !c.tables || !c.tables.opdIn || !c.tables.opdOut) throw new ParameterError(`components[${i}].tables`, 'must be {opdIn, opdOut} micro OPD tables');
  checkNumber(`components[${i}].scaleNm`, c.scaleNm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
  checkChoice(`components[${i}].axis`, c.axis, STRUCTURE_AXES);
  checkInteger(`components[${i}].waves`, c.waves, 1, maxWaves);
}

export class StructuralColorMaterial extends THREE.ShaderMaterial {
  readonly isStructuralColorMaterial = true;
  private _components: StructureComponent[];
  private _globalMap: TextureData | null;
  private _reflectance: TextureData;
  private _intensity: IntensitySpec | null;
  private _illuminant: string;
  private _shading: ShadingMode;
  private _mode: ColourMode;
  private _spectralSamples: number;
  private _mirrorLights: boolean;
  private _owned = new Map<string, THREE.Texture>();

  constructor(o: StructuralColorMaterialOptions) {
    super();
    this.type = 'StructuralColorMaterial';
    if (!o || !Array.isArray(o.components) || o.components.length < 1 || o.components.length > 2) throw new ParameterError('components', 'must be an array of 1 or 2 structure components');
    this._reflectance = o.reflectance ?? sharedReflectanceData();
    o.components.forEach((c, i) => checkComponent(c, i, this._reflectance.height));
    this._components = o.components.map((c) => ({ ...c }));
    this._globalMap = o.globalMap ?? null;
    this._intensity = o.intensity ?? null;
    if (this._intensity) this.checkIntensity(this._intensity);
    this._illuminant = parseIlluminant(o.illuminant ?? 'E').name;
    this._shading = checkChoice('shading', o.shading ?? 'per-pixel', SHADING_MODES);
    this._mode = checkChoice('mode', o.mode ?? 'lookup', COLOUR_MODES);
    this._spectralSamples = checkInteger('spectralSamples', o.spectralSamples ?? 81, 2, 471);
    if (o.mirrorLights !== undefined && typeof o.mirrorLights !== 'boolean') throw new ParameterError('mirrorLights', `must be true or false, got ${String(o.mirrorLights)}`);
    this._mirrorLights = o.mirrorLights ?? false;
    this.lights = true;
    this.vertexShader = assembleShader('structural.vert.glsl');
    this.fragmentShader = assembleShader('structural.frag.glsl');
    this.uniforms = {
      ...THREE.UniformsUtils.clone(THREE.UniformsLib.lights),
      uLightRatio: { value: new THREE.Vector3(1, 1, 1) },
      uWhiteInv: { value: new THREE.Vector3(1, 1, 1) },
      uEnvTint: { value: new THREE.Vector3(1, 1, 1) },
      uStrength: { value: 1 },
      uEnvIntensity: { value: 1 },
      uShininess: { value: 0 },
      uOpacity: { value: 1 },
      uEnvMap: { value: null },
      uReflectance: { value: null },
      uReflectanceMeta: { value: new THREE.Vector4() },
      uSpectralWeights: { value: null },
      uGlobalMap: { value: null },
      uIntensity: { value: null },
      uIntensityMeta: { value: new THREE.Vector4() },
      uIntensityComponent: { value: 0 },
    };
    for (let i = 0; i < 2; i++) {
      Object.assign(this.uniforms, {
        [`uOpd${i}`]: { value: null },
        [`uOpdInMeta${i}`]: { value: new THREE.Vector4() }, [`uOpdOutMeta${i}`]: { value: new THREE.Vector4() },
        [`uScale${i}`]: { value: 1 }, [`uAxis${i}`]: { value: 0 }, [`uWaves${i}`]: { value: 1 }, [`uGlobal${i}`]: { value: 0 },
      });
    }
    this.defines = { NUM_COMPONENTS: this._components.length, SPECTRAL_SAMPLES: this._spectralSamples };
    if (o.unclipped) this.defines.UNCLIPPED_OUTPUT = '';
    this.transparent = o.transparent ?? false;
    this.premultipliedAlpha = true;
    this.side = o.side ?? THREE.FrontSide;
    this.strength = o.strength ?? 1;
    this.envIntensity = o.envIntensity ?? 1;
    this.shininess = o.shininess ?? 0;
    this.opacity = o.opacity ?? 1;
    this.envMap = o.envMap ?? null;
    this.rebuildTextures();
    this.applyDefines();
  }

  // ---- textures -------------------------------------------------------------------------

  private _dropWithoutDispose = false;

  private own(key: string, tex: THREE.Texture | null): THREE.Texture | null {
    const old = this._owned.get(key);
    // After a context loss the old GPU objects died with the context: forget them (disposing
    // would delete handles of the lost context, a WebGL INVALID_OPERATION).
    if (old && old !== tex && !this._dropWithoutDispose) old.dispose();
    if (tex) this._owned.set(key, tex); else this._owned.delete(key);
    return tex;
  }

  /**
   * (Re)creates every GPU texture from the plain data, disposing the old ones. Called on
   * construction and after a WebGL context restore (the GPU copies are gone then).
   */
  rebuildTextures(options: { afterContextLoss?: boolean } = {}): void {
    this._dropWithoutDispose = options.afterContextLoss === true;
    try { this.rebuildAll(); } finally { this._dropWithoutDispose = false; }
  }

  private rebuildAll(): void {
    const u = this.uniforms;
    this._components.forEach((_c, i) => this.uploadComponent(i));
    u.uReflectance.value = this.own('reflectance', toDataTexture(this._reflectance));
    u.uReflectanceMeta.value.set(this._reflectance.uAxis.max, this._reflectance.width, this._reflectance.height, 0);
    u.uGlobalMap.value = this.own('global', this._globalMap ? toDataTexture(this._globalMap, THREE.LinearFilter, THREE.RepeatWrapping, 1) : constantTexture(1));
    if (this._intensity) this.uploadIntensity(); else this.own('intensity', null);
    this.uploadLight();
  }

  private uploadComponent(i: number): void {
    const c = this._components[i], u = this.uniforms;
    u[`uOpd${i}`].value = this.own(`opd${i}`, packedOpdTexture(c.tables));
    u[`uOpdInMeta${i}`].value = opdTableMeta(c.tables.opdIn);
    u[`uOpdOutMeta${i}`].value = opdTableMeta(c.tables.opdOut);
    u[`uScale${i}`].value = c.scaleNm;
    u[`uAxis${i}`].value = c.axis === 'bitangent' ? 1 : 0;
    u[`uWaves${i}`].value = c.waves;
    u[`uGlobal${i}`].value = c.useGlobalMap ? 1 : 0;
  }

  private uploadIntensity(): void {
    const s = this._intensity!, u = this.uniforms;
    u.uIntensity.value = this.own('intensity', toDataTexture(s.texture, THREE.LinearFilter, THREE.ClampToEdgeWrapping, 1));
    u.uIntensityMeta.value.set(s.texture.uAxis.max, s.texture.width, s.slitWidthNm, Number(s.texture.meta.lambdaRefNm ?? 550));
    u.uIntensityComponent.value = s.component;
  }

  private uploadLight(): void {
    this.uniforms.uLightRatio.value = illuminantRatio(this._illuminant);
    const white = illuminantToLinearSRGB(parseIlluminant(this._mode === 'spectral' ? this._illuminant : 'E'));
    this.uniforms.uWhiteInv.value = new THREE.Vector3(1 / white[0], 1 / white[1], 1 / white[2]);
    // the environment (neutral under D65) as lit by the chosen spectrum: rgb(S) / rgb(D65)
    const s = illuminantToLinearSRGB(parseIlluminant(this._illuminant)), d = illuminantToLinearSRGB(parseIlluminant('D65'));
    this.uniforms.uEnvTint.value = new THREE.Vector3(s[0] / d[0], s[1] / d[1], s[2] / d[2]);
    this.uniforms.uSpectralWeights.value = this._mode === 'spectral' ? this.own('spectral', spectralWeightsTexture(this._illuminant, this._spectralSamples)) : this.own('spectral', null);
  }

  private checkIntensity(s: IntensitySpec): void {
    if (!s.texture) throw new ParameterError('intensity.texture', 'must be an intensity TextureData');
    checkNumber('intensity.slitWidthNm', s.slitWidthNm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    checkInteger('intensity.component', s.component, 0, this._components.length - 1);
  }

  private applyDefines(): void {
    const d = this.defines as Record<string, unknown>;
    const want: Record<string, boolean> = {
      PER_VERTEX_OPD: this._shading === 'per-vertex',
      SPECTRAL_REFERENCE: this._mode === 'spectral',
      USE_GLOBAL_MAP: this._globalMap !== null,
      USE_INTENSITY: this._intensity !== null,
      USE_ENV: this.uniforms.uEnvMap.value !== null,
      MIRROR_LIGHTS: this._mirrorLights,
      ISOTROPIC_STRUCTURE: this._components.every((c) => isIsotropic(c.tables.opdIn) && isIsotropic(c.tables.opdOut)),
    };
    let changed = false;
    for (const [k, on] of Object.entries(want)) {
      if (on && !(k in d)) { d[k] = ''; changed = true; }
      if (!on && k in d) { delete d[k]; changed = true; }
    }
    if (d.NUM_COMPONENTS !== this._components.length) { d.NUM_COMPONENTS = this._components.length; changed = true; }
    if (d.SPECTRAL_SAMPLES !== this._spectralSamples) { d.SPECTRAL_SAMPLES = this._spectralSamples; changed = true; }
    if (changed) this.needsUpdate = true;
  }

  // ---- parameters (uniforms: no recompilation) --------------------------------------------

  get components(): readonly Readonly<StructureComponent>[] { return this._components; }

  /** Scale of component i (film thickness for global value 1, or pitch), nm, (0, 100000]. */
  setScale(i: number, nm: number): void {
    checkInteger('component', i, 0, this._components.length - 1);
    checkNumber(`components[${i}].scaleNm`, nm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    this._components[i].scaleNm = nm;
    this.uniforms[`uScale${i}`].value = nm;
  }

  /** Waves m of component i, integer in [1, rows of the reflectance texture]. */
  setWaves(i: number, m: number): void {
    checkInteger('component', i, 0, this._components.length - 1);
    checkInteger(`components[${i}].waves`, m, 1, this._reflectance.height);
    this._components[i].waves = m;
    this.uniforms[`uWaves${i}`].value = m;
  }

  /** Replaces component i's micro OPD tables (e.g. after an n_film change); disposes the old textures. */
  setTables(i: number, tables: MicroOpdTables): void {
    checkInteger('component', i, 0, this._components.length - 1);
    if (!tables || !tables.opdIn || !tables.opdOut) throw new ParameterError('tables', 'must be {opdIn, opdOut} micro OPD tables');
    this._components[i].tables = tables;
    this.uploadComponent(i);
    this.applyDefines();
  }

  /** The global texture (thickness distribution) or null; on ↔ off recompiles, a swap does not. */
  get globalMap(): TextureData | null { return this._globalMap; }
  set globalMap(map: TextureData | null) {
    if (map !== null && (!map || !(map.data instanceof Float32Array))) throw new ParameterError('globalMap', 'must be a TextureData or null');
    this._globalMap = map;
    this.uniforms.uGlobalMap.value = this.own('global', map ? toDataTexture(map, THREE.LinearFilter, THREE.RepeatWrapping, 1) : constantTexture(1));
    this.applyDefines();
  }

  /** Slit width a of the intensity highlight, nm, (0, 100000]. */
  set slitWidthNm(nm: number) {
    if (!this._intensity) throw new ParameterError('slitWidthNm', 'this material has no intensity texture');
    checkNumber('slitWidthNm', nm, { min: 0, max: MAX_SCALE_NM, minExclusive: true, unit: 'nm' });
    this._intensity.slitWidthNm = nm;
    this.uniforms.uIntensityMeta.value.z = nm;
  }
  get slitWidthNm(): number { return this._intensity ? this._intensity.slitWidthNm : NaN; }

  /** Light spectrum for every light: E | D65 | A | F11 | blackbody:<K>. A uniform (and, in spectral mode, an 81×1 texture). */
  get illuminant(): string { return this._illuminant; }
  set illuminant(name: string) {
    this._illuminant = parseIlluminant(name, 'illuminant').name;
    this.uploadLight();
  }

  /** per-pixel (default) or per-vertex OPD; a define: switching recompiles. */
  get shading(): ShadingMode { return this._shading; }
  set shading(s: ShadingMode) {
    this._shading = checkChoice('shading', s, SHADING_MODES);
    this.applyDefines();
  }

  /** Lights share the mirror direction's OPD (a define: switching recompiles). */
  get mirrorLights(): boolean { return this._mirrorLights; }
  set mirrorLights(on: boolean) {
    if (typeof on !== 'boolean') throw new ParameterError('mirrorLights', `must be true or false, got ${String(on)}`);
    this._mirrorLights = on;
    this.applyDefines();
  }

  /** lookup (the paper's reflectance texture) or spectral (per-pixel integration, the reference). */
  get mode(): ColourMode { return this._mode; }
  set mode(m: ColourMode) {
    this._mode = checkChoice('mode', m, COLOUR_MODES);
    this.uploadLight();
    this.applyDefines();
  }

  /** Scale of the light reflection, [0, 100]. */
  get strength(): number { return this.uniforms.uStrength.value; }
  set strength(v: number) { this.uniforms.uStrength.value = checkNumber('strength', v, { min: 0, max: 100 }); }

  /** Light lobe: 0 = N·L, n > 0 = normalised Blinn-Phong exponent, [0, 10000]. */
  get shininess(): number { return this.uniforms.uShininess.value; }
  set shininess(v: number) { this.uniforms.uShininess.value = checkNumber('shininess', v, { min: 0, max: 10000 }); }

  /** Scale of the environment reflection, [0, 100]. */
  get envIntensity(): number { return this.uniforms.uEnvIntensity.value; }
  set envIntensity(v: number) { this.uniforms.uEnvIntensity.value = checkNumber('envIntensity', v, { min: 0, max: 100 }); }

  /** The environment (a PMREM cube texture from PMREMGenerator) or null. Not owned: not disposed here. */
  get envMap(): THREE.Texture | null { return this.uniforms?.uEnvMap?.value ?? null; }
  set envMap(t: THREE.Texture | null) {
    if (t !== null && !(t && (t as THREE.Texture).isTexture)) throw new ParameterError('envMap', 'must be a three.js texture (PMREM cube) or null');
    this.uniforms.uEnvMap.value = t;
    this.applyDefines();
  }

  // three.js's Material has an `opacity` field; route it to the uniform with validation.
  get opacity(): number { return this.uniforms?.uOpacity?.value ?? 1; }
  set opacity(v: number) {
    if (!this.uniforms || !this.uniforms.uOpacity) return; // during super() construction
    this.uniforms.uOpacity.value = checkNumber('opacity', v, { min: 0, max: 1 });
  }

  /** Disposes the material and every texture it owns (the environment is not owned). */
  override dispose(): void {
    for (const t of this._owned.values()) t.dispose();
    this._owned.clear();
    super.dispose();
  }
}
