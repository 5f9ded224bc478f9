/**
 * StructuralColorMaterial: the paper's renderer (Saeki et al., Fig. 3) as a three.js
 * ShaderMaterial drawing a Structure (structure.ts): one or two components, each a pair of
 * micro OPD tables (paper Fig. 4/6b/9) with a scale (film thickness or grating pitch, nm), an axis
 * (tangent or bitangent) and a number of waves m; an optional global texture (Fig. 6a) scaling
 * them; the reflectance texture R(Δ, m) (Fig. 7); an optional intensity texture (eq. 12).
 *
 * The structure is `material.structure`. Made from options (`new StructuralColorMaterial(options)`,
 * every factory), it is the material's own: `dispose()` disposes it, and `clone()` gives the
 * clone its own copy. Given as `{ structure }`, it is the caller's: several materials may share
 * it (its setters act on all of them), and neither dispose() nor clone() touches it (a clone
 * shares it). The structure's parameters are also the material's properties (`illuminant`,
 * `lightPath`, `globalMap`, `thicknessMaxNm`, `filmThicknessMap`…), which set the structure's.
 *
 * The environment: `envMap`, else the scene's `scene.environment` (as MeshStandardMaterial),
 * a PMREM cube (an equirectangular texture is turned into one, once per renderer).
 *
 * Works in an ordinary three.js scene: directional and point lights (three.js's own light
 * uniforms, `lights: true`), an environment map (a PMREM cube texture; its light direction is the
 * eye mirrored about the normal), tone mapping and the output colour space (three.js's chunks),
 * transparency (premultiplied: the reflection adds over the background, which shows through
 * scaled by 1 − opacity).
 *
 * Continuous parameters are uniforms (scale, waves, strength, opacity, light spectrum…): setting
 * them never recompiles. Defines switch features only (the structure's, Structure.defines, and
 * the material's own): PER_VERTEX_OPD, SPECTRAL_REFERENCE,
 * NUM_COMPONENTS, USE_GLOBAL_MAP, USE_INTENSITY, USE_ENV, UNCLIPPED_OUTPUT, MIRROR_LIGHTS,
 * ISOTROPIC_STRUCTURE (set from the data: no table varies along D·U, e.g. a film),
 * PHYSICAL_AMPLITUDES (the texture's rows are cosθi: physical amplitudes),
 * FILTER_OPD (footprint filtering along Δ; on by default), PREFILTERED_3D (set from the table
 * and the renderer: a physical table's footprint levels are read from their 3D texture, one
 * trilinear fetch, where the renderer's MAX_3D_TEXTURE_SIZE holds them) and TRANSMISSION_PASS (the
 * 1 − R tint of what is behind a film); DOMAIN_TILT (crystal domains: the global
 * texture's G, B tilt the normal, opal); OPD_FORMULA0 / OPD_FORMULA1 (set from the data: a
 * component's micro tables are the core's own thin-film, grating or constant tables, unchanged
 * (core microOpdFormula), so the shader evaluates their formula instead of fetching them — the
 * same values without the fetch and the table's bilinear error; any other tables are read);
 * INTENSITY_FORMULA (likewise for the core's own single-slit intensity texture: sin²x / x²).
 *
 * The light path — 'paper' (texture under E × light RGB) or
 * 'exact' (a texture built under the light, from `reflectanceSource`, cached per light);
 * the OPD range check — scale × largest (in + out) micro factor × largest global value must fit
 * the reflectance texture's Δmax, else ParameterError at set time (no silent clamp).
 * Invalid values throw ParameterError and leave the material unchanged.
 */
