/**
 * The page API of the headless harness (src/apps/harness/index.html): what `structural-color
 * render`, the browser tests and `bench` call through page.evaluate. It renders the viewer's own
 * scenes (src/render/scenes) with the same render context — there is one renderer.
 */
import * as THREE from 'three';
import {
  checkChoice, checkInteger, checkNumber, material, thicknessMapFromGrey, ParameterError,
} from '../../core/index.js';
import { checkGlError, createRenderContext, type RenderContext } from '../../three/index.js';
import { SCENES, SCENE_NAMES, placeCamera, type SceneName, type SceneParams, type StructuralScene } from '../scenes/index.js';
import { createCompactDiscMaterial, createThinFilmMaterial } from '../../three/index.js';
import type { StructuralColorMaterial } from '../../three/index.js';
import type { ColourMode, ShadingMode, LightPath } from '../../core/index.js';
import { createPhysicalFilmMaterial, createPhysicalFilmTransmissionMaterial, createPhysicalMultilayerMaterial, setPhysicalFilmIndices } from '../../three/index.js';
import type { ComplexIndex, MultilayerStack } from '../../core/index.js';

export type { RenderRequest, RenderResult } from './protocol.js';
import type { RenderRequest, RenderResult } from './protocol.js';

let ctx: RenderContext | null = null;
const scenes = new Map<SceneName, StructuralScene>();

function context(): RenderContext {
  if (!ctx) {
    const canvas = document.createElement('canvas');
    canvas.width = 256; canvas.height = 256;
    document.body.appendChild(canvas);
    ctx = createRenderContext(canvas, { antialias: true, preserveDrawingBuffer: true });
  }
  return ctx;
}

function sceneFor(name: SceneName): StructuralScene {
  checkChoice('scene', name, SCENE_NAMES);
  let s = scenes.get(name);
  if (!s) { s = SCENES[name](context()); scenes.set(name, s); }
  return s;
}

/** Sets up a scene for a request (parameters reset to the scene's defaults first) and sizes the canvas. */
export function prepare(req: RenderRequest): { s: StructuralScene; w: number; h: number } {
  const w = checkInteger('width', req.width ?? 512, 16, 4096);
  const h = checkInteger('height', req.height ?? 512, 16, 4096);
  const s = sceneFor(req.scene);
  const params = { ...s.defaults, ...(req.params ?? {}) } as Partial<SceneParams>; // setParams validates every field
  if (req.thicknessGrey) {
    const g = req.thicknessGrey;
    params.thicknessMap = thicknessMapFromGrey(g.width, g.height, g.data, g.source);
  }
  s.setParams(params);
  const c = context();
  c.renderer.setSize(w, h, false);
  s.camera.aspect = w / h;
  s.camera.updateProjectionMatrix();
  placeCamera(s.camera, s.target, s.distance, req.cameraAzimuthDeg ?? s.defaultAzimuthDeg, req.cameraElevationDeg ?? s.defaultElevationDeg);
  return { s, w, h };
}

/** Renders one frame of a scene to the canvas and returns it as PNG. */
export function render(req: RenderRequest): RenderResult {
  const { s, w, h } = prepare(req);
  const c = context();
  c.renderer.setRenderTarget(null);
  c.renderer.render(s.scene, s.camera);
  checkGlError(c);
  const url = (c.renderer.domElement as HTMLCanvasElement).toDataURL('image/png');
  return { pngBase64: url.slice(url.indexOf(',') + 1), width: w, height: h, errors: [...c.errors] };
}

/** Renders a scene into a float render target (no tone mapping, linear) and returns RGBA floats. */
export function renderFloat(req: RenderRequest & { unclipped?: boolean }): { data: number[]; width: number; height: number; errors: string[] } {
  const { s, w, h } = prepare(req);
  const c = context();
  const rt = new THREE.WebGLRenderTarget(w, h, { type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: true });
  const tm = c.renderer.toneMapping;
  c.renderer.toneMapping = THREE.NoToneMapping;
  c.renderer.setRenderTarget(rt);
  const hidden = (req.hide ?? []).map((n) => s.scene.getObjectByName(n)).filter((o): o is THREE.Object3D => !!o && o.visible);
  for (const o of hidden) o.visible = false;
  c.renderer.render(s.scene, s.camera);
  for (const o of hidden) o.visible = true;
  const out = new Float32Array(w * h * 4);
  c.renderer.readRenderTargetPixels(rt, 0, 0, w, h, out);
  c.renderer.setRenderTarget(null);
  c.renderer.toneMapping = tm;
  rt.dispose();
  checkGlError(c);
  return { data: Array.from(out), width: w, height: h, errors: [...c.errors] };
}

