/**
 * thinFilmOpdTexel (glsl/thin-film-opd-texel.glsl) — the micro OPD texel of a thin film (paper
 * eq. 9 and 10 without d) at dn = D·N ∈ [0, 1], decoded: (Δin/d, couples, Δout/d, couples) with
 * Δin/d = (n_f² − 2 n_a² sin²θ) / √q and Δout/d = n_f² / √q, q = n_f² − n_a² sin²θ; q ≤ 0 (total
 * internal reflection) gives couples 0 and Δ 0. indices = (n_f, n_a).
 */
import { tsl } from './tsl.js';
import type { TslNode } from './structure-nodes.js';

const { Fn, float, inverseSqrt, max, select, vec2, vec4 } = tsl;

export const thinFilmOpdTexel = Fn(([dn, indices]: TslNode[]) => {
  const nf2 = indices.x.mul(indices.x);
  const na2Sin2 = indices.y.mul(indices.y).mul(float(1).sub(dn.mul(dn)));
  const q = nf2.sub(na2Sin2);
  const couples = select(q.greaterThan(0), float(1), float(0));
  const invRootQ = inverseSqrt(max(q, 1e-20));
  const perD = vec2(nf2.sub(na2Sin2.mul(2)).mul(invRootQ), nf2.mul(invRootQ)).mul(couples);
  return vec4(perD.x, couples, perD.y, couples);
});
