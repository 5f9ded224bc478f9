/**
 * Where a stack totally reflects: light arriving from a transparent outside medium of index
 * n₀ at angle θ₀ carries Snell's invariant n₀ sinθ₀ through every layer (Born & Wolf §1.5.4).
 * At the interface above a transparent medium of index n ≤ n₀ sinθ₀ the transmitted wave is
 * evanescent (N cosθ = √(n² − (n₀ sinθ₀)²) is imaginary): total internal reflection there. A
 * finite layer below such an interface lets some light tunnel through (frustrated TIR), so a
 * flagged film interface does not by itself mean R = 1; a flagged substrate interface under
 * lossless layers does. An absorbing medium (κ > 0) never totally reflects.
 */
import { type Complex } from './complex.js';
import { checkNumber } from '../errors.js';

/** One medium below an interface: a label for reports and its (constant) index. */
export interface NamedMedium {
  readonly name: string;
  readonly n: Complex;
}

/**
 * Labels "upper/lower" of every interface at which the transmitted wave is evanescent, for
 * light from a transparent medium (label outsideName, real index nOutside) at sinThetaI ∈
 * [0, 1] through `media` (listed from the outside down, the substrate last). The exact critical
 * angle counts as total reflection (relative tolerance 1e-12 on n₀ sinθ₀ ≥ n, so that the
 * rounding of sin at θc does not decide it).
 */
export function totallyReflectingInterfaces(outsideName: string, nOutside: number, media: readonly NamedMedium[], sinThetaI: number): string[] {
  checkNumber('nOutside', nOutside, { min: 0, minExclusive: true });
  checkNumber('sinThetaI', sinThetaI, { min: 0, max: 1 });
  const nSin = nOutside * sinThetaI;
  const out: string[] = [];
  let upper = outsideName;
  for (const m of media) {
    if (m.n.im === 0 && nSin > 0 && nSin >= m.n.re * (1 - 1e-12)) out.push(`${upper}/${m.name}`);
    upper = m.name;
  }
  return out;
}