/**
 * The flat test patch that the read-back probes share (here and three-iridescence-readback.ts):
 * a 2 × 2 plane in the scene (N = +z, tangent = +x), an orthographic camera, a 4×4 float render
 * target; tone mapping is off until dispose().
 */
export interface PatchRig<M extends THREE.Material = THREE.Material> {
  readonly scene: THREE.Scene;
  readonly geo: THREE.PlaneGeometry;
  readonly mesh: THREE.Mesh;
  readonly cam: THREE.OrthographicCamera;
  /** Adds one white directional light of intensity 1 to the scene. */
  addLight(): THREE.DirectionalLight;
  /** The material cached under key, made on first use; disposed with the rig. */
  material(key: string, make: () => M): M;
  /** Places the camera 5 units out along the unit direction toward the eye, looking at the patch centre. */
  look(dir: readonly [number, number, number]): void;
  /** Renders the scene into the float target and returns the centre texel's linear RGB. */
  centre(): number[];
  /** Restores the renderer (canvas target, tone mapping) and frees the target, the plane and the cached materials. */
  dispose(): void;
}

/** Sets up the patch on the page's renderer; `tangents`: give the plane a tangent attribute (default true). */
export function createPatchRig<M extends THREE.Material = THREE.Material>(options: { tangents?: boolean } = {}): PatchRig<M> {
  const r = context().renderer;
  const scene = new THREE.Scene();
  const geo = new THREE.PlaneGeometry(2, 2);
  if (options.tangents ?? true) geo.computeTangents();
  const mesh = new THREE.Mesh(geo);
  scene.add(mesh);
  const cam = new THREE.OrthographicCamera(-0.1, 0.1, 0.1, -0.1, 0.1, 20);
  const rt = new THREE.WebGLRenderTarget(4, 4, { type: THREE.FloatType, format: THREE.RGBAFormat });
  const tm = r.toneMapping;
  r.toneMapping = THREE.NoToneMapping;
  const px = new Float32Array(4 * 4 * 4);
  const mats = new Map<string, M>();
  return {
    scene, geo, mesh, cam,
    addLight() {
      const light = new THREE.DirectionalLight(0xffffff, 1);
      scene.add(light);
      return light;
    },
    material(key, make) {
      let m = mats.get(key);
      if (!m) { m = make(); mats.set(key, m); }
      return m;
    },
    look(dir) {
      cam.position.set(5 * dir[0], 5 * dir[1], 5 * dir[2]);
      cam.lookAt(0, 0, 0);
      cam.updateMatrixWorld();
    },
    centre() {
      r.setRenderTarget(rt);
      r.render(scene, cam);
      r.readRenderTargetPixels(rt, 0, 0, 4, 4, px);
      const o = (2 * 4 + 2) * 4;
      return [px[o], px[o + 1], px[o + 2]];
    },
    dispose() {
      r.setRenderTarget(null);
      r.toneMapping = tm;
      rt.dispose();
      geo.dispose();
      for (const m of mats.values()) m.dispose();
    },
  };
}

/** Angle of a patch case in radians, from degrees validated to [0, maxDeg]. */
function patchTheta(deg: number, maxDeg = 89): number {
  return (checkNumber('thetaDeg', deg, { min: 0, max: maxDeg }) * Math.PI) / 180;
}

export interface PatchCase {
  thicknessNm: number;
  /** Angle of incidence = angle of view (specular geometry), degrees in [0, 89]. */
  thetaDeg: number;
  nFilm?: number;
  waves?: number;
  illuminant?: string;
  mode?: ColourMode;
  shading?: ShadingMode;
  spectralSamples?: number;
  mirrorLights?: boolean;
  /** 'paper' (default) or 'exact' light path. */
  lightPath?: LightPath;
  /**
   * Physical amplitudes (Fresnel/Airy, cosθi rows) with this substrate; omitted = the paper's
   * equal waves. filmMaterial / substrateMaterial name catalogue materials (core dispersion.ts;
   * a dispersive film then replaces nFilm).
   */
  physical?: { nSubstrate?: ComplexIndex; filmMaterial?: string; substrateMaterial?: string };
  /** A physical multilayer (transfer-matrix table); thicknessNm is then its thickness scale s, (0, 2]. */
  multilayer?: MultilayerStack;
}