import * as THREE from 'three';
import {
  checkBoolean, checkChoice, checkNumber, ParameterError, SHADING_MODES, AMPLITUDE_MODELS, COLOR_MODES, LIGHT_PATHS,
  type AmplitudeModel, type ColorMode, type LightPath, type MicroOpdTables, type ShadingMode, type TextureData,
} from '../core/index.js';
import { assembleShader } from './shader-assembly.js';
import { ReadThroughUniform } from './read-through-uniform.js';
import type { MicroOpdTablesInput } from './texture-input.js';
import { cubeFromCubeUV, isCubeUVEnvironment } from './cube-uv-environment.js';
import { mirrorEnvironment } from './mirror-environment.js';
import { filtersFloatTextures, fitReflectanceToRenderer, makeFloatTablesComplete, max3DTextureSize } from './gpu-textures.js';
import {
  Structure, STRUCTURE_AXES, STRUCTURE_UNIFORM_NAMES,
  type IntensitySpec, type ReflectanceSource, type StructureAxis, type StructureComponent, type StructureDirection, type StructureOptions,
} from './structure.js';
import { MIRRORED_STRUCTURE_PROPERTIES, mirrorStructureProperties } from './structure-properties.js';
import { checkSide, splitMaterialOptions, structureOf } from './structure-build.js';

export { structureOf };

export type { AmplitudeModel, ColorMode, LightPath, ShadingMode, IntensitySpec, ReflectanceSource, StructureAxis, StructureComponent };
export { AMPLITUDE_MODELS, COLOR_MODES, LIGHT_PATHS, SHADING_MODES, STRUCTURE_AXES };

/** The material's own options (the rest of StructuralColorMaterialOptions are the structure's, StructureOptions). */
export interface StructuralColorMaterialOwnOptions {
  /**
   * A structure to draw, not owned by the material (its caller disposes it; several materials
   * may share it). A StructuralColorMaterial stands for its structure. Without it, the material
   * makes its own from the StructureOptions given, and disposes it with itself.
   */
  structure?: Structure | StructuralColorMaterial;
  /** 'per-pixel' OPD, or 'per-vertex' with the OPD interpolated (the paper's). @default 'per-pixel' */
  shading?: ShadingMode;
  /** The environment (a PMREM cube texture), not owned by the material. @default null (scene.environment is used) */
  envMap?: THREE.Texture | null;
  /** Scale of the environment reflection, [0, 100]. @default 1 */
  envMapIntensity?: number;
  /** Scale of the lights' reflection, [0, 100]. @default 1 */
  strength?: number;
  /** Light lobe: 0 = N·L, n > 0 = normalised Blinn-Phong exponent, [0, 10000]. @default 0 */
  shininess?: number;
  /** Opacity, [0, 1] (premultiplied: what is behind shows through scaled by 1 − opacity). @default 1 */
  opacity?: number;
  /** Blended with what is behind (three.js's Material.transparent), true or false. @default false */
  transparent?: boolean;
  /**
   * THREE.FrontSide, BackSide or DoubleSide (transparent DoubleSide: three.js draws the back
   * faces, then the front faces, as for its own materials; `forceSinglePass` is false).
   * @default THREE.FrontSide
   */
  side?: THREE.Side;
  /**
   * Lights use the mirror direction's OPD (one lookup per pixel instead of one per light): an
   * approximation for mirror-like structures with a narrow light lobe (films). @default false
   */
  mirrorLights?: boolean;
  /** Skip the gamut step and output raw linear sRGB (float read-back). @default false */
  unclipped?: boolean;
}

/**
 * Options of StructuralColorMaterial: the structure's (StructureOptions, when no `structure` is
 * given) and the material's own. Every one has a default, so `new StructuralColorMaterial()`
 * (what three.js's `clone()` calls) is a soap film: n 1.33, 1400 nm, m = 2, no global texture.
 */
export interface StructuralColorMaterialOptions extends Omit<StructureOptions, 'three' | 'model'>, StructuralColorMaterialOwnOptions {
  /** A factory's named parameters (see Structure). @default none */
  model?: StructureOptions['model'];
}

/** Where StructuralColorMaterial's direction U comes from (see StructureDirection). */
export const COLOR_MATERIAL_DIRECTIONS = ['tangent', 'circular', 'uv'] as const;


