/**
 * Multilayer, combined and physical-film scenes (issue 4 items 2–3), all on the same generic
 * StructuralColorMaterial: a Morpho wing (chitin/air multilayer × ridge grating, physical:
 * combined.ts's product texture), a jewel beetle (the paper's mode: m equal waves per period), a
 * dielectric mirror (physical: the transfer-matrix table R(s, cosθi)), an oil slick on wet asphalt and anodised titanium (physical films on
 * water / on a metal), and the DVD / Blu-ray discs (cd.ts). Scene parameters used here:
 * illuminant, lightPath, strength, envIntensity, shininess, shading, waves (periods, paper
 * multilayers), thicknessScale (period or film thickness multiplier).
 */
import * as THREE from 'three';
import type { RenderContext } from '../environment.js';
import {
  buildCombinedTexture, buildGratingOpdTables, buildThinFilmOpdTables, equalWavePeriod, parseIlluminant, type MultilayerStack, type TextureData,
} from '../../core/index.js';
import { StructuralColorMaterial } from '../structural-color-material.js';
import { createPhysicalFilmMaterial, createPhysicalMultilayerMaterial, physicalThicknessMap } from '../physical-structures.js';
import { checkParams, DEFAULT_PARAMS, disposeObject, thicknessMapData, type SceneName, type SceneParams, type StructuralScene } from './common.js';

/** Morpho lamellae (issue 4's example; after Vukusic et al. 1999, Kinoshita 2008): chitin 1.56 × 80 nm / air × 120 nm, 10 periods. */
export const MORPHO_STACK: MultilayerStack = { nOutside: 1, layers: [{ n: 1.56, thicknessNm: 80 }, { n: 1.0, thicknessNm: 120 }], repeat: 10, nSubstrate: 1.56 };
/** Ridge spacing of the Morpho scale's grating, nm (our choice within the reported 0.6–1.4 µm) and the ridges a coherent spot covers. */
export const MORPHO_RIDGE_PITCH_NM = 1200;
export const MORPHO_RIDGE_WAVES = 4;
/**
 * Jewel beetle (Chrysochroa-like green elytra; literature-like values after Stavenga et al.
 * 2011, J. Exp. Biol. 214: chitin n ≈ 1.55 and melanised chitin n ≈ 1.68, period ≈ 170 nm,
 * about 10–20 periods): chitin 1.55 × 90 nm / melanoprotein 1.68 × 78 nm, 12 periods.
 */
export const JEWEL_BEETLE_LAYERS = [{ n: 1.55, thicknessNm: 90 }, { n: 1.68, thicknessNm: 78 }] as const;
export const JEWEL_BEETLE_PERIODS = 12;
/** Quarter-wave Bragg mirror for λ0 = 550 nm: TiO2 2.35 / SiO2 1.46, d = λ0 / 4n, 8 periods. */
export const BRAGG_LAMBDA0_NM = 550;
export const BRAGG_LAYERS = [{ n: 2.35, thicknessNm: 550 / (4 * 2.35) }, { n: 1.46, thicknessNm: 550 / (4 * 1.46) }] as const;
export const BRAGG_PERIODS = 8;
/** The mirror as a stack: TiO2/SiO2 quarter-wave pairs on glass (n 1.52), in air. */
export const BRAGG_STACK: MultilayerStack = { nOutside: 1, layers: BRAGG_LAYERS, repeat: BRAGG_PERIODS, nSubstrate: 1.52 };
/** Titanium at 550 nm (Johnson & Christy 1974): n ≈ 2.16 + 2.92i; anodic TiO2 n ≈ 2.4 (our values, constant over λ). */
export const TITANIUM_INDEX = { re: 2.16, im: 2.92 };
export const ANODIC_TIO2_INDEX = 2.4;

let morphoTexture: TextureData | null = null;
/** The Morpho wing's combined table R(Δg, cosθe) under E (~1 s, once per page). */
function morphoData(): TextureData {
  if (!morphoTexture) morphoTexture = buildCombinedTexture({ waves: MORPHO_RIDGE_WAVES, element: { kind: 'multilayer', stack: MORPHO_STACK }, illuminant: 'E' });
  return morphoTexture;
}

