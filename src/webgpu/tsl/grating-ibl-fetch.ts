/**
 * gratingIblFetch (glsl/grating-ibl-fetch.glsl) — the material's environment (three.js's PMREM
 * node of the environment the drawn material sees, with its envMapRotation; not yet ×
 * envMapIntensity) along a world-space direction w of any length (the PMREM's cube lookup reads
 * only its direction), at roughness r. env: the PMREM node the material's EnvironmentNode
 * resolved (structure-material.ts).
 */
import { tsl } from './tsl.js';
import type { TslNode } from './structure-nodes.js';

const { isolate } = tsl;

export function gratingIblFetch(env: TslNode, w: TslNode, roughness: TslNode): TslNode {
  return isolate(env.context({ getUV: () => w, getTextureLevel: () => roughness }));
}
