/**
 * The shader-cost section of `bench` (`bench --only cost`): a static, GPU-independent count of
 * what each material's fragment shader does per pixel. The page (harness/shader-source.ts) hands
 * over the GLSL three.js gives the WebGL driver for each material on the client scene (one
 * directional + two point lights, the RoomEnvironment PMREM, ACES); here it is compiled to
 * SPIR-V with glslang, optimised with `spirv-opt -O` and its instructions counted from
 * `spirv-dis`: texture samples, arithmetic, total; ratios to three.js's plain
 * MeshPhysicalMaterial in the same run.
 *
 * What is changed in the GLSL before glslang, and why (prepareGlslForGlslang):
 *  - `#version 300 es` → `#version 310 es`: glslang emits SPIR-V from ES sources of 310 or later
 *    only; 3.10 keeps 3.00's meaning.
 *  - three.js's helper `average( vec3 )` is renamed: glslang declares a built-in of that name.
 *  - Loops with literal bounds are unrolled, as a GPU compiler would and as three.js already does
 *    for its own light loops (`#pragma unroll_loop_start`): short `for ( int i = a; i < b; i ++ )`
 *    loops without `break` are written out as copies of their body, each in a one-trip
 *    `do { } while ( false )` so a `continue` keeps its meaning (spirv-opt does not unroll a loop
 *    with a `continue`); every other `for` gets `[[unroll]]` (GL_EXT_control_flow_attributes),
 *    which spirv-opt unrolls where the trip count is constant. Loops still in the optimised code
 *    (a trip count known only at run time) are counted once: the `loops` column.
 * Default-block (loose) uniforms become one uniform block (glslang `-R`, relaxed Vulkan rules), so
 * the module passes spirv-opt's validation; a uniform read is then an access chain and a load,
 * counted as memory, not arithmetic.
 *
 * The counts are code size after optimisation, not time: a vector instruction counts once
 * whatever its width, a branch's two sides both count, and no GPU's scheduling, latency or
 * texture cache is modelled.
 *
 * Where Mesa's ir3 and Bifrost compilers are built (scripts/ensure-gpu-compilers.sh), each row
 * also gets an Adreno 630's and a Mali-G52's counts of the same program (bench-cost-gpu.ts):
 * production GPU compilers' instructions, registers, no-op cycles and cycle estimates, from the
 * GLSL ES 3.00 as three.js gives it, with only the constant loops written out
 * (prepareGlslForDriver).
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { HarnessSession } from '../node/browser.js';
import type { ShaderSourceRow } from '../harness/shader-source.js';
import { UsageError } from './errors.js';
import { bifrostFragmentCounts, gpuCompilersDir, hasGpuCompilers, ir3FragmentCounts, type BifrostCounts, type Ir3Counts } from './bench-cost-gpu.js';

/** The command-line tools the section runs (Debian packages glslang-tools and spirv-tools). */
export const SHADER_TOOLS = ['glslangValidator', 'spirv-opt', 'spirv-dis'] as const;

/** Instructions of one optimised shader, by class. */
export interface ShaderCounts {
  /** Texture reads: OpImageSample*, OpImageSparseSample*, OpImageFetch, OpImageGather, OpImageDrefGather, OpImageRead. */
  samples: number;
  /** Arithmetic: the SPIR-V Arithmetic, Bit, Relational and Logical (with OpSelect), Conversion and Derivative classes, and every OpExtInst (GLSL.std.450). */
  arithmetic: number;
  /** Of the arithmetic, the OpExtInst calls (GLSL.std.450: sqrt, pow, exp, mix, clamp, ...). */
  extInst: number;
  /** OpLoad, OpStore, OpAccessChain, OpInBoundsAccessChain, OpVariable, OpCopyMemory. */
  memory: number;
  /** OpCompositeConstruct/Extract/Insert, OpVectorShuffle, OpVector*Dynamic, OpCopyObject, OpTranspose, OpUndef. */
  composite: number;
  /** Branches, OpPhi, OpSwitch, returns, OpKill/OpDemoteToHelperInvocation, OpFunctionCall. */
  control: number;
  /** Loops left after optimisation (OpLoopMerge of a loop that can go round more than once). */
  loops: number;
  /** The samples by the texture (sampler uniform) they read, e.g. { envMap: 2, dfgLUT: 1 }. */
  samplesByTexture: Record<string, number>;
  /** Every instruction in the function bodies but the markers (OpFunction, OpFunctionParameter, OpFunctionEnd, OpLabel, OpLoopMerge, OpSelectionMerge, OpLine, OpNoLine). */
  total: number;
}