const filmMaps = new Map<string, WeakMap<TextureData, TextureData>>();
/** A film scene's global map d / dmax = mix(minRatio, 1, t), cached per map and ratio. */
function filmMap(map: TextureData, minRatio: number): TextureData {
  let w = filmMaps.get(String(minRatio));
  if (!w) { w = new WeakMap(); filmMaps.set(String(minRatio), w); }
  let d = w.get(map);
  if (!d) { d = physicalThicknessMap(map, minRatio, 1); w.set(map, d); }
  return d;
}
function setFilmMap(m: StructuralColorMaterial, map: TextureData): void {
  if (m.globalMap !== map) m.globalMap = map;
}

interface SceneSpec {
  name: SceneName;
  background: number;
  distance: number; azimuthDeg: number; elevationDeg: number;
  initial: Partial<SceneParams>;
  geometry(): THREE.BufferGeometry;
  material(ctx: RenderContext, p: SceneParams): StructuralColorMaterial;
  /** Objects for context (backdrop, asphalt…). */
  extras?(scene: THREE.Scene): void;
  /** Scene-specific parameter effects (thickness/period scale, waves). */
  apply(m: StructuralColorMaterial, p: SceneParams): void;
  /** Validation of the scene-specific effects before anything changes. */
  check(m: StructuralColorMaterial, p: SceneParams): void;
}

function buildScene(ctx: RenderContext, spec: SceneSpec, initial: Partial<SceneParams>): StructuralScene {
  checkParams(initial);
  const params: SceneParams = { ...DEFAULT_PARAMS, ...spec.initial, ...initial };
  const scene = new THREE.Scene();
  scene.name = spec.name;
  scene.background = new THREE.Color(spec.background);
  scene.environment = ctx.envMap;
  spec.extras?.(scene);
  const material = spec.material(ctx, params);
  const mesh = new THREE.Mesh<THREE.BufferGeometry, THREE.Material>(spec.geometry(), material);
  mesh.name = 'structure';
  scene.add(mesh);
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(-2, 4, 5);
  scene.add(sun);
  const lamp = new THREE.PointLight(0xffffff, 5, 0, 2);
  lamp.position.set(2.5, 2, 2.5);
  scene.add(lamp);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 100);
  const target = new THREE.Vector3(0, 0, 0);
  const restore = () => { material.rebuildTextures({ afterContextLoss: true }); material.envMap = ctx.envMap; scene.environment = ctx.envMap; };
  ctx.onRestore.push(restore);
  const self: StructuralScene = {
    name: spec.name, scene, camera, target, distance: spec.distance, defaultAzimuthDeg: spec.azimuthDeg, defaultElevationDeg: spec.elevationDeg,
    materials: [material], params, defaults: { ...params },
    setParams(p) {
      checkParams(p);
      const next = { ...params, ...p };
      parseIlluminant(next.illuminant, 'illuminant');
      spec.check(material, next);
      Object.assign(params, p);
      spec.apply(material, params);
      material.lightPath = params.lightPath;
      material.illuminant = params.illuminant;
      material.shading = params.shading;
      material.strength = params.strength;
      material.envIntensity = params.envIntensity;
      material.shininess = params.shininess;
      if (material.reflectanceAxis === 'waves') material.mode = params.mode;
    },
    setMaterialOverride(m) { mesh.material = m ?? material; },
    dispose() {
      const i = ctx.onRestore.indexOf(restore);
      if (i >= 0) ctx.onRestore.splice(i, 1);
      mesh.material = material;
      disposeObject(scene);
    },
  };
  self.setParams({});
  return self;
}

/** A paper-mode multilayer: m = periods equal waves with the period's round-trip OPD (effective-index layer). */
function paperMultilayer(ctx: RenderContext, layers: readonly { n: number; thicknessNm: number }[], p: SceneParams): StructuralColorMaterial {
  const per = equalWavePeriod(layers);
  return new StructuralColorMaterial({
    components: [{ tables: buildThinFilmOpdTables(per.nEffective), scaleNm: per.periodNm * p.thicknessScale, axis: 'tangent', waves: p.waves, useGlobalMap: false }],
    illuminant: p.illuminant, lightPath: p.lightPath, envMap: ctx.envMap, envIntensity: p.envIntensity, strength: p.strength, shininess: p.shininess, mode: p.mode,
  });
}

