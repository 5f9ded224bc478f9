/**
 * StructuralPhysicalMaterial: structural colour as the specular reflectance of three.js's own
 * physical shading. A subclass of MeshPhysicalMaterial whose shader is three.js's, with the
 * structure's reflectance entering where three.js's iridescence enters:
 *  - per light, the F of BRDF_GGX (lights_physical_pars_fragment) becomes, with physical
 *    amplitudes, F_Schlick + strength · (R_structure − R_bare base) (zero thickness: three.js's
 *    own F; a one-component structure reads R_structure − R_bare base from one table, the change
 *    from the bare base, REFLECTANCE_CHANGE: structure.ts readsReflectanceChange), with the paper's equal waves mix(F_Schlick, R_structure, strength); for a structure that depends on the light's
 *    direction across the surface (a grating, STRUCTURE_OWN_LOBE) the specular BRDF itself
 *    becomes mix(F·D·V, R_structure(L, V), strength): a grating's colour lies in its diffraction
 *    orders, which the microfacet lobe around the mirror direction would hide (R × light ×
 *    N·L, the paper's shading, as StructuralColorMaterial with shininess 0). Where the
 *    structure is looked up per light, each light's term is computed once per pixel before
 *    three.js's light loops (glsl/structural-light-table.glsl) and the loops hand it to their
 *    light by index: the same values, with the structure's per-pixel state dead while three.js
 *    shades (fewer registers: docs/shader-cost.md);
 *  - for the environment, the F0 of three.js's split-sum environment BRDF takes the same change
 *    (or, equal waves, becomes R_structure) in the mirror direction (structuralEnvF0), so a
 *    rough structure blurs the environment through the PMREM like any rough surface.
 * Everything else is three.js's: map, normalMap (the structure sees the perturbed normal),
 * roughness, metalness (a metal base: the structure's reflectance tinted by the base colour's
 * hue), clearcoat, transmission, alpha/ao/emissive maps, envMapIntensity, shadows, fog,
 * clipping, logarithmic depth, vertex colours, instancing, batching, skinning and morphs.
 *
 * The structure is a Structure (structure.ts; any structure: films in both amplitude models,
 * multilayers, gratings, discs, combined structures, either light path), or a
 * StructuralColorMaterial standing for its `structure`. This material reads the structure's
 * uniforms (the same objects: the structure's setters — scale, waves, illuminant, light path,
 * tables, thickness, indices — act on this material too, no recompile) and its defines
 * (Structure.defines; a change of them recompiles this material on its next frame), and the
 * GLSL chunks (src/three/glsl, one copy). The structure's parameters are also this material's
 * properties under names that are not MeshPhysicalMaterial's (thicknessMaxNm, nFilm…, the
 * film's map as filmThicknessMap: three.js's thicknessMap is the transmission thickness).
 *
 * Ownership: a Structure given (`{ structure }`, `material.structure = s`) is the caller's:
 * this material never disposes it, and any number of materials may share it. A
 * StructuralColorMaterial given for its structure, when it owns it (every factory's), shares
 * that ownership: this material disposes the structure too (disposal frees GPU copies only,
 * re-uploaded on the next draw, so the other material keeps working). A structure the
 * material was handed to own (bindStructure(s, true): the glTF plugin's films) is disposed with
 * it. clone() shares the structure (as three.js's clone shares maps); where the source owns it,
 * so does the clone (either's dispose frees the GPU copies; the other's next draw uploads them again).
 *
 * Light spectrum: three.js's lights keep their RGB colours; the structure's reflectance is
 * relative to a white reflector under the structure's illuminant (paper light path: under E, the
 * light's colour from three.js; exact path: the texture built under the light's spectrum).
 *
 * The direction U (gratings, discs): the geometry's tangents ('tangent'), the uv frame rotated by
 * `structureRotation` and turned by `structureDirectionMap` (RG, KHR_materials_anisotropy
 * encoding) ('uv'), or circles around `structureCenter` about `structureAxis` in object space
 * ('circular': a disc on a plain CircleGeometry or RingGeometry).
 *
 * clone()/copy(): three.js's Material.clone calls the constructor without arguments, then copy().
 */