const SAMPLE = /^OpImage(Sparse)?(Sample|Fetch|Gather|DrefGather|Read)/;
const ARITHMETIC = new Set([
  // Arithmetic
  'OpSNegate', 'OpFNegate', 'OpIAdd', 'OpFAdd', 'OpISub', 'OpFSub', 'OpIMul', 'OpFMul', 'OpUDiv', 'OpSDiv', 'OpFDiv', 'OpUMod', 'OpSRem', 'OpSMod', 'OpFRem', 'OpFMod',
  'OpVectorTimesScalar', 'OpMatrixTimesScalar', 'OpVectorTimesMatrix', 'OpMatrixTimesVector', 'OpMatrixTimesMatrix', 'OpOuterProduct', 'OpDot',
  'OpIAddCarry', 'OpISubBorrow', 'OpUMulExtended', 'OpSMulExtended',
  // Bit
  'OpShiftRightLogical', 'OpShiftRightArithmetic', 'OpShiftLeftLogical', 'OpBitwiseOr', 'OpBitwiseXor', 'OpBitwiseAnd', 'OpNot',
  'OpBitFieldInsert', 'OpBitFieldSExtract', 'OpBitFieldUExtract', 'OpBitReverse', 'OpBitCount',
  // Relational and Logical
  'OpAny', 'OpAll', 'OpIsNan', 'OpIsInf', 'OpIsFinite', 'OpIsNormal', 'OpSignBitSet', 'OpLessOrGreater', 'OpOrdered', 'OpUnordered',
  'OpLogicalEqual', 'OpLogicalNotEqual', 'OpLogicalOr', 'OpLogicalAnd', 'OpLogicalNot', 'OpSelect',
  'OpIEqual', 'OpINotEqual', 'OpUGreaterThan', 'OpSGreaterThan', 'OpUGreaterThanEqual', 'OpSGreaterThanEqual', 'OpULessThan', 'OpSLessThan', 'OpULessThanEqual', 'OpSLessThanEqual',
  'OpFOrdEqual', 'OpFUnordEqual', 'OpFOrdNotEqual', 'OpFUnordNotEqual', 'OpFOrdLessThan', 'OpFUnordLessThan', 'OpFOrdGreaterThan', 'OpFUnordGreaterThan',
  'OpFOrdLessThanEqual', 'OpFUnordLessThanEqual', 'OpFOrdGreaterThanEqual', 'OpFUnordGreaterThanEqual',
  // Conversion
  'OpConvertFToU', 'OpConvertFToS', 'OpConvertSToF', 'OpConvertUToF', 'OpUConvert', 'OpSConvert', 'OpFConvert', 'OpQuantizeToF16', 'OpBitcast',
  // Derivative
  'OpDPdx', 'OpDPdy', 'OpFwidth', 'OpDPdxFine', 'OpDPdyFine', 'OpFwidthFine', 'OpDPdxCoarse', 'OpDPdyCoarse', 'OpFwidthCoarse',
  'OpExtInst',
]);
const MEMORY = new Set(['OpLoad', 'OpStore', 'OpAccessChain', 'OpInBoundsAccessChain', 'OpVariable', 'OpCopyMemory']);
const COMPOSITE = new Set(['OpCompositeConstruct', 'OpCompositeExtract', 'OpCompositeInsert', 'OpVectorShuffle', 'OpVectorExtractDynamic', 'OpVectorInsertDynamic', 'OpCopyObject', 'OpTranspose', 'OpUndef']);
const CONTROL = new Set(['OpBranch', 'OpBranchConditional', 'OpSwitch', 'OpPhi', 'OpReturn', 'OpReturnValue', 'OpKill', 'OpTerminateInvocation', 'OpDemoteToHelperInvocation', 'OpUnreachable', 'OpFunctionCall']);
const MARKERS = new Set(['OpFunction', 'OpFunctionParameter', 'OpFunctionEnd', 'OpLabel', 'OpLoopMerge', 'OpSelectionMerge', 'OpLine', 'OpNoLine']);

