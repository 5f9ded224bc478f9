/**
 * The living soap film on WebGPURenderer (three/webgpu, its WebGPU backend or its WebGL2
 * fallback): the thickness h of core film-drainage.ts in a float cube map (two ping-pong
 * CubeRenderTargets, one draw of a QuadMesh per face and step), stepped with the core's fixed
 * time step from t = 0, so that the state at time T is always the same, and resampled into the
 * sphere's own (u, v) parametrisation as the bubble structure's global texture
 * (R = h / LIVING_FILM_MAX_NM). The same passes, uniforms and physics as LivingFilmSimulation
 * (structural-color/three, WebGLRenderer), ported to TSL (tsl/living-film-step.ts,
 * tsl/living-film-equirect.ts). Render-to-texture passes only: no CPU read-back except for tests
 * (readThickness).
 */
import * as THREE from 'three/webgpu';
import {
  checkInteger, checkLivingFilmParams, livingFilmSteps, ParameterError, LIVING_FILM_DROP, LIVING_FILM_MAX_NM,
  type LivingFilmParams,
} from '../core/index.js';
// the simulation's internals, shared with the core's CPU steps (not public)
import { drainageCoefficient, swirlVortices, LIVING_FILM_DT_S, SWIRL_SIGMA } from '../core/flow/film-drainage.js';
import { tsl } from './tsl/tsl.js';
import { cubeFaceDirection } from './tsl/cube-face-direction.js';
import { livingFilmStep } from './tsl/living-film-step.js';
import { livingFilmEquirect } from './tsl/living-film-equirect.js';
import { halfFloatSplit } from './tsl/half-float-split.js';
import type { TslNode } from './tsl/structure-nodes.js';

const { Fn, cubeTexture, float, normalize, screenUV, uniform, vec2, vec3, vec4 } = tsl;

const VORTICES = 4;

/** What of the node builder the passes read: the backend's conventions. */
interface CoordinateBuilder { isFlipY(): boolean; renderer: { coordinateSystem: number } }

/**
 * The texel (s, t) of the fragment drawn, t = 0 at the target's first texture row (the cube
 * map's own convention): three.js's screenUV is top-down on both backends, which is the first
 * row on WebGPU and the last on WebGL2 (isFlipY).
 */
function texelSt(builder: CoordinateBuilder): TslNode {
  return builder.isFlipY() ? vec2(screenUV.x, screenUV.y.oneMinus()) : screenUV;
}

/**
 * A cube render target's texture read in direction d by the cube map's own face selection:
 * three.js mirrors x of every cube lookup on WebGPU (the convention of its environment maps),
 * and of none of a render target's on WebGL2.
 */
function nativeCubeDirection(builder: CoordinateBuilder, d: TslNode): TslNode {
  return builder.renderer.coordinateSystem === THREE.WebGPUCoordinateSystem ? vec3(d.x.negate(), d.y, d.z) : d;
}

export interface LivingFilmSize {
  /** Cube face texels, 16 … 512 (default 64). */
  faceSize?: number;
  /** The global texture's width, texels, 16 … 4096 (default 512). */
  equirectWidth?: number;
  /** The global texture's height, texels, 8 … 4096 (default 256). */
  equirectHeight?: number;
}

export class LivingFilmNodeSimulation {
  /** The global texture for the bubble structure (sphere u, v → h / LIVING_FILM_MAX_NM): a three/webgpu RenderTarget's texture. */
  readonly globalTexture: THREE.Texture;
  /** The film's parameters, checked and with the defaults filled in (checkLivingFilmParams). */
  readonly params: Readonly<LivingFilmParams>;
  /** Cube face texels, 16 … 512. */
  readonly faceSize: number;
  private readonly targets: [THREE.CubeRenderTarget, THREE.CubeRenderTarget];
  private readonly equirect: THREE.RenderTarget;
  private readonly stepMaterial = new THREE.NodeMaterial();
  private readonly equirectMaterial = new THREE.NodeMaterial();
  private readonly quad = new THREE.QuadMesh(this.stepMaterial);
  /** The previous state's texture (the step reads it) and the current one (the resampling reads it). */
  private readonly prevNode: TslNode;
  private readonly filmNode: TslNode;
  private readonly faceUniform: TslNode = uniform(0);
  private readonly initUniform: TslNode = uniform(1);
  private readonly vortexUniforms: TslNode[] = Array.from({ length: VORTICES }, () => uniform(new THREE.Vector4()));
  private current = 0;
  private steps = -1; // no state yet
  private dirty = true;

