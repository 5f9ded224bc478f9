/**
 * A glTF scene with many structured materials, built after Khronos's IridescenceDielectricSpheres
 * and IridescenceMetallicSpheres sample assets: 7 film indices × 7 bases (4 dielectric IORs,
 * 3 metals) × 7 thickness ranges = 343 spheres, each with its own KHR_materials_iridescence
 * material, 49 distinct film/base pairs. The asset is made in the page by three.js's own
 * GLTFExporter, then loaded twice on the page's renderer, interleaved: by a plain GLTFLoader
 * (three.js's iridescence) and through StructuralColorGLTFPlugin. Each load is timed from the
 * bytes to the parsed scene and to its first drawn frame (compile + draw + a 1-pixel readPixels),
 * and counts the shader programs and GPU textures it added (renderer.info, read before and
 * after; everything is disposed between loads) and the bytes of GPU texture storage it
 * allocated (the WebGL context's texStorage/texImage calls during the load, mip levels
 * included, by the internal format's texel size), and how much of the load the page spent
 * inside WebGL's texture upload calls and its compile, link and program-query calls. After all the loads, the distinct film tables
 * each of our loads bound are built again from their own descriptors (the core's builders, the
 * same sizes, footprint levels as the renderer makes them), timed apart from the loads: the
 * tables' own build time, which a load of the asset cannot avoid. Each of our loads draws under
 * a light no earlier load used (a blackbody of 6501 K, 6502 K, …; D65 costs the same to build),
 * so that it finds no table of an earlier load in the page's caches: every load is a first load.
 * Last, it times what fresh memory costs on this machine for one level texture's bytes
 * (measureFreshMemory): a table's levels and their GPU texture are both new memory in every load.
 */
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import {
  buildFootprintLevelAtlas, buildFresnelFilmReflectanceTexture, buildPrefilteredReflectanceTexture, checkInteger, fitsFootprintLevelAtlas, firstFilterFootprintNm, prefilterLevelCount, reflectanceChangeFromBare,
  type Complex, type TextureQuantity,
} from '../../core/index.js';
import { StructuralColorGLTFPlugin, structuresUnder } from '../../three/index.js';
import { frameSync, renderContext } from './harness.js';

/** Film indices of the asset's columns (KHR_materials_iridescence iridescenceIor). */
const FILM_IORS = [1.2, 1.33, 1.45, 1.6, 1.8, 2.0, 2.3];
/** Bases: dielectric IORs (KHR_materials_ior), then metals as base colour with metalness 1 (linear sRGB F0). */
const BASES: { ior?: number; metalColor?: [number, number, number] }[] = [
  { ior: 1.33 }, { ior: 1.5 }, { ior: 1.8 }, { ior: 2.2 },
  { metalColor: [0.97, 0.96, 0.91] }, // silver-like
  { metalColor: [1.0, 0.78, 0.34] }, // gold-like
  { metalColor: [0.55, 0.56, 0.55] }, // iron-like
];
/** Thickness maxima of the rows, nm (minimum 100 nm; the glTF default maximum is 400). */
const THICKNESS_MAX_NM = [250, 300, 400, 500, 600, 800, 1000];

export interface GltfScaleAsset { materials: number; distinctPairs: number; bytes: ArrayBuffer }