/**
 * Counts the instructions of a `spirv-dis` listing (friendly or raw ids) by class, over the
 * function bodies only (types, constants, decorations and names are not code). A loop whose
 * back edge branches on the constant false (a written-out loop body, see the module comment)
 * goes round once and is not counted in `loops`.
 */
export function countSpirvInstructions(disassembly: string): ShaderCounts {
  const c: ShaderCounts = { samples: 0, arithmetic: 0, extInst: 0, memory: 0, composite: 0, control: 0, loops: 0, samplesByTexture: {}, total: 0 };
  const falseIds = new Set<string>();
  // result id → first operand after the result type, for following a sample back to its sampler variable
  const firstOperand = new Map<string, string>();
  const samplerOf = (id: string): string => {
    for (let k = 0; k < 8; k++) {
      const next = firstOperand.get(id);
      if (next === undefined) break;
      id = next;
    }
    return id.replace(/^%/, '');
  };
  let inFunction = false, loopMerges = 0, oneTrip = 0;
  for (const line of disassembly.split('\n')) {
    const m = /^\s*(?:(%\S+)\s*=\s*)?(Op\w+)(.*)$/.exec(line);
    if (!m) continue;
    const [, id, op, rest] = m;
    const operands = rest.trim().split(/\s+/);
    if (id && (op === 'OpLoad' || op === 'OpSampledImage' || op === 'OpImage' || op === 'OpCopyObject' || op === 'OpAccessChain')) firstOperand.set(id, operands[1]);
    if (op === 'OpConstantFalse' && id) falseIds.add(id);
    if (op === 'OpFunction') inFunction = true;
    if (!inFunction) continue;
    if (op === 'OpFunctionEnd') inFunction = false;
    if (op === 'OpLoopMerge') loopMerges++;
    if (op === 'OpBranchConditional' && falseIds.has(operands[0])) oneTrip++;
    if (MARKERS.has(op)) continue;
    c.total++;
    if (SAMPLE.test(op)) {
      c.samples++;
      const texture = samplerOf(operands[1]);
      c.samplesByTexture[texture] = (c.samplesByTexture[texture] ?? 0) + 1;
    }
    else if (ARITHMETIC.has(op)) { c.arithmetic++; if (op === 'OpExtInst') c.extInst++; }
    else if (MEMORY.has(op)) c.memory++;
    else if (COMPOSITE.has(op)) c.composite++;
    else if (CONTROL.has(op)) c.control++;
  }
  c.loops = loopMerges - oneTrip;
  return c;
}

/** Loops with literal bounds and at most this many trips are written out (three.js's light loops, small sums). */
export const UNROLL_MAX_TRIPS = 16;

/** Index of the brace closing the one opening at `open` (src[open] === '{'), or -1. Comments must be gone. */
function closingBrace(src: string, open: number): number {
  let depth = 0;
  for (let i = open; i < src.length; i++) {
    if (src[i] === '{') depth++;
    else if (src[i] === '}' && --depth === 0) return i;
  }
  return -1;
}

