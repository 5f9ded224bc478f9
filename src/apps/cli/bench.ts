/**
 * `structural-color bench [--json]`: the soap bubble at 512² and 1024² with every material mode
 * interleaved in one page, then each structure scene against a plain MeshPhysicalMaterial on
 * the same mesh (src/render/bench.ts): median frame times and their ratio to three.js's
 * MeshPhysicalMaterial measured in the same run; then the anti-aliasing error. Run it when
 * nothing else heavy runs: the renderer is software (SwiftShader) and shares the machine's cores.
 */
import type { Command } from 'commander';
import type { SliderBenchResult } from '../harness/slider-bench.js';
import type { FreshMemoryCost, GltfScaleRow } from '../harness/gltf-scale-bench.js';
import type { ScaleBenchRow } from '../harness/scale-bench.js';
import type { WebgpuBenchRow } from '../harness/webgpu-bench.js';
import { checkInteger } from '../../core/index.js';
import { openHarnessForCli } from './render.js';
import { action, parseNumberOption } from './errors.js';
import { benchTextureBuilds, type TextureBuildRow } from './bench-textures.js';
import { benchStartup, type StartupRow } from './bench-startup.js';
import { benchShaderCost, checkShaderTools, formatShaderCostTable, type ShaderCostRow } from './bench-cost.js';
import { ParameterError } from '../../core/index.js';
import type { FurnaceRow, OrdinaryDiscRow } from '../harness/ordinary-disc.js';

/** Sections of `bench`, in the order they run (--only picks some). */
export const BENCH_SECTIONS = ['textures', 'startup', 'client', 'breakdown', 'sliders', 'living', 'bubble', 'structures', 'aliasing', 'gltf', 'scale', 'cost', 'discs', 'webgpu'] as const;
type BenchSection = (typeof BENCH_SECTIONS)[number];
type SliderRow = SliderBenchResult;
interface ClientRow { row: string; family: string; size: number; median_ms: number; ratio_to_three_physical: number; frames: number }
interface BreakdownRow { case: string; variant: string; size: number; median_ms: number; ratio_to_three_physical: number; replaced_lines: number }

/** One step of the living soap film (GPU simulation) against a frame of the soap bubble. */
interface LivingRow { size: number; frame_ms: number; step_ms: number; share_of_frame: number }

interface BenchOptions { json?: boolean; frames?: string; sizes?: string; only?: string }
interface Row { mode: string; size: number; median_ms: number; ratio_to_three_physical: number; frames: number }
interface AliasingRow { case: string; size: number; mean_de_unfiltered: number; mean_de_filtered: number; pixels: number }
interface StructureRow { scene: string; amplitudes: string; size: number; median_ms: number; three_physical_ms: number; ratio_to_three_physical: number; frames: number }