function paperMultilayerSpec(name: SceneName, layers: readonly { n: number; thicknessNm: number }[], periods: number, geometry: () => THREE.BufferGeometry, view: { distance: number; azimuthDeg: number; elevationDeg: number }): SceneSpec {
  const per = equalWavePeriod(layers);
  return {
    name, background: 0x101418, ...view,
    initial: { waves: periods, thicknessScale: 1, strength: 1, envIntensity: 0.6, shininess: 40 },
    geometry,
    material: (ctx, p) => paperMultilayer(ctx, layers, p),
    check: (m, p) => m.checkScale(0, per.periodNm * p.thicknessScale),
    apply: (m, p) => { m.setScale(0, per.periodNm * p.thicknessScale); m.setWaves(0, p.waves); },
  };
}

/** A flat wing-shaped plate (an ellipse with a notch-free outline) in the XY plane, tangent along +X (the ridges run along Y: the grating axis is X). */
export function createWingGeometry(): THREE.BufferGeometry {
  const shape = new THREE.Shape();
  shape.moveTo(0, -0.2);
  shape.bezierCurveTo(0.6, -0.9, 1.5, -0.6, 1.3, 0.2);
  shape.bezierCurveTo(1.2, 0.9, 0.4, 1.0, 0, 0.25);
  shape.bezierCurveTo(-0.4, 1.0, -1.2, 0.9, -1.3, 0.2);
  shape.bezierCurveTo(-1.5, -0.6, -0.6, -0.9, 0, -0.2);
  const g = new THREE.ShapeGeometry(shape, 48);
  const n = g.attributes.position.count;
  const tangent = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) { tangent[4 * i] = 1; tangent[4 * i + 3] = 1; }
  g.setAttribute('tangent', new THREE.BufferAttribute(tangent, 4));
  return g;
}

function sphere(sx = 1, sy = 1, sz = 1): () => THREE.BufferGeometry {
  return () => { const g = new THREE.SphereGeometry(1, 128, 64); g.scale(sx, sy, sz); g.computeTangents(); return g; };
}