/** Environment cubes made from equirectangular textures, per renderer (PMREM; freed with their texture). */
const equirectCubes = new WeakMap<THREE.WebGLRenderer, Map<THREE.Texture, THREE.WebGLRenderTarget>>();
/**
 * The cube the shader samples for an environment texture: a cube as it is (mirrorEnvironment),
 * an equirectangular texture through PMREMGenerator once per renderer (as three.js's own
 * materials treat scene.environment), else null (an image still loading, another mapping).
 */
function environmentCube(renderer: THREE.WebGLRenderer, env: THREE.Texture): THREE.Texture | null {
  if ((env as THREE.CubeTexture).isCubeTexture) return mirrorEnvironment(renderer, env);
  if (isCubeUVEnvironment(env)) return cubeFromCubeUV(renderer, env);
  const equirect = env.mapping === THREE.EquirectangularReflectionMapping || env.mapping === THREE.EquirectangularRefractionMapping;
  const img = env.image as { width?: number; height?: number } | null;
  if (!equirect || !img || !img.width || !img.height) return null;
  let perRenderer = equirectCubes.get(renderer);
  if (!perRenderer) equirectCubes.set(renderer, perRenderer = new Map());
  let rt = perRenderer.get(env);
  if (!rt) {
    const pmrem = new THREE.PMREMGenerator(renderer);
    rt = pmrem.fromEquirectangular(env);
    pmrem.dispose();
    perRenderer.set(env, rt);
    // the texture's own dispose event frees a cube copy made of it (cube-uv-environment.ts)
    env.addEventListener('dispose', () => { rt!.texture.dispose(); rt!.dispose(); perRenderer!.delete(env); });
  }
  // three.js r180–r186 make the PMREM as a 2D cube UV atlas, r187 as a cube
  return isCubeUVEnvironment(rt.texture) ? cubeFromCubeUV(renderer, rt.texture) : mirrorEnvironment(renderer, rt.texture);
}

export class StructuralColorMaterial extends THREE.ShaderMaterial {
  readonly isStructuralColorMaterial = true;
  private _structure!: Structure;
  /** Whether the material made its structure (then dispose() disposes it and clone() copies it). */
  private _ownsStructure = false;
  /** The structure's `version` the defines were last taken at. */
  private _structureVersion = -1;
  private _defineKey = '';
  /** The environment as given (the uniform holds its level-0 copy, see onBeforeRender). */
  private _envMap: THREE.Texture | null = null;
  private _shading!: ShadingMode;
  private _mirrorLights!: boolean;
  private _unclipped = false;
  /** Whether the environment bound at the last draw (envMap or scene.environment) exists. */
  private _hasEnv = false;
  /**
   * The largest 3D texture the renderer takes (texels per axis): a physical table's footprint
   * levels are read as one 3D texture only where they fit. 2048 (what WebGL2 GPUs report) until
   * the first draw reads the renderer's own.
   */
  private _max3DSize = 2048;
  /** The last renderer does not filter float textures (filtersFloatTextures): the MANUAL_FILTER define. */
  private _manualFilter = false;

  constructor(options: StructuralColorMaterialOptions = {}) {
    super();
    this.type = 'StructuralColorMaterial';
    // ShaderMaterial sets forceSinglePass = true; three.js's own materials leave it false, so a
    // transparent DoubleSide mesh is drawn back faces first, then front faces. In one pass the
    // triangles blend in index order: a sphere's back face lands in front of or behind its front
    // face by latitude row, which shows as horizontal bands along the eye's level. copy() takes
    // the source's value.
    this.forceSinglePass = false;
    if (options === null || typeof options !== 'object') throw new ParameterError('options', 'must be an object of StructuralColorMaterialOptions');
    const { own, structure: structureOptions } = splitMaterialOptions(options);
    let structure: Structure, owns: boolean;
    if (own.structure !== undefined) {
      const extra = Object.keys(structureOptions).filter((k) => structureOptions[k] !== undefined);
      if (extra.length) throw new ParameterError(extra[0], 'is an option of the structure: give either `structure` or the structure\'s options, not both');
      structure = structureOf(own.structure); owns = false;
    } else {
      structure = new Structure({ ...(structureOptions as StructureOptions), three: THREE }); owns = true;
    }
    this.init(structure, owns, own as StructuralColorMaterialOwnOptions);
  }