import * as THREE from 'three';
import { checkChoice, checkNumber, ParameterError } from '../core/index.js';
import { assembleShader } from './shader-assembly.js';
import type { StructuralColorMaterial } from './structural-color-material.js';
import { structureOf } from './structure-build.js';
import { ReadThroughUniform } from './read-through-uniform.js';
import { changeUniformName, readsReflectanceChange, Structure, STRUCTURE_DIRECTIONS, STRUCTURE_UNIFORM_NAMES, type StructureDirection } from './structure.js';
import { filtersFloatTextures, fitReflectanceToRenderer, makeFloatTablesComplete, max3DTextureSize } from './gpu-textures.js';
import { floatEnvironment, madeFloatEnvironment } from './mirror-environment.js';
import { MIRRORED_STRUCTURE_PROPERTIES, mirrorStructureProperties } from './structure-properties.js';

export { STRUCTURE_DIRECTIONS, type StructureDirection };
/**
 * The specular lobe of direct lights: 'microfacet' (three.js's GGX with the structure's F),
 * 'structure' (the structure's reflectance is the BRDF: gratings), 'auto' (default: 'structure'
 * for a structure with a direction, i.e. a grating, 'microfacet' for an isotropic one).
 */
export type StructureLobe = 'auto' | 'microfacet' | 'structure';
export const STRUCTURE_LOBES: readonly StructureLobe[] = ['auto', 'microfacet', 'structure'];

export interface StructuralPhysicalParameters extends THREE.MeshPhysicalMaterialParameters {
  /**
   * The structure (material.structure of any structure factory, or a StructuralColorMaterial
   * standing for its own), or null: a plain MeshPhysicalMaterial. Not owned: the caller disposes it.
   */
  structure?: Structure | StructuralColorMaterial | null;
  /** Blend of the structure's reflectance over three.js's Schlick F, [0, 1] (default 1; glTF iridescenceFactor). */
  structureStrength?: number;
  /** R channel multiplies structureStrength (first uv set; glTF iridescenceTexture), or null. */
  structureStrengthMap?: THREE.Texture | null;
  structureDirection?: StructureDirection;
  /** 'uv' direction: rotation from the uv tangent, rad, counter-clockwise, [−2π, 2π]. */
  structureRotation?: number;
  /** 'uv' direction: RG = direction in tangent space ([0, 1] → [−1, 1]), or null. */
  structureDirectionMap?: THREE.Texture | null;
  /** 'circular' direction: the centre, object space (default the origin). */
  structureCenter?: THREE.Vector3;
  /** 'circular' direction: the disc's axis, object space (default +z: CircleGeometry, RingGeometry). */
  structureAxis?: THREE.Vector3;
  /**
   * Each light's own OPD (true) or the mirror direction's shared by every light (false).
   * Default: true for a structure with a direction (gratings), false for an isotropic one.
   */
  perLightOpd?: boolean | null;
  structureLobe?: StructureLobe;
  /** The structure's factory parameters, set on it after it is bound (see Structure). */
  filmThicknessMap?: Structure['thicknessMap'];
  thicknessMinNm?: number;
  thicknessMaxNm?: number;
  thicknessScale?: number;
  nFilm?: unknown;
  nOutside?: number;
  nSubstrate?: unknown;
  stack?: unknown;
  pitchNm?: number;
  trackPitchNm?: number;
  pitPitchNm?: number;
  waves?: number;
  trackWaves?: number;
  pitWaves?: number;
  /** The structure's light spectrum (Structure.illuminant). */
  illuminant?: string;
  /** The structure's light path (Structure.lightPath). */
  lightPath?: Structure['lightPath'];
}

/** The structure's parameters this material carries as its own properties (material name → structure name). */
const PHYSICAL_MIRRORED: Readonly<Record<string, string>> = { ...MIRRORED_STRUCTURE_PROPERTIES, illuminant: 'illuminant', lightPath: 'lightPath', filterOpd: 'filterOpd' };
/** The direction a material without a structure keeps until one is bound (then the structure's is set from it). */
interface PendingDirection { structureDirection?: StructureDirection; structureCenter?: THREE.Vector3; structureAxis?: THREE.Vector3; structureRotation?: number }


/**
 * The oldest three.js whose physical shading this material enters: r186 split the direct
 * specular term (`specularBRDF`) and the environment's split sum (`material.dfg`) into the
 * shapes the patches below expect. StructuralColorMaterial and the node materials do not
 * patch three.js's chunks.
 */
export const STRUCTURAL_PHYSICAL_MIN_THREE_REVISION = 186;

/** Whether this three.js has sun lights (r187: `SunLight`, shaded by RE_Direct like the others). */
const THREE_HAS_SUN_LIGHTS = THREE.ShaderChunk.lights_fragment_begin.includes('getSunLightInfo(');