/**
 * The flat test patch: a uniform film (no global map, no environment) lit by one white
 * directional light of intensity 1 at θ, seen by an orthographic camera at the mirror angle;
 * rendered unclipped into a 4×4 float target with no tone mapping. Returns the linear sRGB of
 * the centre texel per case, which the tests compare with the core (CPU) model:
 * texel = R(Δ) · ratio · cosθ.
 */
export function renderPatch(cases: PatchCase[]): { rgb: number[][]; errors: string[] } {
  const c = context();
  const rig = createPatchRig<StructuralColorMaterial>();
  const light = rig.addLight();
  const rgb: number[][] = [];
  try {
    for (const k of cases) {
      const theta = patchTheta(k.thetaDeg);
      const key = `${k.mode ?? 'lookup'}|${k.shading ?? 'per-pixel'}|${k.spectralSamples ?? 81}|${k.nFilm ?? 1.33}|${k.mirrorLights ?? false}|${JSON.stringify(k.physical ?? null)}|${JSON.stringify(k.multilayer ?? null)}`;
      const m = rig.material(key, () => k.multilayer
        ? createPhysicalMultilayerMaterial({ stack: k.multilayer, shading: k.shading, unclipped: true, envMap: null, illuminant: 'E', lightPath: 'paper' })
        : k.physical
        ? createPhysicalFilmMaterial({ nFilm: k.physical.filmMaterial ? material(k.physical.filmMaterial, 'physical.filmMaterial') : k.nFilm ?? 1.33, nSubstrate: k.physical.substrateMaterial ? material(k.physical.substrateMaterial, 'physical.substrateMaterial') : k.physical.nSubstrate ?? 1, thicknessMap: null, thicknessMaxNm: 100, shading: k.shading, mirrorLights: k.mirrorLights, unclipped: true, envMap: null, illuminant: 'E', lightPath: 'paper', opdMaxNm: 5000 })
        : createThinFilmMaterial({ nFilm: k.nFilm ?? 1.33, thicknessMap: null, thicknessScale: 0.05, mode: k.mode, shading: k.shading, spectralSamples: k.spectralSamples, mirrorLights: k.mirrorLights, unclipped: true, envMap: null }));
      m.setScale(0, checkNumber('thicknessNm', k.thicknessNm, { min: 0, max: 100000, minExclusive: true }));
      if (!k.physical && !k.multilayer) m.setWaves(0, k.waves ?? 2);
      m.lightPath = 'paper';
      m.illuminant = k.illuminant ?? 'E';
      m.lightPath = k.lightPath ?? 'paper';
      rig.mesh.material = m;
      light.position.set(-Math.sin(theta), 0, Math.cos(theta));
      rig.look([Math.sin(theta), 0, Math.cos(theta)]);
      rgb.push(rig.centre());
    }
  } finally {
    rig.dispose();
  }
  checkGlError(c);
  return { rgb, errors: [...c.errors] };
}

/**
 * A unit sphere (with tangents) under a directional and a point light, seen from 4 units, drawn
 * into a 64² float target without tone mapping: draw(renderer, material) → RGBA floats.
 */
function litSphere(): { draw(r: THREE.WebGLRenderer, m: THREE.Material): Float32Array; dispose(): void } {
  const scene = new THREE.Scene();
  const geo = new THREE.SphereGeometry(1, 48, 24);
  geo.computeTangents();
  const mesh = new THREE.Mesh(geo);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(1, 2, 3);
  const lamp = new THREE.PointLight(0xffffff, 8, 0, 2);
  lamp.position.set(-2, 1, 2);
  scene.add(mesh, sun, lamp);
  const cam = new THREE.PerspectiveCamera(35, 1, 0.1, 20);
  cam.position.set(0, 0, 4);
  cam.lookAt(0, 0, 0);
  const rt = new THREE.WebGLRenderTarget(64, 64, { type: THREE.FloatType, format: THREE.RGBAFormat });
  return {
    draw(r, m) {
      mesh.material = m;
      const tm = r.toneMapping;
      r.toneMapping = THREE.NoToneMapping;
      r.setRenderTarget(rt);
      r.render(scene, cam);
      const px = new Float32Array(64 * 64 * 4);
      r.readRenderTargetPixels(rt, 0, 0, 64, 64, px);
      r.setRenderTarget(null);
      r.toneMapping = tm;
      return px;
    },
    dispose() { geo.dispose(); rt.dispose(); },
  };
}

