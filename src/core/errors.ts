/**
 * Parameter validation. Every public entry point checks its inputs with these helpers, so a bad
 * value is reported with the parameter's name and its allowed range instead of producing NaN.
 */

/** Thrown for any invalid user-facing parameter; `parameter` names it, the message gives the range. */
export class ParameterError extends Error {
  readonly parameter: string;
  constructor(parameter: string, message: string) {
    super(`${parameter}: ${message}`);
    this.name = 'ParameterError';
    this.parameter = parameter;
  }
}

function describe(value: unknown): string {
  if (typeof value === 'number') return Number.isNaN(value) ? 'NaN' : String(value);
  if (typeof value === 'string') return JSON.stringify(value);
  return String(value);
}

/** A finite number in [min, max] (bounds exclusive where asked). Returns the value. */
export function checkNumber(
  parameter: string,
  value: unknown,
  range: { min?: number; max?: number; minExclusive?: boolean; maxExclusive?: boolean; unit?: string } = {},
): number {
  const unit = range.unit ? ` ${range.unit}` : '';
  const lo = range.min === undefined ? '-∞' : `${range.min}`;
  const hi = range.max === undefined ? '∞' : `${range.max}`;
  const interval = `${range.minExclusive || range.min === undefined ? '(' : '['}${lo}, ${hi}${range.maxExclusive || range.max === undefined ? ')' : ']'}${unit}`;
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new ParameterError(parameter, `must be a finite number in ${interval}, got ${describe(value)}`);
  }
  const belowMin = range.min !== undefined && (range.minExclusive ? value <= range.min : value < range.min);
  const aboveMax = range.max !== undefined && (range.maxExclusive ? value >= range.max : value > range.max);
  if (belowMin || aboveMax) {
    throw new ParameterError(parameter, `must be in ${interval}, got ${describe(value)}`);
  }
  return value;
}

/** An integer in [min, max]. */
export function checkInteger(parameter: string, value: unknown, min: number, max: number): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min || value > max) {
    throw new ParameterError(parameter, `must be an integer in [${min}, ${max}], got ${describe(value)}`);
  }
  return value;
}

/** A boolean option or setter value: true or false. */
export function checkBoolean(parameter: string, value: unknown): boolean {
  if (typeof value !== 'boolean') throw new ParameterError(parameter, `must be true or false, got ${describe(value)}`);
  return value;
}

/** One of a fixed set of strings. */
export function checkChoice<T extends string>(parameter: string, value: unknown, choices: readonly T[]): T {
  if (typeof value !== 'string' || !(choices as readonly string[]).includes(value)) {
    throw new ParameterError(parameter, `must be one of ${choices.join(', ')}, got ${describe(value)}`);
  }
  return value as T;
}

/** A signed angle in degrees strictly inside (-90°, 90°); returns radians. */
export function checkAngleDeg(parameter: string, value: unknown): number {
  return (checkNumber(parameter, value, { min: -90, max: 90, minExclusive: true, maxExclusive: true, unit: '°' }) * Math.PI) / 180;
}
