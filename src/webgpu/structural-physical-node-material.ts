/**
 * StructuralPhysicalNodeMaterial: structural colour as the specular reflectance of three.js's
 * physical node shading (WebGPURenderer, on its WebGPU and WebGL2 backends). A subclass of
 * MeshPhysicalNodeMaterial whose lighting model extends three.js's PhysicalLightingModel
 * (StructuralLightingModel): per light, the F of the GGX BRDF becomes, with physical amplitudes,
 * F_Schlick + strength · (R_structure − R_bare) (zero thickness: three.js's own F), with the
 * paper's equal waves mix(F_Schlick, R_structure, strength); for a structure with a direction
 * (a grating, a disc) the specular BRDF itself becomes mix(GGX, R_structure(L, V), strength);
 * the environment's F0 takes the same change in the mirror direction. The same model as
 * StructuralPhysicalMaterial (WebGLRenderer), ported to TSL (src/webgpu/tsl, one function per
 * GLSL chunk). Everything else is three.js's.
 *
 * The structure is any reflection structure from the factories (films in both amplitude
 * models, multilayers, gratings, discs, combined structures; an opal's domain tilt is ignored,
 * as by StructuralPhysicalMaterial); its uniforms are read at every draw (structure-state.ts),
 * so the structure's setters (thickness, scale, waves, illuminant, tables…) act without a
 * rebuild; its define-level switches rebuild on the next frame (structure-material.ts).
 * Physically based gratings (amplitudes 'physical' of the discs and foil) are drawn as by
 * StructuralPhysicalMaterial (StructuralLightingModel). Not ported, ParameterError: the spectral
 * reference mode (mode 'spectral') and the living film's WebGLRenderTarget thickness. Combining a structure
 * with three.js's own iridescence is not supported (both change the same F).
 *
 * The direction U (gratings, discs): the geometry's tangents ('tangent'), the uv frame rotated
 * by `structureRotation` and turned by `structureDirectionMap` ('uv'), or circles around
 * `structureCenter` about `structureAxis` in object space ('circular').
 */
import { MeshPhysicalNodeMaterial, type MeshPhysicalNodeMaterialParameters, type NodeBuilder, type PhysicalLightingModel, type Texture } from 'three/webgpu';
import { checkChoice, checkNumber, ParameterError } from '../core/index.js';
import { tsl } from './tsl/tsl.js';
import type { StructureSwitches, TslNode } from './tsl/structure-nodes.js';
import { StructuralLightingModel } from './structural-lighting-model.js';
import { buildStructureNodes, checkTexture, directionNodes, switchWatch } from './material-structure.js';
import { withStructure, type StructureParameters } from './structure-material.js';
import { structureState } from './structure-state.js';
import { changeUniformName, readsReflectanceChange, REFLECTANCE_CHANGE_UNIFORMS } from '../three/structure.js';

export { STRUCTURE_DIRECTIONS, type StructureDirection } from './structure-material.js';

const { materialReference } = tsl;

/** 'microfacet' (three.js's GGX with the structure's F), 'structure' (the reflectance is the BRDF: gratings), 'auto' (by the structure). */
export type StructureLobe = 'auto' | 'microfacet' | 'structure';
export const STRUCTURE_LOBES: readonly StructureLobe[] = ['auto', 'microfacet', 'structure'];

export interface StructuralPhysicalNodeParameters extends MeshPhysicalNodeMaterialParameters, StructureParameters {
  /** Blend of the structure's reflectance over three.js's Schlick F, [0, 1] (default 1). */
  structureStrength?: number;
  /** R channel multiplies structureStrength (first uv set), or null. */
  structureStrengthMap?: Texture | null;
  /** Each light's own OPD (true) or the mirror direction's (false); null: per light for a structure with a direction. */
  perLightOpd?: boolean | null;
  structureLobe?: StructureLobe;
}

export class StructuralPhysicalNodeMaterial extends withStructure(MeshPhysicalNodeMaterial) {
  readonly isStructuralPhysicalNodeMaterial = true;
  private _strength = 1;
  private _strengthMap: Texture | null = null;
  private _perLight: boolean | null = null;
  private _lobe: StructureLobe = 'auto';
  private _change: { defines: Readonly<Record<string, string | number>>; lobe: StructureLobe; table: unknown; reads: boolean } | null = null;
  private _changeView: { base: Record<string, { value: unknown }>; uniforms: Record<string, { value: unknown }> } | null = null;