/**
 * Writes out `for ( int i = a; i < b; i ++ ) { body }` loops (also `<=`, `++ i`, `i += 1`) with
 * integer literal bounds, at most UNROLL_MAX_TRIPS trips and no `break` in the body: one copy of
 * the body per trip, `{ const int i = k; do { body } while ( false ); }`, so `continue` ends that
 * trip as it did. Nested loops are written out too. The source must have no comments.
 */
export function unrollConstantLoops(src: string): { source: string; unrolled: number } {
  const head = /\bfor\s*\(\s*int\s+(\w+)\s*=\s*(-?\d+)\s*;\s*(\w+)\s*(<=?)\s*(-?\d+)\s*;\s*(?:(\w+)\s*\+\+|\+\+\s*(\w+)|(\w+)\s*\+=\s*1)\s*\)\s*\{/g;
  let unrolled = 0, from = 0;
  for (;;) {
    head.lastIndex = from;
    const m = head.exec(src);
    if (!m) break;
    const [whole, v, a, v2, cmp, b] = m;
    const step = m[6] ?? m[7] ?? m[8];
    const open = m.index + whole.length - 1;
    const close = closingBrace(src, open);
    const trips = Number(b) - Number(a) + (cmp === '<=' ? 1 : 0);
    const body = close < 0 ? '' : src.slice(open + 1, close);
    if (close < 0 || v2 !== v || step !== v || trips < 0 || trips > UNROLL_MAX_TRIPS || /\bbreak\b/.test(body)) { from = m.index + 3; continue; }
    const copies = Array.from({ length: trips }, (_x, k) => `{ const int ${v} = ${Number(a) + k}; do {${body}} while ( false ); }`).join('\n');
    src = src.slice(0, m.index) + copies + src.slice(close + 1);
    unrolled++;
    from = m.index;
  }
  return { source: src, unrolled };
}

/** Removes // and /* *\/ comments (line breaks kept, so glslang's line numbers still match the page's source). */
function stripComments(src: string): string {
  return src.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, '')).replace(/\/\/[^\n]*/g, '');
}

/**
 * The GLSL three.js hands the driver (WebGL2: `#version 300 es`), changed only as glslang needs
 * and as loops are unrolled (see the module comment). `unroll: false` leaves the loops as they
 * are. Returns the source and a list of what was changed.
 */