/** The 343-sphere asset as .glb bytes (three.js's GLTFExporter). */
export async function buildIridescentSpheresGlb(): Promise<GltfScaleAsset> {
  const scene = new THREE.Scene();
  const geometry = new THREE.SphereGeometry(0.4, 32, 16);
  let i = 0;
  for (const [a, nFilm] of FILM_IORS.entries()) {
    for (const [b, base] of BASES.entries()) {
      for (const [c, maxNm] of THICKNESS_MAX_NM.entries()) {
        const material = new THREE.MeshPhysicalMaterial({
          name: `film-${i++}`, roughness: 0.15,
          color: base.metalColor ? new THREE.Color(...base.metalColor) : new THREE.Color(0.02, 0.02, 0.02),
          metalness: base.metalColor ? 1 : 0, ior: base.ior ?? 1.5,
          iridescence: 1, iridescenceIOR: nFilm, iridescenceThicknessMinimum: 100, iridescenceThicknessMaximum: maxNm,
        });
        const mesh = new THREE.Mesh(geometry, material);
        mesh.position.set((a - 3) * 1.0, (b - 3) * 1.0, (c - 3) * 1.0);
        scene.add(mesh);
      }
    }
  }
  const bytes = await new GLTFExporter().parseAsync(scene, { binary: true }) as ArrayBuffer;
  geometry.dispose();
  scene.traverse((o) => { if ((o as THREE.Mesh).isMesh) ((o as THREE.Mesh).material as THREE.Material).dispose(); });
  return { materials: i, distinctPairs: FILM_IORS.length * BASES.length, bytes };
}

export interface GltfScaleRow {
  loader: 'three' | 'structural-color';
  materials: number;
  /** Bytes to parsed scene, ms. */
  parse_ms: number;
  /** Parsed scene to its first frame drawn (compile, draw, 1-pixel read back), ms. */
  first_frame_ms: number;
  total_ms: number;
  programs: number;
  textures: number;
  /** Bytes of GPU texture storage allocated during the load and first frame (texStorage/texImage, every mip level). */
  texture_bytes: number;
  /** Of total_ms, the page's time inside WebGL's texture upload calls (texImage, texSubImage, texStorage), ms. */
  upload_ms: number;
  /** Of total_ms, the page's time inside WebGL's compile, link and program-query calls, ms. */
  program_ms: number;
  /** Distinct reflectance tables the loaded materials bind (0 for three.js's loader). */
  tables: number;
  /** Those tables built again from their descriptors, ms, apart from the load (0 for three.js's loader). */
  tables_build_ms: number;
  /** Their footprint levels built again, ms, apart from the load (0 for three.js's loader). */
  levels_build_ms: number;
  errors: string[];
}

/** Bytes per texel of the WebGL2 sized internal formats a three.js scene allocates (unknown formats: 16, the largest). */
function texelBytes(gl: WebGL2RenderingContext, internalFormat: number): number {
  const sizes: [number, number][] = [
    [gl.RGBA32F, 16], [gl.RGB32F, 12], [gl.RG32F, 8], [gl.R32F, 4], [gl.RGBA16F, 8], [gl.RGB16F, 6], [gl.RG16F, 4], [gl.R16F, 2],
    [gl.RGBA8, 4], [gl.SRGB8_ALPHA8, 4], [gl.RGB8, 3], [gl.RG8, 2], [gl.R8, 1], [gl.RGBA, 4], [gl.RGB, 3],
    [gl.DEPTH24_STENCIL8, 4], [gl.DEPTH_COMPONENT24, 4], [gl.DEPTH_COMPONENT32F, 4], [gl.DEPTH_COMPONENT16, 2],
  ];
  return sizes.find(([f]) => f === internalFormat)?.[1] ?? 16;
}

/** What countTextureWork measured: texture storage bytes, and the page's time inside the upload and program calls. */
interface TextureWork { bytes: number; uploadMs: number; programMs: number }

/**
 * Counts, until the returned stop(), the bytes of GPU texture storage a WebGL2 context allocates
 * (texStorage2D/3D: every level, halving; texImage2D/3D: the level given), and times the calls
 * that move texels (texImage2D/3D, texSubImage2D/3D, texStorage2D/3D) and those that compile,
 * link and query programs (compileShader, linkProgram, get*Parameter, get*InfoLog): the page's
 * side of each call (in Chromium, a program query waits for the compile; an upload copies the
 * texels to the GPU process, which may finish the upload during a later call).
 */
