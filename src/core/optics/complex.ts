/**
 * Minimal complex arithmetic for the Fresnel, Airy and transfer-matrix code (fresnel.ts,
 * thin-film-airy.ts, multilayer.ts). Values are small immutable objects {re, im}; the hot loops
 * of the texture builders inline the arithmetic instead.
 *
 * Convention (Born & Wolf, Principles of Optics, §1.5, §14.1; Heavens, Optical Properties of
 * Thin Solid Films, ch. 4): time dependence e^{−iωt}, so a plane wave is e^{i(k·r − ωt)} and an
 * absorbing medium has the complex index N = n + iκ with κ ≥ 0 (pbrt-v4 uses the same sign).
 */
import { ParameterError } from '../errors.js';
import { N_MAX } from './thin-film.js';

export interface Complex {
  readonly re: number;
  readonly im: number;
}

export const ZERO: Complex = { re: 0, im: 0 };
export const ONE: Complex = { re: 1, im: 0 };

export function complex(re: number, im = 0): Complex {
  return { re, im };
}
export function cAdd(a: Complex, b: Complex): Complex {
  return { re: a.re + b.re, im: a.im + b.im };
}
export function cSub(a: Complex, b: Complex): Complex {
  return { re: a.re - b.re, im: a.im - b.im };
}
export function cMul(a: Complex, b: Complex): Complex {
  return { re: a.re * b.re - a.im * b.im, im: a.re * b.im + a.im * b.re };
}
export function cScale(a: Complex, s: number): Complex {
  return { re: a.re * s, im: a.im * s };
}
/** a / b (Smith's algorithm, robust against overflow for large |b|). */
export function cDiv(a: Complex, b: Complex): Complex {
  if (Math.abs(b.re) >= Math.abs(b.im)) {
    const q = b.im / b.re, den = b.re + b.im * q;
    return { re: (a.re + a.im * q) / den, im: (a.im - a.re * q) / den };
  }
  const q = b.re / b.im, den = b.re * q + b.im;
  return { re: (a.re * q + a.im) / den, im: (a.im * q - a.re) / den };
}
export function cConj(a: Complex): Complex {
  return { re: a.re, im: -a.im };
}
export function cNeg(a: Complex): Complex {
  return { re: -a.re, im: -a.im };
}
/** |a|². */
export function cAbs2(a: Complex): number {
  return a.re * a.re + a.im * a.im;
}
export function cAbs(a: Complex): number {
  return Math.hypot(a.re, a.im);
}
/** e^{a}. */
export function cExp(a: Complex): Complex {
  const m = Math.exp(a.re);
  return { re: m * Math.cos(a.im), im: m * Math.sin(a.im) };
}
/** cos a = cos x cosh y − i sin x sinh y. */
export function cCos(a: Complex): Complex {
  return { re: Math.cos(a.re) * Math.cosh(a.im), im: -Math.sin(a.re) * Math.sinh(a.im) };
}
/** sin a = sin x cosh y + i cos x sinh y. */
export function cSin(a: Complex): Complex {
  return { re: Math.sin(a.re) * Math.cosh(a.im), im: Math.cos(a.re) * Math.sinh(a.im) };
}

/**
 * Square root on the branch with Im ≥ 0 (and Re ≥ 0 when the result is real). This is the
 * branch of N cosθ = √(N² − n₀² sin²θ₀) for a wave that decays away from the interface (an
 * absorbing medium, or the evanescent wave of total internal reflection): with e^{−iωt},
 * e^{i k₀ N cosθ z} decays for Im(N cosθ) > 0. A negative real argument gives +i√|a|
 * whatever the sign of its zero imaginary part.
 */
export function cSqrtUpper(a: Complex): Complex {
  const r = Math.hypot(a.re, a.im);
  if (r === 0) return ZERO;
  let re = Math.sqrt(Math.max(0, (r + a.re) / 2));
  let im = Math.sqrt(Math.max(0, (r - a.re) / 2));
  if (a.im < 0) re = -re; // (re + i im)² must have the sign of a.im in its imaginary part
  if (im < 0 || (im === 0 && re < 0)) { re = -re; im = -im; }
  return { re, im };
}

/** A refractive index: a real number (dielectric) or n + iκ (absorbing, κ ≥ 0). */
export type ComplexIndex = number | Complex;

/** Converts a ComplexIndex to a Complex. */
export function toComplex(n: ComplexIndex): Complex {
  return typeof n === 'number' ? { re: n, im: 0 } : n;
}

/**
 * Validates a complex refractive index N = n + iκ: n finite in (0, N_MAX], κ finite in
 * [0, N_MAX] (κ < 0 would be a gain medium, not supported). Throws a ParameterError naming
 * `parameter` and the range. Returns it as a Complex.
 */
export function checkComplexIndex(parameter: string, value: unknown): Complex {
  let re: unknown, im: unknown;
  if (typeof value === 'number') { re = value; im = 0; }
  else if (value && typeof value === 'object' && 're' in value && 'im' in value) { re = (value as Complex).re; im = (value as Complex).im; }
  else throw new ParameterError(parameter, `must be a refractive index n or n + iκ with n in (0, ${N_MAX}] and κ in [0, ${N_MAX}], got ${String(value)}`);
  if (typeof re !== 'number' || !Number.isFinite(re) || re <= 0 || re > N_MAX) {
    throw new ParameterError(parameter, `real part n must be a finite number in (0, ${N_MAX}], got ${typeof re === 'number' && Number.isNaN(re) ? 'NaN' : String(re)}`);
  }
  if (typeof im !== 'number' || !Number.isFinite(im) || im < 0 || im > N_MAX) {
    throw new ParameterError(parameter, `extinction coefficient κ (imaginary part) must be a finite number in [0, ${N_MAX}], got ${typeof im === 'number' && Number.isNaN(im) ? 'NaN' : String(im)}`);
  }
  return { re, im };
}

/**
 * Parses a refractive index written as `1.5`, `0.96+6.69i`, `0.96 + 6.69 i`, `2.5-0i` or
 * `6.69i`-free forms like `1e0+2e-1i`; validates it with checkComplexIndex.
 */
export function parseComplexIndex(parameter: string, text: string): Complex {
  if (typeof text !== 'string') throw new ParameterError(parameter, `must be a refractive index such as 1.5 or 0.96+6.69i, got ${String(text)}`);
  const t = text.replace(/\s+/g, '');
  const num = '[+-]?(?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][+-]?\\d+)?';
  const m = new RegExp(`^(${num})(?:([+-])((?:\\d+\\.?\\d*|\\.\\d+)(?:[eE][+-]?\\d+)?)?[ij])?$`).exec(t);
  if (!m) throw new ParameterError(parameter, `must be a refractive index such as 1.5 or 0.96+6.69i (n in (0, ${N_MAX}], κ in [0, ${N_MAX}]), got ${JSON.stringify(text)}`);
  const re = Number(m[1]);
  let im = 0;
  if (m[2] !== undefined) {
    const mag = m[3] === undefined ? 1 : Number(m[3]);
    im = m[2] === '-' ? -mag : mag;
  }
  return checkComplexIndex(parameter, { re, im });
}

/** Text form `n+κi` (or `n` when κ = 0), the inverse of parseComplexIndex. */
export function formatComplexIndex(n: Complex): string {
  return n.im === 0 ? `${n.re}` : `${n.re}${n.im < 0 ? '-' : '+'}${Math.abs(n.im)}i`;
}
