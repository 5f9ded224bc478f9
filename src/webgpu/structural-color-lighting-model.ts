/**
 * StructuralColorLightingModel: the paper's shading (Saeki et al., Fig. 3; glsl/structural.frag.glsl)
 * as a three.js node lighting model: per light, R(Δ_light) × the light's colour (three.js's, with
 * its attenuation and shadows) × lightLobe; the environment: R(Δ_mirror) relative to a white
 * reflector × the environment's radiance in the mirror direction (three.js's PMREM at the
 * material's roughness). No diffuse term. Every light uses its own Δ, or, for a structure made
 * with mirrorLights (an approximation for narrow lobes), the mirror direction's. Crystal domains (DOMAIN_TILT, opal) tilt the
 * normal as on WebGL (domainNormal). A physically based grating (PHYSICAL_GRATING) replaces the
 * whole OPD path, as StructuralColorMaterial's physicalGratingShade: per light its BRDF
 * (physicalGratingLight, α = the structure's roughness², clamped to [0.02, 1]) × light colour ×
 * N·L; the environment through the zero order and the pits' haze in the mirror direction and
 * through the orders (physicalGratingEnvOrders), all at the material's roughness (default 0: the
 * sharpest level, as on WebGL), from the environment node the material's
 * StructuralEnvironmentNode hands over; both tinted by the light's spectrum ratio, not by the
 * environment's tint.
 */
import { LightingModel, type NodeBuilder } from 'three/webgpu';
import { tsl } from './tsl/tsl.js';
import { componentTexels } from './tsl/component-texels.js';
import { globalValue } from './tsl/global-value.js';
import { lightFootprint } from './tsl/light-footprint.js';
import { lightLobe } from './tsl/light-lobe.js';
import { lightOpd } from './tsl/light-opd.js';
import { structureColor } from './tsl/structure-color.js';
import { geometryTangent, structureDirection, type DirectionNodes } from './tsl/structure-direction.js';
import { domainNormal } from './tsl/domain-normal.js';
import { structureOpdFromTexels } from './tsl/structure-opd-from-texels.js';
import { physicalGratingLight } from './tsl/physical-grating-light.js';
import { physicalGratingEnvOrders } from './tsl/physical-grating-env-orders.js';
import { gratingIblFetch } from './tsl/grating-ibl-fetch.js';
import { gratingIblRadiance } from './tsl/grating-ibl-radiance.js';
import { gratingZeroColor } from './tsl/grating-zero-color.js';
import { gratingHazeColor } from './tsl/grating-haze-color.js';
import type { StructureNodes, TslNode } from './tsl/structure-nodes.js';
import type { EnvironmentTaker } from './material-structure.js';

const { clamp, dot, fwidth, materialEnvIntensity, mix, normalize, positionView, positionViewDirection, normalView, reflect, roughness, select, uv, vec2, vec3 } = tsl;

interface PaperPixelState {
  N: TslNode; E: TslNode; T: TslNode; B: TslNode; e0: TslNode; e1: TslNode; g: TslNode;
  mirrorOpd: TslNode; footprint: TslNode; mirrorColor: TslNode;
}

export class StructuralColorLightingModel extends LightingModel implements EnvironmentTaker {
  private state: PaperPixelState | null = null;
  /** A physically based grating's grating vector U (across the grooves, view space), per pixel. */
  private gratingU: TslNode = null;
  /** The environment node of this build (StructuralEnvironmentNode), or null without one. */
  environment: TslNode | null = null;

  /** watch: a zero float added into the strength, whose per-draw update checks the material's switches. */
  constructor(private readonly structure: StructureNodes, private readonly direction: DirectionNodes, private readonly watch: TslNode) { super(); }

  override start(builder: NodeBuilder): void {
    const s = this.structure;
    const E = positionViewDirection;
    let N = select(dot(normalView, E).lessThan(0), normalView.negate(), normalView).toVar(); // two-sided: the side facing the eye reflects
    if (s.domainTilt) N = domainNormal(s, N, geometryTangent(), uv()).toVar(); // the domain's lattice-plane normal
    const [T, B] = s.isotropic ? [vec3(0), vec3(0)] : structureDirection(this.direction, N, positionView);
    const g = globalValue(s, uv()).toVar();
    const [e0, e1] = componentTexels(s, E, N, T, B);
    const mirrorOpd = (s.isotropic ? structureOpdFromTexels(s, e0, e1, e0, e1, g) : lightOpd(s, reflect(E.negate(), N), N, T, B, e0, e1, g)).toVar();
    const footprint = (s.filterOpd ? fwidth(mirrorOpd.xy) : vec2(0)).toVar();
    const mirrorColor = structureColor(s, mirrorOpd, clamp(dot(N, E), 0, 1), footprint).toVar();
    this.state = { N, E, T, B, e0, e1, g, mirrorOpd, footprint, mirrorColor };
    if (s.physicalGrating) this.gratingU = normalize(mix(T, B, s.u('uGratingAxis'))).toVar();
    super.start(builder);
  }

  override direct(light: TslNode): void {
    const st = this.state!, s = this.structure;
    const { lightDirection: L, lightColor, reflectedLight } = light;
    const nl = dot(st.N, L);
    if (s.physicalGrating) {
      const r = clamp(s.u('uGratingRoughness'), 0.02, 1);
      const brdf = physicalGratingLight(s, L, st.E, st.N, this.gratingU, r.mul(r));
      const lit = select(nl.greaterThan(0), brdf.mul(lightColor).mul(nl), vec3(0));
      reflectedLight.directSpecular.addAssign(lit.mul(s.u('uStrength').add(this.watch)).mul(s.u('uLightRatio')));
      return;
    }
    let colour = st.mirrorColor;
    if (!s.mirrorLights) {
      const opd = lightOpd(s, L, st.N, st.T, st.B, st.e0, st.e1, st.g);
      const fp = lightFootprint(s, opd, st.mirrorOpd, st.footprint);
      colour = structureColor(s, opd, clamp(dot(L, normalize(L.add(st.E))), 0, 1), fp);
    }
    const lobe = lightLobe(st.N, L, st.E, nl.max(1e-6), s.u('uShininess'));
    const lit = select(nl.greaterThan(0), colour.mul(lightColor).mul(lobe), vec3(0));
    reflectedLight.directSpecular.addAssign(lit.mul(s.u('uStrength').add(this.watch)).mul(s.u('uLightRatio')));
  }

  override indirect(builder: NodeBuilder): void {
    const st = this.state!, s = this.structure;
    const { radiance, reflectedLight } = builder.context as unknown as { radiance?: TslNode; reflectedLight: TslNode };
    if (s.physicalGrating) {
      const env = this.environment, U = this.gratingU;
      if (!env) return;
      const Lr = reflect(st.E.negate(), st.N).toVar();
      const uLr = dot(U, Lr);
      // the pits' haze is read from the mirror direction too (approximation, as on WebGL)
      const mirror = gratingIblRadiance(env, Lr, roughness).mul(gratingZeroColor(s, uLr).add(gratingHazeColor(s, uLr)));
      const orders = physicalGratingEnvOrders(s, st.E, st.N, U, (w) => gratingIblFetch(env, w, roughness), materialEnvIntensity);
      reflectedLight.indirectSpecular.addAssign(mirror.add(orders).mul(s.u('uLightRatio')));
      return;
    }
    if (!radiance) return;
    // the environment's RGB is its own light: the reflectance relative to a white reflector, so Δ = 0 mirrors it unchanged
    reflectedLight.indirectSpecular.addAssign(radiance.mul(st.mirrorColor).mul(s.u('uWhiteInv')));
  }
}