let fragmentPars: string | null = null, vertexPars: string | null = null, vertexBlock: string | null = null;
const patchedChunks: Record<string, string> = {};

/** Inserts `add` after the first `anchor` found after `from` in `src`; throws if three.js's chunk no longer has it. */
function insertAfter(src: string, anchor: string, add: string, from = ''): string {
  const start = from ? src.indexOf(from) : 0;
  const i = start < 0 ? -1 : src.indexOf(anchor, start);
  if (i < 0) throw new Error(`StructuralPhysicalMaterial: three.js chunk has no "${anchor}"${from ? ` after "${from}"` : ''} (three.js version not supported)`);
  return src.slice(0, i + anchor.length) + add + src.slice(i + anchor.length);
}

/** three.js's chunks with the structure's entry points (see the module comment). */
function patched(name: 'lights_physical_pars_fragment' | 'lights_fragment_begin'): string {
  if (patchedChunks[name]) return patchedChunks[name];
  let s = THREE.ShaderChunk[name];
  if (name === 'lights_physical_pars_fragment') {
    s = insertAfter(s, 'vec3 F = F_Schlick( f0, f90, dotVH );', `
	#if defined( STRUCTURAL_COLOR ) && defined( PHYSICAL_GRATING )
		F = physicalGratingFresnel( lightDir, F ); // physical-grating.ts: the zero order's colour
	#elif defined( STRUCTURAL_COLOR ) && ! defined( STRUCTURE_OWN_LOBE ) && defined( SC_LIGHT_TABLE )
		F = structuralLightFresnel( F, scLight.a ); // this light's, from structuralLightTable
	#elif defined( STRUCTURAL_COLOR ) && ! defined( STRUCTURE_OWN_LOBE )
		F = structuralLightFresnel( F, structuralLightReflectance( lightDir, viewDir ) );
	#endif
`, 'vec3 BRDF_GGX(');
    s = insertAfter(s, 'vec3 specularBRDF = BRDF_GGX( directLight.direction, geometryViewDir, geometryNormal, material );', `
	#if defined( STRUCTURAL_COLOR ) && defined( STRUCTURE_OWN_LOBE )
		specularBRDF = mix( specularBRDF, scLight.a, scStrength ); // this light's structuralLightBrdf, from structuralLightTable
	#endif
	#if defined( STRUCTURAL_COLOR ) && defined( PHYSICAL_GRATING )
		// physical-grating.ts: each diffraction order's lobe, α = three.js's roughness², and the pits' haze
		specularBRDF += scLight.b; // this light's strength × tint × (orders + haze), from structuralLightTable
	#endif
`);
    // physical-grating.ts: the environment through a physically based grating's orders
    s = insertAfter(s, 'inout ReflectedLight reflectedLight) {', `
	#if defined( STRUCTURAL_COLOR ) && defined( PHYSICAL_GRATING ) && defined( USE_ENVMAP ) && ( defined( ENVMAP_TYPE_PMREM ) || defined( ENVMAP_TYPE_CUBE_UV ) )
		vec3 scU = normalize( mix( scT, scB, uGratingAxis ) );
		reflectedLight.indirectSpecular += scStrength * scTintDirect * ( physicalGratingEnvOrders( geometryViewDir, scN, scU, material.roughness )
			+ gratingIblRadiance( reflect( - geometryViewDir, scN ), 0.45 ) * gratingHazeColor( dot( scU, reflect( - geometryViewDir, scN ) ) ) );
	#endif
`, 'void RE_IndirectSpecular_Physical(');
    const n = s.split('computeMultiscattering( material.dfg, material.specularColor,').length - 1;
    if (n < 2 || !s.includes('computeMultiscattering( material.dfg, material.diffuseColor,')) throw new Error('StructuralPhysicalMaterial: three.js chunk has no computeMultiscattering calls (three.js version not supported)');
    s = s.split('computeMultiscattering( material.dfg, material.specularColor, material.specularF90,').join('computeMultiscattering( material.dfg, SC_ENV_F0( material.specularColor ), SC_ENV_F90( material.specularF90 ),');
    s = s.split('computeMultiscattering( material.dfg, material.diffuseColor, material.specularF90,').join('computeMultiscattering( material.dfg, SC_ENV_F0( material.diffuseColor ), SC_ENV_F90( material.specularF90 ),');
    // a physically based grating (physical-grating.ts): its zero order's colour already holds the
    // Fresnel rise toward grazing, so three.js's F90 term is taken out (F0 scaled to keep Fss·Ess = Z·Ess)
    s = `#if defined( STRUCTURAL_COLOR ) && defined( PHYSICAL_GRATING )\n#define SC_ENV_F0( c ) physicalGratingEnvF0( c, material.dfg )\n#define SC_ENV_F90( f ) mix( f, 0.0, scStrength )\n#elif defined( STRUCTURAL_COLOR )\n#define SC_ENV_F0( c ) structuralEnvF0( c )\n#define SC_ENV_F90( f ) ( f )\n#else\n#define SC_ENV_F0( c ) ( c )\n#define SC_ENV_F90( f ) ( f )\n#endif\n${s}`;
  } else {
    s = insertAfter(s, 'vec3 geometryViewDir = ( isOrthographic ) ? vec3( 0, 0, 1 ) : normalize( vViewPosition );', `
#ifdef STRUCTURAL_COLOR
	structuralSetup( normal, geometryViewDir, - vViewPosition, material.specularColorBlended );
#ifdef PHYSICAL_GRATING
	scV = geometryViewDir; // physical-grating-env-f0.glsl's mirror direction
#endif
#ifdef SC_LIGHT_TABLE
	structuralLightTable( geometryPosition, geometryViewDir, pow2( material.roughness ) ); // every light's structure terms, before three.js's loops
#endif
#endif
`);
    // each light three.js shades with RE_Direct takes its term from structuralLightTable
    const lights = [['getPointLightInfo( pointLight, geometryPosition, directLight );', 'scPointLight'], ['getSpotLightInfo( spotLight, geometryPosition, directLight );', 'scSpotLight'], ['getDirectionalLightInfo( directionalLight, directLight );', 'scDirLight']];
    if (THREE_HAS_SUN_LIGHTS) lights.push(['getSunLightInfo( sunLight, directLight );', 'scSunLight']);
    for (const [anchor, table] of lights) s = insertAfter(s, anchor, `\n\t\t#ifdef SC_LIGHT_TABLE\n\t\tscLight = ${table}[ i ];\n\t\t#endif`);
    const shaded = s.split('RE_Direct( directLight,').length - 1;
    if (shaded !== lights.length) throw new Error(`StructuralPhysicalMaterial: three.js's lights_fragment_begin shades ${shaded} kinds of light with RE_Direct, this material knows ${lights.length} (three.js version not supported)`);
  }
  patchedChunks[name] = s;
  return s;
}