/**
 * A physical film (oil 1.5 on water, 600 nm, per-light OPD, the footprint filter on, so the
 * footprint level varies over the sphere) on a sphere under a directional and a point light,
 * rendered 64² into float targets (no tone mapping) by two renderers: the page's own, and a new
 * one whose context reports MAX_3D_TEXTURE_SIZE = max3DSize. Returns whether each material
 * reads its footprint levels as one 3D texture, the largest per-channel difference of the two
 * images, the brightest channel (the image is not black), and the largest difference the
 * footprint filter makes (a third image by the page's renderer with filterOpd off: the levels
 * above 0 are read).
 */
export function renderPhysicalTableLayouts(max3DSize: number): { as3D: boolean[]; maxDiff: number; maxValue: number; filterDiff: number; errors: string[] } {
  checkInteger('max3DSize', max3DSize, 1, 1 << 16);
  const c = context();
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const limited = new THREE.WebGLRenderer({ canvas, antialias: false });
  const gl = limited.getContext() as WebGL2RenderingContext;
  const getParameter = gl.getParameter.bind(gl);
  gl.getParameter = (p: number) => (p === gl.MAX_3D_TEXTURE_SIZE ? max3DSize : getParameter(p));
  const sphere = litSphere();
  const images: Float32Array[] = [], as3D: boolean[] = [], mats: StructuralColorMaterial[] = [];
  try {
    for (const [r, filterOpd] of [[c.renderer, true], [limited, true], [c.renderer, false]] as const) {
      const m = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, thicknessMap: null, thicknessMaxNm: 100, mirrorLights: false, unclipped: true, envMap: null, illuminant: 'E', lightPath: 'paper', opdMaxNm: 5000 });
      m.setScale(0, 600);
      m.filterOpd = filterOpd;
      mats.push(m);
      images.push(sphere.draw(r, m));
      as3D.push(m.defines.PREFILTERED_3D !== undefined && (m.uniforms.uReflectancePrefiltered3D.value as THREE.Data3DTexture | null)?.isData3DTexture === true);
    }
  } finally {
    for (const m of mats) m.dispose();
    sphere.dispose();
    limited.dispose();
  }
  let maxDiff = 0, maxValue = 0, filterDiff = 0;
  for (let i = 0; i < images[0].length; i++) {
    if (i % 4 === 3) continue;
    maxDiff = Math.max(maxDiff, Math.abs(images[0][i] - images[1][i]));
    filterDiff = Math.max(filterDiff, Math.abs(images[0][i] - images[2][i]));
    maxValue = Math.max(maxValue, images[0][i]);
  }
  checkGlError(c);
  return { as3D: as3D.slice(0, 2), maxDiff, maxValue, filterDiff, errors: [...c.errors] };
}

/**
 * A physical film's indices changed in place (setPhysicalFilmIndices, three steps as in a
 * drag) against a new material of the final indices, on a lit sphere (float read-back, 64²,
 * the page's renderer): whether the GPU textures and the shader program stayed the same, the
 * largest difference to the new material's picture, and how much the change moved the picture.
 */
