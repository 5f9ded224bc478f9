/**
 * Diffraction grating (paper §4.2, eq. 11–12; Fig. 8).
 *
 * Slits a pitch d apart along the unit grating vector τ (in the surface, across the slits).
 * For a distant viewer the waves from neighbouring slits differ in path by (eq. 11)
 *   Δout = d sin(cos⁻¹(τ·E) − π/2) = −d (τ·E),
 * and likewise Δin = −d (τ·L) for the light, L and E pointing away from the surface. We drop
 * the common sign (the reflectance of equal waves is even in Δ) and write, with signed angles
 * in the plane of τ and N (sinθ = τ·direction),
 *   Δ = Δin + Δout = d (sinθi + sinθo),
 * which is 0 in the specular direction θo = −θi and kλ in the k-th diffraction order.
 */
import { checkNumber } from '../errors.js';

/** Δ/d of one direction: τ·D (= sinθ of its signed angle), −1…1. */
export function gratingOpdPerNm(tauDotDirection: number): number {
  return tauDotDirection;
}

/**
 * Δ = d (sinθi + sinθo) in nm, for pitchNm > 0 and signed angles in radians in (−π/2, π/2).
 */
export function gratingOpd(pitchNm: number, thetaIRad: number, thetaORad: number): number {
  checkNumber('pitchNm', pitchNm, { min: 0, minExclusive: true, unit: 'nm' });
  checkNumber('thetaIRad', thetaIRad, { min: -Math.PI / 2, max: Math.PI / 2, minExclusive: true, maxExclusive: true, unit: 'rad' });
  checkNumber('thetaORad', thetaORad, { min: -Math.PI / 2, max: Math.PI / 2, minExclusive: true, maxExclusive: true, unit: 'rad' });
  return pitchNm * (Math.sin(thetaIRad) + Math.sin(thetaORad));
}

/** θo (radians) of the k-th diffraction order for incidence θi: sinθo = kλ/d − sinθi; NaN if evanescent. */
export function diffractionOrderAngle(order: number, lambdaNm: number, pitchNm: number, thetaIRad: number): number {
  const s = (order * lambdaNm) / pitchNm - Math.sin(thetaIRad);
  return Math.abs(s) < 1 ? Math.asin(s) : NaN;
}

/**
 * Paper eq. 12, single-slit intensity: sin²x / x², 1 at x = 0. With x = π a (sinθi + sinθo)/λ
 * for a slit of width a; the paper evaluates it at one representative wavelength (an
 * approximation it states), and so do we (see intensity-texture.ts).
 */
export function singleSlitIntensity(x: number): number {
  if (Math.abs(x) < 1e-6) return 1 - (x * x) / 3;
  const s = Math.sin(x) / x;
  return s * s;
}