/**
 * The patched text of a three.js shader source, by its text: every material of a scene patches
 * the same two sources (three.js calls onBeforeCompile once per material, before it finds their
 * shared program), so each is patched once. Bounded: a few entries (the sources of the three.js
 * versions and shader libraries in use).
 */
const patchedSources = new Map<string, string>();
function memoised(source: string, patch: (s: string) => string): string {
  let out = patchedSources.get(source);
  if (out === undefined) {
    if (patchedSources.size >= 8) patchedSources.delete(patchedSources.keys().next().value!);
    out = patch(source);
    patchedSources.set(source, out);
  }
  return out;
}

function glsl(): { fragmentPars: string; vertexPars: string; vertexBlock: string } {
  // + a physically based grating's functions (physical-grating.ts; empty without PHYSICAL_GRATING)
  fragmentPars ??= `${assembleShader('structural-physical-pars.glsl')}\n${assembleShader('physical-grating-pars.glsl')}\n${assembleShader('structural-light-table.glsl')}`;
  vertexPars ??= assembleShader('structural-pbr-vertex-pars.glsl');
  vertexBlock ??= assembleShader('structural-pbr-vertex.glsl');
  return { fragmentPars, vertexPars, vertexBlock };
}

export class StructuralPhysicalMaterial extends THREE.MeshPhysicalMaterial {
  readonly isStructuralPhysicalMaterial = true;
  private _structure: Structure | null = null;
  private _ownsStructure = false;
  private _structureVersion = -1;
  private _pending: PendingDirection = {};
  /** Structure parameters set while the material had no structure (see structure-properties.ts), set on the next one bound. */
  readonly pendingStructureParameters: Record<string, unknown> = {};
  private _perLight: boolean | null = null;
  private _lobe: StructureLobe = 'auto';
  private _defineKey = '';
  /** The defines this material added last (removed before the next set is added: three.js's own stay). */
  private _addedDefines: string[] = [];
  /** The renderer's largest 3D texture, read before each draw (see Structure.footprintLevelsFit3D). */
  private _max3DSize = 2048;
  /** The last renderer does not filter float textures (filtersFloatTextures): the MANUAL_FILTER define. */
  private _manualFilter = false;
  /** This material's own uniforms (the structure's are read through at compile time, see onBeforeCompile). */
  readonly structuralUniforms = {
    uStructureStrength: { value: 1 },
    uStructureStrengthMap: { value: null as THREE.Texture | null },
    uStructureDirectionMap: { value: null as THREE.Texture | null },
  };
  /** The structure's uniforms as this material binds them: each reads the structure's own object (so a new structure needs no recompile). */
  private readonly _structureUniforms: Record<string, THREE.IUniform> = {};
  /** The compiled defines hold REFLECTANCE_CHANGE: the levels uniforms read the structure's change from the bare base. */
  private _readsChange = false;
  /** The renderer of the last draw (onBeforeRender): whose float32 environment copy uGratingEnvMap binds. */
  private _renderer: THREE.WebGLRenderer | null = null;
  /**
   * uGratingEnvMap (physical-grating-uniforms.glsl), read when three.js uploads the uniforms, after
   * it has resolved the environment: the PMREM three.js binds as envMap, as its float32 copy once
   * onBeforeRender has made one (mirror-environment.ts floatEnvironment). Read-only.
   */
  private readonly _gratingEnvUniform: THREE.IUniform = ((m: StructuralPhysicalMaterial) => ({
    get value(): THREE.Texture | null { return m.gratingEnvironment(false); },
    set value(_v: unknown) { /* three.js's environment decides */ },
  }))(this);