export function renderPhysicalFilmIndexInPlace(): { sameTextures: boolean; newPrograms: number; maxDiff: number; changed: number; maxValue: number; errors: string[] } {
  const c = context();
  const r = c.renderer;
  const sphere = litSphere();
  const draw = (m: THREE.Material) => sphere.draw(r, m);
  const film = (nFilm: number, nSubstrate: number) => createPhysicalFilmMaterial({ nFilm, nSubstrate, thicknessMap: null, thicknessMaxNm: 600, mirrorLights: false, unclipped: true, envMap: null, illuminant: 'D65', opdMaxNm: 5000 });
  const m = film(1.33, 1.5), fresh = film(1.5, 2);
  try {
    const before = draw(m);
    const textures = () => [m.uniforms.uReflectance.value, m.uniforms.uReflectancePrefiltered.value, m.uniforms.uReflectancePrefiltered3D.value, m.uniforms.uOpd0.value];
    const texturesBefore = textures();
    const programs = r.info.programs?.length ?? 0;
    for (const [nFilm, nSubstrate] of [[1.4, 1.5], [1.45, 1.8], [1.5, 2]] as const) {
      setPhysicalFilmIndices([m], { nFilm, nSubstrate });
      draw(m);
    }
    const after = draw(m);
    const newPrograms = (r.info.programs?.length ?? 0) - programs;
    const sameTextures = textures().slice(0, 3).every((t, i) => t === texturesBefore[i]);
    const want = draw(fresh);
    let maxDiff = 0, changed = 0, maxValue = 0;
    for (let i = 0; i < want.length; i++) {
      if (i % 4 === 3) continue;
      maxDiff = Math.max(maxDiff, Math.abs(after[i] - want[i]));
      changed = Math.max(changed, Math.abs(after[i] - before[i]));
      maxValue = Math.max(maxValue, want[i]);
    }
    checkGlError(c);
    return { sameTextures, newPrograms, maxDiff, changed, maxValue, errors: [...c.errors] };
  } finally {
    m.dispose(); fresh.dispose(); sphere.dispose();
  }
}

export interface GratingPatchCase {
  /** Unit directions toward the light and toward the eye, patch frame: N = +z, tangent = +x. */
  lightDir: [number, number, number];
  viewDir: [number, number, number];
  mode?: ColourMode;
  /** Track pitch, nm (default 1600, the CD; 740 DVD, 320 Blu-ray). */
  trackPitchNm?: number;
}

/**
 * The CD's material (two gratings, multiplied, and the sinc² highlight) on the flat patch, for
 * arbitrary light and eye directions; unclipped linear sRGB of the centre texel per case.
 * GPU = R(Δ_track, m_track) ⊙ R(Δ_pit, m_pit) · I(u) · N·L (E light, white, intensity 1).
 */
export function renderGratingPatch(cases: GratingPatchCase[]): { rgb: number[][]; errors: string[]; tangentW: number } {
  const c = context();
  const rig = createPatchRig<StructuralColorMaterial>();
  const tangentW = (rig.geo.attributes.tangent as THREE.BufferAttribute).getW(0);
  const light = rig.addLight();
  const rgb: number[][] = [];
  try {
    for (const k of cases) {
      const mode = k.mode ?? 'lookup';
      rig.mesh.material = rig.material(`${mode}|${k.trackPitchNm ?? 1600}`, () => createCompactDiscMaterial({ mode, unclipped: true, envMap: null, strength: 1, illuminant: 'E', trackPitchNm: k.trackPitchNm ?? 1600 }));
      light.position.set(...k.lightDir);
      rig.cam.up.set(0, 1, 0);
      if (Math.abs(k.viewDir[1]) > 0.99) rig.cam.up.set(0, 0, 1);
      rig.look(k.viewDir);
      rgb.push(rig.centre());
    }
  } finally {
    rig.dispose();
  }
  checkGlError(c);
  return { rgb, errors: [...c.errors], tangentW };
}

export interface TransmissionCase { thicknessNm: number; thetaDeg: number; nFilm?: number; illuminant?: string }

/**
 * A physical film patch's transmission pass over a grey backdrop: the backdrop's linear colour
 * seen through the film divided by the one seen without it, per channel (= the colour of 1 − R
 * relative to white), centre texel, float target.
 */
export function renderTransmissionPatch(cases: TransmissionCase[]): { ratio: number[][]; errors: string[] } {
  const c = context();
  const rig = createPatchRig<StructuralColorMaterial>();
  const film = rig.mesh;
  const back = new THREE.Mesh(new THREE.PlaneGeometry(50, 50), new THREE.MeshBasicMaterial({ color: new THREE.Color(0.5, 0.5, 0.5) }));
  rig.scene.add(back);
  const ratio: number[][] = [];
  try {
    for (const k of cases) {
      const theta = patchTheta(k.thetaDeg);
      const m = rig.material(`${k.nFilm ?? 1.33}`, () => createPhysicalFilmTransmissionMaterial({ nFilm: k.nFilm ?? 1.33, thicknessMap: null, thicknessMaxNm: 100, side: THREE.DoubleSide, opdMaxNm: 5000 }));
      m.setScale(0, checkNumber('thicknessNm', k.thicknessNm, { min: 0, max: 100000, minExclusive: true }));
      m.illuminant = k.illuminant ?? 'D65';
      film.material = m;
      // the backdrop sits behind the patch along the view axis
      rig.look([Math.sin(theta), 0, Math.cos(theta)]);
      back.position.set(-3 * Math.sin(theta), 0, -3 * Math.cos(theta));
      back.lookAt(rig.cam.position);
      film.visible = false;
      const without = rig.centre();
      film.visible = true;
      const withFilm = rig.centre();
      ratio.push(withFilm.map((v, i) => v / without[i]));
    }
  } finally {
    rig.dispose();
    back.geometry.dispose();
    (back.material as THREE.Material).dispose();
  }
  checkGlError(c);
  return { ratio, errors: [...c.errors] };
}

