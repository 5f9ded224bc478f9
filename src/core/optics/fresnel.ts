/**
 * Fresnel amplitude coefficients at a plane interface between two media of complex index
 * N = n + iκ (κ ≥ 0), for s (TE, E perpendicular to the plane of incidence) and p (TM).
 *
 * References: Born & Wolf, Principles of Optics (7th ed.), §1.5.2 eq. 20–21 and §14.2 (absorbing
 * media); O. S. Heavens, Optical Properties of Thin Solid Films (1955), §4.2; Pharr, Jakob,
 * Humphreys, Physically Based Rendering 4th ed. (pbrt-v4), §9.5 `FrComplex` (same e^{−iωt}
 * sign convention, κ ≥ 0).
 *
 * With q_j = N_j cosθ_j = √(N_j² − (n₀ sinθ₀)²) (Snell's invariant n₀ sinθ₀ is real: the light
 * arrives from a transparent medium; branch Im q ≥ 0, see complex.ts `cSqrtUpper`):
 *   r_s = (N₁cosθ₁ − N₂cosθ₂) / (N₁cosθ₁ + N₂cosθ₂),   t_s = 2N₁cosθ₁ / (N₁cosθ₁ + N₂cosθ₂)
 *   r_p = (N₁cosθ₂ − N₂cosθ₁) / (N₁cosθ₂ + N₂cosθ₁),   t_p = 2N₁cosθ₁ / (N₂cosθ₁ + N₁cosθ₂)
 * Sign convention for r_p: the one of Heavens / Macleod (tilted admittance η_p = N / cosθ), in
 * which r_s = r_p = (N₁ − N₂)/(N₁ + N₂) at normal incidence; Born & Wolf's r_p is the negative
 * of this. Every reflectance |r|², and every multiple-beam sum that uses one convention
 * consistently (thin-film-airy.ts, multilayer.ts), is the same in both. t_p is the ratio of the
 * electric-field amplitudes (Born & Wolf eq. 1.5.20).
 *
 * Energy (Born & Wolf §1.5.3, generalised to an absorbing exit medium through the Poynting
 * vector's normal component):
 *   T_s = Re(N₂cosθ₂) / Re(N₁cosθ₁) · |t_s|²,   T_p = Re(N₂* cosθ₂) / Re(N₁* cosθ₁) · |t_p|².
 */
import {
  cAbs2, cAdd, cConj, cDiv, cMul, cScale, cSqrtUpper, cSub, type Complex, type ComplexIndex, toComplex,
} from './complex.js';
import { checkIndexOrMaterial, isDispersive, type IndexOrMaterial } from './dispersion.js';
import { checkNumber, ParameterError } from '../errors.js';

/** Amplitude coefficients of one interface for both polarisations. */
export interface FresnelAmplitudes {
  readonly rs: Complex;
  readonly rp: Complex;
  readonly ts: Complex;
  readonly tp: Complex;
  /** cosθ in medium 1 (incidence side), complex when medium 1 absorbs (not allowed here: real). */
  readonly cosTheta1: Complex;
  /** cosθ in medium 2: complex for a metal, purely imaginary beyond the critical angle (TIR). */
  readonly cosTheta2: Complex;
}

/**
 * N cosθ in a medium of index nMedium for Snell's invariant nSinTheta = n₀ sinθ₀ (real),
 * √(N² − (n₀ sinθ₀)²) on the decaying branch (Im ≥ 0). Unitless.
 */
export function nCosTheta(nMedium: Complex, nSinTheta: number): Complex {
  const n2 = { re: nMedium.re * nMedium.re - nMedium.im * nMedium.im, im: 2 * nMedium.re * nMedium.im };
  return cSqrtUpper({ re: n2.re - nSinTheta * nSinTheta, im: n2.im });
}

/**
 * N cosθ in a medium of index nMedium for light from a transparent medium of index nOutside at
 * incidence cosThetaI: √(N² − n₀² sin²θ₀) written as √((N − n₀)(N + n₀) + n₀² cos²θ₀) (real
 * parts; κ enters through N²), which avoids the cancellation of 1 − cos²θ₀ near grazing
 * incidence (there nCosTheta of the outside medium itself would round to 0 for cosθ₀ < 1e-8).
 * Same branch as nCosTheta. Unitless.
 */
