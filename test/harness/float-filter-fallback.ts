/**
 * Page functions of the float-filtering fallback test (window.structuralColor): a WebGL2
 * renderer without OES_texture_float_linear, where a 32-bit float texture with a linear filter
 * is incomplete and reads as black. hideFloatTextureLinear hides the extension from every WebGL
 * context made after it (call it before the page's renderer exists); clientRowPixels renders
 * client-bench rows (the torus knot, three lights, RoomEnvironment, ACES) at 8 bits, so that
 * the test compares a page with the extension against one without.
 */
import * as THREE from 'three';
import { renderContext } from '../../src/apps/harness/harness.js';
import { CLIENT_BENCH_EXTRA_ROWS, CLIENT_BENCH_ROWS, clientBenchScene } from '../../src/apps/harness/client-bench.js';
import { thicknessMapData } from '../../src/apps/scenes/common.js';
import { createThinFilmMaterial, LivingFilmSimulation, sharedReflectanceFor } from '../../src/three/index.js';

const EXTENSION = 'OES_texture_float_linear';

/** Hides OES_texture_float_linear from getExtension and getSupportedExtensions of every WebGL context; true once hidden. */
export function hideFloatTextureLinear(): boolean {
  for (const C of [WebGL2RenderingContext, WebGLRenderingContext]) {
    const getExtension = C.prototype.getExtension, getSupported = C.prototype.getSupportedExtensions;
    const proto = C.prototype as unknown as { getExtension(name: string): unknown };
    const original = getExtension as unknown as (this: WebGLRenderingContext, name: string) => unknown;
    proto.getExtension = function (this: WebGLRenderingContext, name: string) { return name === EXTENSION ? null : original.call(this, name); };
    C.prototype.getSupportedExtensions = function (this: WebGLRenderingContext) { return (getSupported.call(this) ?? []).filter((n) => n !== EXTENSION); };
  }
  return true;
}

export interface ClientRowPixels {
  /** three.js's view of the extension on the page's renderer. */
  floatLinear: boolean;
  rows: Array<{
    name: string;
    /** RGBA8, bottom row first (readPixels). */
    pixels: number[];
    /** The material's MANUAL_FILTER define is on. */
    manualFilter: boolean;
    /** Float textures among the structure's uniforms that still filter linearly. */
    linearFloatTables: number;
  }>;
  errors: string[];
}

/** Renders each named client-bench row (three frames, the last read back) at size². */
export function clientRowPixels(names: string[], size = 64): ClientRowPixels {
  const ctx = renderContext(), r = ctx.renderer, gl = r.getContext();
  const before = ctx.errors.length;
  const { scene, camera, mesh } = clientBenchScene(ctx);
  const all = [...CLIENT_BENCH_ROWS, ...CLIENT_BENCH_EXTRA_ROWS];
  const map = thicknessMapData('drainage');
  const thicknessTexture = new THREE.DataTexture(new Uint8Array(map.width * map.height * 4).map((_v, i) => Math.round(255 * map.data[i])), map.width, map.height);
  thicknessTexture.needsUpdate = true;
  const old = mesh.material;
  r.setSize(size, size, false);
  const rows: ClientRowPixels['rows'] = [];
  try {
    for (const name of names) {
      const row = all.find((x) => x.name === name);
      if (!row) throw new Error(`no client-bench row ${name}`);
      const made = row.create({ ctx, thicknessMap: map, thicknessTexture });
      mesh.material = made.material;
      for (let f = 0; f < 3; f++) r.render(scene, camera);
      const px = new Uint8Array(size * size * 4);
      gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const m = made.material as THREE.Material & { structure?: { uniforms: Record<string, { value: unknown }> }; uniforms?: Record<string, { value: unknown }> };
      const uniforms = m.structure?.uniforms ?? m.uniforms ?? {};
      let linearFloatTables = 0;
      for (const u of Object.values(uniforms)) {
        const t = u.value as THREE.Texture | null;
        if (t && (t as { isTexture?: boolean }).isTexture && t.type === THREE.FloatType && !t.isRenderTargetTexture && (t.magFilter !== THREE.NearestFilter || t.minFilter !== THREE.NearestFilter)) linearFloatTables++;
      }
      rows.push({ name, pixels: Array.from(px), manualFilter: 'MANUAL_FILTER' in ((m as { defines?: object }).defines ?? {}), linearFloatTables });
      if (made.owned) made.material.dispose();
    }
  } finally {
    mesh.material = old;
    thicknessTexture.dispose();
  }
  return { floatLinear: r.extensions.has(EXTENSION), rows, errors: ctx.errors.slice(before) };
}