  /** Binds `structure` and sets the material's own fields from options (the constructor, and copy()). */
  private init(structure: Structure, owns: boolean, o: StructuralColorMaterialOwnOptions): void {
    this._shading = checkChoice('shading', o.shading ?? 'per-pixel', SHADING_MODES);
    if (this._shading === 'per-vertex' && structure.domainTilt) throw new ParameterError('shading', "'per-vertex' is not available with domainTilt (the domains' normals are read per pixel)");
    if (this._shading === 'per-vertex' && structure.structureDirection === 'uv') throw new ParameterError('shading', "'per-vertex' needs a vertex direction: structureDirection 'uv' is per-pixel only");
    if (structure.transmissionPass && structure.amplitudes !== 'physical') throw new ParameterError('transmissionPass', 'needs a physical-amplitude structure (a film)');
    this._mirrorLights = o.mirrorLights === undefined ? false : checkBoolean('mirrorLights', o.mirrorLights);
    const transparent = o.transparent === undefined ? false : checkBoolean('transparent', o.transparent);
    const side = checkSide(o.side ?? THREE.FrontSide);
    this._unclipped = o.unclipped === true;
    this._structure = structure.attach(THREE);
    this._ownsStructure = owns;
    this.lights = true;
    this.vertexShader = assembleShader('structural.vert.glsl');
    this.fragmentShader = assembleShader('structural.frag.glsl');
    const uniforms: Record<string, THREE.IUniform> = {
      ...THREE.UniformsUtils.clone(THREE.UniformsLib.lights),
      uStrength: { value: 1 },
      uEnvMapIntensity: { value: 1 },
      uShininess: { value: 0 },
      uOpacity: { value: 1 },
      uEnvMap: { value: null },
      uEncodeTint: { value: 0 },
    };
    // the structure's uniforms, read through (the same objects for every material drawing the structure)
    const resolve = (name: string): THREE.IUniform | undefined => this._structure.uniforms[name];
    for (const name of STRUCTURE_UNIFORM_NAMES) uniforms[name] = new ReadThroughUniform(resolve, name);
    this.uniforms = uniforms;
    this.transparent = transparent;
    this.premultipliedAlpha = true;
    if (structure.transmissionPass) {
      // what is behind × the transmitted colour (src factor 0, dst factor src colour); alpha kept
      this.transparent = true;
      this.blending = THREE.CustomBlending;
      this.blendEquation = THREE.AddEquation;
      this.blendSrc = THREE.ZeroFactor;
      this.blendDst = THREE.SrcColorFactor;
      this.blendSrcAlpha = THREE.ZeroFactor;
      this.blendDstAlpha = THREE.OneFactor;
      this.depthWrite = false;
    }
    this.side = side;
    this.strength = o.strength ?? 1;
    this.envMapIntensity = o.envMapIntensity ?? 1;
    this.shininess = o.shininess ?? 0;
    this.opacity = o.opacity ?? 1;
    this.envMap = o.envMap ?? null;
    this._defineKey = '';
    this.syncDefines();
  }

  /**
   * The structure drawn (see the module comment for who owns it). Setting one binds it (the
   * material no longer owns a structure it made: dispose that one yourself), with no recompile
   * where the switches agree.
   */
  get structure(): Structure { return this._structure; }
  set structure(s: Structure | StructuralColorMaterial) { this.bindStructure(s, false); }