export function registerBench(program: Command): void {
  program
    .command('bench')
    .description('Benchmark the soap bubble (structural-color: paper, exact light, unfiltered, physical, physical with transmission; spectral reference; three.js iridescence / physical), every structure scene vs three.js physical, and the anti-aliasing error vs a 16-spp reference')
    .option('--json', 'print {"results":[{mode,size,median_ms,ratio_to_three_physical}],"structures":[{scene,amplitudes,size,median_ms,three_physical_ms,ratio_to_three_physical}],"aliasing":[{case,size,mean_de_unfiltered,mean_de_filtered,pixels}],"client":[{row,family,size,median_ms,ratio_to_three_physical}],"breakdown":[{case,variant,size,median_ms,ratio_to_three_physical,replaced_lines}],"textures","startup","sliders","living","cost":[{row,family,material,fragment:{samples,arithmetic,total,...},samples_ratio_to_three_physical,arithmetic_ratio_to_three_physical,total_ratio_to_three_physical,target,meets_target,adreno630,maliG52}],"webgpu":[{backend,scene,row,size,median_ms,ratio_to_three_physical_node}]}')
    .option('--frames <n>', 'timed frames per mode and size, 3 … 1000 (default 15)')
    .option('--sizes <list>', 'comma-separated square sizes in px (default 512,1024)')
    .option('--only <sections>', `comma-separated sections to run, of ${BENCH_SECTIONS.join(', ')} (default all)`)
    .action(action(async (opts: BenchOptions) => {
      const frames = checkInteger('--frames', parseNumberOption('--frames', opts.frames) ?? 15, 3, 1000);
      const sizes = (opts.sizes ?? '512,1024').split(',').map((t) => checkInteger('--sizes', parseNumberOption('--sizes', t), 16, 4096));
      const only = (opts.only ?? BENCH_SECTIONS.join(',')).split(',').map((t) => t.trim());
      for (const t of only) if (!(BENCH_SECTIONS as readonly string[]).includes(t)) throw new ParameterError('--only', `must be a comma-separated list of ${BENCH_SECTIONS.join(', ')}, got ${JSON.stringify(t)}`);
      const want = (x: BenchSection) => only.includes(x);
      const textures: TextureBuildRow[] = want('textures') ? benchTextureBuilds(9, 1) : [];
      let rows: Row[] = [];
      let aliasing: AliasingRow[] = [];
      let structures: StructureRow[] = [];
      let client: ClientRow[] = [];
      let breakdown: BreakdownRow[] = [];
      let sliders: SliderRow[] = [];
      let living: LivingRow[] = [];
      let gltf: { asset: { materials: number; distinct_pairs: number; bytes: number }; rows: GltfScaleRow[]; fresh_memory: FreshMemoryCost } | null = null;
      let scale: ScaleBenchRow[] = [];
      let cost: ShaderCostRow[] = [];
      let discs: { discs: OrdinaryDiscRow[]; furnace: FurnaceRow[] } = { discs: [], furnace: [] };
      let webgpu: WebgpuBenchRow[] = [];
      // start-up needs fresh pages of its own: before the shared session
      const startup: StartupRow[] = want('startup') ? await benchStartup('soap-bubble', sizes[0]) : [];
      const costOn = want('cost') && checkShaderTools(opts.only === undefined);
      const browser = only.some((x) => x !== 'textures' && x !== 'startup' && x !== 'webgpu');
      const session = browser ? await openHarnessForCli() : null;
      try {
        if (session && want('client')) client = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runClientBench(o: unknown): Promise<ClientRow[]> } }).structuralColor.runClientBench(o), { sizes, frames });
        if (session && want('breakdown')) breakdown = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runClientBreakdown(o: unknown): Promise<BreakdownRow[]> } }).structuralColor.runClientBreakdown(o), { size: sizes[0], frames });
        if (session && want('sliders')) sliders = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runSliderBench(o: unknown): Promise<SliderRow[]> } }).structuralColor.runSliderBench(o), { size: sizes[0], steps: 12 });
        if (session && want('living')) {
          const l = await session.page.evaluate((o) => (window as unknown as { structuralColor: { livingFilmCost(o: unknown): { frameMs: number; stepMs: number; ratio: number; errors: string[] } } }).structuralColor.livingFilmCost(o), { frames, width: sizes[0], height: sizes[0] });
          if (l.errors.length) throw new Error(l.errors.join('; '));
          living = [{ size: sizes[0], frame_ms: l.frameMs, step_ms: l.stepMs, share_of_frame: l.ratio }];
        }
        if (session && want('bubble')) rows = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runBench(o: unknown): Promise<Row[]> } }).structuralColor.runBench(o), { sizes, frames });
        if (session && want('structures')) structures = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runStructureBench(o: unknown): Promise<StructureRow[]> } }).structuralColor.runStructureBench(o), { sizes, frames });
        // anti-aliasing error against a 16-spp (4×4 supersampled) reference, 96² (see src/render/bench.ts runAliasing)
        if (session && want('aliasing')) aliasing = await session.page.evaluate(() => (window as unknown as { structuralColor: { runAliasing(o: unknown): AliasingRow[] } }).structuralColor.runAliasing({ size: 96 }));
        if (session && want('gltf')) gltf = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runGltfScaleBench(o: unknown): Promise<NonNullable<typeof gltf>> } }).structuralColor.runGltfScaleBench(o), { size: 256, rounds: 3 });
        if (session && want('scale')) scale = await session.page.evaluate((o) => (window as unknown as { structuralColor: { runScaleBench(o: unknown): Promise<ScaleBenchRow[]> } }).structuralColor.runScaleBench(o), { size: 256, frames: Math.min(frames, 7) });
        if (session && costOn) cost = await benchShaderCost(session);
        // physically based gratings: the CD in an ordinary scene and the white furnace (harness ordinary-disc.ts)
        if (session && want('discs')) discs = await session.page.evaluate(() => (window as unknown as { structuralColor: { runOrdinaryDiscs(o: unknown): { discs: OrdinaryDiscRow[]; furnace: FurnaceRow[] } } }).structuralColor.runOrdinaryDiscs({ size: 128 }));
        if (session?.pageErrors.length) throw new Error(session.pageErrors.join('; '));
      } finally {
        await session?.close();
      }
      // WebGPURenderer needs Chromium's WebGPU flags: a browser of its own, after the WebGL sections
      if (want('webgpu')) {
        const gpu = await openHarnessForCli({ webgpu: true });
        try {
          webgpu = await gpu.page.evaluate((o) => (window as unknown as { structuralColor: { runWebgpuBench(o: unknown): Promise<WebgpuBenchRow[]> } }).structuralColor.runWebgpuBench(o), { size: sizes[0], frames });
          if (gpu.pageErrors.length) throw new Error(gpu.pageErrors.join('; '));
        } finally {
          await gpu.close();
        }
      }
      if (opts.json) {
        process.stdout.write(`${JSON.stringify({ textures, startup, sliders, living, client: client.map(({ frames: _f, ...r }) => r), breakdown, results: rows.map(({ mode, size, median_ms, ratio_to_three_physical }) => ({ mode, size, median_ms, ratio_to_three_physical })), structures: structures.map(({ frames: _f, ...r }) => r), aliasing, gltf, scale, cost, discs, webgpu })}\n`);
        return;
      }
      if (textures.length) {
        process.stdout.write('texture builds (Node, one core): texture                          texels      median ms   target ms   × reference\n');
        for (const t of textures) process.stdout.write(`${t.texture.padEnd(64)} ${t.size.padStart(9)} ${t.median_ms.toFixed(2).padStart(12)} ${(t.reference ? 'reference' : t.target_ms === null ? '' : String(t.target_ms)).padStart(11)} ${(t.ratio_to_reference === null ? '' : t.ratio_to_reference.toFixed(3)).padStart(13)}\n`);
        process.stdout.write('(medians of 9 builds, timed after untimed builds of every case and then 5 of the same case; reference builds once)\n\n');
      }
      if (startup.length) {
        process.stdout.write(`start-up (soap bubble, ${sizes[0]}²; each in a fresh page)${' '.repeat(24)}ms\n`);
        for (const t of startup) process.stdout.write(`${t.what.padEnd(64)} ${t.ms.toFixed(1).padStart(9)}\n`);
        process.stdout.write('\n');
      }
      for (const l of living) {
        process.stdout.write(`living soap film (GPU simulation, soap bubble ${l.size}²): one step ${l.step_ms.toFixed(1)} ms against a frame of ${l.frame_ms.toFixed(1)} ms: ${(100 * l.share_of_frame).toFixed(1)} % of the frame (target ≤ 20 %)\n\n`);
      }
      if (client.length) {
        process.stdout.write('client scene (opaque torus knot, 1 directional + 2 point lights, RoomEnvironment, ACES): row   size   median ms   × three-physical\n');
        for (const r of client) process.stdout.write(`${r.row.padEnd(40)} ${String(r.size).padStart(5)} ${r.median_ms.toFixed(2).padStart(11)} ${r.ratio_to_three_physical.toFixed(2).padStart(18)}\n`);
        process.stdout.write(`(${frames} frames per row and size, interleaved; ratio to plain MeshPhysicalMaterial in the same rounds)\n\n`);
      }
      if (breakdown.length) {
        process.stdout.write(`where the time goes (client scene ${sizes[0]}²; each variant takes one kind of work out of the shipped shader): case: variant   × three-physical\n`);
        for (const r of breakdown) process.stdout.write(`${`${r.case}: ${r.variant}`.padEnd(78)} ${r.ratio_to_three_physical.toFixed(2).padStart(6)}\n`);
        process.stdout.write(`(${frames} frames per row, interleaved with plain MeshPhysicalMaterial; a removed fetch returns a placeholder, not the colour)\n\n`);
      }
      if (sliders.length) {
        process.stdout.write(`live sliders (client scene ${sizes[0]}², one step per frame): case   steps   frame median ms   max ms   max × previous   change median / max ms   still frame ms\n`);
        for (const r of sliders) process.stdout.write(`${r.case.padEnd(42)} ${String(r.steps).padStart(5)} ${r.median_ms.toFixed(1).padStart(10)} ${r.max_ms.toFixed(1).padStart(9)} ${r.max_ratio_to_previous.toFixed(2).padStart(9)} ${`${r.change_median_ms.toFixed(1)} / ${r.change_max_ms.toFixed(1)}`.padStart(16)} ${r.still_median_ms.toFixed(1).padStart(10)}\n`);
        process.stdout.write('(a frame = the change (texture rebuild, in place) + its upload and the draw; every step in --json)\n\n');
      }
      if (rows.length) process.stdout.write('soap bubble: mode                   size   median ms   × three-physical\n');
      for (const r of rows) process.stdout.write(`${r.mode.padEnd(36)} ${String(r.size).padStart(5)} ${r.median_ms.toFixed(2).padStart(11)} ${r.ratio_to_three_physical.toFixed(2).padStart(18)}\n`);
      if (rows.length) process.stdout.write(`(${frames} frames per mode and size, interleaved; SwiftShader software WebGL2)\n`);
      if (structures.length) process.stdout.write('\nstructure scenes: scene (amplitudes)    size   median ms   three-physical ms   × three-physical\n');
      for (const r of structures) process.stdout.write(`${`${r.scene} (${r.amplitudes})`.padEnd(36)} ${String(r.size).padStart(5)} ${r.median_ms.toFixed(2).padStart(11)} ${r.three_physical_ms.toFixed(2).padStart(19)} ${r.ratio_to_three_physical.toFixed(2).padStart(18)}\n`);
      if (structures.length) process.stdout.write('(each scene\'s structural material vs a plain MeshPhysicalMaterial on the same mesh, interleaved)\n');
      if (aliasing.length) process.stdout.write('\nanti-aliasing: mean ΔE2000 vs 16-spp reference (4×4 supersampled, box-downsampled)\ncase                 size   unfiltered   filtered   pixels\n');
      for (const a of aliasing) process.stdout.write(`${a.case.padEnd(20)} ${String(a.size).padStart(5)} ${a.mean_de_unfiltered.toFixed(3).padStart(12)} ${a.mean_de_filtered.toFixed(3).padStart(10)} ${String(a.pixels).padStart(8)}\n`);
      if (gltf) {
        const med = (l: string, k: 'parse_ms' | 'first_frame_ms' | 'total_ms') => { const v = gltf!.rows.filter((r) => r.loader === l).map((r) => r[k]).sort((a, b) => a - b); return v[(v.length - 1) >> 1]; };
        process.stdout.write(`\nglTF with many materials (${gltf.asset.materials} KHR_materials_iridescence spheres, ${gltf.asset.distinct_pairs} film/base pairs, GLTFExporter, 256²): loader   parse ms   first frame ms   total ms   programs   textures\n`);
        for (const l of ['three', 'structural-color']) {
          const r = gltf.rows.find((x) => x.loader === l)!;
          process.stdout.write(`${l.padEnd(20)} ${med(l, 'parse_ms').toFixed(0).padStart(9)} ${med(l, 'first_frame_ms').toFixed(0).padStart(16)} ${med(l, 'total_ms').toFixed(0).padStart(10)} ${String(r.programs).padStart(10)} ${String(r.textures).padStart(10)}\n`);
        }
        const ratio = med('structural-color', 'total_ms') / med('three', 'total_ms');
        process.stdout.write(`(medians of ${gltf.rows.length / 2} interleaved loads each; structural-color ÷ three, total: ${ratio.toFixed(2)})\n`);
        const oursRows = gltf.rows.filter((r) => r.loader === 'structural-color');
        const medOf = (v: number[]) => { const x = [...v].sort((a, b) => a - b); return x[(x.length - 1) >> 1]; };
        const tablesMs = medOf(oursRows.map((r) => r.tables_build_ms)), levelsMs = medOf(oursRows.map((r) => r.levels_build_ms));
        const bound = 1.5 * med('three', 'total_ms') + tablesMs + levelsMs;
        const workOf = (l: string, k: 'upload_ms' | 'program_ms') => medOf(gltf!.rows.filter((r) => r.loader === l).map((r) => r[k]));
        process.stdout.write(`of the totals, inside WebGL's texture uploads: structural-color ${workOf('structural-color', 'upload_ms').toFixed(0)} ms, three ${workOf('three', 'upload_ms').toFixed(0)} ms; inside its compile, link and program queries: structural-color ${workOf('structural-color', 'program_ms').toFixed(0)} ms, three ${workOf('three', 'program_ms').toFixed(0)} ms\n`);
        process.stdout.write(`GPU texture memory: structural-color ${(oursRows[0].texture_bytes / 2 ** 20).toFixed(1)} MiB (${oursRows[0].tables} distinct tables), three ${(gltf.rows.find((r) => r.loader === 'three')!.texture_bytes / 2 ** 20).toFixed(1)} MiB; the distinct tables built apart: ${tablesMs.toFixed(0)} ms + their footprint levels ${levelsMs.toFixed(0)} ms; structural-color total ${med('structural-color', 'total_ms').toFixed(0)} ms against 1.5 × three + tables = ${bound.toFixed(0)} ms\n`);
        const f = gltf.fresh_memory;
        process.stdout.write(`fresh memory on this machine, per ${f.mib.toFixed(0)} MiB (one table's levels; medians of 9): writing a new array ${f.write_new_ms.toFixed(1)} ms, the same again ${f.write_again_ms.toFixed(1)} ms; uploading into a new texture ${f.upload_new_ms.toFixed(1)} ms, into the same again ${f.upload_again_ms.toFixed(1)} ms\n`);
      }
      if (scale.length) {
        process.stdout.write('\nscale with the scene (spheres on a grid, 1 directional + 2 point lights, RoomEnvironment, 256²): kind   layout   N   first frame ms   median ms   × three-physical   programs   textures   heap MB\n');
        for (const r of scale) process.stdout.write(`${r.kind.padEnd(26)} ${r.layout.padEnd(10)} ${String(r.count).padStart(5)} ${r.first_frame_ms.toFixed(0).padStart(8)} ${r.median_ms.toFixed(1).padStart(9)} ${r.ratio_to_three_physical.toFixed(2).padStart(7)} ${String(r.programs).padStart(5)} ${String(r.textures).padStart(6)} ${r.heap_mb === null ? '   n/a' : r.heap_mb.toFixed(1).padStart(7)}\n`);
        process.stdout.write('(instanced: one InstancedMesh; meshes: N meshes, one material; materials: N meshes, a clone each; kinds interleaved per layout and N)\n');
      }
      if (webgpu.length) {
        process.stdout.write(`\nWebGPURenderer (node materials; sky environment; half-float target, 1-pixel read-back per frame): backend   scene   row   size   median ms   × three-physical-node\n`);
        for (const r of webgpu) process.stdout.write(`${r.backend.padEnd(13)} ${r.scene.padEnd(7)} ${r.row.padEnd(50)} ${String(r.size).padStart(5)} ${r.median_ms.toFixed(2).padStart(9)} ${r.ratio_to_three_physical_node.toFixed(2).padStart(7)}\n`);
        process.stdout.write(`(${frames} rounds, rows interleaved; ratio to plain MeshPhysicalNodeMaterial on the same scene and backend; WebGPU is SwiftShader's Vulkan, webgpu-webgl the forceWebGL fallback)\n`);
      }
      if (cost.length) process.stdout.write(`${rows.length || structures.length || aliasing.length ? '\n' : ''}${formatShaderCostTable(cost)}`);
      if (discs.discs.length) process.stdout.write('\ndiscs in an ordinary scene (RoomEnvironment, 1 directional 2 + 2 point lights 20, ACES, 128², roughness 0.1):\ndisc (amplitudes)      material   median C*   p99 C*   streak/mirror   CPU reference   η₁/η₀ (550 nm)\n');
      for (const r of discs.discs) process.stdout.write(`${`${r.disc} (${r.amplitudes})`.padEnd(22)} ${r.material.padEnd(9)} ${r.median_chroma.toFixed(2).padStart(10)} ${r.p99_chroma.toFixed(1).padStart(8)} ${r.streak_to_mirror.toFixed(5).padStart(15)} ${(r.amplitudes === 'physical' ? r.predicted.toFixed(5) : '').padStart(15)} ${(r.amplitudes === 'physical' ? r.eta1_over_eta0.toFixed(3) : '').padStart(16)}\n`);
      if (discs.furnace.length) process.stdout.write('\nwhite furnace (uniform white environment of radiance 1, no lights, float, 64², each factory\'s default illuminant; max and mean of the largest of X/Xw, Y/Yw, Z/Zw, and the largest sRGB channel): structure   material   max   mean   max channel\n');
      for (const r of discs.furnace) process.stdout.write(`${r.structure.padEnd(20)} ${r.material.padEnd(9)} ${r.max.toFixed(5).padStart(9)} ${r.mean.toFixed(4).padStart(8)} ${r.max_channel.toFixed(5).padStart(9)}\n`);
    }));
}