export function nCosThetaAt(nMedium: Complex, nOutside: number, cosThetaI: number): Complex {
  const re = (nMedium.re - nOutside) * (nMedium.re + nOutside) - nMedium.im * nMedium.im + nOutside * nOutside * cosThetaI * cosThetaI;
  return cSqrtUpper({ re, im: 2 * nMedium.re * nMedium.im });
}

/**
 * Complex cosθ in a medium of index nMedium given Snell's invariant nSinTheta = n₀ sinθ₀:
 * cosθ = √(N² − (n₀ sinθ₀)²) / N (Born & Wolf §14.2). Real in (0, 1] for a transparent medium
 * below the critical angle, i·(positive) beyond it (total internal reflection), complex in an
 * absorbing medium.
 */
export function complexCosTheta(nMedium: ComplexIndex, nSinTheta: number): Complex {
  const n = toComplex(nMedium);
  return cDiv(nCosTheta(n, nSinTheta), n);
}

/**
 * n1, n2 as constants: a DispersiveIndex (dispersion.ts) is read at lambdaNm, which it then
 * requires.
 */
function resolvePair(n1: IndexOrMaterial, n2: IndexOrMaterial, lambdaNm: number | undefined): [Complex, Complex] {
  const a = checkIndexOrMaterial('n1', n1), b = checkIndexOrMaterial('n2', n2);
  if ((isDispersive(a) || isDispersive(b)) && lambdaNm === undefined) throw new ParameterError('lambdaNm', 'is required when n1 or n2 is a dispersive index (a wavelength in nm within its range)');
  const at = (n: Complex | typeof a): Complex => (isDispersive(n) ? n.at(checkNumber('lambdaNm', lambdaNm, { min: 0, minExclusive: true, unit: 'nm' })) : n);
  return [at(a), at(b)];
}

/**
 * Fresnel coefficients for light going from medium 1 (index n1, transparent: real part > 0, κ
 * must be 0 because the angle of incidence is defined in it) into medium 2 (any complex index,
 * κ ≥ 0), at incidence cosThetaI ∈ [0, 1] in medium 1. Unitless. Born & Wolf §1.5.2 / §14.2;
 * sign convention for r_p in the file comment. Either index may be a DispersiveIndex, read at
 * lambdaNm (nm; required then, ignored for constants).
 */
export function fresnelAmplitudes(n1: IndexOrMaterial, n2: IndexOrMaterial, cosThetaI: number, lambdaNm?: number): FresnelAmplitudes {
  const [N1, N2] = resolvePair(n1, n2, lambdaNm);
  if (N1.im !== 0) checkNumber('n1 (extinction κ of the incidence medium)', N1.im, { min: 0, max: 0 });
  checkNumber('cosThetaI', cosThetaI, { min: 0, max: 1 });
  const sinThetaI = Math.sqrt(Math.max(0, 1 - cosThetaI * cosThetaI));
  return interfaceAmplitudes(N1, N2, N1.re * sinThetaI);
}

/**
 * Unchecked core of fresnelAmplitudes for an interface between any two media (either may
 * absorb) given the real Snell invariant nSinTheta = n₀ sinθ₀ of the incidence medium of a
 * stack. Used inside the Airy and transfer-matrix code, where inputs are already validated.
 * q1, q2 (N cosθ of the two media) may be given, computed without cancellation by nCosThetaAt.
 */
export function interfaceAmplitudes(N1: Complex, N2: Complex, nSinTheta: number, q1: Complex = nCosTheta(N1, nSinTheta), q2: Complex = nCosTheta(N2, nSinTheta)): FresnelAmplitudes {
  // q1 = N₁ cosθ₁, q2 = N₂ cosθ₂ (callers near grazing incidence pass them from nCosThetaAt)
  const cosTheta1 = cDiv(q1, N1), cosTheta2 = cDiv(q2, N2);
  // No interface (N₁ = N₂): r = 0, t = 1 at every angle, also at grazing incidence where the
  // quotients below are 0/0.
  if (N1.re === N2.re && N1.im === N2.im) return { rs: { re: 0, im: 0 }, rp: { re: 0, im: 0 }, ts: { re: 1, im: 0 }, tp: { re: 1, im: 0 }, cosTheta1, cosTheta2 };
  const rs = cDiv(cSub(q1, q2), cAdd(q1, q2));
  const ts = cDiv(cScale(q1, 2), cAdd(q1, q2));
  const a = cMul(N1, cosTheta2), b = cMul(N2, cosTheta1); // N₁cosθ₂, N₂cosθ₁
  const rp = cDiv(cSub(a, b), cAdd(a, b));
  const tp = cDiv(cScale(q1, 2), cAdd(b, a));
  return { rs, rp, ts, tp, cosTheta1, cosTheta2 };
}

