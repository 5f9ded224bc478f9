/**
 * gratingIblRadiance (glsl/grating-ibl-radiance.glsl) — the material's environment (three.js's
 * PMREM node of the environment the drawn material sees, with its envMapRotation and
 * envMapIntensity) in a view-space direction L at roughness r, as three.js's environment reads
 * it in the mirror direction: the radiance a lobe around L gathers. env: the PMREM node the
 * material's EnvironmentNode resolved (structure-material.ts).
 */
import { tsl } from './tsl.js';
import { gratingIblFetch } from './grating-ibl-fetch.js';
import type { TslNode } from './structure-nodes.js';

const { cameraWorldMatrix, materialEnvIntensity } = tsl;

export function gratingIblRadiance(env: TslNode, L: TslNode, roughness: TslNode): TslNode {
  return gratingIblFetch(env, L.transformDirection(cameraWorldMatrix), roughness).mul(materialEnvIntensity);
}