  /**
   * renderer: a WebGPURenderer whose init() has resolved; params: the film's
   * (checkLivingFilmParams); o: the sizes (LivingFilmSize). Float targets. On a WebGPU device
   * without float filtering ('float32-filterable' on WebGPU, OES_texture_float_linear on the
   * WebGL2 backend) the cube targets are half float, h stored as the sum of two half floats
   * (R + G, halfFloatSplit: filterable, h to about 2⁻²² of it); the global texture stays float,
   * with nearest filtering (the node materials filter it by hand there).
   */
  constructor(private readonly renderer: THREE.WebGPURenderer, params: Partial<LivingFilmParams> = {}, o: LivingFilmSize = {}) {
    if (!(renderer as Partial<THREE.WebGPURenderer>)?.isWebGPURenderer) throw new ParameterError('renderer', 'must be a three/webgpu WebGPURenderer (LivingFilmSimulation from structural-color/three runs on WebGLRenderer)');
    if (!renderer.initialized) throw new ParameterError('renderer', 'must be initialized first (await renderer.init())');
    this.params = checkLivingFilmParams(params);
    this.faceSize = checkInteger('faceSize', o.faceSize ?? 64, 16, 512);
    const w = checkInteger('equirectWidth', o.equirectWidth ?? 512, 16, 4096), h = checkInteger('equirectHeight', o.equirectHeight ?? 256, 8, 4096);
    // float filtering: WebGPU's 'float32-filterable'; on the WebGL2 backend OES_texture_float_linear
    const backend = renderer.backend as { isWebGPUBackend?: boolean; extensions?: { has(name: string): boolean } };
    const floatFilterable = backend.isWebGPUBackend === true ? renderer.hasFeature('float32-filterable') : backend.extensions?.has('OES_texture_float_linear') === true;
    const halfFloat = !floatFilterable;
    const options = { type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.LinearFilter, magFilter: THREE.LinearFilter, generateMipmaps: false, depthBuffer: false } as const;
    const cubeOptions = { ...options, type: halfFloat ? THREE.HalfFloatType : THREE.FloatType };
    this.targets = [new THREE.CubeRenderTarget(this.faceSize, cubeOptions), new THREE.CubeRenderTarget(this.faceSize, cubeOptions)];
    // read by hand where floats do not filter: nearest (a float texture with a linear filter is incomplete on WebGL2 there)
    const globalFilter = floatFilterable ? THREE.LinearFilter : THREE.NearestFilter;
    this.equirect = new THREE.RenderTarget(w, h, { ...options, minFilter: globalFilter, magFilter: globalFilter, wrapS: THREE.RepeatWrapping });
    this.globalTexture = this.equirect.texture;

    this.prevNode = cubeTexture(this.targets[0].texture);
    this.filmNode = cubeTexture(this.targets[0].texture);
    const k = uniform(drainageCoefficient(this.params)), dt = uniform(LIVING_FILM_DT_S);
    const stepUniforms = {
      init: this.initUniform, dt, k,
      evaporation: uniform(this.params.evaporationNmPerS), black: uniform(this.params.blackFilmNm),
      initial: uniform(new THREE.Vector2(this.params.initialTopNm, this.params.initialBottomNm)),
      drop: uniform(new THREE.Vector3(LIVING_FILM_DROP.thicknessNm, LIVING_FILM_DROP.tauS, LIVING_FILM_DROP.fromY)),
      vortices: this.vortexUniforms, vortexSigma: uniform(SWIRL_SIGMA),
    };
    // h = R + G (G = 0 in float targets)
    const read = (builder: CoordinateBuilder, node: TslNode) => (q: TslNode) => { const t = node.sample(nativeCubeDirection(builder, q)).level(0); return t.r.add(t.g); };
    this.stepMaterial.fragmentNode = Fn((builder: CoordinateBuilder) => {
      const p = normalize(cubeFaceDirection(this.faceUniform, texelSt(builder)));
      const hNm = livingFilmStep(p, read(builder, this.prevNode), stepUniforms);
      return halfFloat ? vec4(halfFloatSplit(hNm), 0, 1) : vec4(hNm, 0, 0, 1);
    })();
    const maxNm = uniform(LIVING_FILM_MAX_NM);
    // screenUV is the sampling uv of a render target's texture on both backends (three.js flips it on WebGL2)
    this.equirectMaterial.fragmentNode = Fn((builder: CoordinateBuilder) => {
      const g = livingFilmEquirect(screenUV, read(builder, this.filmNode), maxNm);
      return vec4(g, g, g, float(1));
    })();
    for (const m of [this.stepMaterial, this.equirectMaterial]) { m.depthTest = false; m.depthWrite = false; m.blending = THREE.NoBlending; }
  }