  constructor(parameters: StructuralPhysicalParameters = {}) {
    super();
    const revision = Number.parseInt(THREE.REVISION, 10);
    if (revision < STRUCTURAL_PHYSICAL_MIN_THREE_REVISION) {
      throw new Error(`StructuralPhysicalMaterial needs three.js r${STRUCTURAL_PHYSICAL_MIN_THREE_REVISION} or later (this is r${THREE.REVISION}); StructuralColorMaterial works from r180`);
    }
    // type stays 'MeshPhysicalMaterial': three.js picks the shader (ShaderLib.physical) and its uniforms by it
    const { structure, structureStrength, structureStrengthMap, structureDirection, structureRotation, structureDirectionMap, structureCenter, structureAxis, perLightOpd, structureLobe, ...rest } = parameters;
    const mirrored: Record<string, unknown> = {}, physical: Record<string, unknown> = {};
    for (const [k, v] of Object.entries(rest)) (k in PHYSICAL_MIRRORED ? mirrored : physical)[k] = v;
    const resolve = (name: string, write: boolean): THREE.IUniform | undefined => this._structure?.uniforms[this._readsChange && !write ? changeUniformName(name) : name];
    for (const name of STRUCTURE_UNIFORM_NAMES) this._structureUniforms[name] = new ReadThroughUniform(resolve, name);
    this.setValues(physical as THREE.MeshPhysicalMaterialParameters);
    this.structure = structure ?? null;
    if (structureStrength !== undefined) this.structureStrength = structureStrength;
    if (structureStrengthMap !== undefined) this.structureStrengthMap = structureStrengthMap;
    if (structureDirection !== undefined) this.structureDirection = structureDirection;
    if (structureRotation !== undefined) this.structureRotation = structureRotation;
    if (structureDirectionMap !== undefined) this.structureDirectionMap = structureDirectionMap;
    if (structureCenter !== undefined) this.structureCenter = structureCenter;
    if (structureAxis !== undefined) this.structureAxis = structureAxis;
    if (perLightOpd !== undefined) this.perLightOpd = perLightOpd;
    if (structureLobe !== undefined) this.structureLobe = structureLobe;
    for (const [k, v] of Object.entries(mirrored)) if (v !== undefined) (this as unknown as Record<string, unknown>)[k] = v;
  }

  /** The structure (see the module comment for who disposes it), or null for a plain MeshPhysicalMaterial. */
  get structure(): Structure | null { return this._structure; }
  set structure(s: Structure | StructuralColorMaterial | null) {
    // a StructuralColorMaterial that owns its structure hands this material a share of it: an
    // inline `structure={createCompactDiscMaterial()}` (React Three Fiber) is disposed with it
    this.bindStructure(s, s !== null && (s as StructuralColorMaterial).isStructuralColorMaterial === true && (s as StructuralColorMaterial).ownsStructure);
  }