  /**
   * Binds a structure; `owned`: this material disposes it in dispose() and a clone copies it
   * (what the factories do with the structure they make). A structure this material owned
   * before is disposed.
   */
  bindStructure(s: Structure | StructuralColorMaterial, owned: boolean): this {
    const next = structureOf(s);
    if (next === this._structure) { this._ownsStructure = owned; return this; }
    if (next.transmissionPass !== this._structure.transmissionPass) throw new ParameterError('structure', `must be a ${this._structure.transmissionPass ? 'transmission pass' : 'reflection'} structure like this material's (its blending is set for it)`);
    if (this._shading === 'per-vertex' && (next.domainTilt || next.structureDirection === 'uv')) throw new ParameterError('structure', "needs per-pixel shading (domainTilt or structureDirection 'uv')");
    if (this._ownsStructure) this._structure.dispose();
    this._structure = next.attach(THREE);
    this._ownsStructure = owned;
    this.syncDefines();
    return this;
  }

  /** Whether this material made its structure (and disposes it in dispose()). */
  get ownsStructure(): boolean { return this._ownsStructure; }

  /** The material's defines: the structure's and the material's own switches; recompiles on a change. */
  private syncDefines(): void {
    const s = this._structure;
    if (!s) return;
    this._structureVersion = s.version;
    const d: Record<string, string | number> = { ...s.defines };
    const flags: Record<string, boolean> = {
      PER_VERTEX_OPD: this._shading === 'per-vertex',
      USE_ENV: this._hasEnv,
      MIRROR_LIGHTS: this._mirrorLights,
      UNCLIPPED_OUTPUT: this._unclipped,
      PREFILTERED_3D: s.footprintLevelsFit3D(this._max3DSize),
      MANUAL_FILTER: this._manualFilter,
      STRUCTURE_DIR_CIRCULAR: s.structureDirection === 'circular',
      // 'uv' needs the pixel's uv derivatives: a per-vertex material draws it as 'tangent'
      STRUCTURE_DIR_UV: s.structureDirection === 'uv' && this._shading === 'per-pixel',
    };
    for (const [k, on] of Object.entries(flags)) if (on) d[k] = '';
    const key = JSON.stringify(d);
    if (key === this._defineKey) return;
    this._defineKey = key;
    this.defines = d;
    this.needsUpdate = true;
  }

  /**
   * Before each draw: a map texture that has loaded is read (Structure.update), the renderer's
   * 3D texture limit, the environment (envMap, else scene.environment; a PMREM cube is bound as
   * its single-level float copy, mirror-environment.ts), and the structure's switches. The
   * transmission pass multiplies the framebuffer; on the sRGB canvas that holds encoded values,
   * so the factor is encoded too (T^(1/2.2), an approximation of the sRGB curve).
   */
  override onBeforeRender(renderer: THREE.WebGLRenderer, scene?: THREE.Scene): void {
    this._structure.update();
    if (typeof renderer?.getContext === 'function') {
      this._max3DSize = max3DTextureSize(renderer);
      this._manualFilter = !filtersFloatTextures(renderer);
      fitReflectanceToRenderer(this._structure, renderer);
    }
    if (this._manualFilter) makeFloatTablesComplete(this._structure.uniforms);
    const env = this._envMap ?? (this._structure.transmissionPass ? null : scene?.environment ?? null);
    const bound = env && typeof renderer?.getContext === 'function' ? environmentCube(renderer, env) : null;
    this.uniforms.uEnvMap.value = bound;
    this._hasEnv = bound !== null;
    if (this._structure.transmissionPass) this.uniforms.uEncodeTint.value = renderer.getRenderTarget() === null && renderer.outputColorSpace === THREE.SRGBColorSpace ? 1 : 0;
    this.syncDefines();
  }

  // ---- the material's own parameters ---------------------------------------------------------

  /** per-pixel (default) or per-vertex OPD; a define: switching recompiles. */
  get shading(): ShadingMode { return this._shading; }
  set shading(s: ShadingMode) {
    const v = checkChoice('shading', s, SHADING_MODES);
    if (v === 'per-vertex' && this._structure.domainTilt) throw new ParameterError('shading', "'per-vertex' is not available with domainTilt (the domains' normals are read per pixel)");
    if (v === 'per-vertex' && this._structure.structureDirection === 'uv') throw new ParameterError('shading', "'per-vertex' needs a vertex direction: structureDirection 'uv' is per-pixel only");
    this._shading = v;
    this.syncDefines();
  }