function countTextureWork(gl: WebGL2RenderingContext): () => TextureWork {
  const work: TextureWork = { bytes: 0, uploadMs: 0, programMs: 0 };
  const g = gl as unknown as Record<string, (...a: unknown[]) => unknown>;
  const originals = new Map<string, (...a: unknown[]) => unknown>();
  const wrap = (name: string, key: 'uploadMs' | 'programMs', count?: (a: unknown[]) => number) => {
    const f = g[name];
    originals.set(name, f);
    g[name] = function (...a: unknown[]) {
      if (count) work.bytes += count(a);
      const t0 = performance.now();
      try { return f.apply(gl, a); } finally { work[key] += performance.now() - t0; }
    };
  };
  const faces = (target: number) => (target === gl.TEXTURE_CUBE_MAP ? 6 : 1);
  wrap('texStorage2D', 'uploadMs', ([target, levels, internalFormat, width, height]) => {
    let b = 0;
    for (let l = 0; l < Number(levels); l++) b += faces(Number(target)) * Math.max(1, Number(width) >> l) * Math.max(1, Number(height) >> l) * texelBytes(gl, Number(internalFormat));
    return b;
  });
  wrap('texStorage3D', 'uploadMs', ([target, levels, internalFormat, width, height, depth]) => {
    let b = 0;
    for (let l = 0; l < Number(levels); l++) b += Math.max(1, Number(width) >> l) * Math.max(1, Number(height) >> l) * (target === gl.TEXTURE_3D ? Math.max(1, Number(depth) >> l) : Number(depth)) * texelBytes(gl, Number(internalFormat));
    return b;
  });
  wrap('texImage2D', 'uploadMs', (a) => (a.length >= 8 ? Number(a[3]) * Number(a[4]) * texelBytes(gl, Number(a[2])) : 0));
  wrap('texImage3D', 'uploadMs', (a) => Number(a[3]) * Number(a[4]) * Number(a[5]) * texelBytes(gl, Number(a[2])));
  wrap('texSubImage2D', 'uploadMs');
  wrap('texSubImage3D', 'uploadMs');
  for (const name of ['compileShader', 'linkProgram', 'getProgramParameter', 'getShaderParameter', 'getProgramInfoLog', 'getShaderInfoLog']) wrap(name, 'programMs');
  return () => {
    for (const [name, f] of originals) g[name] = f;
    return work;
  };
}

/** What a film table was built from: its descriptor (indices, Δmax, light, quantity) and size. */
interface TableSpec { meta: { nFilm: number; nOutside: number; nSubstrate: Complex; opdMaxNm: number; illuminant: string; quantity: TextureQuantity }; width: number; height: number }

/**
 * Builds film tables again from their specs, then their footprint levels as the renderer makes
 * a physical table's for the asset's materials (the table's change from its bare base, which
 * three.js's physical shading reads; every row's first width 2 texels, levels to Δmax; the
 * packed atlas where the table fits it, which is what the films' lookups read): the two build
 * times, ms (the levels' including the change).
 */
function rebuildTables(tables: readonly TableSpec[]): { tablesMs: number; levelsMs: number } {
  let tablesMs = 0, levelsMs = 0;
  for (const { meta: m, width, height } of tables) {
    const t0 = performance.now();
    const again = buildFresnelFilmReflectanceTexture({ nFilm: m.nFilm, nOutside: m.nOutside, nSubstrate: m.nSubstrate, opdMaxNm: m.opdMaxNm, illuminant: m.illuminant, quantity: m.quantity, opdSamples: width, cosSamples: height });
    const t1 = performance.now();
    const w1 = firstFilterFootprintNm((again.uAxis.max - again.uAxis.min) / (again.width - 1));
    const levels = prefilterLevelCount(again.uAxis.max, w1);
    // three.js's physical shading reads the levels of the table's change from its bare base
    const change = reflectanceChangeFromBare(again);
    if (fitsFootprintLevelAtlas(change.width, levels)) buildFootprintLevelAtlas(change, w1, levels);
    else buildPrefilteredReflectanceTexture(change, new Array<number>(change.height).fill(w1), levels, 'level-major');
    tablesMs += t1 - t0;
    levelsMs += performance.now() - t1;
  }
  return { tablesMs, levelsMs };
}

