/**
 * The living soap film on the GPU (core film-drainage.ts): the thickness h in a float cube map
 * (ping-pong render targets, one draw per face and step, no pole singularity), stepped with a
 * fixed time step from t = 0 so that the state at time T is always the same, and resampled
 * into the sphere's own (u, v) parametrisation as the bubble material's global texture
 * (R = h / LIVING_FILM_MAX_NM). Render-to-texture passes only: no CPU read-back except for
 * tests (readThickness). On a renderer that does not filter float textures
 * (filtersFloatTextures: WebGL2 without OES_texture_float_linear) the cube targets are half
 * float, h stored as the sum of two half floats (R + G, glsl/half-float-split.glsl: filterable,
 * h to about 2⁻²² of it), and the global texture is float with nearest filtering (the materials
 * filter it by hand there).
 */
import * as THREE from 'three';
import {
  checkInteger, checkLivingFilmParams, livingFilmSteps, LIVING_FILM_DROP, LIVING_FILM_MAX_NM,
  type LivingFilmParams,
} from '../core/index.js';
// the simulation's internals, shared with the core's CPU steps (not public)
import { drainageCoefficient, swirlVortices, LIVING_FILM_DT_S, SWIRL_SIGMA } from '../core/flow/film-drainage.js';
import { assembleShader } from './shader-assembly.js';
import { filtersFloatTextures } from './gpu-textures.js';

const VORTICES = 4;

export class LivingFilmSimulation {
  /** The global texture for the bubble material (sphere u, v → h / LIVING_FILM_MAX_NM). */
  readonly globalTexture: THREE.Texture;
  readonly params: Readonly<LivingFilmParams>;
  readonly faceSize: number;
  private readonly targets: [THREE.WebGLCubeRenderTarget, THREE.WebGLCubeRenderTarget];
  private readonly equirect: THREE.WebGLRenderTarget;
  private readonly stepMaterial: THREE.ShaderMaterial;
  private readonly equirectMaterial: THREE.ShaderMaterial;
  private readonly quad: THREE.Mesh;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private current = 0;
  private steps = -1; // no state yet
  private dirty = true;
  /** The cube targets hold h as two half floats (the renderer does not filter float textures). */
  private readonly halfFloat: boolean;

