/**
 * textureBilinear — a texture's bilinear filter by hand at uv ∈ [0, 1]² (level 0): the four
 * texels around uv · size − 0.5, loaded on integer coordinates clamped to the edge ('clamp') or
 * wrapped along s and clamped along t ('wrap-s': the global texture's RepeatWrapping on s,
 * ClampToEdgeWrapping on t), blended by the fractions. For 32-bit float textures on a renderer without
 * float filtering (WebGPU without 'float32-filterable'), where a plain sample would be nearest
 * and three.js's explicit-level polyfill wraps at the edge even for a clamped texture. The
 * same weights as the GPU's filter (which rounds them to 8 bits on many GPUs).
 */
import { tsl } from './tsl.js';
import type { TslNode } from './structure-nodes.js';

const { floor, ivec2, mix, textureSize, vec2 } = tsl;

export type TextureWrap = 'clamp' | 'wrap-s';

/** base: a texture node (its binding is shared); track: gives each derived read node its per-draw texture. */
export function textureBilinear(base: TslNode, uv: TslNode, wrap: TextureWrap, track: (n: TslNode) => TslNode): TslNode {
  const size = vec2(textureSize(track(base.load(ivec2(0, 0))), 0));
  const p = vec2(uv).mul(size).sub(0.5);
  const i0 = floor(p);
  const f = p.sub(i0);
  const clamped = (i: TslNode): TslNode => i.clamp(vec2(0, 0), size.sub(1));
  const index = (i: TslNode): TslNode => ivec2(wrap === 'wrap-s' ? vec2(i.x.sub(size.x.mul(floor(i.x.div(size.x)))), clamped(i).y) : clamped(i));
  const a = index(i0), b = index(i0.add(1));
  const t00 = track(base.load(ivec2(a.x, a.y))), t10 = track(base.load(ivec2(b.x, a.y)));
  const t01 = track(base.load(ivec2(a.x, b.y))), t11 = track(base.load(ivec2(b.x, b.y)));
  return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}
