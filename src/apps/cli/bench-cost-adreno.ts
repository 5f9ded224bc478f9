/**
 * A real GPU compiler's counts for `bench --only cost`: Mesa's freedreno ir3 compiler, the shader
 * compiler of Mesa's open driver for Qualcomm Adreno GPUs, run on the CPU (no GPU needed) for an
 * Adreno 630 (`ir3_compiler -g 630`, Mesa 22.3.6 built by scripts/ensure-gpu-compiler.sh).
 *
 * It is given the GLSL ES 3.00 program three.js hands WebGL2, vertex and fragment shader, with
 * only the loops of literal trip count written out (bench-cost.ts prepareGlslForDriver), and
 * returns the fragment shader's Adreno instructions. Mesa's own GLSL front end and NIR optimise it
 * as Mesa's driver would (inlining, constant folding, uniform-only work hoisted into the
 * preamble, register allocation, scheduling). Qualcomm's own driver is a different compiler;
 * these are one production compiler's figures for one GPU, not the GPU's timing.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { homedir, tmpdir } from 'node:os';
import { join } from 'node:path';

/** The Mesa release the counts come from (scripts/ensure-gpu-compiler.sh builds it). */
export const IR3_MESA_VERSION = '22.3.6';
/** The GPU the compiler targets: Adreno 630 (a6xx, Snapdragon 845). */
export const IR3_GPU_ID = 630;

/** Adreno 630 instructions of one fragment shader's per-pixel code (the per-draw preamble apart). */
export interface Ir3Counts {
  /** Instructions a pixel runs, no-ops left out: every instruction after the preamble, `(rptN)` counted N + 1 times, both sides of a branch counted. */
  instructions: number;
  /** No-op cycles the scheduler left in the same code (latency it could not fill): `nop` lines (× their repeat) and `(nopN)` flags. */
  nops: number;
  /** Texture samples in the per-pixel code: `sam*`, `isam`, `gather4*`, and fetches prefetched before the shader starts (`@tex`). */
  samples: number;
  /** Instructions of the preamble (`shps` … its target): work on uniforms only, run once per draw, not per pixel. */
  preamble: number;
  /** Full-precision (32-bit) vec4 registers the shader uses, from the compiler's statistics: more registers, fewer pixels in flight. */
  fullRegisters: number;
  /** Half-precision vec4 registers, from the same statistics. */
  halfRegisters: number;
}

const FLAG = /\(([a-z]+)(\d*)\)/g;
const SAMPLE_OP = /^(i?sam|gather4)/;

/**
 * Counts the disassembly `ir3_compiler` prints for a fragment shader (see Ir3Counts). Throws
 * when the text has no instructions or no statistics line.
 */
export function countIr3Disassembly(text: string): Ir3Counts {
  const c: Ir3Counts = { instructions: 0, nops: 0, samples: 0, preamble: 0, fullRegisters: 0, halfRegisters: 0 };
  let preambleEnd: string | null = null, inPreamble = false, seen = 0;
  for (const raw of text.split('\n')) {
    const line = raw.trim();
    if (!line) continue;
    const stats = /^; FRAG prog \d+\/\d+: \d+ last-baryf, (\d+) half, (\d+) full/.exec(line);
    if (stats) { c.halfRegisters = Number(stats[1]); c.fullRegisters = Number(stats[2]); continue; }
    if (line.startsWith(';')) continue;
    if (line.startsWith('@tex')) { c.samples++; continue; }
    if (line.startsWith('@')) continue;
    const label = /^(l\d+):$/.exec(line);
    if (label) { if (label[1] === preambleEnd) inPreamble = false; continue; }
    const m = /^((?:\([a-z]+\d*\))*)\s*([a-z][\w.]*)(.*)$/.exec(line);
    if (!m) continue;
    const [, flags, op, rest] = m;
    seen++;
    let repeat = 1, nopFlags = 0;
    for (const f of flags.matchAll(FLAG)) {
      if (f[1] === 'rpt') repeat = Number(f[2]) + 1;
      else if (f[1] === 'nop') nopFlags += Number(f[2]);
    }
    if (op === 'shps') {
      const target = /#(l\d+)/.exec(rest);
      if (target) { preambleEnd = target[1]; inPreamble = true; }
    }
    if (inPreamble) { if (op !== 'nop') c.preamble += repeat; continue; }
    if (op === 'nop') { c.nops += repeat; continue; }
    c.nops += nopFlags;
    c.instructions += repeat;
    if (SAMPLE_OP.test(op)) c.samples++;
  }
  if (!seen) throw new Error('countIr3Disassembly: no instructions in the compiler output');
  if (!c.fullRegisters) throw new Error('countIr3Disassembly: no "; FRAG prog" statistics line in the compiler output');
  return c;
}

/**
 * Where the compiler is: $STRUCTURAL_COLOR_IR3_COMPILER, else
 * ${XDG_CACHE_HOME:-~/.cache}/structural-color/mesa-22.3.6-ir3/ir3_compiler (the build script's place).
 */
export function ir3CompilerPath(): string {
  const env = process.env.STRUCTURAL_COLOR_IR3_COMPILER;
  if (env) return env;
  const cache = process.env.XDG_CACHE_HOME || join(homedir(), '.cache');
  return join(cache, 'structural-color', `mesa-${IR3_MESA_VERSION}-ir3`, 'ir3_compiler');
}

/** Whether the compiler is built (scripts/ensure-gpu-compiler.sh). */
export function hasIr3Compiler(): boolean {
  return existsSync(ir3CompilerPath());
}

/**
 * Compiles a WebGL2 program (GLSL ES 3.00 vertex and fragment shader, loops already prepared)
 * for an Adreno 630 with Mesa's ir3 compiler and counts the fragment shader (countIr3Disassembly).
 * `what` names the program in errors.
 */
export function ir3FragmentCounts(vertex: string, fragment: string, what: string): Ir3Counts {
  if (!hasIr3Compiler()) throw new Error(`ir3FragmentCounts: no ir3_compiler at ${ir3CompilerPath()}: build it with bash scripts/ensure-gpu-compiler.sh (about 3 min)`);
  const dir = mkdtempSync(join(tmpdir(), 'sc-ir3-'));
  try {
    const vert = join(dir, 'shader.vert'), frag = join(dir, 'shader.frag');
    writeFileSync(vert, vertex);
    writeFileSync(frag, fragment);
    let out: string;
    try {
      out = execFileSync(ir3CompilerPath(), ['-g', String(IR3_GPU_ID), vert, frag], { encoding: 'utf8', maxBuffer: 256 << 20, stdio: ['ignore', 'pipe', 'pipe'] });
    } catch (e) {
      const err = e as { stdout?: string; stderr?: string; message: string };
      const tail = `${err.stdout ?? ''}${err.stderr ?? ''}`.split('\n').filter((l) => l.trim()).slice(-8).join('\n');
      throw new Error(`ir3_compiler failed on ${what}: ${tail || err.message}`);
    }
    return countIr3Disassembly(out);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