  /** faceSize: cube face texels, 16 … 512 (default 64); equirect: global texture size (default 512 × 256). */
  constructor(private readonly renderer: THREE.WebGLRenderer, params: Partial<LivingFilmParams> = {}, o: { faceSize?: number; equirectWidth?: number; equirectHeight?: number } = {}) {
    this.params = checkLivingFilmParams(params);
    this.faceSize = checkInteger('faceSize', o.faceSize ?? 64, 16, 512);
    this.halfFloat = !filtersFloatTextures(renderer);
    const cubeOptions = { type: this.halfFloat ? THREE.HalfFloatType : THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.LinearFilter, magFilter: THREE.LinearFilter, generateMipmaps: false, depthBuffer: false } as const;
    this.targets = [new THREE.WebGLCubeRenderTarget(this.faceSize, cubeOptions), new THREE.WebGLCubeRenderTarget(this.faceSize, cubeOptions)];
    const w = checkInteger('equirectWidth', o.equirectWidth ?? 512, 16, 4096), h = checkInteger('equirectHeight', o.equirectHeight ?? 256, 8, 4096);
    const globalFilter = this.halfFloat ? THREE.NearestFilter : THREE.LinearFilter;
    this.equirect = new THREE.WebGLRenderTarget(w, h, { type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: globalFilter, magFilter: globalFilter, generateMipmaps: false, depthBuffer: false, wrapS: THREE.RepeatWrapping });
    this.globalTexture = this.equirect.texture;
    const vertexShader = assembleShader('fullscreen.vert.glsl');
    this.stepMaterial = new THREE.ShaderMaterial({
      defines: { LIVING_FILM_VORTICES: VORTICES, ...(this.halfFloat ? { HALF_FLOAT_SPLIT: '' } : {}) },
      uniforms: {
        uPrev: { value: null }, uFace: { value: 0 }, uInit: { value: 1 }, uDt: { value: LIVING_FILM_DT_S },
        uK: { value: drainageCoefficient(this.params) }, uEvap: { value: this.params.evaporationNmPerS }, uBlack: { value: this.params.blackFilmNm },
        uInitial: { value: new THREE.Vector2(this.params.initialTopNm, this.params.initialBottomNm) },
        uDrop: { value: new THREE.Vector3(LIVING_FILM_DROP.thicknessNm, LIVING_FILM_DROP.tauS, LIVING_FILM_DROP.fromY) },
        uVortex: { value: Array.from({ length: VORTICES }, () => new THREE.Vector4()) }, uVortexSigma: { value: SWIRL_SIGMA },
      },
      vertexShader, fragmentShader: assembleShader('living-film-step.frag.glsl'), depthTest: false, depthWrite: false,
    });
    this.equirectMaterial = new THREE.ShaderMaterial({
      defines: this.halfFloat ? { HALF_FLOAT_SPLIT: '' } : {},
      uniforms: { uFilm: { value: null }, uMaxNm: { value: LIVING_FILM_MAX_NM } },
      vertexShader, fragmentShader: assembleShader('living-film-equirect.frag.glsl'), depthTest: false, depthWrite: false,
    });
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.stepMaterial);
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
  }

  /** Forgets the state (after a context loss): the next advanceTo simulates from 0 again. */
  invalidate(): void { this.steps = -1; this.dirty = true; }

  /** Simulated time of the current state, s. */
  get timeS(): number { return Math.max(0, this.steps) * LIVING_FILM_DT_S; }

  /** Steps the film to time T (s, [0, 3600]): from the current state if T is later, else from 0. Returns the steps run. */
  advanceTo(timeS: number): number {
    const target = livingFilmSteps(timeS);
    let run = 0;
    const r = this.renderer;
    const prevTarget = r.getRenderTarget();
    const prevAutoClear = r.autoClear;
    r.autoClear = false;
    try {
      if (this.steps < 0 || target < this.steps) { this.pass(true); this.steps = 0; run++; }
      while (this.steps < target) { this.pass(false); this.steps++; run++; }
      if (run > 0 || this.dirty) { this.resample(); this.dirty = false; }
    } finally {
      r.setRenderTarget(prevTarget);
      r.autoClear = prevAutoClear;
    }
    return run;
  }

  /** One step (or the initial state) into the other cube target. */
  private pass(init: boolean): void {
    const u = this.stepMaterial.uniforms;
    const src = this.targets[this.current], dst = this.targets[1 - this.current];
    u.uPrev.value = src.texture;
    u.uInit.value = init ? 1 : 0;
    // the swirl field at the middle of the step (deterministic in the step index)
    const v = swirlVortices(this.params, (this.steps + 0.5) * LIVING_FILM_DT_S);
    v.forEach((x, k) => (u.uVortex.value as THREE.Vector4[])[k].set(x.center[0], x.center[1], x.center[2], x.strength));
    this.quad.material = this.stepMaterial;
    for (let face = 0; face < 6; face++) {
      u.uFace.value = face;
      this.renderer.setRenderTarget(dst, face);
      this.renderer.render(this.scene, this.camera);
    }
    this.current = 1 - this.current;
  }

  private resample(): void {
    this.equirectMaterial.uniforms.uFilm.value = this.targets[this.current].texture;
    this.quad.material = this.equirectMaterial;
    this.renderer.setRenderTarget(this.equirect);
    this.renderer.render(this.scene, this.camera);
  }

  /** Read-back for tests: h (nm) of every cube texel with its direction. */
  readThickness(): { h: Float32Array; dir: Float32Array } {
    const n = this.faceSize, r = this.renderer;
    const h = new Float32Array(6 * n * n), dir = new Float32Array(6 * n * n * 3);
    const px = this.halfFloat ? new Uint16Array(n * n * 4) : new Float32Array(n * n * 4);
    // h = R (float targets) or R + G (two half floats)
    const value = (x: number) => (this.halfFloat ? THREE.DataUtils.fromHalfFloat(x) : x);
    for (let face = 0; face < 6; face++) {
      r.readRenderTargetPixels(this.targets[this.current], 0, 0, n, n, px, face);
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
        const k = face * n * n + j * n + i;
        h[k] = this.halfFloat ? value(px[4 * (j * n + i)]) + value(px[4 * (j * n + i) + 1]) : px[4 * (j * n + i)];
        const sc = (2 * (i + 0.5)) / n - 1, tc = (2 * (j + 0.5)) / n - 1;
        const d = [[1, -tc, -sc], [-1, -tc, sc], [sc, 1, tc], [sc, -1, -tc], [sc, -tc, 1], [-sc, -tc, -1]][face];
        const l = Math.hypot(d[0], d[1], d[2]);
        dir[3 * k] = d[0] / l; dir[3 * k + 1] = d[1] / l; dir[3 * k + 2] = d[2] / l;
      }
    }
    return { h, dir };
  }

  dispose(): void {
    this.targets[0].dispose(); this.targets[1].dispose(); this.equirect.dispose();
    this.stepMaterial.dispose(); this.equirectMaterial.dispose(); this.quad.geometry.dispose();
  }
}
