/**
 * The material's GLSL library: every `.glsl` file in ./glsl (one function, or one block of
 * declarations, per file, each with a header comment), shipped as strings
 * (glsl-chunks.generated.ts, written at build time by scripts/build-glsl.mjs), and the include
 * mechanism (shader-include.ts) over it.
 */
import { assembleShaderFrom } from './shader-include.js';
import { GLSL_CHUNKS } from './glsl-chunks.generated.js';

export { GLSL_CHUNKS };

/** A shader with its `#include "…"` lines resolved; throws on an unknown name or a cycle. */
export function assembleShader(name: string, library: Readonly<Record<string, string>> = GLSL_CHUNKS): string {
  return assembleShaderFrom(name, library);
}