  /**
   * Binds a structure; `owned`: this material disposes it in dispose() (and a clone copies it).
   * A direction set while the material had no structure is given to the structure.
   */
  bindStructure(s: Structure | StructuralColorMaterial | null, owned: boolean): void {
    const next = s === null ? null : structureOf(s);
    if (next && next.transmissionPass) throw new ParameterError('structure', 'must be a reflection structure, not a transmission pass (use transmission of MeshPhysicalMaterial for what is behind)');
    if (this._structure && this._ownsStructure && this._structure !== next) this._structure.dispose();
    this._structure = next ? next.attach(THREE) : null;
    this._ownsStructure = next !== null && owned;
    if (next) {
      const p = this._pending;
      if (p.structureDirection !== undefined) next.structureDirection = p.structureDirection;
      if (p.structureCenter !== undefined) next.structureCenter = p.structureCenter;
      if (p.structureAxis !== undefined) next.structureAxis = p.structureAxis;
      if (p.structureRotation !== undefined) next.structureRotation = p.structureRotation;
      this._pending = {};
      const params = this.pendingStructureParameters;
      for (const k of Object.keys(params)) { const v = params[k]; delete params[k]; (next as unknown as Record<string, unknown>)[k] = v; }
    }
    this.syncDefines();
  }

  /** Whether this material disposes its structure (bindStructure(s, true)). */
  get ownsStructure(): boolean { return this._ownsStructure; }

  get structureStrength(): number { return this.structuralUniforms.uStructureStrength.value; }
  set structureStrength(v: number) { this.structuralUniforms.uStructureStrength.value = checkNumber('structureStrength', v, { min: 0, max: 1 }); }

  get structureStrengthMap(): THREE.Texture | null { return this.structuralUniforms.uStructureStrengthMap.value; }
  set structureStrengthMap(t: THREE.Texture | null) { this.structuralUniforms.uStructureStrengthMap.value = checkTexture('structureStrengthMap', t); this.syncDefines(); }

  /** Where U comes from (the structure's, Structure.structureDirection: shared by every material drawing it). */
  get structureDirection(): StructureDirection { return this._structure?.structureDirection ?? this._pending.structureDirection ?? 'tangent'; }
  set structureDirection(d: StructureDirection) {
    const v = checkChoice('structureDirection', d, STRUCTURE_DIRECTIONS);
    if (this._structure) this._structure.structureDirection = v; else this._pending.structureDirection = v;
    this.syncDefines();
  }

  /** 'uv' direction: rotation from the uv tangent, rad, counter-clockwise, [−2π, 2π] (the structure's). */
  get structureRotation(): number { return this._structure?.structureRotation ?? this._pending.structureRotation ?? 0; }
  set structureRotation(rad: number) {
    const v = checkNumber('structureRotation', rad, { min: -2 * Math.PI, max: 2 * Math.PI, unit: 'rad' });
    if (this._structure) this._structure.structureRotation = v; else this._pending.structureRotation = v;
  }

  get structureDirectionMap(): THREE.Texture | null { return this.structuralUniforms.uStructureDirectionMap.value; }
  set structureDirectionMap(t: THREE.Texture | null) { this.structuralUniforms.uStructureDirectionMap.value = checkTexture('structureDirectionMap', t); this.syncDefines(); }

  /** 'circular' direction: the centre, object space (the structure's). */
  get structureCenter(): THREE.Vector3 { return (this._structure?.structureCenter as THREE.Vector3) ?? (this._pending.structureCenter ??= new THREE.Vector3()); }
  set structureCenter(v: THREE.Vector3) {
    if (!(v instanceof THREE.Vector3) || ![v.x, v.y, v.z].every(Number.isFinite)) throw new ParameterError('structureCenter', 'must be a THREE.Vector3 with finite components (object space)');
    if (this._structure) this._structure.structureCenter = v; else this._pending.structureCenter = v.clone();
  }