/** The living film (LivingFilmSimulation, 32² faces, a 128 × 64 global texture) at time T (s): h of every cube texel (nm) and the global texture's R, rows bottom-up. */
export function livingFilmDump(timeS: number): { h: number[]; global: number[]; halfFloatCube: boolean; errors: string[] } {
  const c = renderContext(), r = c.renderer;
  const before = c.errors.length;
  const sim = new LivingFilmSimulation(r, {}, { faceSize: 32, equirectWidth: 128, equirectHeight: 64 });
  try {
    sim.advanceTo(timeS);
    const { h } = sim.readThickness();
    const target = (sim.globalTexture as THREE.Texture & { renderTarget: THREE.WebGLRenderTarget }).renderTarget;
    const px = new Float32Array(128 * 64 * 4);
    r.readRenderTargetPixels(target, 0, 0, 128, 64, px);
    const global: number[] = [];
    for (let i = 0; i < 128 * 64; i++) global.push(px[4 * i]);
    return { h: Array.from(h), global, halfFloatCube: (sim as unknown as { halfFloat: boolean }).halfFloat, errors: c.errors.slice(before) };
  } finally {
    sim.dispose();
  }
}

/** Makes every WebGL context made after it report MAX_TEXTURE_SIZE = size (a smaller GPU's limit); true once set. */
export function limitMaxTextureSize(size: number): boolean {
  for (const C of [WebGL2RenderingContext, WebGLRenderingContext]) {
    const proto = C.prototype as unknown as { getParameter(p: number): unknown };
    const original = proto.getParameter;
    proto.getParameter = function (this: WebGLRenderingContext, p: number) { return p === 0x0d33 ? size : original.call(this, p); };
  }
  return true;
}

/** The widths of the reflectance textures the named client rows' structures read after one draw (the same scene as clientRowPixels). */
export function clientRowReflectanceWidths(names: string[]): Record<string, number> {
  const ctx = renderContext(), r = ctx.renderer;
  const { scene, camera, mesh } = clientBenchScene(ctx);
  const all = [...CLIENT_BENCH_ROWS, ...CLIENT_BENCH_EXTRA_ROWS];
  const map = thicknessMapData('drainage');
  const old = mesh.material;
  const out: Record<string, number> = {};
  try {
    for (const name of names) {
      const row = all.find((x) => x.name === name);
      if (!row) throw new Error(`no client-bench row ${name}`);
      const made = row.create({ ctx, thicknessMap: map, thicknessTexture: null as unknown as THREE.Texture });
      mesh.material = made.material;
      r.render(scene, camera);
      out[name] = (made.material as THREE.Material & { structure: { reflectanceTexture: { width: number } } }).structure.reflectanceTexture.width;
      if (made.owned) made.material.dispose();
    }
  } finally {
    mesh.material = old;
  }
  return out;
}

/**
 * A paper film whose structure has a reflectance source of its own, 6144 Δ samples wide, drawn
 * twice on the page's renderer: the console errors fitReflectanceToRenderer wrote (caught here,
 * not passed on) and the width the structure still reads.
 */
export function ownTooWideReflectance(): { errors: string[]; width: number } {
  const ctx = renderContext(), r = ctx.renderer;
  const { scene, camera, mesh } = clientBenchScene(ctx);
  const material = createThinFilmMaterial({ amplitudes: 'paper' });
  const own = (illuminant: string) => sharedReflectanceFor(illuminant, 6144);
  material.structure.setReflectanceSource(own);
  const old = mesh.material, consoleError = console.error;
  const errors: string[] = [];
  console.error = (...a: unknown[]) => { errors.push(a.map(String).join(' ')); };
  try {
    mesh.material = material;
    r.render(scene, camera);
    r.render(scene, camera);
  } finally {
    console.error = consoleError;
    mesh.material = old;
  }
  const width = material.structure.reflectanceTexture.width;
  material.dispose();
  return { errors: errors.filter((e) => e.startsWith('structural-color:')), width };
}