  /** Lights share the mirror direction's OPD (a define: switching recompiles). */
  get mirrorLights(): boolean { return this._mirrorLights; }
  set mirrorLights(on: boolean) {
    this._mirrorLights = checkBoolean('mirrorLights', on);
    this.syncDefines();
  }

  /**
   * A physically based grating's surface roughness (physical-grating.ts), [0.02, 1], α = roughness²;
   * NaN (and ParameterError on set) for any other structure.
   */
  get roughness(): number { return this._structure.physicalGrating ? this._structure.uniforms.uGratingRoughness.value : NaN; }
  set roughness(v: number) {
    if (!this._structure.physicalGrating) throw new ParameterError('roughness', "only a physically based grating (amplitudes 'physical' of a disc or foil) has a roughness");
    this._structure.uniforms.uGratingRoughness.value = checkNumber('roughness', v, { min: 0.02, max: 1 });
  }

  /** Scale of the light reflection, [0, 100]. */
  get strength(): number { return this.uniforms.uStrength.value; }
  set strength(v: number) { this.uniforms.uStrength.value = checkNumber('strength', v, { min: 0, max: 100 }); }

  /** Light lobe: 0 = N·L, n > 0 = normalised Blinn-Phong exponent, [0, 10000]. */
  get shininess(): number { return this.uniforms.uShininess.value; }
  set shininess(v: number) { this.uniforms.uShininess.value = checkNumber('shininess', v, { min: 0, max: 10000 }); }

  /** Scale of the environment reflection, [0, 100]. */
  get envMapIntensity(): number { return this.uniforms.uEnvMapIntensity.value; }
  set envMapIntensity(v: number) { this.uniforms.uEnvMapIntensity.value = checkNumber('envMapIntensity', v, { min: 0, max: 100 }); }

  /** The environment (a PMREM cube texture, or an equirectangular texture) or null for scene.environment. Not owned: not disposed here. */
  get envMap(): THREE.Texture | null { return this._envMap; }
  set envMap(t: THREE.Texture | null) {
    if (t !== null && !(t && (t as THREE.Texture).isTexture)) throw new ParameterError('envMap', 'must be a three.js texture (PMREM cube) or null');
    this._envMap = t;
    // bound before the first draw too (a cube as it is; onBeforeRender binds the level-0 copy)
    const cube = t && (t as THREE.CubeTexture).isCubeTexture ? t : null;
    this.uniforms.uEnvMap.value = cube;
    this._hasEnv = cube !== null;
    this.syncDefines();
  }

  // three.js's Material has an `opacity` field; route it to the uniform with validation.
  get opacity(): number { return this.uniforms?.uOpacity?.value ?? 1; }
  set opacity(v: number) {
    if (!this.uniforms || !this.uniforms.uOpacity) return; // during super() construction
    this.uniforms.uOpacity.value = checkNumber('opacity', v, { min: 0, max: 1 });
  }

  // ---- the structure's parameters, through the material --------------------------------------