  /** 'circular' direction: the disc's axis, object space, normalised (the structure's). */
  get structureAxis(): THREE.Vector3 { return (this._structure?.structureAxis as THREE.Vector3) ?? (this._pending.structureAxis ??= new THREE.Vector3(0, 0, 1)); }
  set structureAxis(v: THREE.Vector3) {
    if (!(v instanceof THREE.Vector3) || ![v.x, v.y, v.z].every(Number.isFinite) || v.lengthSq() === 0) throw new ParameterError('structureAxis', 'must be a non-zero THREE.Vector3 with finite components (object space)');
    if (this._structure) this._structure.structureAxis = v; else this._pending.structureAxis = v.clone().normalize();
  }

  /** null: automatic (per light for a structure with a direction). */
  get perLightOpd(): boolean | null { return this._perLight; }
  set perLightOpd(v: boolean | null) {
    if (v !== null && typeof v !== 'boolean') throw new ParameterError('perLightOpd', `must be true, false or null (automatic), got ${String(v)}`);
    this._perLight = v; this.syncDefines();
  }

  get structureLobe(): StructureLobe { return this._lobe; }
  set structureLobe(v: StructureLobe) { this._lobe = checkChoice('structureLobe', v, STRUCTURE_LOBES); this.syncDefines(); }

  /** The defines this material needs now: the structure's (Structure.defines), plus its own switches. */
  private wantedDefines(): Record<string, string | number> {
    const s = this._structure;
    if (!s) return {};
    const out: Record<string, string | number> = { ...s.defines };
    const isotropic = 'ISOTROPIC_STRUCTURE' in out;
    out.STRUCTURAL_COLOR = '';
    if (THREE_HAS_SUN_LIGHTS) out.SC_SUN_LIGHTS = '';
    if (this._perLight ?? !isotropic) {
      out.STRUCTURE_PER_LIGHT = '';
      // each light's lookup from the 3D footprint levels (one trilinear fetch). With the lights
      // sharing the mirror value there is one lookup per pixel, and through this shader the 2D
      // stack's two fetches measured faster on SwiftShader (1.42 against 1.60 of a plain frame,
      // `bench --only breakdown`); per light the 3D texture did (1.64 against 1.80).
      if (s.footprintLevelsFit3D(this._max3DSize)) out.PREFILTERED_3D = '';
    }
    // a physically based grating (physical-grating.ts) is three.js's GGX lobe (its zero order) plus its orders' lobes: never the structure's own lobe
    const physicalGrating = 'PHYSICAL_GRATING' in out;
    if (!physicalGrating && (this._lobe === 'structure' || (this._lobe === 'auto' && !isotropic))) out.STRUCTURE_OWN_LOBE = '';
    const direction = s.structureDirection;
    if (!isotropic) out[direction === 'uv' ? 'STRUCTURE_DIR_UV' : direction === 'circular' ? 'STRUCTURE_DIR_CIRCULAR' : 'STRUCTURE_DIR_TANGENT'] = '';
    if (this.structuralUniforms.uStructureStrengthMap.value) out.USE_STRUCTURE_STRENGTH_MAP = '';
    if (direction === 'uv' && this.structuralUniforms.uStructureDirectionMap.value) out.USE_STRUCTURE_DIRECTION_MAP = '';
    // a film or multilayer: its lookups read R − R_bare from one table, no bare base fetch
    if (readsReflectanceChange(s, 'STRUCTURE_OWN_LOBE' in out)) out.REFLECTANCE_CHANGE = '';
    if (this._manualFilter) out.MANUAL_FILTER = '';
    return out;
  }

  /** Brings the defines in line with the structure and the switches; recompiles on a change. */
  private syncDefines(): void {
    if (!this.structuralUniforms) return; // during super() construction
    this._structureVersion = this._structure?.version ?? -1;
    const want = this.wantedDefines();
    const key = JSON.stringify(want);
    if (key === this._defineKey) return;
    this._defineKey = key;
    this._readsChange = 'REFLECTANCE_CHANGE' in want;
    const d = (this.defines ??= {}) as Record<string, unknown>;
    for (const k of this._addedDefines) delete d[k];
    Object.assign(d, want);
    this._addedDefines = Object.keys(want);
    this.needsUpdate = true;
  }

  /** Before each draw: a map texture that has loaded is read (Structure.update), the renderer's 3D texture limit, and the structure's switches. */
  override onBeforeRender(renderer: THREE.WebGLRenderer): void {
    const s = this._structure;
    if (!s) return;
    s.update();
    if (typeof renderer?.getContext === 'function') {
      this._max3DSize = max3DTextureSize(renderer);
      this._manualFilter = !filtersFloatTextures(renderer);
      fitReflectanceToRenderer(s, renderer);
      this._renderer = renderer;
    }
    if (this._manualFilter) makeFloatTablesComplete(s.uniforms);
    this.syncDefines();
    // a physically based grating reads the environment 18 times a pixel: from a float32 copy
    // (made here, outside three.js's uniform upload; the environment three.js resolved for the
    // previous draw, so a first draw binds the PMREM itself)
    if ('PHYSICAL_GRATING' in (this.defines ?? {})) this.gratingEnvironment(true);
  }

