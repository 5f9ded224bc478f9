/**
 * bareReflectance (glsl/bare-reflectance.glsl) — structureColor at Δ = 0 for every component:
 * the bare base a physical-amplitude structure's change is measured against (R_bare). The
 * texture's Δ = 0 column at row cosθi, one fetch shared by every component, times the slit
 * intensity at u = 0; no footprint filter (a constant Δ has no footprint). With the footprint
 * filter the column is read from level 0 of the footprint levels (the table itself, stacked
 * level-major; the first of uPrefilterMeta.w row blocks, one per level or the atlas's shelves),
 * the texture the lookups read.
 */
import { tsl } from './tsl.js';
import { intensityLookup } from './intensity-lookup.js';
import { structureColor } from './structure-color.js';
import type { StructureNodes, TslNode } from './structure-nodes.js';

const { clamp, float, vec2, vec4 } = tsl;

export function bareReflectance(s: StructureNodes, cosI: TslNode): TslNode {
  if (!s.physical) return structureColor(s, vec4(0), cosI, vec2(0));
  const meta = s.u('uReflectanceMeta');
  const y = clamp(cosI, 0, 1).mul(meta.z.sub(1)).add(0.5).div(meta.z);
  let c = s.filterOpd
    ? s.texel('uReflectancePrefiltered', vec2(float(0.5).div(meta.y), y.div(s.u('uPrefilterMeta').w))).rgb
    : s.texel('uReflectance', vec2(float(0.5).div(meta.y), y)).rgb;
  if (s.components > 1) c = c.mul(c);
  if (s.useIntensity) c = c.mul(intensityLookup(s, float(0)));
  return c;
}