  /** The structure components (tables as the core's TextureData). */
  get components(): readonly Readonly<StructureComponent & { tables: MicroOpdTables }>[] { return this._structure.components; }
  /** Structure.setScale. */
  setScale(i: number, nm: number): void { this._structure.setScale(i, nm); }
  /** Structure.checkScale. */
  checkScale(i: number, nm: number, map?: TextureData | null, tables?: MicroOpdTables, reflectance?: TextureData): void {
    this._structure.checkScale(i, nm, map === undefined ? this._structure.globalMap : map, tables, reflectance);
  }
  /** Structure.setWaves. */
  setWaves(i: number, m: number): void { this._structure.setWaves(i, m); }
  /** Structure.setTables. */
  setTables(i: number, input: MicroOpdTablesInput): void { this._structure.setTables(i, input); this.syncDefines(); }
  /** Structure.batch. */
  batch(fn: () => void): void { this._structure.batch(fn); this.syncDefines(); }
  /** Structure.globalMap. */
  get globalMap(): TextureData | null { return this._structure.globalMap; }
  set globalMap(input: TextureData | THREE.Texture | null) { this._structure.globalMap = input; this.syncDefines(); }
  /** Structure.setGlobalGpuTexture. */
  setGlobalGpuTexture(tex: THREE.Texture, maxValue: number, name?: string, thicknessMaxNm?: number): void { this._structure.setGlobalGpuTexture(tex, maxValue, name, thicknessMaxNm); this.syncDefines(); }
  /** Structure.slitWidthNm. */
  get slitWidthNm(): number { return this._structure.slitWidthNm; }
  set slitWidthNm(nm: number) { this._structure.slitWidthNm = nm; }
  /** Structure.illuminant. */
  get illuminant(): string { return this._structure.illuminant; }
  set illuminant(name: string) { this._structure.illuminant = name; this.syncDefines(); }
  /** Structure.lightPath. */
  get lightPath(): LightPath { return this._structure.lightPath; }
  set lightPath(p: LightPath) { this._structure.lightPath = p; this.syncDefines(); }
  /** Structure.amplitudes. */
  get amplitudes(): AmplitudeModel { return this._structure.amplitudes; }
  /** Structure.filterOpd. */
  get filterOpd(): boolean { return this._structure.filterOpd; }
  set filterOpd(on: boolean) { this._structure.filterOpd = on; this.syncDefines(); }
  /** Structure.mode. */
  get mode(): ColorMode { return this._structure.mode; }
  set mode(m: ColorMode) { this._structure.mode = m; this.syncDefines(); }
  /** Structure.domainTilt. */
  get domainTilt(): boolean { return this._structure.domainTilt; }
  /** Structure.setReflectanceTexture. */
  setReflectanceTexture(t: TextureData | null): void { this._structure.setReflectanceTexture(t); this.syncDefines(); }
  /** Structure.reflectanceSource. */
  get reflectanceSource(): ReflectanceSource | null { return this._structure.reflectanceSource; }
  /** Structure.setReflectanceSource. */
  setReflectanceSource(source: ReflectanceSource): void { this._structure.setReflectanceSource(source); this.syncDefines(); }
  /** Structure.setIntensityTexture. */
  setIntensityTexture(t: TextureData): void { this._structure.setIntensityTexture(t); this.syncDefines(); }
  /** Structure.intensityTexture. */
  get intensityTexture(): TextureData | null { return this._structure.intensityTexture; }
  /** Structure.reflectanceTexture. */
  get reflectanceTexture(): TextureData { return this._structure.reflectanceTexture; }
  /** Structure.rebuildTextures (after a WebGL context restore). */
  rebuildTextures(options: { afterContextLoss?: boolean } = {}): void { this._structure.rebuildTextures(options); }

  /** Where U comes from: 'tangent', 'circular' or 'uv' (Structure.structureDirection; a define: switching recompiles). */
  get structureDirection(): StructureDirection { return this._structure.structureDirection; }
  set structureDirection(d: StructureDirection) {
    const v = checkChoice('structureDirection', d, COLOR_MATERIAL_DIRECTIONS);
    if (v === 'uv' && this._shading === 'per-vertex') throw new ParameterError('structureDirection', "'uv' is per-pixel only (shading is 'per-vertex')");
    this._structure.structureDirection = v;
    this.syncDefines();
  }
  /** 'circular' direction: the centre, object space (Structure.structureCenter). */
  get structureCenter(): THREE.Vector3 { return this._structure.structureCenter as THREE.Vector3; }
  set structureCenter(v: THREE.Vector3) { this._structure.structureCenter = v; }
  /** 'circular' direction: the axis, object space, normalised (Structure.structureAxis). */
  get structureAxis(): THREE.Vector3 { return this._structure.structureAxis as THREE.Vector3; }
  set structureAxis(v: THREE.Vector3) { this._structure.structureAxis = v; }
  /** 'uv' direction: rotation from the uv tangent, rad, [−2π, 2π] (Structure.structureRotation). */
  get structureRotation(): number { return this._structure.structureRotation; }
  set structureRotation(rad: number) { this._structure.structureRotation = rad; }