  /** The environment three.js binds for this material (its PMREM), as its float32 copy where one exists (`make`: make it). */
  private gratingEnvironment(make: boolean): THREE.Texture | null {
    const r = this._renderer;
    const env = r ? (r.properties.get(this) as { envMap?: THREE.Texture | null }).envMap ?? null : null;
    if (!r || !env) return env;
    return make ? floatEnvironment(r, env) : madeFloatEnvironment(r, env);
  }

  override customProgramCacheKey(): string { return `structural-physical:${this._defineKey}`; }

  override onBeforeCompile(shader: THREE.WebGLProgramParametersWithUniforms): void {
    if (!this._structure) return;
    const g = glsl();
    Object.assign(shader.uniforms, this._structureUniforms, this.structuralUniforms, { uGratingEnvMap: this._gratingEnvUniform });
    shader.vertexShader = memoised(shader.vertexShader, (v) => v
      .replace('#include <common>', `#include <common>\n${g.vertexPars}`)
      .replace('#include <project_vertex>', `#include <project_vertex>\n${g.vertexBlock}`));
    shader.fragmentShader = memoised(shader.fragmentShader, (f) => f
      .replace('#include <lights_physical_pars_fragment>', `${g.fragmentPars}\n${patched('lights_physical_pars_fragment')}`)
      .replace('#include <lights_fragment_begin>', patched('lights_fragment_begin')));
  }

  /** three.js's copy(): the structure is shared (as three.js's clone shares maps), owned by the copy where the source owns it. */
  override copy(source: StructuralPhysicalMaterial): this {
    super.copy(source);
    if (!source.isStructuralPhysicalMaterial) return this;
    const u = this.structuralUniforms, su = source.structuralUniforms;
    u.uStructureStrength.value = su.uStructureStrength.value;
    u.uStructureStrengthMap.value = su.uStructureStrengthMap.value;
    u.uStructureDirectionMap.value = su.uStructureDirectionMap.value;
    this._perLight = source._perLight;
    this._lobe = source._lobe;
    this._pending = { ...source._pending };
    this.defines = { ...source.defines };
    this._addedDefines = [...source._addedDefines];
    this._defineKey = '';
    // shared, as three.js's clone shares maps; an owned one is owned by both (disposal frees GPU copies only)
    this.bindStructure(source._structure, source._ownsStructure);
    return this;
  }

  /** Disposes the material, and its structure if it owns it (bindStructure(s, true)). */
  override dispose(): void {
    if (this._ownsStructure) this._structure?.dispose();
    super.dispose();
  }
}

// The structure's factory parameters (thicknessMaxNm, nFilm…; the film's map as filmThicknessMap), illuminant, lightPath, filterOpd
export interface StructuralPhysicalMaterial {
  /** Structure.thicknessMap (MeshPhysicalMaterial's thicknessMap is the transmission thickness). */
  filmThicknessMap: Structure['thicknessMap'];
  thicknessMinNm: number | undefined;
  thicknessMaxNm: number | undefined;
  thicknessScale: number | undefined;
  nFilm: unknown;
  nOutside: number | undefined;
  nSubstrate: unknown;
  stack: unknown;
  pitchNm: number | undefined;
  trackPitchNm: number | undefined;
  pitPitchNm: number | undefined;
  waves: number | undefined;
  trackWaves: number | undefined;
  pitWaves: number | undefined;
  /** Structure.illuminant (undefined without a structure). */
  illuminant: string | undefined;
  /** Structure.lightPath. */
  lightPath: Structure['lightPath'] | undefined;
  /** Structure.filterOpd. */
  filterOpd: boolean | undefined;
}
mirrorStructureProperties(StructuralPhysicalMaterial.prototype, PHYSICAL_MIRRORED);

function checkTexture(name: string, t: THREE.Texture | null): THREE.Texture | null {
  if (t !== null && !(t && (t as THREE.Texture).isTexture)) throw new ParameterError(name, 'must be a three.js Texture or null');
  return t;
}
