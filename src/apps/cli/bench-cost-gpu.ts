/**
 * Production GPU compilers' counts for `bench --only cost`: two of Mesa's drivers' shader
 * compilers, run on the CPU (no GPU needed), built by scripts/ensure-gpu-compilers.sh from Mesa
 * 22.3.6:
 *  - freedreno's ir3 compiler (Mesa's driver for Qualcomm Adreno GPUs) for an Adreno 630
 *    (`ir3_compiler -g 630`): the per-pixel instructions, no-op cycles, samples and registers;
 *  - panfrost's Bifrost compiler (Mesa's driver for Arm Mali GPUs) for a Mali-G52
 *    (`bifrost_compiler --gpu=G52`): its instructions and its normalised cycle estimates per
 *    unit (arithmetic, texture, varying, load/store; the compiler's own heuristic, which its
 *    source says matches Arm Mobile Studio's), threads and register spills.
 *
 * Each is given the GLSL ES 3.00 program three.js hands WebGL2, vertex and fragment shader, with
 * only the loops of literal trip count written out (bench-cost.ts prepareGlslForDriver). Mesa's
 * own GLSL front end and NIR optimise it as the driver would (inlining, constant folding, loop
 * unrolling, uniform-only work hoisted out of the per-pixel code where the GPU can, register
 * allocation, scheduling). Qualcomm's and Arm's own drivers are other compilers; these are two
 * production compilers' figures for two GPUs, static, not the GPUs' timing.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { homedir, tmpdir } from 'node:os';
import { join } from 'node:path';

/** The Mesa release the counts come from (scripts/ensure-gpu-compilers.sh builds it). */
export const MESA_VERSION = '22.3.6';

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

/** Mali-G52 (Bifrost) statistics of one fragment shader, as the compiler prints them (BIFROST_MESA_DEBUG=shaderdb). */
export interface BifrostCounts {
  /** Bifrost instructions (both sides of a branch counted). */
  instructions: number;
  /** The compiler's cycle estimate: the largest of the four below (normalised: 24 arithmetic tuples, 2 texture messages, 16 16-bit varying channels or 1 load/store message per cycle). */
  cycles: number;
  arithmeticCycles: number;
  textureCycles: number;
  varyingCycles: number;
  loadStoreCycles: number;
  /** Threads per execution slot: 2 when the shader fits in 32 work registers, else 1 (half the pixels in flight). */
  threads: number;
  /** Registers spilled to memory and read back (each a load/store message). */
  spills: number;
  fills: number;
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
 * Reads the fragment shader's statistics line `bifrost_compiler` prints with
 * BIFROST_MESA_DEBUG=shaderdb on a Bifrost GPU (see BifrostCounts). Throws when there is none.
 */
export function parseBifrostStats(text: string): BifrostCounts {
  const m = /SHADER-DB: MESA_SHADER_FRAGMENT shader: (\d+) inst, \d+ tuples, \d+ clauses, ([\d.]+) cycles, ([\d.]+) arith, ([\d.]+) texture, ([\d.]+) vary, ([\d.]+) ldst, \d+ quadwords, (\d+) threads,.*?(\d+):(\d+) spills:fills/.exec(text);
  if (!m) throw new Error('parseBifrostStats: no Bifrost fragment-shader statistics line in the compiler output');
  const n = m.slice(1).map(Number);
  return { instructions: n[0], cycles: n[1], arithmeticCycles: n[2], textureCycles: n[3], varyingCycles: n[4], loadStoreCycles: n[5], threads: n[6], spills: n[7], fills: n[8] };
}

/**
 * The folder holding the two compilers: $STRUCTURAL_COLOR_GPU_COMPILERS, else
 * ${XDG_CACHE_HOME:-~/.cache}/structural-color/mesa-22.3.6 (the build script's place).
 */
export function gpuCompilersDir(): string {
  const env = process.env.STRUCTURAL_COLOR_GPU_COMPILERS;
  if (env) return env;
  const cache = process.env.XDG_CACHE_HOME || join(homedir(), '.cache');
  return join(cache, 'structural-color', `mesa-${MESA_VERSION}`);
}

/** Whether both compilers are built (scripts/ensure-gpu-compilers.sh). */
export function hasGpuCompilers(): boolean {
  return ['ir3_compiler', 'bifrost_compiler'].every((t) => existsSync(join(gpuCompilersDir(), t)));
}

/**
 * Runs one compiler on a vertex + fragment program in a fresh folder (bifrost_compiler writes its
 * binaries to the working folder) and returns what it printed, stdout then stderr.
 */
function compileProgram(tool: 'ir3_compiler' | 'bifrost_compiler', args: string[], vertex: string, fragment: string, what: string, env?: NodeJS.ProcessEnv): string {
  const path = join(gpuCompilersDir(), tool);
  if (!existsSync(path)) throw new Error(`${tool}: not found at ${path}: build it with bash scripts/ensure-gpu-compilers.sh (about 3 min)`);
  const dir = mkdtempSync(join(tmpdir(), 'sc-gpu-'));
  try {
    const vert = join(dir, 'shader.vert'), frag = join(dir, 'shader.frag');
    writeFileSync(vert, vertex);
    writeFileSync(frag, fragment);
    const r = spawnSync(path, [...args, vert, frag], { cwd: dir, env: env && { ...process.env, ...env }, encoding: 'utf8', maxBuffer: 256 << 20 });
    const out = `${r.stdout ?? ''}${r.stderr ?? ''}`;
    if (r.error || r.status !== 0) {
      const tail = out.split('\n').filter((l) => l.trim()).slice(-8).join('\n');
      throw new Error(`${tool} failed on ${what}: ${tail || r.error?.message || `exit ${r.status ?? r.signal}`}`);
    }
    return out;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * Compiles a WebGL2 program (GLSL ES 3.00 vertex and fragment shader, loops already prepared)
 * for an Adreno 630 with Mesa's ir3 compiler and counts the fragment shader (countIr3Disassembly).
 * `what` names the program in errors.
 */
export function ir3FragmentCounts(vertex: string, fragment: string, what: string): Ir3Counts {
  return countIr3Disassembly(compileProgram('ir3_compiler', ['-g', '630'], vertex, fragment, what));
}

/**
 * Compiles a WebGL2 program (as ir3FragmentCounts) for a Mali-G52 with Mesa's Bifrost compiler
 * and reads the fragment shader's statistics (parseBifrostStats).
 */
export function bifrostFragmentCounts(vertex: string, fragment: string, what: string): BifrostCounts {
  return parseBifrostStats(compileProgram('bifrost_compiler', ['--gpu=G52', 'compile'], vertex, fragment, what, { BIFROST_MESA_DEBUG: 'shaderdb' }));
}