  // ---- lifetime ----------------------------------------------------------------------------

  /** The material's own options as they are now (toOptions without the structure's). */
  private ownOptions(): StructuralColorMaterialOwnOptions {
    return {
      shading: this._shading, envMap: this._envMap, envMapIntensity: this.envMapIntensity, strength: this.strength, shininess: this.shininess,
      opacity: this.opacity, transparent: this.transparent, side: this.side, mirrorLights: this._mirrorLights, unclipped: this._unclipped,
    };
  }

  /**
   * The options that rebuild this material as it is now: the structure's (Structure.toOptions;
   * the data shared, not copied) and the material's own.
   */
  toOptions(): StructuralColorMaterialOptions {
    const { three: _three, ...structure } = this._structure.toOptions();
    return { ...structure, ...this.ownOptions() };
  }

  /**
   * three.js's copy(): every Material property (blending, depth, name, userData…) as three.js
   * copies it, the material's own parameters, and the structure: a structure the source owns is
   * copied (Structure.clone: its own GPU textures, the same plain data), a structure the source
   * was given is shared. `clone()` is `new StructuralColorMaterial().copy(this)`.
   */
  override copy(source: StructuralColorMaterial): this {
    if (!(source instanceof StructuralColorMaterial)) throw new ParameterError('source', 'must be a StructuralColorMaterial');
    if (this._structure && this._ownsStructure) this._structure.dispose();
    super.copy(source);
    this.init(source._ownsStructure ? source._structure.clone() : source._structure, source._ownsStructure, source.ownOptions());
    // Material.copy's fields that init sets from options come back from the source as they are
    this.blending = source.blending; this.blendSrc = source.blendSrc; this.blendDst = source.blendDst; this.blendEquation = source.blendEquation;
    this.blendSrcAlpha = source.blendSrcAlpha; this.blendDstAlpha = source.blendDstAlpha; this.depthWrite = source.depthWrite; this.transparent = source.transparent;
    return this;
  }

  override clone(): this {
    return new (this.constructor as new () => this)().copy(this);
  }

  /** Disposes the material, and its structure if it made it (a given structure is its caller's; the environment is never owned). */
  override dispose(): void {
    if (this._ownsStructure) this._structure.dispose();
    super.dispose();
  }
}

// The structure's factory parameters (thicknessMaxNm, nFilm, trackPitchNm…; the film's map as filmThicknessMap)
export interface StructuralColorMaterial {
  /** Structure.thicknessMap (three.js's name thicknessMap is MeshPhysicalMaterial's transmission thickness). */
  filmThicknessMap: TextureData | THREE.Texture | null | undefined;
  /** Structure.thicknessMinNm, nm. */
  thicknessMinNm: number | undefined;
  /** Structure.thicknessMaxNm, nm. */
  thicknessMaxNm: number | undefined;
  /** Structure.thicknessScale. */
  thicknessScale: number | undefined;
  /** Structure.nFilm. */
  nFilm: unknown;
  /** Structure.nOutside. */
  nOutside: number | undefined;
  /** Structure.nSubstrate. */
  nSubstrate: unknown;
  /** Structure.stack. */
  stack: unknown;
  /** Structure.pitchNm, nm. */
  pitchNm: number | undefined;
  /** Structure.trackPitchNm, nm. */
  trackPitchNm: number | undefined;
  /** Structure.pitPitchNm, nm. */
  pitPitchNm: number | undefined;
  /** Structure.waves. */
  waves: number | undefined;
  /** Structure.trackWaves. */
  trackWaves: number | undefined;
  /** Structure.pitWaves. */
  pitWaves: number | undefined;
}
mirrorStructureProperties(StructuralColorMaterial.prototype, MIRRORED_STRUCTURE_PROPERTIES);