/**
 * What fresh memory costs here, for the bytes of one film table's footprint levels (1024 × 640
 * RGBA float, 10 MiB), medians of `rounds`, ms: writing a new Float32Array (as the level build
 * writes its output) against writing the same array again, and uploading into a new texture
 * (texStorage2D, then texSubImage2D, as three.js uploads a DataTexture) against uploading into
 * it again. The differences are the first touch of new pages, in the page's process and in the
 * GPU process.
 */
export interface FreshMemoryCost { mib: number; write_new_ms: number; write_again_ms: number; upload_new_ms: number; upload_again_ms: number }
function measureFreshMemory(gl: WebGL2RenderingContext, rounds: number): FreshMemoryCost {
  const width = 1024, height = 640, floats = width * height * 4;
  const source = new Float32Array(floats);
  for (let i = 0; i < floats; i++) source[i] = (i % 251) / 251;
  const px = new Uint8Array(4);
  const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const times: Record<'writeNew' | 'writeAgain' | 'uploadNew' | 'uploadAgain', number[]> = { writeNew: [], writeAgain: [], uploadNew: [], uploadAgain: [] };
  const previous = gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture | null;
  // every array and texture stays alive until the end, as a load's levels do: freed memory
  // that an allocator hands out again would not be new
  const arrays: Float32Array[] = [], textures: WebGLTexture[] = [];
  for (let r = 0; r < rounds; r++) {
    let t0 = performance.now();
    const a = new Float32Array(floats);
    arrays.push(a);
    a.set(source);
    times.writeNew.push(performance.now() - t0);
    t0 = performance.now();
    a.set(source);
    times.writeAgain.push(performance.now() - t0);
    const tex = gl.createTexture();
    textures.push(tex);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    sync();
    t0 = performance.now();
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, a);
    sync();
    times.uploadNew.push(performance.now() - t0);
    t0 = performance.now();
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, a);
    sync();
    times.uploadAgain.push(performance.now() - t0);
  }
  for (const tex of textures) gl.deleteTexture(tex);
  arrays.length = 0;
  gl.bindTexture(gl.TEXTURE_2D, previous);
  const median = (v: number[]) => [...v].sort((x, y) => x - y)[(v.length - 1) >> 1];
  return { mib: (floats * 4) / 2 ** 20, write_new_ms: median(times.writeNew), write_again_ms: median(times.writeAgain), upload_new_ms: median(times.uploadNew), upload_again_ms: median(times.uploadAgain) };
}

/** Loads of ours so far on the page (each under a light of its own). */
let coldLoads = 0;

