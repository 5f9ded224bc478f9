/**
 * The material's GLSL library: every `.glsl` file in ./glsl (one function, or one block of
 * declarations, per file, each with a header comment), loaded by vite as raw text, and the
 * include mechanism (shader-include.ts) over it.
 */
import { assembleShaderFrom } from './shader-include.js';

const chunks = import.meta.glob('./glsl/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

/** The GLSL sources by file name (e.g. 'micro-opd.glsl'). */
export const GLSL_CHUNKS: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(chunks).map(([path, text]) => [path.replace(/^.*\//, ''), text]),
);

/** A shader with its `#include "…"` lines resolved; throws on an unknown name or a cycle. */
export function assembleShader(name: string, library: Readonly<Record<string, string>> = GLSL_CHUNKS): string {
  return assembleShaderFrom(name, library);
}