export function prepareGlslForGlslang(source: string, options: { unroll?: boolean } = {}): { source: string; adjustments: string[] } {
  const adjustments: string[] = [];
  let s = stripComments(source);
  if (!/^\s*#version\s+300\s+es\b/.test(s)) throw new Error(`prepareGlslForGlslang: expected "#version 300 es" (WebGL2), got ${JSON.stringify(s.split('\n')[0])}`);
  const extension = options.unroll === false ? '' : '\n#extension GL_EXT_control_flow_attributes : enable';
  s = s.replace(/^\s*#version\s+300\s+es\b/, `#version 310 es${extension}`);
  adjustments.push('#version 300 es → 310 es');
  if (/\baverage\s*\(/.test(s)) { s = s.replace(/\baverage\s*\(/g, 'scAverage('); adjustments.push('average( ) renamed'); }
  if (options.unroll !== false) {
    const u = unrollConstantLoops(s);
    s = u.source;
    const rest = (s.match(/\bfor\s*\(/g) ?? []).length;
    s = s.replace(/\bfor\s*\(/g, '[[unroll]] for (');
    adjustments.push(`${u.unrolled} constant loops written out, ${rest} marked [[unroll]]`);
  }
  return { source: s, adjustments };
}

/**
 * The GLSL three.js hands the driver, for a GPU driver's own compiler (bench-cost-gpu.ts):
 * comments removed and the loops of literal trip count written out as for glslang
 * (unrollConstantLoops); `#version 300 es` and everything else kept.
 */
export function prepareGlslForDriver(source: string): string {
  return unrollConstantLoops(stripComments(source)).source;
}

/**
 * Whether glslang and spirv-tools are installed. Missing: a UsageError naming what to install,
 * or with `optional` (plain `bench`, every section) a note on stderr and false.
 */
export function checkShaderTools(optional = false): boolean {
  const missing = SHADER_TOOLS.filter((t) => spawnSync(t, ['--version'], { stdio: 'ignore' }).error);
  if (!missing.length) return true;
  const message = `bench --only cost needs ${missing.join(', ')}: install Debian's glslang-tools and spirv-tools (apt-get install glslang-tools spirv-tools, or bash scripts/ensure-shader-tools.sh)`;
  if (!optional) throw new UsageError(message);
  process.stderr.write(`structural-color: skipping the shader-cost section: ${message}\n`);
  return false;
}

function run(tool: string, args: string[], what: string): void {
  try {
    execFileSync(tool, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    const err = e as { stdout?: Buffer; stderr?: Buffer; message: string };
    const out = `${err.stdout?.toString() ?? ''}${err.stderr?.toString() ?? ''}`.split('\n').filter((l) => l.trim()).slice(0, 8).join('\n');
    throw new Error(`${tool} failed on ${what}: ${out || err.message}`);
  }
}

/**
 * Compiles one GLSL ES 3.00 shader (as three.js gives it to WebGL2) to SPIR-V with glslang,
 * optimises it with `spirv-opt -O` and counts its instructions (countSpirvInstructions).
 * `what` names the shader in error messages.
 */
export function glslInstructionCounts(source: string, stage: 'vert' | 'frag', what: string, options: { unroll?: boolean } = {}): ShaderCounts & { adjustments: string[] } {
  const dir = mkdtempSync(join(tmpdir(), 'sc-shader-cost-'));
  try {
    const prepared = prepareGlslForGlslang(source, options);
    const glsl = join(dir, `shader.${stage}`), spv = join(dir, 'shader.spv'), opt = join(dir, 'shader.opt.spv'), dis = join(dir, 'shader.spvasm');
    writeFileSync(glsl, prepared.source);
    run('glslangValidator', ['-V', '-R', '--auto-map-locations', '--auto-map-bindings', '-S', stage, '-o', spv, glsl], what);
    run('spirv-opt', ['-O', spv, '-o', opt], what);
    run('spirv-dis', [opt, '-o', dis], what);
    return { ...countSpirvInstructions(readFileSync(dis, 'utf8')), adjustments: prepared.adjustments };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Target of a family: films and multilayers ≤ three.js's iridescence in samples and arithmetic; gratings and discs ≤ 1.5 × plain physical in arithmetic. */
export type CostTarget = 'iridescence' | '1.5x-physical' | null;
export function costTarget(family: string): CostTarget {
  if (family === 'film' || family === 'film-mirror-lights' || family === 'multilayer' || family === 'opal') return 'iridescence';
  if (family === 'disc' || family === 'grating') return '1.5x-physical';
  return null;
}

export interface ShaderCostRow {
  row: string;
  family: string;
  material: string;
  /** The fragment shader, loops with constant trip counts unrolled. */
  fragment: ShaderCounts;
  /** The fragment shader with its loops as written (each loop body counted once). */
  fragment_rolled: ShaderCounts;
  vertex: ShaderCounts;
  samples_ratio_to_three_physical: number;
  arithmetic_ratio_to_three_physical: number;
  total_ratio_to_three_physical: number;
  target: CostTarget;
  /** Whether the row meets its target (null: no target). */
  meets_target: boolean | null;
  /** The same program compiled for an Adreno 630 by Mesa's ir3 compiler (null: the compilers are not built). */
  adreno630: Ir3Counts | null;
  /** adreno630.instructions over three.js plain physical's (null: not built). */
  adreno630_instructions_ratio_to_three_physical: number | null;
  /** The same program compiled for a Mali-G52 by Mesa's Bifrost compiler (null: not built). */
  maliG52: BifrostCounts | null;
  /** maliG52.cycles over three.js plain physical's (null: not built). */
  maliG52_cycles_ratio_to_three_physical: number | null;
}

const round3 = (v: number) => Math.round(v * 1000) / 1000;

/** One row's program through Mesa's two compilers (bench-cost-gpu.ts), its loops prepared as a driver gets them. */
function gpuCounts(s: ShaderSourceRow): { adreno: Ir3Counts; mali: BifrostCounts } {
  const vertex = prepareGlslForDriver(s.vertex), fragment = prepareGlslForDriver(s.fragment);
  return { adreno: ir3FragmentCounts(vertex, fragment, s.row), mali: bifrostFragmentCounts(vertex, fragment, s.row) };
}

/**
 * Reads every row's shaders from the page (shaderCostSources; `rows` picks some by name, the
 * baseline and three.js's iridescence always) and counts them. Needs the tools (checkShaderTools).
 * `gpu` (default: whether Mesa's compilers are built, hasGpuCompilers) adds the Adreno 630 and
 * Mali-G52 counts; true without the compilers is a UsageError naming the build script.
 */
export async function benchShaderCost(session: HarnessSession, options: { rows?: string[]; gpu?: boolean } = {}): Promise<ShaderCostRow[]> {
  checkShaderTools();
  const built = hasGpuCompilers();
  const gpu = options.gpu ?? built;
  const how = `Mesa's ir3_compiler and bifrost_compiler, not found in ${gpuCompilersDir()} (build them with the repository's scripts/ensure-gpu-compilers.sh, about 3 min, or set STRUCTURAL_COLOR_GPU_COMPILERS)`;
  if (gpu && !built) throw new UsageError(`the Adreno 630 and Mali-G52 counts need ${how}`);
  if (!gpu && options.gpu === undefined) process.stderr.write(`structural-color: shader cost without the Adreno 630 and Mali-G52 columns: they need ${how}\n`);
  const rows = options.rows ? [...new Set(['three-physical', 'three-iridescence', ...options.rows])] : undefined;
  const sources = await session.page.evaluate((o) => (window as unknown as { structuralColor: { shaderCostSources(o: unknown): ShaderSourceRow[] } }).structuralColor.shaderCostSources(o), { rows });
  if (session.pageErrors.length) throw new Error(session.pageErrors.join('; '));
  const counted = sources.map((s) => ({
    s,
    fragment: glslInstructionCounts(s.fragment, 'frag', `${s.row} (fragment)`),
    fragmentRolled: glslInstructionCounts(s.fragment, 'frag', `${s.row} (fragment)`, { unroll: false }),
    vertex: glslInstructionCounts(s.vertex, 'vert', `${s.row} (vertex)`),
    ...(gpu ? gpuCounts(s) : { adreno: null, mali: null }),
  }));
  const base = counted.find((c) => c.s.row === 'three-physical')?.fragment;
  const irid = counted.find((c) => c.s.row === 'three-iridescence')?.fragment;
  if (!base || !irid) throw new Error('benchShaderCost: the page returned no three-physical or three-iridescence row');
  const baseGpu = counted.find((c) => c.s.row === 'three-physical');
  const strip = ({ adjustments: _a, ...c }: ShaderCounts & { adjustments: string[] }): ShaderCounts => c;
  return counted.map(({ s, fragment, fragmentRolled, vertex, adreno: a, mali }) => {
    const target = costTarget(s.family);
    const meets = target === 'iridescence' ? fragment.samples <= irid.samples && fragment.arithmetic <= irid.arithmetic
      : target === '1.5x-physical' ? fragment.arithmetic <= 1.5 * base.arithmetic : null;
    return {
      row: s.row, family: s.family, material: s.material,
      fragment: strip(fragment), fragment_rolled: strip(fragmentRolled), vertex: strip(vertex),
      samples_ratio_to_three_physical: round3(fragment.samples / base.samples),
      arithmetic_ratio_to_three_physical: round3(fragment.arithmetic / base.arithmetic),
      total_ratio_to_three_physical: round3(fragment.total / base.total),
      target, meets_target: meets,
      adreno630: a,
      adreno630_instructions_ratio_to_three_physical: a && baseGpu?.adreno ? round3(a.instructions / baseGpu.adreno.instructions) : null,
      maliG52: mali,
      maliG52_cycles_ratio_to_three_physical: mali && baseGpu?.mali ? round3(mali.cycles / baseGpu.mali.cycles) : null,
    };
  });
}

const MATERIAL_TEXT: Record<string, string> = { StructuralColorMaterial: 'standalone', StructuralPhysicalMaterial: 'physical', MeshPhysicalMaterial: 'three' };
const TARGET_TEXT: Record<string, string> = { iridescence: '≤ iridescence', '1.5x-physical': '≤ 1.5× phys' };

/** The section's table, as `bench` prints it; the Adreno 630 and Mali-G52 columns when the rows have them. */
export function formatShaderCostTable(rows: ShaderCostRow[]): string {
  const gpu = rows.some((r) => r.adreno630);
  const lines = [
    'shader cost (fragment shader as three.js gives it to WebGL2 on the client scene: 1 directional + 2 point lights, RoomEnvironment, ACES;',
    'glslang → SPIR-V, spirv-opt -O, constant loops unrolled; static instruction counts, not time)',
    `${'row'.padEnd(48)} ${'material'.padEnd(10)} samples  arith   total  loops  samples×  arith×  total×  target           met${gpu ? '   A630 instr  nops  regs  A630×   G52 cycles  thr  G52×' : ''}`,
  ];
  for (const r of rows) {
    const f = r.fragment;
    const mat = MATERIAL_TEXT[r.material] ?? r.material;
    const a = r.adreno630, m = r.maliG52;
    const gpuText = !gpu || !a || !m ? '' : `  ${String(a.instructions).padStart(11)} ${String(a.nops).padStart(5)} ${String(a.fullRegisters).padStart(5)} ${(r.adreno630_instructions_ratio_to_three_physical ?? 0).toFixed(2).padStart(6)}  ${m.cycles.toFixed(1).padStart(11)} ${String(m.threads).padStart(4)} ${(r.maliG52_cycles_ratio_to_three_physical ?? 0).toFixed(2).padStart(5)}`;
    lines.push(`${r.row.padEnd(48)} ${mat.padEnd(10)} ${String(f.samples).padStart(7)} ${String(f.arithmetic).padStart(6)} ${String(f.total).padStart(7)} ${String(f.loops).padStart(6)} ${r.samples_ratio_to_three_physical.toFixed(2).padStart(9)} ${r.arithmetic_ratio_to_three_physical.toFixed(2).padStart(7)} ${r.total_ratio_to_three_physical.toFixed(2).padStart(7)}  ${(r.target ? TARGET_TEXT[r.target] : '').padEnd(15)} ${(r.meets_target === null ? '' : r.meets_target ? 'yes' : 'NO').padEnd(3)}${gpuText}`);
  }
  lines.push('(× = ratio to three.js\'s plain MeshPhysicalMaterial; three.js unrolls its per-light loops itself (#pragma unroll_loop); targets: films, multilayers, opal ≤ three.js iridescence in samples and arith; gratings, discs arith ≤ 1.5× plain physical)');
  if (gpu) lines.push('(Mesa 22.3.6 on the same program: A630 = ir3 for an Adreno 630, per-pixel instructions, no-ops, vec4 registers; G52 = Bifrost for a Mali-G52, estimated cycles, threads; docs/shader-cost.md)');
  return `${lines.join('\n')}\n`;
}