/** Loads the asset with one loader, draws its first frame at size², and disposes everything. */
async function loadAndDraw(bytes: ArrayBuffer, loaderName: GltfScaleRow['loader'], size: number): Promise<{ row: GltfScaleRow; tables: TableSpec[] }> {
  const ctx = renderContext();
  const { renderer } = ctx;
  const errors: string[] = [];
  const onError = (e: ErrorEvent) => errors.push(e.message);
  window.addEventListener('error', onError);
  const before = { programs: renderer.info.programs?.length ?? 0, textures: renderer.info.memory.textures };
  const stopCounting = countTextureWork(renderer.getContext() as WebGL2RenderingContext);
  const loader = new GLTFLoader();
  // a light no earlier load on the page used: the load builds its tables cold (the page's table caches key them by light)
  const illuminant = `blackbody:${6500 + ++coldLoads}`;
  if (loaderName === 'structural-color') loader.register((parser) => new StructuralColorGLTFPlugin(parser, { illuminant }));
  const t0 = performance.now();
  const gltf = await loader.parseAsync(bytes.slice(0), '');
  const t1 = performance.now();
  const scene = new THREE.Scene();
  scene.environment = ctx.envMap;
  scene.add(gltf.scene);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(1, 2, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
  camera.position.set(6, 5, 9);
  camera.lookAt(0, 0, 0);
  const target = new THREE.WebGLRenderTarget(size, size);
  renderer.setRenderTarget(target);
  const sync = frameSync(renderer);
  renderer.render(scene, camera);
  sync();
  const t2 = performance.now();
  const work = stopCounting();
  const materials = new Set<THREE.Material>();
  gltf.scene.traverse((o) => { const m = (o as THREE.Mesh).material; if (m) for (const x of Array.isArray(m) ? m : [m]) materials.add(x); });
  const row: GltfScaleRow = {
    loader: loaderName, materials: materials.size, parse_ms: t1 - t0, first_frame_ms: t2 - t1, total_ms: t2 - t0,
    programs: (renderer.info.programs?.length ?? 0) - before.programs, textures: renderer.info.memory.textures - before.textures,
    texture_bytes: work.bytes, upload_ms: work.uploadMs, program_ms: work.programMs, tables: 0, tables_build_ms: 0, levels_build_ms: 0, errors,
  };
  const tables = [...new Set(structuresUnder(gltf.scene).map((s) => s.reflectanceTexture))]
    .map((t) => ({ meta: t.meta as TableSpec['meta'], width: t.width, height: t.height }));
  row.tables = tables.length;
  renderer.setRenderTarget(null);
  target.dispose();
  gltf.scene.traverse((o) => { const m = o as THREE.Mesh; if (m.isMesh) { m.geometry.dispose(); for (const x of Array.isArray(m.material) ? m.material : [m.material]) x.dispose(); } });
  window.removeEventListener('error', onError);
  return { row, tables };
}

let singleAsset: GltfScaleAsset | null = null;
let lastTables: TableSpec[] = [];
/**
 * One load of the 343-sphere asset (built once per page) by one loader, as a row of
 * runGltfScaleBench without the tables' build times: for a caller that measures each load on
 * its own (e.g. the processes' CPU time around it); gltfScaleRebuildTables then times the
 * last load's tables.
 */
export async function gltfScaleLoad(o: { loader: GltfScaleRow['loader']; size?: number }): Promise<GltfScaleRow> {
  const size = checkInteger('size', o.size ?? 256, 16, 2048);
  singleAsset ??= await buildIridescentSpheresGlb();
  const { row, tables } = await loadAndDraw(singleAsset.bytes, o.loader, size);
  lastTables = tables;
  return row;
}
/** The film tables of the last gltfScaleLoad built again (see rebuildTables), ms. */
export function gltfScaleRebuildTables(): { tables_build_ms: number; levels_build_ms: number } {
  const { tablesMs, levelsMs } = rebuildTables(lastTables);
  return { tables_build_ms: tablesMs, levels_build_ms: levelsMs };
}

/**
 * Both loaders on the 343-sphere asset, `rounds` times each, interleaved (three first in odd
 * rounds, ours first in even ones). Returns every round's rows; the CLI reports medians.
 */
export async function runGltfScaleBench(o: { size?: number; rounds?: number } = {}): Promise<{ asset: { materials: number; distinct_pairs: number; bytes: number }; rows: GltfScaleRow[]; fresh_memory: FreshMemoryCost }> {
  const size = checkInteger('size', o.size ?? 256, 16, 2048);
  const rounds = checkInteger('rounds', o.rounds ?? 1, 1, 20);
  const asset = await buildIridescentSpheresGlb();
  const loads: { row: GltfScaleRow; tables: TableSpec[] }[] = [];
  for (let r = 0; r < rounds; r++) {
    const order: GltfScaleRow['loader'][] = r % 2 === 0 ? ['three', 'structural-color'] : ['structural-color', 'three'];
    for (const l of order) loads.push(await loadAndDraw(asset.bytes, l, size));
  }
  // after every load: the rebuilds' garbage is no load's
  for (const { row, tables } of loads) {
    const { tablesMs, levelsMs } = rebuildTables(tables);
    Object.assign(row, { tables_build_ms: tablesMs, levels_build_ms: levelsMs });
  }
  const rows = loads.map((l) => l.row);
  const freshMemory = measureFreshMemory(renderContext().renderer.getContext() as WebGL2RenderingContext, 9);
  return { asset: { materials: asset.materials, distinct_pairs: asset.distinctPairs, bytes: asset.bytes.byteLength }, rows, fresh_memory: freshMemory };
}