/** Runs a validation probe and reports the ParameterError it throws, if any; cleanup runs either way. */
function probe(run: () => void, cleanup: () => void): { error: string | null; parameter: string | null } {
  try {
    run();
    return { error: null, parameter: null };
  } catch (e) {
    if (e instanceof ParameterError) return { error: e.message, parameter: e.parameter };
    throw e;
  } finally {
    cleanup();
  }
}

/** Validation probe of the physical film material: constructs one with these options and reports the ParameterError, if any. */
export function tryPhysical(options: Record<string, unknown>, after?: { setScale?: number; lightPath?: string; mode?: string }): { error: string | null; parameter: string | null } {
  let m: StructuralColorMaterial | null = null;
  return probe(() => {
    m = createPhysicalFilmMaterial({ thicknessMap: null, envMap: null, ...options });
    if (after?.setScale !== undefined) m.setScale(0, after.setScale);
    if (after?.lightPath !== undefined) m.lightPath = after.lightPath as LightPath;
    if (after?.mode !== undefined) m.mode = after.mode as ColourMode;
  }, () => m?.dispose());
}

/** Validation probe for the tests: applies a parameter set and reports the ParameterError, if any. */
export function tryParams(sceneName: SceneName, params: Record<string, unknown>): { error: string | null; parameter: string | null } {
  const s = sceneFor(sceneName);
  return probe(() => s.setParams(params as Partial<SceneParams>), () => s.setParams(s.defaults));
}

/**
 * Validation probe of the material itself: sets one property (or calls setScale/setWaves) on a
 * fresh thin-film material and reports the ParameterError, if any, and whether the uniforms
 * stayed finite.
 */
export function tryMaterial(property: string, value: unknown): { error: string | null; parameter: string | null } {
  const m = createThinFilmMaterial({ thicknessMap: null, envMap: null });
  return probe(() => {
    if (property === 'setScale') m.setScale(0, value as number);
    else if (property === 'setWaves') m.setWaves(0, value as number);
    else (m as unknown as Record<string, unknown>)[property] = value;
  }, () => m.dispose());
}

/** Loses and restores the WebGL context, then renders: proves the restore path rebuilds textures. */
export async function loseAndRestore(req: RenderRequest): Promise<RenderResult> {
  const c = context();
  const ext = c.renderer.getContext().getExtension('WEBGL_lose_context');
  if (!ext) throw new Error('WEBGL_lose_context unavailable');
  const canvas = c.renderer.domElement;
  const lost = new Promise<void>((res) => canvas.addEventListener('webglcontextlost', () => res(), { once: true }));
  ext.loseContext();
  await lost;
  // restoreContext is only allowed once the lost event has been fully dispatched (its default
  // prevented by three.js): wait a task, not just a microtask
  await new Promise((res) => setTimeout(res, 50));
  const restored = new Promise<void>((res) => canvas.addEventListener('webglcontextrestored', () => setTimeout(res, 0), { once: true }));
  ext.restoreContext();
  await restored;
  return render(req);
}

/** GPU memory the renderer holds (three.js's counters), for the slider-leak test. */
export function memoryInfo(): { textures: number; geometries: number; programs: number } {
  const info = context().renderer.info;
  return { textures: info.memory.textures, geometries: info.memory.geometries, programs: info.programs?.length ?? 0 };
}

export function renderContext(): RenderContext { return context(); }

/**
 * Waits for the GPU: a 1-pixel readPixels (gl.finish() returns at once in Chromium), so a
 * frame's time is taken when it is drawn.
 */
export function frameSync(renderer: THREE.WebGLRenderer): () => void {
  const gl = renderer.getContext();
  const px = new Uint8Array(4);
  return () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
}
export function getScene(name: SceneName): StructuralScene { return sceneFor(name); }