  constructor(parameters: StructuralPhysicalNodeParameters = {}) {
    super();
    const { structure, structureDirection, structureRotation, structureDirectionMap, structureCenter, structureAxis, structureStrength, structureStrengthMap, perLightOpd, structureLobe, ...physical } = parameters;
    this.setValues(physical);
    if (structureStrength !== undefined) this.structureStrength = structureStrength;
    if (structureStrengthMap !== undefined) this.structureStrengthMap = structureStrengthMap;
    if (perLightOpd !== undefined) this.perLightOpd = perLightOpd;
    if (structureLobe !== undefined) this.structureLobe = structureLobe;
    this.setStructureParameters({ structure, structureDirection, structureRotation, structureDirectionMap, structureCenter, structureAxis });
  }

  get structureStrength(): number { return this._strength; }
  set structureStrength(v: number) { this._strength = checkNumber('structureStrength', v, { min: 0, max: 1 }); }

  get structureStrengthMap(): Texture | null { return this._strengthMap; }
  set structureStrengthMap(t: Texture | null) { this._strengthMap = checkTexture('structureStrengthMap', t); this.needsUpdate = true; }

  /** null: automatic (per light for a structure with a direction). */
  get perLightOpd(): boolean | null { return this._perLight; }
  set perLightOpd(v: boolean | null) {
    if (v !== null && typeof v !== 'boolean') throw new ParameterError('perLightOpd', `must be true, false or null (automatic), got ${String(v)}`);
    this._perLight = v; this.needsUpdate = true;
  }

  get structureLobe(): StructureLobe { return this._lobe; }
  set structureLobe(v: StructureLobe) { this._lobe = checkChoice('structureLobe', v, STRUCTURE_LOBES); this.needsUpdate = true; }

  private lobeOptions(isotropic: boolean): { perLight: boolean; ownLobe: boolean } {
    return { perLight: this._perLight ?? !isotropic, ownLobe: this._lobe === 'structure' || (this._lobe === 'auto' && !isotropic) };
  }

  override materialSwitches(sw: StructureSwitches): unknown[] {
    return [...super.materialSwitches(sw), this.lobeOptions(sw.isotropic), this._strengthMap !== null];
  }

  /** Whether this material's lookups read the structure's change from its bare base (readsReflectanceChange), for its defines now. */
  private readsChange(): boolean {
    const s = this.structure;
    if (!s) return false;
    const { defines: d, uniforms: u } = structureState(s);
    const table = u.uReflectanceChange.value;
    if (this._change?.defines !== d || this._change.lobe !== this._lobe || this._change.table !== table) {
      this._change = { defines: d, lobe: this._lobe, table, reads: readsReflectanceChange(s, this.lobeOptions('ISOTROPIC_STRUCTURE' in d).ownLobe) };
    }
    return this._change.reads;
  }

  /** The structure's uniforms (live, through the prototype); reading the change from the bare base, its levels are uReflectanceChange(3D). */
  override get structureUniforms(): Record<string, { value: unknown }> {
    const base = super.structureUniforms;
    if (!this.readsChange()) return base;
    if (this._changeView?.base !== base) {
      const view = Object.create(base) as Record<string, { value: unknown }>;
      for (const name of REFLECTANCE_CHANGE_UNIFORMS) view[name] = base[changeUniformName(name)];
      this._changeView = { base, uniforms: view };
    }
    return this._changeView.uniforms;
  }

  override setupLightingModel(builder?: NodeBuilder): PhysicalLightingModel {
    const base = super.setupLightingModel() as PhysicalLightingModel;
    const s = this.structure;
    if (!s || !builder) return base;
    const nodes = { ...buildStructureNodes(s, builder, this.structureUniforms), reflectanceChange: this.readsChange() };
    let strength: TslNode = materialReference('structureStrength', 'float').add(switchWatch());
    if (this._strengthMap) strength = strength.mul(materialReference('structureStrengthMap', 'texture').r);
    const direction = directionNodes(this.structureDirection, this.structureDirectionMap !== null);
    return new StructuralLightingModel(base, nodes, { strength, direction }, this.lobeOptions(nodes.isotropic));
  }

  override copy(source: this): this {
    super.copy(source);
    if (!source.isStructuralPhysicalNodeMaterial) return this;
    this._strength = source._strength;
    this._strengthMap = source._strengthMap;
    this._perLight = source._perLight;
    this._lobe = source._lobe;
    return this;
  }
}