const SPECS: Record<string, SceneSpec> = {
  'morpho-wing': {
    name: 'morpho-wing', background: 0x0c0e12, distance: 4.2, azimuthDeg: 0, elevationDeg: 20,
    initial: { strength: 1.5, envIntensity: 0.5, shininess: 0, thicknessScale: 1 },
    geometry: createWingGeometry,
    material: (ctx, p) => new StructuralColorMaterial({
      // the ridge grating across the wing (U = tangent), element factor = the lamellar stack (physical TMM)
      components: [{ tables: buildGratingOpdTables(), scaleNm: MORPHO_RIDGE_PITCH_NM * p.thicknessScale, axis: 'tangent', waves: 1, useGlobalMap: false }],
      reflectance: morphoData(), reflectanceAxis: 'cos', lightPath: 'paper',
      illuminant: p.illuminant, envMap: ctx.envMap, envIntensity: p.envIntensity, strength: p.strength, shininess: p.shininess, side: THREE.DoubleSide,
    }),
    // the combined table is built under E only (a fixed texture): the light path is the paper's;
    // 'exact' is refused by the material (ParameterError 'lightPath')
    check: (m, p) => { m.checkScale(0, MORPHO_RIDGE_PITCH_NM * p.thicknessScale); if (p.lightPath === 'exact') m.lightPath = 'exact'; },
    apply: (m, p) => m.setScale(0, MORPHO_RIDGE_PITCH_NM * p.thicknessScale),
  },
  'jewel-beetle': paperMultilayerSpec('jewel-beetle', JEWEL_BEETLE_LAYERS, JEWEL_BEETLE_PERIODS, sphere(0.7, 0.55, 1.2), { distance: 4.4, azimuthDeg: 30, elevationDeg: 30 }),
  // the dielectric mirror in the physical mode: the transfer-matrix table R(s, cosθi) of the
  // quarter-wave stack on glass (the jewel beetle shows the paper's mode for multilayers)
  'dielectric-mirror': {
    name: 'dielectric-mirror', background: 0x101418, distance: 3.6, azimuthDeg: 0, elevationDeg: 0,
    initial: { thicknessScale: 1, strength: 1, envIntensity: 0.6, shininess: 40 },
    geometry: () => { const g = new THREE.CircleGeometry(1, 96); g.computeTangents(); return g; },
    material: (ctx, p) => createPhysicalMultilayerMaterial({ stack: BRAGG_STACK, thicknessScale: p.thicknessScale, illuminant: p.illuminant, lightPath: p.lightPath, envMap: ctx.envMap, envIntensity: p.envIntensity, strength: p.strength, shininess: p.shininess }),
    check: (m, p) => m.checkScale(0, p.thicknessScale),
    apply: (m, p) => m.setScale(0, p.thicknessScale),
  },
  'oil-slick': {
    name: 'oil-slick', background: 0x1a1d22, distance: 3.6, azimuthDeg: 0, elevationDeg: 35,
    initial: { thicknessMap: 'swirl', thicknessScale: 1, strength: 1, envIntensity: 1, shininess: 150 },
    geometry: () => { const g = new THREE.PlaneGeometry(3, 3).rotateX(-Math.PI / 2); g.computeTangents(); return g; },
    extras: (scene) => {
      // wet asphalt under the water: dark and rough (a plain three.js material)
      const asphalt = new THREE.Mesh(new THREE.PlaneGeometry(3, 3).rotateX(-Math.PI / 2), new THREE.MeshStandardMaterial({ color: 0x1b1b1d, roughness: 0.9 }));
      asphalt.position.y = -0.002;
      asphalt.name = 'asphalt';
      scene.add(asphalt);
    },
    // oil 1.5 on water 1.33, up to 600 nm (the film adds over the dark asphalt: transparent, additive)
    material: (ctx, p) => {
      const m = createPhysicalFilmMaterial({ nFilm: 1.5, nSubstrate: 1.33, thicknessMap: thicknessMapData(p.thicknessMap), thicknessMaxNm: 600 * p.thicknessScale, illuminant: p.illuminant, lightPath: p.lightPath, envMap: ctx.envMap, envIntensity: p.envIntensity, strength: p.strength, shininess: p.shininess, transparent: true, opacity: 0, opdMaxNm: 5000 });
      m.depthWrite = false;
      return m;
    },
    check: (m, p) => m.checkScale(0, 600 * p.thicknessScale, filmMap(thicknessMapData(p.thicknessMap), 0)),
    apply: (m, p) => m.batch(() => { setFilmMap(m, filmMap(thicknessMapData(p.thicknessMap), 0)); m.setScale(0, 600 * p.thicknessScale); }),
  },
  'anodised-titanium': {
    name: 'anodised-titanium', background: 0x15171a, distance: 4.2, azimuthDeg: 20, elevationDeg: 15,
    initial: { thicknessMap: 'rings', thicknessScale: 1, strength: 1, envIntensity: 1, shininess: 60 },
    geometry: () => { const g = new THREE.TorusGeometry(0.8, 0.32, 96, 192); g.computeTangents(); return g; },
    // TiO2 (2.4) on titanium (2.16 + 2.92i), 20–250 nm: the anodising colours (gold, purple, blue, …)
    material: (ctx, p) => createPhysicalFilmMaterial({ nFilm: ANODIC_TIO2_INDEX, nSubstrate: TITANIUM_INDEX, thicknessMap: thicknessMapData(p.thicknessMap), thicknessMinNm: 20 * p.thicknessScale, thicknessMaxNm: 250 * p.thicknessScale, illuminant: p.illuminant, lightPath: p.lightPath, envMap: ctx.envMap, envIntensity: p.envIntensity, strength: p.strength, shininess: p.shininess, opdMaxNm: 5000 }),
    check: (m, p) => m.checkScale(0, 250 * p.thicknessScale, filmMap(thicknessMapData(p.thicknessMap), 20 / 250)),
    apply: (m, p) => m.batch(() => { setFilmMap(m, filmMap(thicknessMapData(p.thicknessMap), 20 / 250)); m.setScale(0, 250 * p.thicknessScale); }),
  },
};

export function createStructureScene(name: 'morpho-wing' | 'jewel-beetle' | 'dielectric-mirror' | 'oil-slick' | 'anodised-titanium') {
  return (ctx: RenderContext, params: Partial<SceneParams> = {}): StructuralScene => buildScene(ctx, SPECS[name], params);
}
