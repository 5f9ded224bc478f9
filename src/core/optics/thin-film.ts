/**
 * Thin-film optical path difference (paper §4.1, eq. 5–10; Fig. 5).
 *
 * A film of index n_f and thickness d in a medium of index n_a. The wave reflected at the lower
 * interface travels A→B→C→D→E, the one reflected at the top A'→B'→D→E; their OPD is
 *   Δ = n_f (BC + CD) − n_a B'D = 2 d √(n_f² − n_a² sin²θ)                          (eq. 8)
 * The paper splits it into a part fixed by the incident direction and a part fixed by the
 * outgoing one, so each can be a texture indexed by one direction:
 *   Δin(θi)  = n_f BC − n_a B'D = d (n_f² − 2 n_a² sin²θi) / √(n_f² − n_a² sin²θi)     (eq. 9)
 *   Δout(θo) = n_f CD          = d n_f² / √(n_f² − n_a² sin²θo)                        (eq. 10)
 * At θi = θo, Δin + Δout = eq. 8 exactly; at θi ≠ θo the sum is the paper's approximation (a
 * specular film has θi = θo; the split lets environment and rough lighting use one table).
 *
 * n_f < n_a (e.g. an air gap in glass) is allowed. Beyond the critical angle, n_a sinθ ≥ n_f,
 * no wave enters the film (total internal reflection): there is no second wave and no
 * interference, so these functions return NaN and callers treat the point as a single wave
 * (R = 1, see micro-opd-texture.ts). n_a sinθ = n_f exactly is counted as total reflection.
 */
import { checkNumber } from '../errors.js';

/** Allowed refractive index range for films and media (real part). */
export const N_MIN = 1e-3;
export const N_MAX = 10;

/** Validates a refractive index: finite, > 0, at most N_MAX. */
export function checkIndex(parameter: string, n: unknown): number {
  return checkNumber(parameter, n, { min: 0, max: N_MAX, minExclusive: true });
}

/** n_f² − n_a² sin²θ; ≤ 0 means total internal reflection. */
function cos2Term(sinTheta: number, nFilm: number, nOutside: number): number {
  return nFilm * nFilm - nOutside * nOutside * sinTheta * sinTheta;
}

/** True where light at sinθ (in the outside medium) is totally reflected at the film. */
export function thinFilmIsTotallyReflected(sinTheta: number, nFilm: number, nOutside: number): boolean {
  return cos2Term(sinTheta, nFilm, nOutside) <= 0;
}

/** Eq. 9 without d: Δin/d for incidence sinθi (0…1); NaN under total internal reflection. */
export function thinFilmOpdInPerNm(sinThetaI: number, nFilm: number, nOutside: number): number {
  const q = cos2Term(sinThetaI, nFilm, nOutside);
  if (q <= 0) return NaN;
  return (nFilm * nFilm - 2 * nOutside * nOutside * sinThetaI * sinThetaI) / Math.sqrt(q);
}

/** Eq. 10 without d: Δout/d for exit sinθo (0…1); NaN under total internal reflection. */
export function thinFilmOpdOutPerNm(sinThetaO: number, nFilm: number, nOutside: number): number {
  const q = cos2Term(sinThetaO, nFilm, nOutside);
  if (q <= 0) return NaN;
  return (nFilm * nFilm) / Math.sqrt(q);
}

/**
 * Eq. 9 + eq. 10: OPD in nm of a film thicknessNm (≥ 0) for incidence θi and exit θo, angles
 * in radians in (−π/2, π/2) (only |θ| matters), indices in (0, N_MAX]. NaN under total
 * internal reflection on either side.
 */
export function thinFilmOpd(thicknessNm: number, thetaIRad: number, thetaORad: number, nFilm: number, nOutside = 1): number {
  checkNumber('thicknessNm', thicknessNm, { min: 0, unit: 'nm' });
  checkIndex('nFilm', nFilm);
  checkIndex('nOutside', nOutside);
  checkNumber('thetaIRad', thetaIRad, { min: -Math.PI / 2, max: Math.PI / 2, minExclusive: true, maxExclusive: true, unit: 'rad' });
  checkNumber('thetaORad', thetaORad, { min: -Math.PI / 2, max: Math.PI / 2, minExclusive: true, maxExclusive: true, unit: 'rad' });
  return thicknessNm * (thinFilmOpdInPerNm(Math.sin(thetaIRad), nFilm, nOutside) + thinFilmOpdOutPerNm(Math.sin(thetaORad), nFilm, nOutside));
}

/** Eq. 8: OPD in nm at equal angles θ, 2 d √(n_f² − n_a² sin²θ); NaN under total internal reflection. */
export function thinFilmOpdSpecular(thicknessNm: number, thetaRad: number, nFilm: number, nOutside = 1): number {
  const q = cos2Term(Math.sin(thetaRad), nFilm, nOutside);
  if (q <= 0) return NaN;
  return 2 * thicknessNm * Math.sqrt(q);
}
