/**
 * StructuralLightingModel: three.js's PhysicalLightingModel with a structure's reflectance
 * entering where three.js's own iridescence enters, by extension (every method calls super):
 *  - start(): the structure's per-pixel state (structuralSetup) before three.js's own;
 *  - direct(), per light: three.js's light, then the structure's change of its specular term.
 *    Microfacet lobe: the GGX BRDF is F·D·V, so replacing F by structuralLightFresnel adds
 *    (F_structure − F) · D·V (D·V = the GGX BRDF with F = 1). Own lobe (gratings): the specular
 *    BRDF becomes mix(BRDF_GGX, structuralLightBrdf, strength), each light's own direction.
 *    A physically based grating (PHYSICAL_GRATING): three.js's GGX lobe is the zero order
 *    (F = physicalGratingFresnel) and each diffraction order's lobe and the pits' haze are added
 *    (physicalGratingOrders, physicalGratingHaze, α = three.js's roughness²), each light's own
 *    direction. All scaled by three.js's irradiance and multiple-scattering compensation, as
 *    its own term;
 *  - computeMultiscattering(): the environment's F0 (dielectric and metallic) becomes
 *    structuralEnvF0 of it, in the mirror direction; for a physically based grating
 *    physicalGratingEnvF0, with F90 taken out by the strength (the zero order's colour already
 *    rises toward grazing);
 *  - indirectSpecular(), a physically based grating only: three.js's, plus the environment seen
 *    through the orders (physicalGratingEnvOrders at three.js's roughness) and the pits' haze
 *    (the environment at roughness 0.45 in the mirror direction), from the environment node the
 *    material's StructuralEnvironmentNode hands over.
 * Everything else (normal maps, roughness, clearcoat, sheen, transmission, shadows, fog…) is
 * three.js's, untouched.
 */
import { BRDF_GGX, F_Schlick, float, normalView, positionView, positionViewDirection, roughness, specularColorBlended, specularF90, vec3 } from 'three/tsl';
import { PhysicalLightingModel } from 'three/webgpu';
import type { NodeBuilder } from 'three/webgpu';
import { structuralSetup, type StructuralPixelState, type StructuralShadingInput } from './tsl/structural-setup.js';
import { structuralLightFresnel } from './tsl/structural-light-reflectance.js';
import { structuralLightBrdf } from './tsl/structural-light-brdf.js';
import { structuralEnvF0 } from './tsl/structural-env-f0.js';
import { physicalGratingFresnel } from './tsl/physical-grating-fresnel.js';
import { physicalGratingOrders } from './tsl/physical-grating-orders.js';
import { physicalGratingHaze } from './tsl/physical-grating-haze.js';
import { physicalGratingEnvF0 } from './tsl/physical-grating-env-f0.js';
import { physicalGratingEnvOrders } from './tsl/physical-grating-env-orders.js';
import { gratingIblFetch } from './tsl/grating-ibl-fetch.js';
import { gratingIblRadiance } from './tsl/grating-ibl-radiance.js';
import { gratingHazeColor } from './tsl/grating-haze-color.js';
import { tsl } from './tsl/tsl.js';
import type { StructureNodes, TslNode } from './tsl/structure-nodes.js';
import type { EnvironmentTaker } from './material-structure.js';

export interface StructuralLobeOptions {
  /** Each light's own OPD (true) or the mirror direction's (false). */
  perLight: boolean;
  /** The structure's reflectance is the specular BRDF of direct lights (gratings). */
  ownLobe: boolean;
}

const { dot, materialEnvIntensity, mix, normalize, reflect } = tsl;

/** The pits' haze reads the environment at this roughness in the mirror direction (as StructuralPhysicalMaterial). */
const HAZE_ENV_ROUGHNESS = 0.45;

export class StructuralLightingModel extends PhysicalLightingModel implements EnvironmentTaker {
  private state: StructuralPixelState | null = null;
  /** A physically based grating's grating vector U (across the grooves, view space), per pixel. */
  private gratingU: TslNode = null;
  /** The environment node of this build (StructuralEnvironmentNode), or null without one. */
  environment: TslNode | null = null;

