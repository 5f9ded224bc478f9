/**
 * The benchmark's page side: the soap bubble at each size with four materials interleaved in
 * one page — structural-color (lookup), spectral-reference, three-iridescence
 * (MeshPhysicalMaterial with iridescence) and three-physical (the same without).
 * Every program is compiled first; frames are synchronised by a 1-pixel readPixels (gl.finish()
 * returns at once in Chromium); modes are interleaved round by round; medians are reported.
 */
import * as THREE from 'three';
import { checkInteger } from '../core/index.js';
import { getScene, renderContext } from './harness.js';
import { placeCamera } from './scenes/index.js';
import { createThinFilmMaterial } from './structures.js';
import { thicknessMapData } from './scenes/common.js';

export const BENCH_MODES = ['structural-color', 'spectral-reference', 'three-iridescence', 'three-physical'] as const;
export type BenchMode = (typeof BENCH_MODES)[number];

export interface BenchResult { mode: BenchMode; size: number; median_ms: number; ratio_to_three_physical: number; frames: number }

function median(a: number[]): number {
  const s = [...a].sort((x, y) => x - y);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

export async function runBench(options: { sizes?: number[]; frames?: number; warmup?: number } = {}): Promise<BenchResult[]> {
  const sizes = options.sizes ?? [512, 1024];
  const frames = checkInteger('frames', options.frames ?? 15, 3, 1000);
  const warmup = checkInteger('warmup', options.warmup ?? 2, 0, 100);
  const ctx = renderContext();
  const r = ctx.renderer;
  const s = getScene('soap-bubble');
  s.setParams(s.defaults);
  const ours = s.materials[0];
  const map = thicknessMapData('drainage');
  const spectral = createThinFilmMaterial({ thicknessMap: map, thicknessScale: s.params.thicknessScale, nFilm: s.params.nFilm, waves: s.params.waves, mode: 'spectral', envMap: ctx.envMap, transparent: true, opacity: s.params.opacity, side: THREE.DoubleSide, illuminant: s.params.illuminant, shininess: s.params.shininess, mirrorLights: true, strength: s.params.strength, envIntensity: s.params.envIntensity });
  spectral.depthWrite = false;
  // three.js's thin-film iridescence over the same thickness map and range (0–1400 nm), as a
  // transparent double-sided dielectric like the bubble.
  const thicknessTex = new THREE.DataTexture(new Uint8Array(map.width * map.height * 4).map((_v, i) => Math.round(255 * map.data[i])), map.width, map.height);
  thicknessTex.needsUpdate = true;
  const physical = (iridescence: boolean) => {
    const m = new THREE.MeshPhysicalMaterial({ color: 0xffffff, metalness: 0, roughness: 0.05, transparent: true, opacity: s.params.opacity, side: THREE.DoubleSide, depthWrite: false });
    if (iridescence) {
      m.iridescence = 1; m.iridescenceIOR = 1.33; m.iridescenceThicknessRange = [0, 1400]; m.iridescenceThicknessMap = thicknessTex;
    }
    return m;
  };
  const materials: Record<BenchMode, THREE.Material> = {
    'structural-color': ours, 'spectral-reference': spectral, 'three-iridescence': physical(true), 'three-physical': physical(false),
  };
  const gl = r.getContext();
  const px = new Uint8Array(4);
  const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const results: BenchResult[] = [];
  try {
    for (const size of sizes) {
      checkInteger('size', size, 16, 4096);
      r.setSize(size, size, false);
      s.camera.aspect = 1; s.camera.updateProjectionMatrix();
      placeCamera(s.camera, s.target, s.distance, s.defaultAzimuthDeg, s.defaultElevationDeg);
      for (const m of BENCH_MODES) { s.setMaterialOverride(materials[m]); r.compile(s.scene, s.camera); r.render(s.scene, s.camera); sync(); }
      for (let i = 0; i < warmup; i++) for (const m of BENCH_MODES) { s.setMaterialOverride(materials[m]); r.render(s.scene, s.camera); sync(); }
      const times: Record<string, number[]> = Object.fromEntries(BENCH_MODES.map((m) => [m, []]));
      for (let f = 0; f < frames; f++) {
        // rotate the order each round so no mode always follows the same one
        for (let j = 0; j < BENCH_MODES.length; j++) {
          const m = BENCH_MODES[(j + f) % BENCH_MODES.length];
          s.setMaterialOverride(materials[m]);
          sync();
          const t0 = performance.now();
          r.render(s.scene, s.camera);
          sync();
          times[m].push(performance.now() - t0);
        }
        await new Promise((res) => setTimeout(res, 0));
      }
      const base = median(times['three-physical']);
      for (const m of BENCH_MODES) {
        const med = median(times[m]);
        results.push({ mode: m, size, median_ms: Math.round(med * 1000) / 1000, ratio_to_three_physical: Math.round((med / base) * 1000) / 1000, frames });
      }
    }
  } finally {
    s.setMaterialOverride(null);
    spectral.dispose();
    materials['three-iridescence'].dispose();
    materials['three-physical'].dispose();
    thicknessTex.dispose();
  }
  return results;
}
