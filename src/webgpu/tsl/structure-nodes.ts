/**
 * The structure as TSL nodes: its define-level switches (decided when the node graph is built,
 * as the GLSL's #ifdefs) and its uniforms and textures (read at every draw from the drawn
 * material's structure, so materials whose switches are equal share one program and still draw
 * their own structure). Every TSL port of the GLSL chunks (this folder) reads the structure
 * through a StructureNodes.
 *
 * Texture reads: with the GPU's bilinear filter where the renderer filters 32-bit float
 * textures (WebGL2 with OES_texture_float_linear; WebGPU with 'float32-filterable'), otherwise
 * four texel loads blended by hand (textureBilinear), with the edge clamped (or wrapped, for
 * the global texture, along s) on integer texel coordinates. Every read takes level 0 (the tables have no
 * mipmaps), which WGSL allows outside uniform control flow. A float table read by hand is set to
 * nearest filtering before its first draw (nearestFloatTable): on the WebGL2 backend without
 * OES_texture_float_linear a float texture with a linear filter is incomplete, and even its
 * texel loads read black.
 */
import { tsl } from './tsl.js';
import { FloatType, NearestFilter, type Texture } from 'three/webgpu';
const { materialReference, uniformTexture } = tsl;
import { textureBilinear, type TextureWrap } from './texture-bilinear.js';

/** A TSL node. (three.js's TSL typings do not carry the shader types through; the docstrings name them.) */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type TslNode = any;

/** The structure's define-level switches, read from its defines (names as in the GLSL). */
export interface StructureSwitches {
  /** NUM_COMPONENTS: 1 or 2. */
  components: number;
  /** ISOTROPIC_STRUCTURE: no table depends on D·U (a film). */
  isotropic: boolean;
  /** PHYSICAL_AMPLITUDES: the reflectance texture's rows are cosθi. */
  physical: boolean;
  /** FILTER_OPD: the footprint filter along Δ. */
  filterOpd: boolean;
  useGlobalMap: boolean;
  useIntensity: boolean;
  intensityFormula: boolean;
  /** OPD_FORMULA0, OPD_FORMULA1: 0 table, 1 thin film, 2 grating, 3 constant. */
  formulas: [number, number];
  /** SPECTRAL_REFERENCE: the spectral reference (not ported: the node materials read the reflectance texture). */
  spectral: boolean;
  /** DOMAIN_TILT: crystal domains tilt the normal (opal). */
  domainTilt: boolean;
  /** MIRROR_LIGHTS: the paper's shading gives every light the mirror direction's Δ (an approximation for narrow lobes). */
  mirrorLights: boolean;
  /** PHYSICAL_GRATING: a physically based grating (its orders' lobes, uGrating* tables) in place of the OPD path. */
  physicalGrating: boolean;
  /** FOOTPRINT_LEVEL_ATLAS: a physical table's 2D footprint levels are the packed atlas (core footprint-level-atlas.ts). */
  levelAtlas: boolean;
  /** REFLECTANCE_CHANGE (physical shading, readsReflectanceChange): the levels read are the change from the bare base, R − R_bare, and no bare base is fetched. */
  reflectanceChange: boolean;
}

export function structureSwitches(d: Readonly<Record<string, string | number>>): StructureSwitches {
  return {
    components: Number(d.NUM_COMPONENTS ?? 1),
    isotropic: 'ISOTROPIC_STRUCTURE' in d,
    physical: 'PHYSICAL_AMPLITUDES' in d,
    filterOpd: 'FILTER_OPD' in d,
    useGlobalMap: 'USE_GLOBAL_MAP' in d,
    useIntensity: 'USE_INTENSITY' in d,
    intensityFormula: 'INTENSITY_FORMULA' in d,
    formulas: [Number(d.OPD_FORMULA0 ?? 0), Number(d.OPD_FORMULA1 ?? 0)],
    spectral: 'SPECTRAL_REFERENCE' in d,
    domainTilt: 'DOMAIN_TILT' in d,
    mirrorLights: 'MIRROR_LIGHTS' in d,
    physicalGrating: 'PHYSICAL_GRATING' in d,
    levelAtlas: 'FOOTPRINT_LEVEL_ATLAS' in d,
    reflectanceChange: 'REFLECTANCE_CHANGE' in d,
  };
}

/** A material that draws a structure: its uniforms by the GLSL's names, read at every draw. */
export interface StructureUniformSource {
  readonly structureUniforms: Record<string, { value: unknown }>;
}

export interface StructureNodes extends StructureSwitches {
  /** Texture reads by hand (no float filtering on this renderer). */
  manualFilter: boolean;
  /** The structure's uniform `name` (float, vec2, vec3 or vec4 as its value). */
  u(name: string): TslNode;
  /** The structure's texture `name` at uv ∈ [0, 1]², level 0, filtered (vec4). */
  texel(name: string, uv: TslNode, wrap?: TextureWrap): TslNode;
}

function uniformType(v: unknown): string {
  if (typeof v === 'number') return 'float';
  const o = v as { isVector2?: boolean; isVector3?: boolean; isVector4?: boolean };
  if (o?.isVector2) return 'vec2';
  if (o?.isVector3) return 'vec3';
  if (o?.isVector4) return 'vec4';
  throw new Error(`structure uniform of unsupported type: ${String(v)}`);
}

/**
 * The nodes of a structure whose uniforms at build time are `uniforms` (their types, and the
 * textures the program is built with) and whose switches are `switches`.
 */
/**
 * A 32-bit float data texture set to nearest filtering (and marked for upload) if it was not:
 * the tables filtered by hand, whose sampler's filter then plays no part. Render targets'
 * textures are left alone.
 */
function nearestFloatTable(t: Texture): Texture {
  if (t && t.type === FloatType && !t.isRenderTargetTexture && (t.magFilter !== NearestFilter || t.minFilter !== NearestFilter)) {
    t.magFilter = NearestFilter;
    t.minFilter = NearestFilter;
    t.needsUpdate = true;
  }
  return t;
}

export function structureNodes(switches: StructureSwitches, uniforms: Record<string, { value: unknown }>, manualFilter: boolean): StructureNodes {
  const scalars = new Map<string, TslNode>();
  const textures = new Map<string, TslNode>();
  const current = (name: string) => (frame: { material: StructureUniformSource }) => frame.material.structureUniforms[name].value as Texture;
  return {
    ...switches,
    manualFilter,
    u(name) {
      let n = scalars.get(name);
      if (!n) {
        if (!(name in uniforms)) throw new Error(`structure has no uniform ${name}`);
        n = materialReference(`structureUniforms.${name}.value`, uniformType(uniforms[name].value));
        scalars.set(name, n);
      }
      return n;
    },
    texel(name, uv, wrap = 'clamp') {
      let base = textures.get(name);
      if (!base) {
        const t = uniforms[name]?.value as Texture | null;
        if (!t) throw new Error(`structure has no texture ${name}`);
        base = uniformTexture(t);
        textures.set(name, base);
      }
      // every read of the shared binding takes the drawn material's texture before the draw
      const track = (n: TslNode) => n.onObjectUpdate(current(name));
      if (manualFilter) return textureBilinear(base, uv, wrap, (n: TslNode) => n.onObjectUpdate((frame: { material: StructureUniformSource }) => nearestFloatTable(current(name)(frame))));
      return track(base.sample(uv).level(0));
    },
  };
}