  /** Forgets the state (after a device loss): the next advanceTo simulates from 0 again. */
  invalidate(): void { this.steps = -1; this.dirty = true; }

  /** Simulated time of the current state, s. */
  get timeS(): number { return Math.max(0, this.steps) * LIVING_FILM_DT_S; }

  /** Steps the film to time T (s, [0, 3600]): from the current state if T is later, else from 0. Returns the steps run. */
  advanceTo(timeS: number): number {
    const target = livingFilmSteps(timeS);
    let run = 0;
    const r = this.renderer;
    const prevTarget = r.getRenderTarget(), prevFace = r.getActiveCubeFace(), prevMip = r.getActiveMipmapLevel();
    const prevAutoClear = r.autoClear;
    r.autoClear = false;
    try {
      if (this.steps < 0 || target < this.steps) { this.pass(true); this.steps = 0; run++; }
      while (this.steps < target) { this.pass(false); this.steps++; run++; }
      if (run > 0 || this.dirty) { this.resample(); this.dirty = false; }
    } finally {
      r.setRenderTarget(prevTarget, prevFace, prevMip);
      r.autoClear = prevAutoClear;
    }
    return run;
  }

  /** One step (or the initial state) into the other cube target. */
  private pass(init: boolean): void {
    const dst = this.targets[1 - this.current];
    this.prevNode.value = this.targets[this.current].texture;
    this.initUniform.value = init ? 1 : 0;
    // the swirl field at the middle of the step (deterministic in the step index)
    swirlVortices(this.params, (this.steps + 0.5) * LIVING_FILM_DT_S)
      .forEach((x, i) => (this.vortexUniforms[i].value as THREE.Vector4).set(x.center[0], x.center[1], x.center[2], x.strength));
    this.quad.material = this.stepMaterial;
    for (let face = 0; face < 6; face++) {
      this.faceUniform.value = face;
      this.renderer.setRenderTarget(dst, face);
      this.quad.render(this.renderer);
    }
    this.current = 1 - this.current;
  }

  private resample(): void {
    this.filmNode.value = this.targets[this.current].texture;
    this.quad.material = this.equirectMaterial;
    this.renderer.setRenderTarget(this.equirect);
    this.quad.render(this.renderer);
  }

  /** Read-back for tests: h (nm) of every cube texel with its direction (LivingFilmSimulation's layout). */
  async readThickness(): Promise<{ h: Float32Array; dir: Float32Array }> {
    const n = this.faceSize;
    const h = new Float32Array(6 * n * n), dir = new Float32Array(6 * n * n * 3);
    for (let face = 0; face < 6; face++) {
      const px = await this.renderer.readRenderTargetPixelsAsync(this.targets[this.current], 0, 0, n, n, 0, face) as ArrayLike<number>;
      const value = (x: number) => px instanceof Uint16Array ? THREE.DataUtils.fromHalfFloat(x) : x;
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
        const k = face * n * n + j * n + i;
        h[k] = value(px[4 * (j * n + i)]) + value(px[4 * (j * n + i) + 1]);
        const sc = (2 * (i + 0.5)) / n - 1, tc = (2 * (j + 0.5)) / n - 1;
        const d = [[1, -tc, -sc], [-1, -tc, sc], [sc, 1, tc], [sc, -1, -tc], [sc, -tc, 1], [-sc, -tc, -1]][face];
        const l = Math.hypot(d[0], d[1], d[2]);
        dir[3 * k] = d[0] / l; dir[3 * k + 1] = d[1] / l; dir[3 * k + 2] = d[2] / l;
      }
    }
    return { h, dir };
  }

  /** Frees the render targets and materials (the global texture with them). */
  dispose(): void {
    this.targets[0].dispose(); this.targets[1].dispose(); this.equirect.dispose();
    this.stepMaterial.dispose(); this.equirectMaterial.dispose();
  }
}