/** Power reflectance and transmittance of one interface, s, p and their unpolarised mean. */
export interface FresnelPower {
  readonly Rs: number;
  readonly Rp: number;
  readonly Ts: number;
  readonly Tp: number;
  /** (Rs + Rp) / 2: unpolarised light. */
  readonly R: number;
  /** (Ts + Tp) / 2. */
  readonly T: number;
}

/**
 * Reflectance and transmittance of an interface (Born & Wolf §1.5.3; transmittance through the
 * Poynting vector, formulas in the file comment). n1 transparent (real), n2 any with κ ≥ 0,
 * cosThetaI ∈ [0, 1]. Beyond the critical angle Rs = Rp = 1 and Ts = Tp = 0. For an absorbing
 * n2, T is the power that enters medium 2 (and is absorbed there), so R + T = 1 still holds.
 * Dispersive indices are read at lambdaNm (nm), as in fresnelAmplitudes.
 */
export function fresnelPower(n1: IndexOrMaterial, n2: IndexOrMaterial, cosThetaI: number, lambdaNm?: number): FresnelPower {
  const [N1, N2] = resolvePair(n1, n2, lambdaNm);
  const f = fresnelAmplitudes(N1, N2, cosThetaI);
  if (N1.re === N2.re && N1.im === N2.im) return { Rs: 0, Rp: 0, Ts: 1, Tp: 1, R: 0, T: 1 }; // no interface
  const Rs = cAbs2(f.rs), Rp = cAbs2(f.rp);
  const den = N1.re * cosThetaI; // Re(N₁ cosθ₁), N₁ real
  let Ts = 0, Tp = 0;
  if (den > 0) {
    Ts = (cMul(N2, f.cosTheta2).re / den) * cAbs2(f.ts);
    Tp = (cMul(cConj(N2), f.cosTheta2).re / den) * cAbs2(f.tp);
  }
  return { Rs, Rp, Ts, Tp, R: (Rs + Rp) / 2, T: (Ts + Tp) / 2 };
}

/** Brewster angle in radians from medium n1 into n2 (both real): atan(n2 / n1), where Rp = 0. */
export function brewsterAngleRad(n1: number, n2: number): number {
  checkNumber('n1', n1, { min: 0, minExclusive: true });
  checkNumber('n2', n2, { min: 0, minExclusive: true });
  return Math.atan2(n2, n1);
}

/**
 * Approximate constant indices at 550 nm, for tests, scenes and CLI defaults. Approximation:
 * real metals and oxides are dispersive; these are single values near the middle of the
 * visible range, not tables (for N(λ) use the catalogue of dispersion.ts, `material(name)`).
 *  - aluminium 1.015 + 6.627i: A. D. Rakić, Appl. Opt. 34, 4755 (1995), the table of evaporated
 *    films (refractiveindex.info main/Al/nk/Rakic.yml), interpolated linearly to 550 nm between
 *    its rows 0.87340 + 6.2418i at 516.60 nm and 1.0728 + 6.7839i at 563.57 nm. (The
 *    Lorentz–Drude fit of Rakić et al. 1998, the catalogue's `material('aluminium')`, gives
 *    0.966 + 6.458i at 550 nm.)
 *  - titanium 2.54 + 3.43i: Johnson & Christy, Phys. Rev. B 9 (1974) 5056, near 550 nm.
 *  - TiO2 2.5 (anatase, thin films ≈ 2.3–2.6), SiO2 1.46, glass 1.5, water 1.33, soap film
 *    1.33, oil 1.5, chitin 1.56 (Morpho scales, Vukusic et al. Proc. R. Soc. B 266 (1999) 1403).
 */
export const INDEX_550NM = {
  air: 1,
  water: 1.33,
  soapFilm: 1.33,
  oil: 1.5,
  glass: 1.5,
  silica: 1.46,
  titania: 2.5,
  chitin: 1.56,
  aluminium: { re: 1.015, im: 6.627 } as Complex,
  titanium: { re: 2.54, im: 3.43 } as Complex,
} as const;