  /** base: the model three.js's material made (its feature flags are taken over, whatever three.js's version has). */
  constructor(base: PhysicalLightingModel, private readonly structure: StructureNodes, private readonly input: StructuralShadingInput, private readonly lobe: StructuralLobeOptions) {
    super();
    for (const [k, v] of Object.entries(base)) if (typeof v === 'boolean') (this as unknown as Record<string, boolean>)[k] = v;
  }

  override start(builder: NodeBuilder): void {
    const s = this.structure;
    const st = structuralSetup(s, this.input, normalView, positionViewDirection, positionView, specularColorBlended);
    this.state = st;
    if (s.physicalGrating) this.gratingU = normalize(mix(st.T, st.B, s.u('uGratingAxis'))).toVar();
    super.start(builder);
  }

  override computeMultiscattering(singleScatter: TslNode, multiScatter: TslNode, f90: TslNode, f0: TslNode, iridescenceF0: TslNode = null): void {
    const st = this.state, s = this.structure;
    let F0 = f0, F90 = f90;
    if (st && s.physicalGrating) {
      F0 = physicalGratingEnvF0(s, st, this.gratingU, positionViewDirection, f0, (this as unknown as { dfg: TslNode }).dfg);
      F90 = mix(f90, float(0), st.strength);
    } else if (st) F0 = structuralEnvF0(s, st, f0);
    (super.computeMultiscattering as (...a: TslNode[]) => void)(singleScatter, multiScatter, F90, F0, iridescenceF0);
  }

  override direct(light: TslNode, builder: NodeBuilder): void {
    super.direct(light, builder);
    const st = this.state, s = this.structure;
    if (!st) return;
    const { lightDirection: L, lightColor, reflectedLight } = light;
    const V = positionViewDirection;
    const irradiance = normalView.dot(L).clamp().mul(lightColor);
    const self = this as unknown as { iridescenceFresnel: TslNode; iridescence: boolean; anisotropy: boolean; multiScatteringCompensation?: TslNode };
    let delta: TslNode;
    if (this.lobe.ownLobe && !s.physicalGrating) {
      const ggx = BRDF_GGX({ lightDirection: L, f0: specularColorBlended, f90: specularF90, roughness, f: self.iridescenceFresnel, USE_IRIDESCENCE: self.iridescence, USE_ANISOTROPY: self.anisotropy } as never);
      delta = structuralLightBrdf(s, st, L, V).sub(ggx).mul(st.strength);
    } else {
      const dotVH = V.dot(L.add(V).normalize()).clamp();
      const F = F_Schlick({ f0: specularColorBlended, f90: specularF90, dotVH } as never);
      const dv = BRDF_GGX({ lightDirection: L, f0: vec3(1), f90: float(1), roughness, USE_ANISOTROPY: self.anisotropy } as never);
      if (s.physicalGrating) {
        const alpha = roughness.mul(roughness), U = this.gratingU;
        const orders = physicalGratingOrders(s, L, V, st.N, U, alpha).add(physicalGratingHaze(s, st.N, U, L, V, alpha));
        delta = physicalGratingFresnel(s, st, U, L, F).sub(F).mul(dv).add(orders.mul(st.strength).mul(st.tintDirect));
      } else delta = structuralLightFresnel(s, st, this.lobe.perLight, L, V, F).sub(F).mul(dv);
    }
    reflectedLight.directSpecular.addAssign(irradiance.mul(delta).mul(self.multiScatteringCompensation ?? float(1)));
  }

  override indirectSpecular(builder: NodeBuilder): void {
    super.indirectSpecular(builder);
    const st = this.state, s = this.structure, env = this.environment;
    if (!st || !s.physicalGrating || !env) return;
    const { reflectedLight } = builder.context as unknown as { reflectedLight: TslNode };
    const V = positionViewDirection, U = this.gratingU;
    const Lr = reflect(V.negate(), st.N).toVar();
    const orders = physicalGratingEnvOrders(s, V, st.N, U, (w) => gratingIblFetch(env, w, roughness), materialEnvIntensity);
    const haze = gratingIblRadiance(env, Lr, float(HAZE_ENV_ROUGHNESS)).mul(gratingHazeColor(s, dot(U, Lr)));
    reflectedLight.indirectSpecular.addAssign(orders.add(haze).mul(st.strength).mul(st.tintDirect));
  }
}
