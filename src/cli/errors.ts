/** CLI error reporting: a clear one-line message and a non-zero exit, never a stack trace. */
import { ParameterError } from '../core/errors.js';

/** An error of the user's input that is not a core parameter (a file, a directory). */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

/** Wraps a command action: known errors print `structural-color: error: …` and exit 2. */
export function action<A extends unknown[]>(fn: (...args: A) => Promise<void> | void): (...args: A) => Promise<void> {
  return async (...args: A) => {
    try {
      await fn(...args);
    } catch (err) {
      if (err instanceof ParameterError || err instanceof UsageError) {
        process.stderr.write(`structural-color: error: ${err.message}\n`);
        process.exit(2);
      }
      const message = err instanceof Error ? err.message : String(err);
      process.stderr.write(`structural-color: internal error: ${message}\n`);
      if (process.env.STRUCTURAL_COLOR_DEBUG) process.stderr.write(`${(err as Error)?.stack ?? ''}\n`);
      process.exit(70);
    }
  };
}

/** Parses a CLI number option strictly: the whole text must be a number. */
export function parseNumberOption(parameter: string, text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const v = text.trim() === '' ? NaN : Number(text);
  if (!Number.isFinite(v)) throw new ParameterError(parameter, `must be a finite number, got ${JSON.stringify(text)}`);
  return v;
}
