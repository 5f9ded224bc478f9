/**
 * Page functions of the physical-shading tests (window.structuralColor): assets built in the
 * page with three.js's GLTFExporter (normal-mapped rough dielectric, normal-mapped metal,
 * skinned mesh posed by a bone, morph target at weight 1, InstancedMesh of 50 bubbles, a
 * shadow-casting object over a plane), loaded back twice — by a plain GLTFLoader (three.js's
 * MeshPhysicalMaterial) and through StructuralColorGLTFPlugin — and rendered alike into a float
 * target (linear sRGB, alpha = coverage); and a compact disc on a RingGeometry with the
 * circular direction. Images cross the page boundary as plain number arrays (≤ 256²).
 */
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { buildFresnelFilmReflectanceTexture, buildThicknessMap, checkInteger, material, thicknessMapFromGrey } from '../../src/core/index.js';
import { createPhysicalFilmMaterial } from '../../src/three/index.js';
import { checkGlError } from '../../src/apps/render-context.js';
import { renderContext } from '../../src/apps/harness/harness.js';
import { StructuralColorGLTFPlugin, structuresUnder } from '../../src/three/index.js';
import { StructuralPhysicalMaterial, type StructureDirection } from '../../src/three/index.js';
import { createCompactDiscMaterial, createJewelBeetleMaterial, createThinFilmMaterial } from '../../src/three/index.js';
import type { StructuralColorMaterial } from '../../src/three/index.js';
import { getScene } from '../../src/apps/harness/harness.js';
import type { SceneName } from '../../src/apps/scenes/index.js';
import { renderGltf } from '../../src/apps/harness/gltf-harness.js';
import { gltfScene } from '../../src/apps/viewer/gltf-viewer.js';
import { placeCamera } from '../../src/apps/scenes/index.js';

export const PBR_ASSETS = ['rough-dielectric', 'metal', 'skinned', 'morph', 'instanced', 'shadow'] as const;
export type PbrAsset = (typeof PBR_ASSETS)[number];

/** A tangent-space normal map of sinusoidal bumps (n × n texels, `waves` periods each way), on a canvas. */
function bumpNormalMap(n = 64, waves = 6, amp = 0.6): THREE.Texture {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = n;
  const g2 = canvas.getContext('2d')!;
  const img = g2.createImageData(n, n);
  const px = img.data;
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * waves * i) / n, b = (2 * Math.PI * waves * j) / n;
    const dx = -amp * Math.cos(a) * Math.sin(b), dy = -amp * Math.sin(a) * Math.cos(b);
    const l = Math.hypot(dx, dy, 1);
    const o = 4 * (j * n + i);
    px[o] = Math.round((dx / l * 0.5 + 0.5) * 255); px[o + 1] = Math.round((dy / l * 0.5 + 0.5) * 255); px[o + 2] = Math.round((1 / l * 0.5 + 0.5) * 255); px[o + 3] = 255;
  }
  g2.putImageData(img, 0, 0);
  // a canvas texture: GLTFExporter draws normal maps through a 2D canvas
  const t = new THREE.CanvasTexture(canvas);
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.colorSpace = THREE.NoColorSpace;
  return t;
}

/** A uniform thickness texture (G = g/255; R, B decoys). */
function thicknessTexture(g: number): THREE.DataTexture {
  const px = new Uint8Array(4 * 4 * 4);
  for (let i = 0; i < 16; i++) { px[4 * i] = 0; px[4 * i + 1] = g; px[4 * i + 2] = 255; px[4 * i + 3] = 255; }
  const t = new THREE.DataTexture(px, 4, 4, THREE.RGBAFormat);
  t.needsUpdate = true;
  return t;
}

function filmMaterial(o: { color: number; metalness: number; roughness: number; thicknessG: number; normalMap?: boolean }): THREE.MeshPhysicalMaterial {
  return new THREE.MeshPhysicalMaterial({
    color: o.color, metalness: o.metalness, roughness: o.roughness, ior: 1.5,
    normalMap: o.normalMap ? bumpNormalMap() : null,
    iridescence: 1, iridescenceIOR: 1.4, iridescenceThicknessRange: [0, 500], iridescenceThicknessMap: thicknessTexture(o.thicknessG),
  });
}

/** The test asset's scene (before export). thicknessG: the film's thickness texture value (0: no film thickness). */
function assetScene(kind: PbrAsset, thicknessG: number): THREE.Scene {
  const scene = new THREE.Scene();
  if (kind === 'rough-dielectric' || kind === 'metal') {
    const metal = kind === 'metal';
    const m = new THREE.Mesh(new THREE.TorusGeometry(0.7, 0.3, 32, 64), filmMaterial({ color: metal ? 0xffc860 : 0x202020, metalness: metal ? 1 : 0, roughness: metal ? 0.3 : 0.45, thicknessG, normalMap: true }));
    m.rotation.x = -0.5;
    scene.add(m);
  } else if (kind === 'skinned') {
    const geo = new THREE.CylinderGeometry(0.25, 0.25, 2, 24, 16);
    const pos = geo.attributes.position;
    const idx: number[] = [], wts: number[] = [];
    for (let i = 0; i < pos.count; i++) { const w = Math.min(1, Math.max(0, (pos.getY(i) + 0.2) / 0.6)); idx.push(0, 1, 0, 0); wts.push(1 - w, w, 0, 0); }
    geo.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(idx, 4));
    geo.setAttribute('skinWeight', new THREE.Float32BufferAttribute(wts, 4));
    const root = new THREE.Bone(); root.position.y = -1;
    const tip = new THREE.Bone(); tip.position.y = 1.1;
    root.add(tip);
    const mesh = new THREE.SkinnedMesh(geo, filmMaterial({ color: 0x303030, metalness: 0, roughness: 0.3, thicknessG }));
    mesh.add(root);
    mesh.bind(new THREE.Skeleton([root, tip]));
    tip.rotation.z = 1.0; // the pose: the upper half bent by the tip bone
    scene.add(mesh);
  } else if (kind === 'morph') {
    const geo = new THREE.SphereGeometry(0.8, 48, 24);
    const p = geo.attributes.position;
    const target = new Float32Array(p.count * 3);
    for (let i = 0; i < p.count; i++) { const x = p.getX(i), y = p.getY(i), z = p.getZ(i); target[3 * i] = x * 0.6; target[3 * i + 1] = y * 0.5; target[3 * i + 2] = z * 0.6; }
    geo.morphAttributes.position = [new THREE.Float32BufferAttribute(target, 3)];
    const mesh = new THREE.Mesh(geo, filmMaterial({ color: 0x303030, metalness: 0, roughness: 0.25, thicknessG }));
    mesh.updateMorphTargets();
    mesh.morphTargetInfluences![0] = 1; // a stretched sphere (×1.6 in x and z, ×1.5 in y)
    scene.add(mesh);
  } else if (kind === 'instanced') {
    const mesh = new THREE.InstancedMesh(new THREE.SphereGeometry(0.18, 24, 12), filmMaterial({ color: 0x000000, metalness: 0, roughness: 0.05, thicknessG }), 50);
    const m = new THREE.Matrix4();
    for (let i = 0; i < 50; i++) {
      const a = i * 2.399963, r = 0.2 * Math.sqrt(i);
      m.makeScale(0.6 + 0.4 * ((i * 7) % 5) / 4, 0.6 + 0.4 * ((i * 7) % 5) / 4, 0.6 + 0.4 * ((i * 7) % 5) / 4).setPosition(r * Math.cos(a), r * Math.sin(a), 0.3 * Math.sin(i));
      mesh.setMatrixAt(i, m);
    }
    scene.add(mesh);
  } else {
    const box = new THREE.Mesh(new THREE.BoxGeometry(0.9, 0.9, 0.9), filmMaterial({ color: 0x406080, metalness: 0, roughness: 0.4, thicknessG }));
    box.name = 'caster'; box.position.y = 0.6;
    const plane = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), filmMaterial({ color: 0xc0c0c0, metalness: 0, roughness: 0.8, thicknessG }));
    plane.name = 'ground'; plane.rotation.x = -Math.PI / 2;
    scene.add(box, plane);
  }
  return scene;
}

async function exportAsset(kind: PbrAsset, thicknessG: number): Promise<ArrayBuffer> {
  const out = await new GLTFExporter().parseAsync(assetScene(kind, thicknessG), { binary: true });
  return out as ArrayBuffer;
}

async function load(bytes: ArrayBuffer, ours: boolean): Promise<GLTF> {
  const loader = new GLTFLoader();
  if (ours) loader.register((p) => new StructuralColorGLTFPlugin(p, { illuminant: 'D65' }));
  return loader.parseAsync(bytes.slice(0), '');
}

export interface PbrRender { width: number; height: number; rgba: number[]; materialTypes: string[]; errors: string[] }

/** Renders a loaded asset into a float target: room environment, one directional light, camera fitted to the bounds. */
function renderLoaded(root: THREE.Object3D, size: number, o: { shadows: boolean; camera?: 'front' | 'above'; dimEnvironment?: boolean }): { rgba: number[]; errors: string[] } {
  const c = renderContext();
  const r = c.renderer;
  const scene = new THREE.Scene();
  scene.environment = c.envMap;
  if (o.dimEnvironment) scene.environmentIntensity = 0.25; // the room would fill a shadow in
  scene.add(root);
  const light = new THREE.DirectionalLight(0xffffff, 2.5);
  light.position.set(-1.5, 3, 2);
  scene.add(light, light.target);
  const box = new THREE.Box3().setFromObject(root, true);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2;
  if (o.shadows) {
    light.castShadow = true;
    light.shadow.mapSize.set(512, 512);
    const sc = light.shadow.camera;
    sc.left = sc.bottom = -radius; sc.right = sc.top = radius; sc.near = 0.1; sc.far = 20;
    light.target.position.copy(centre);
    light.position.copy(centre).add(new THREE.Vector3(-3, 3, 0.5)); // from the side: the shadow falls beside the box, in view
    root.traverse((x) => { x.castShadow = true; x.receiveShadow = true; });
  }
  const cam = new THREE.PerspectiveCamera(35, 1, radius / 50, radius * 50);
  const dir = o.camera === 'above' ? new THREE.Vector3(0.3, 1.2, 1).normalize() : new THREE.Vector3(0.2, 0.25, 1).normalize();
  cam.position.copy(centre).addScaledVector(dir, radius / Math.sin((17.5 * Math.PI) / 180) * 1.05);
  cam.lookAt(centre);
  cam.updateMatrixWorld();
  const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
  const px = new Float32Array(size * size * 4);
  const shadowWas = r.shadowMap.enabled;
  const clear = r.getClearColor(new THREE.Color()), clearAlpha = r.getClearAlpha();
  r.shadowMap.enabled = o.shadows;
  r.setClearColor(0x000000, 0);
  try {
    r.setRenderTarget(rt);
    r.clear();
    r.render(scene, cam);
    r.readRenderTargetPixels(rt, 0, 0, size, size, px);
  } finally {
    r.setRenderTarget(null);
    r.shadowMap.enabled = shadowWas;
    r.setClearColor(clear, clearAlpha);
    rt.dispose();
  }
  checkGlError(c);
  scene.remove(root);
  return { rgba: Array.from(px), errors: [...c.errors] };
}

function disposeAll(root: THREE.Object3D): void {
  for (const s of structuresUnder(root)) s.dispose();
  root.traverse((x) => { const m = x as THREE.Mesh; if (m.isMesh) { m.geometry.dispose(); for (const y of Array.isArray(m.material) ? m.material : [m.material]) y.dispose(); } });
}

/**
 * One asset (thickness texture value thicknessG/255 of a 0–500 nm range), exported by
 * GLTFExporter, loaded by three.js alone and through our plugin, both rendered alike at size².
 * shadows: light casts, every mesh casts and receives.
 */
export async function pbrCompare(kind: PbrAsset, o: { thicknessG?: number; size?: number; shadows?: boolean } = {}): Promise<{ three: PbrRender; ours: PbrRender }> {
  const size = checkInteger('size', o.size ?? 128, 16, 256);
  const bytes = await exportAsset(kind, o.thicknessG ?? 128);
  const out: Record<string, PbrRender> = {};
  for (const ours of [false, true]) {
    const gltf = await load(bytes, ours);
    const types: string[] = [];
    gltf.scene.traverse((x) => { const m = (x as THREE.Mesh).material; if (m) for (const y of Array.isArray(m) ? m : [m]) types.push(`${(x as THREE.InstancedMesh).isInstancedMesh ? 'InstancedMesh' : (x as THREE.Mesh).type}:${y.type}${(y as StructuralPhysicalMaterial).structure ? '+structure' : ''}`); });
    const r = renderLoaded(gltf.scene, size, { shadows: o.shadows ?? kind === 'shadow', camera: kind === 'shadow' ? 'above' : 'front', dimEnvironment: kind === 'shadow' });
    out[ours ? 'ours' : 'three'] = { width: size, height: size, rgba: r.rgba, materialTypes: types, errors: r.errors };
    disposeAll(gltf.scene);
  }
  return { three: out.three, ours: out.ours };
}

/**
 * A compact disc (createCompactDiscMaterial's two gratings and sinc² highlight) as the structure
 * of a StructuralPhysicalMaterial (aluminium-like: white, metalness 1, roughness 0.2) on a plain
 * RingGeometry (no tangents), direction as given; a point light and the camera above the disc at
 * opposite sides; no environment. Linear float read-back.
 */
export function pbrDiscRing(o: { direction?: StructureDirection; size?: number; trackPitchNm?: number } = {}): PbrRender {
  const structure = createCompactDiscMaterial({ amplitudes: 'paper', trackPitchNm: o.trackPitchNm });
  const mat = new StructuralPhysicalMaterial({ structure, color: 0xffffff, metalness: 1, roughness: 0.2, structureDirection: o.direction ?? 'circular', side: THREE.DoubleSide });
  try {
    return renderRing(mat, o.size ?? 128);
  } finally {
    mat.dispose(); structure.dispose();
  }
}

/** The ring scene: the disc lying flat, the camera above it, and (`light`) a point light above the far side. */
function ringScene(mat: THREE.Material, light: boolean): { scene: THREE.Scene; cam: THREE.PerspectiveCamera; mesh: THREE.Mesh; geo: THREE.BufferGeometry } {
  const geo = new THREE.RingGeometry(0.25, 1, 96, 4);
  const mesh = new THREE.Mesh(geo, mat);
  mesh.rotation.x = -Math.PI / 2;
  const scene = new THREE.Scene();
  scene.add(mesh);
  if (light) {
    const point = new THREE.PointLight(0xffffff, 12, 0, 2);
    point.position.set(0, 1.2, -1.2);
    scene.add(point);
  }
  const cam = new THREE.PerspectiveCamera(50, 1, 0.1, 20);
  cam.position.set(0, 1.6, 1.6);
  cam.lookAt(0, 0, 0);
  cam.updateMatrixWorld();
  return { scene, cam, mesh, geo };
}

function renderRing(mat: THREE.Material, sizeIn: number): PbrRender {
  const size = checkInteger('size', sizeIn, 16, 256);
  const c = renderContext();
  const r = c.renderer;
  const { scene, cam, geo } = ringScene(mat, true);
  const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
  const px = new Float32Array(size * size * 4);
  const clear = r.getClearColor(new THREE.Color()), clearAlpha = r.getClearAlpha();
  r.setClearColor(0x000000, 0);
  try {
    r.setRenderTarget(rt);
    r.clear();
    r.render(scene, cam);
    r.readRenderTargetPixels(rt, 0, 0, size, size, px);
  } finally {
    r.setRenderTarget(null);
    r.setClearColor(clear, clearAlpha);
    rt.dispose();
    geo.dispose();
  }
  checkGlError(c);
  return { width: size, height: size, rgba: Array.from(px), materialTypes: [mat.type], errors: [...c.errors] };
}

/**
 * Swapping the structure of a drawn material: a CD material rendered, its structure replaced by
 * a DVD (740 nm tracks) and rendered again, against a fresh material made with the DVD.
 * Returns the mean |Δrgb| of the swapped render against the CD render and against the fresh one.
 */
export function pbrStructureSwap(size = 64): { vsBefore: number; vsFresh: number } {
  const cd = createCompactDiscMaterial({ amplitudes: 'paper' }), dvd = createCompactDiscMaterial({ amplitudes: 'paper', trackPitchNm: 740 });
  const opts = { color: 0xffffff, metalness: 1, roughness: 0.2, structureDirection: 'circular' as const, side: THREE.DoubleSide };
  const m = new StructuralPhysicalMaterial({ structure: cd, ...opts });
  const fresh = new StructuralPhysicalMaterial({ structure: dvd, ...opts });
  try {
    const before = renderRing(m, size);
    m.structure = dvd;
    const after = renderRing(m, size);
    const ref = renderRing(fresh, size);
    const diff = (a: PbrRender, b: PbrRender) => { let d = 0; for (let i = 0; i < a.rgba.length; i++) if (i % 4 !== 3) d += Math.abs(a.rgba[i] - b.rgba[i]); return d / (a.rgba.length * 0.75); };
    return { vsBefore: diff(after, before), vsFresh: diff(after, ref) };
  } finally {
    m.dispose(); fresh.dispose(); cd.dispose(); dvd.dispose();
  }
}

/** clone() and copy(): the clone is a StructuralPhysicalMaterial with the same structure, strength and direction. */
export function pbrCloneCheck(): { isStructural: boolean; type: string; sameStructure: boolean; strength: number; direction: string; center: number[]; defines: string[] } {
  const structure = createCompactDiscMaterial({ amplitudes: 'paper' });
  const m = new StructuralPhysicalMaterial({ structure, structureStrength: 0.7, structureDirection: 'circular', structureCenter: new THREE.Vector3(1, 2, 3), roughness: 0.3 });
  const k = m.clone() as StructuralPhysicalMaterial;
  const out = { isStructural: k instanceof StructuralPhysicalMaterial, type: k.type, sameStructure: k.structure === structure.structure, strength: k.structureStrength, direction: k.structureDirection, center: k.structureCenter.toArray(), defines: Object.keys(k.defines ?? {}).sort() };
  m.dispose(); k.dispose(); structure.dispose();
  return out;
}

/** What GLTFExporter wrote for an asset: extensions used, skins, morph targets, node count. */
export async function pbrAssetInfo(kind: PbrAsset): Promise<{ extensionsUsed: string[]; skins: number; morphTargets: number; nodes: number }> {
  const b = new Uint8Array(await exportAsset(kind, 128));
  const dv = new DataView(b.buffer);
  const json = JSON.parse(new TextDecoder().decode(b.subarray(20, 20 + dv.getUint32(12, true))));
  const morphTargets = (json.meshes ?? []).reduce((n: number, m: any) => n + m.primitives.reduce((k: number, p: any) => k + (p.targets?.length ?? 0), 0), 0);
  return { extensionsUsed: json.extensionsUsed ?? [], skins: json.skins?.length ?? 0, morphTargets, nodes: json.nodes?.length ?? 0 };
}

/** The messages of the ParameterErrors bad StructuralPhysicalMaterial parameters throw. */
export function pbrBadParameters(): Record<string, string> {
  const out: Record<string, string> = {};
  const tryIt = (name: string, f: () => unknown) => { try { f(); out[name] = 'no error'; } catch (e) { out[name] = `${(e as Error).name}: ${(e as Error).message}`; } };
  tryIt('structureStrength', () => new StructuralPhysicalMaterial({ structureStrength: 1.5 }));
  tryIt('structureDirection', () => new StructuralPhysicalMaterial({ structureDirection: 'spiral' as StructureDirection }));
  tryIt('structure', () => new StructuralPhysicalMaterial({ structure: new THREE.MeshBasicMaterial() as never }));
  tryIt('structureAxis', () => new StructuralPhysicalMaterial({ structureAxis: new THREE.Vector3(0, 0, 0) }));
  return out;
}

/**
 * The `render --gltf` path (src/apps/harness/gltf-harness.ts renderGltf: the viewer's framing, lights and
 * tone mapping, through the plugin) of an asset, and the same framing with a plain GLTFLoader
 * (three.js alone): two PNGs, base64.
 */
export async function pbrRenderGltfPaths(kind: PbrAsset, o: { size?: number; thicknessG?: number } = {}): Promise<{ ours: string; three: string; notes: string[]; errors: string[] }> {
  const size = checkInteger('size', o.size ?? 128, 16, 256);
  const bytes = await exportAsset(kind, o.thicknessG ?? 128);
  const u = new Uint8Array(bytes); let bin = '';
  for (let i = 0; i < u.length; i += 0x8000) bin += String.fromCharCode(...u.subarray(i, i + 0x8000));
  const ours = await renderGltf(btoa(bin), { width: size, height: size });
  const c = renderContext();
  const gltf = await load(bytes, false);
  const v = gltfScene(c, { scene: gltf.scene, notes: [] }, 'asset');
  try {
    c.renderer.setSize(size, size, false);
    v.camera.aspect = 1;
    v.camera.updateProjectionMatrix();
    placeCamera(v.camera, v.target, v.distance, v.defaultAzimuthDeg, v.defaultElevationDeg);
    c.renderer.setRenderTarget(null);
    c.renderer.render(v.scene, v.camera);
    checkGlError(c);
    const url = (c.renderer.domElement as HTMLCanvasElement).toDataURL('image/png');
    return { ours: ours.pngBase64, three: url.slice(url.indexOf(',') + 1), notes: ours.notes, errors: [...ours.errors, ...c.errors] };
  } finally {
    v.dispose();
  }
}

export const PBR_FEATURES = ['plain', 'map', 'normalMap', 'roughnessMap', 'metalness', 'clearcoat', 'transmission', 'alphaMap', 'aoMap', 'emissive', 'envMapIntensity', 'vertexColors', 'fog', 'clipping', 'logdepth', 'batched', 'instanced', 'morph', 'skinned', 'shadows'] as const;
export type PbrFeature = (typeof PBR_FEATURES)[number];

function checkerTexture(n = 16): THREE.DataTexture {
  const px = new Uint8Array(n * n * 4);
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) { const v = ((i >> 2) + (j >> 2)) % 2 ? 230 : 60; px.set([v, 255 - v, 128, 255], 4 * (j * n + i)); }
  const t = new THREE.DataTexture(px, n, n, THREE.RGBAFormat);
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.needsUpdate = true;
  return t;
}

/**
 * One MeshPhysicalMaterial feature on a sphere (64², float read-back, room environment, one
 * directional light): three.js's MeshPhysicalMaterial, our material with a zero-thickness
 * physical film (a thickness map of zeros: d = 0, the bare base) and with a 400 nm film. Returns
 * the largest |Δ| between three.js's render and the zero-film one, the mean |Δ| to the film
 * one, and the covered pixel count. logdepth uses its own renderer (a constructor option).
 */
export function pbrFeature(feature: PbrFeature): { maxZeroDiff: number; meanFilmDiff: number; covered: number; errors: string[] } {
  const zeroMap = thicknessMapFromGrey(4, 4, new Array(16).fill(0), 'zeros');
  const zero = createPhysicalFilmMaterial({ nFilm: 1.4, nSubstrate: 1.5, thicknessMap: zeroMap, thicknessMinNm: 0, thicknessMaxNm: 400, illuminant: 'D65' });
  const film = createPhysicalFilmMaterial({ nFilm: 1.4, nSubstrate: 1.5, thicknessMaxNm: 400, illuminant: 'D65' });
  const tex = checkerTexture();
  const params: THREE.MeshPhysicalMaterialParameters = { color: 0x404040, roughness: 0.3, metalness: 0 };
  const f = feature;
  if (f === 'map') params.map = tex;
  if (f === 'normalMap') params.normalMap = bumpNormalMap(32, 3);
  if (f === 'roughnessMap') params.roughnessMap = tex;
  if (f === 'metalness') { params.metalness = 1; params.color = 0xffc860; }
  if (f === 'clearcoat') { params.clearcoat = 1; params.clearcoatRoughness = 0.1; }
  if (f === 'transmission') { params.transmission = 1; params.thickness = 0.5; }
  if (f === 'alphaMap') { params.alphaMap = tex; params.transparent = true; }
  if (f === 'aoMap') params.aoMap = tex;
  if (f === 'emissive') { params.emissive = new THREE.Color(0x302000); params.emissiveMap = tex; }
  if (f === 'vertexColors') params.vertexColors = true;
  if (f === 'fog') params.fog = true;
  if (f === 'clipping') params.clippingPlanes = [new THREE.Plane(new THREE.Vector3(1, 0.3, 0).normalize(), 0.2)];
  const own = f === 'logdepth' ? new THREE.WebGLRenderer({ canvas: document.createElement('canvas'), logarithmicDepthBuffer: true }) : null;
  const c = renderContext();
  // envMapIntensity scales the material's own envMap (scene.environment has its own intensity)
  if (f === 'envMapIntensity') { params.envMap = c.envMap; params.envMapIntensity = 0.3; }
  const r = own ?? c.renderer;
  const size = 64;
  const geo = new THREE.SphereGeometry(0.9, 48, 24);
  if (f === 'vertexColors') { const p = geo.attributes.position; const col = new Float32Array(p.count * 3); for (let i = 0; i < p.count; i++) col.set([0.5 + 0.5 * p.getX(i), 0.5 + 0.5 * p.getY(i), 0.6], 3 * i); geo.setAttribute('color', new THREE.BufferAttribute(col, 3)); }
  if (f === 'morph') { const p = geo.attributes.position; const t = new Float32Array(p.count * 3); for (let i = 0; i < p.count; i++) t.set([p.getX(i) * 1.3, p.getY(i) * 0.7, p.getZ(i)], 3 * i); geo.morphAttributes.position = [new THREE.Float32BufferAttribute(t, 3)]; }
  if (f === 'skinned') {
    const p = geo.attributes.position, idx: number[] = [], w: number[] = [];
    for (let i = 0; i < p.count; i++) { const k = p.getY(i) > 0 ? 1 : 0; idx.push(k, 0, 0, 0); w.push(1, 0, 0, 0); }
    geo.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(idx, 4)); geo.setAttribute('skinWeight', new THREE.Float32BufferAttribute(w, 4));
  }
  const render = (mat: THREE.Material): Float32Array => {
    const scene = new THREE.Scene();
    scene.environment = own ? null : c.envMap;
    scene.background = null;
    if (f === 'fog') scene.fog = new THREE.Fog(0x8090a0, 1.5, 3.5);
    let obj: THREE.Object3D;
    if (f === 'batched') {
      const b = new THREE.BatchedMesh(2, 4096, 16384, mat);
      const g = b.addGeometry(geo);
      const m4 = new THREE.Matrix4();
      b.setMatrixAt(b.addInstance(g), m4.makeTranslation(-0.45, 0, 0).multiply(new THREE.Matrix4().makeScale(0.5, 0.5, 0.5)));
      b.setMatrixAt(b.addInstance(g), m4.makeTranslation(0.45, 0, 0).multiply(new THREE.Matrix4().makeScale(0.5, 0.5, 0.5)));
      obj = b;
    } else if (f === 'instanced') {
      const im = new THREE.InstancedMesh(geo, mat, 3);
      for (let i = 0; i < 3; i++) im.setMatrixAt(i, new THREE.Matrix4().makeTranslation(-0.6 + 0.6 * i, 0.3 * (i - 1), 0).multiply(new THREE.Matrix4().makeScale(0.35, 0.35, 0.35)));
      obj = im;
    } else if (f === 'skinned') {
      const sm = new THREE.SkinnedMesh(geo, mat);
      const b0 = new THREE.Bone(), b1 = new THREE.Bone();
      b0.add(b1); sm.add(b0); sm.bind(new THREE.Skeleton([b0, b1]));
      b1.position.x = 0.4; b1.rotation.z = 0.5;
      obj = sm;
    } else {
      const m = new THREE.Mesh(geo, mat);
      if (f === 'morph') { m.updateMorphTargets(); m.morphTargetInfluences![0] = 1; }
      obj = m;
    }
    scene.add(obj);
    const light = new THREE.DirectionalLight(0xffffff, 2);
    light.position.set(-1, 2, 3);
    scene.add(light);
    if (f === 'shadows') {
      light.castShadow = true; obj.castShadow = true;
      const ground = new THREE.Mesh(new THREE.PlaneGeometry(4, 4), mat);
      ground.position.z = -1; ground.receiveShadow = true;
      scene.add(ground);
    }
    const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
    cam.position.set(0, 0, 3);
    cam.lookAt(0, 0, 0);
    const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
    const px = new Float32Array(size * size * 4);
    const clear = r.getClearColor(new THREE.Color()), clearAlpha = r.getClearAlpha();
    const local = r.localClippingEnabled, shadow = r.shadowMap.enabled;
    r.setClearColor(0x000000, 0);
    r.localClippingEnabled = f === 'clipping';
    r.shadowMap.enabled = f === 'shadows';
    try {
      r.setRenderTarget(rt); r.clear(); r.render(scene, cam); r.readRenderTargetPixels(rt, 0, 0, size, size, px);
    } finally {
      r.setRenderTarget(null); r.setClearColor(clear, clearAlpha); r.localClippingEnabled = local; r.shadowMap.enabled = shadow; rt.dispose();
      if (obj instanceof THREE.BatchedMesh) obj.dispose();
    }
    return px;
  };
  const three = new THREE.MeshPhysicalMaterial(params);
  const oursZero = new StructuralPhysicalMaterial({ ...params, structure: zero });
  const oursFilm = new StructuralPhysicalMaterial({ ...params, structure: film });
  try {
    const a = render(three), b = render(oursZero), d = render(oursFilm);
    let maxZeroDiff = 0, filmDiff = 0, covered = 0;
    for (let i = 0; i < size * size; i++) {
      if (a[4 * i + 3] > 0) covered++;
      for (let k = 0; k < 4; k++) maxZeroDiff = Math.max(maxZeroDiff, Math.abs(a[4 * i + k] - b[4 * i + k]));
      for (let k = 0; k < 3; k++) filmDiff += Math.abs(a[4 * i + k] - d[4 * i + k]);
    }
    if (own) { const gl = r.getContext(); if (gl.getError() !== gl.NO_ERROR) c.errors.push('logdepth renderer: WebGL error'); } else checkGlError(c);
    return { maxZeroDiff, meanFilmDiff: filmDiff / (3 * Math.max(covered, 1)), covered, errors: [...c.errors] };
  } finally {
    three.dispose(); oursZero.dispose(); oursFilm.dispose(); zero.dispose(); film.dispose(); tex.dispose(); geo.dispose();
    own?.dispose();
  }
}

/** The same disc drawn by StructuralColorMaterial itself (the paper's shading) on the RingGeometry, direction as given. */
export function colorMaterialDiscRing(o: { direction?: 'tangent' | 'circular' | 'uv'; size?: number } = {}): PbrRender {
  const m = createCompactDiscMaterial({ amplitudes: 'paper', unclipped: true });
  m.side = THREE.DoubleSide;
  m.structureDirection = o.direction ?? 'circular';
  try { return renderRing(m, o.size ?? 128); } finally { m.dispose(); }
}

/**
 * The plugin's reading of one exported material: iridescence factor 0.8 with an iridescence
 * texture, anisotropy 0.5 rotated 0.3 rad with a direction texture, metal or dielectric base.
 * Returns what the loaded StructuralPhysicalMaterial holds.
 */
export async function pbrPluginInspect(o: { metal?: boolean } = {}): Promise<Record<string, unknown>> {
  const m = new THREE.MeshPhysicalMaterial({
    name: 'aniso-film', color: o.metal ? 0xffc860 : 0x202020, metalness: o.metal ? 1 : 0, roughness: 0.3, ior: 1.6,
    iridescence: 0.8, iridescenceMap: thicknessTexture(200), iridescenceIOR: 1.45, iridescenceThicknessRange: [150, 450], iridescenceThicknessMap: thicknessTexture(128),
    anisotropy: 0.5, anisotropyRotation: 0.3, anisotropyMap: thicknessTexture(90),
  });
  const scene = new THREE.Scene();
  const geo = new THREE.PlaneGeometry(1, 1);
  scene.add(new THREE.Mesh(geo, m));
  const bytes = await new GLTFExporter().parseAsync(scene, { binary: true }) as ArrayBuffer;
  const loader = new GLTFLoader();
  let plugin: StructuralColorGLTFPlugin | null = null;
  loader.register((p) => (plugin = new StructuralColorGLTFPlugin(p)));
  const gltf = await loader.parseAsync(bytes, '');
  const mesh = gltf.scene.getObjectByProperty('isMesh', true) as THREE.Mesh;
  const x = mesh.material as StructuralPhysicalMaterial;
  const sub = x.structure;
  const out = {
    isStructural: x instanceof StructuralPhysicalMaterial, hasStructure: !!sub, name: x.name,
    strength: x.structureStrength, strengthMap: !!x.structureStrengthMap, threeIridescence: x.iridescence,
    direction: x.structureDirection, rotation: x.structureRotation, directionMap: !!x.structureDirectionMap,
    anisotropy: x.anisotropy, metalness: x.metalness, roughness: x.roughness, ior: x.ior,
    thicknessMaxNm: sub ? sub.components[0].scaleNm : null, converted: (plugin as StructuralColorGLTFPlugin | null)?.converted ?? [],
  };
  disposeAll(gltf.scene);
  geo.dispose(); m.dispose();
  return out;
}

/**
 * Every structure through StructuralPhysicalMaterial on a sphere (48², float read-back): the
 * factories (physical film, paper film on both light paths and in spectral mode, CD, DVD) and
 * every scene's own structure material. Returns per structure the shader/WebGL errors and the
 * mean |Δrgb| against a plain MeshPhysicalMaterial of the same base.
 */
export function pbrEveryStructure(): Array<{ name: string; errors: string[]; meanDiff: number }> {
  const c = renderContext();
  const size = 48;
  const base = { color: 0x202020, roughness: 0.25, metalness: 0 };
  const entries: Array<[string, () => StructuralColorMaterial, boolean]> = [
    ['physical film', () => createPhysicalFilmMaterial({ nFilm: 1.33, thicknessMaxNm: 500 }), false],
    ['paper film', () => createThinFilmMaterial({ amplitudes: 'paper', thicknessScale: 0.4 }), false],
    ['paper film, exact light path, D65', () => { const m = createThinFilmMaterial({ amplitudes: 'paper', thicknessScale: 0.4, illuminant: 'D65' }); m.lightPath = 'exact'; return m; }, false],
    ['paper film, spectral reference', () => createThinFilmMaterial({ amplitudes: 'paper', thicknessScale: 0.4, mode: 'spectral' }), false],
    ['CD', () => createCompactDiscMaterial({ amplitudes: 'paper' }), true],
    ['DVD', () => createCompactDiscMaterial({ amplitudes: 'paper', trackPitchNm: 740 }), true],
  ];
  for (const name of ['jewel-beetle', 'dielectric-mirror', 'oil-slick', 'anodized-titanium', 'morpho-wing', 'holographic-foil', 'bluray'] as SceneName[]) {
    entries.push([`scene ${name}`, () => { const s = getScene(name); s.setParams(s.defaults); return s.materials[0]; }, false]);
  }
  const geo = new THREE.SphereGeometry(1, 48, 24);
  const render = (mat: THREE.Material): Float32Array => {
    const scene = new THREE.Scene();
    scene.environment = c.envMap;
    scene.add(new THREE.Mesh(geo, mat));
    const light = new THREE.PointLight(0xffffff, 20, 0, 2);
    light.position.set(-1.5, 2, 2.5);
    scene.add(light);
    const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
    cam.position.set(0, 0, 3.2);
    cam.lookAt(0, 0, 0);
    const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
    const px = new Float32Array(size * size * 4);
    try { c.renderer.setRenderTarget(rt); c.renderer.clear(); c.renderer.render(scene, cam); c.renderer.readRenderTargetPixels(rt, 0, 0, size, size, px); } finally { c.renderer.setRenderTarget(null); rt.dispose(); }
    return px;
  };
  const plain = new THREE.MeshPhysicalMaterial(base);
  const ref = render(plain);
  plain.dispose();
  const out: Array<{ name: string; errors: string[]; meanDiff: number }> = [];
  for (const [name, make, metal] of entries) {
    const before = c.errors.length;
    const structure = make();
    const m = new StructuralPhysicalMaterial({ ...base, ...(metal ? { metalness: 1, color: 0xffffff } : {}), structure, structureDirection: 'circular' });
    const px = render(m);
    checkGlError(c);
    let d = 0;
    for (let i = 0; i < px.length; i++) if (i % 4 !== 3) d += Math.abs(px[i] - ref[i]);
    out.push({ name, errors: c.errors.slice(before), meanDiff: d / (size * size * 3) });
    m.dispose();
    if (!name.startsWith('scene ')) structure.dispose();
  }
  geo.dispose();
  return out;
}

/**
 * A film on titanium (nSubstrate titanium, 60 nm of n 2.0) drawn by StructuralPhysicalMaterial
 * over a metal base (metalness 1, roughness 0.3) of each grey linear F0 given, on a sphere
 * under the shared environment (64², float): per base, the mean linear rgb of plain
 * MeshPhysicalMaterial (three.js), of ours, and of the change ours − three.js, over covered
 * pixels; and Σ|change₀ − change₁| / Σ|change₀| between the first two bases' changes.
 */
export function pbrFilmOnMetalBase(bases: number[]): { bases: Array<{ f0: number; three: number[]; ours: number[]; change: number[] }>; changeDiff01: number; errors: string[] } {
  const c = renderContext();
  const size = 64;
  const film = createPhysicalFilmMaterial({ nFilm: 2.0, nSubstrate: material('titanium'), thicknessMaxNm: 60, illuminant: 'D65' });
  const geo = new THREE.SphereGeometry(0.9, 48, 24);
  const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
  cam.position.set(0, 0, 3);
  cam.lookAt(0, 0, 0);
  const render = (mat: THREE.Material): Float32Array => {
    const scene = new THREE.Scene();
    scene.environment = c.envMap;
    scene.add(new THREE.Mesh(geo, mat));
    const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
    const px = new Float32Array(size * size * 4);
    const clear = c.renderer.getClearColor(new THREE.Color()), clearAlpha = c.renderer.getClearAlpha();
    c.renderer.setClearColor(0x000000, 0);
    try {
      c.renderer.setRenderTarget(rt); c.renderer.clear(); c.renderer.render(scene, cam); c.renderer.readRenderTargetPixels(rt, 0, 0, size, size, px);
    } finally { c.renderer.setRenderTarget(null); c.renderer.setClearColor(clear, clearAlpha); rt.dispose(); }
    return px;
  };
  const changes: Float32Array[] = [];
  const out: Array<{ f0: number; three: number[]; ours: number[]; change: number[] }> = [];
  try {
    for (const f0 of bases) {
      const params: THREE.MeshPhysicalMaterialParameters = { color: new THREE.Color().setRGB(f0, f0, f0, THREE.LinearSRGBColorSpace), metalness: 1, roughness: 0.3 };
      const three = new THREE.MeshPhysicalMaterial(params), ours = new StructuralPhysicalMaterial({ ...params, structure: film });
      const a = render(three), b = render(ours);
      three.dispose(); ours.dispose();
      const change = new Float32Array(size * size * 3);
      const sum = { three: [0, 0, 0], ours: [0, 0, 0], change: [0, 0, 0] };
      let n = 0;
      for (let i = 0; i < size * size; i++) {
        if (a[4 * i + 3] <= 0) continue;
        n++;
        for (let k = 0; k < 3; k++) {
          change[3 * i + k] = b[4 * i + k] - a[4 * i + k];
          sum.three[k] += a[4 * i + k]; sum.ours[k] += b[4 * i + k]; sum.change[k] += change[3 * i + k];
        }
      }
      changes.push(change);
      out.push({ f0, three: sum.three.map((v) => v / n), ours: sum.ours.map((v) => v / n), change: sum.change.map((v) => v / n) });
    }
    let d = 0, m = 0;
    for (let i = 0; i < changes[0].length; i++) { d += Math.abs(changes[0][i] - changes[1][i]); m += Math.abs(changes[0][i]); }
    checkGlError(c);
    return { bases: out, changeDiff01: d / m, errors: [...c.errors] };
  } finally { film.dispose(); geo.dispose(); }
}

/** A mesh of `geo` drawn with `mat` under the environment, a directional light from (−1, 2, 3) and `lights`, seen from (0, 0, 3): float RGBA pixels, size². */
function renderLitSphere(r: THREE.WebGLRenderer, env: THREE.Texture | null, geo: THREE.BufferGeometry, mat: THREE.Material, size: number, lights: THREE.Light[]): Float32Array {
  const scene = new THREE.Scene();
  scene.environment = env;
  scene.add(new THREE.Mesh(geo, mat));
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 2, 3);
  scene.add(light, ...lights);
  const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
  cam.position.set(0, 0, 3);
  cam.lookAt(0, 0, 0);
  const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
  const px = new Float32Array(size * size * 4);
  try {
    r.setRenderTarget(rt); r.clear(); r.render(scene, cam); r.readRenderTargetPixels(rt, 0, 0, size, size, px);
  } finally { r.setRenderTarget(null); rt.dispose(); }
  return px;
}

/**
 * A physical film through physical shading (lights sharing the mirror value, the 2D footprint
 * levels) drawn twice on a sphere, 96², float read-back: from its 1024-sample table, whose levels
 * are the packed atlas (FOOTPRINT_LEVEL_ATLAS), and from the same film tabulated at 1023
 * samples, whose levels are the full level-major stack. A thickness map of swirls over 0–1400 nm
 * gives footprints across the levels. Returns the largest and mean |Δrgb| between the two, the
 * mean |Δrgb| of the film against the bare base (zero thickness), and the defines each drew with.
 */
export function pbrFilmLevelLayouts(size = 96): { maxDiff: number; meanDiff: number; meanFilm: number; atlas: boolean[]; errors: string[] } {
  const c = renderContext(), r = c.renderer;
  const options = { nFilm: 1.33, nSubstrate: 1.5, thicknessMap: buildThicknessMap('swirl', { size: 128, thicknessMaxNm: 1400 }), thicknessMaxNm: 1400, illuminant: 'D65' };
  const packed = createPhysicalFilmMaterial(options);
  const stacked = createPhysicalFilmMaterial(options);
  stacked.structure.setReflectanceSource((illuminant) => buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nSubstrate: 1.5, opdSamples: 1023, illuminant }));
  const bare = createPhysicalFilmMaterial({ ...options, thicknessMap: thicknessMapFromGrey(4, 4, new Array(16).fill(0), 'zeros'), thicknessMinNm: 0 });
  const geo = new THREE.SphereGeometry(0.9, 64, 32);
  const params: THREE.MeshPhysicalMaterialParameters = { color: 0xffffff, roughness: 0.2, metalness: 0 };
  const draw = (structure: StructuralColorMaterial): { px: Float32Array; atlas: boolean } => {
    const mat = new StructuralPhysicalMaterial({ ...params, structure });
    const px = renderLitSphere(r, c.envMap, geo, mat, size, []);
    const atlas = 'FOOTPRINT_LEVEL_ATLAS' in (mat.defines ?? {});
    mat.dispose();
    return { px, atlas };
  };
  try {
    const a = draw(packed), b = draw(stacked), z = draw(bare);
    let maxDiff = 0, sum = 0, film = 0, covered = 0;
    for (let i = 0; i < size * size; i++) {
      if (a.px[4 * i + 3] <= 0) continue;
      covered++;
      for (let k = 0; k < 3; k++) {
        const d = Math.abs(a.px[4 * i + k] - b.px[4 * i + k]);
        maxDiff = Math.max(maxDiff, d); sum += d;
        film += Math.abs(a.px[4 * i + k] - z.px[4 * i + k]);
      }
    }
    checkGlError(c);
    return { maxDiff, meanDiff: sum / (3 * Math.max(covered, 1)), meanFilm: film / (3 * Math.max(covered, 1)), atlas: [a.atlas, b.atlas], errors: [...c.errors] };
  } finally {
    packed.dispose(); stacked.dispose(); bare.dispose(); geo.dispose();
  }
}

/**
 * A physical-amplitude structure through physical shading as shipped, reading its change from
 * the bare base (REFLECTANCE_CHANGE: R − R_bare from one table), against the same material whose
 * shader reads R and R_bare from the table itself (the define taken out and the table's own
 * uniforms bound, in a program of its own): a film with the lights sharing the mirror value, the
 * film with each light's OPD, and the jewel beetle's multilayer (no footprint levels: the plain
 * table). Max and mean |Δrgb| over the covered pixels, and a film's own mean change against a
 * bare base of zero thickness.
 */
export function pbrReflectanceChange(size = 96): { cases: Array<{ name: string; change: boolean; maxDiff: number; meanDiff: number; meanStructure: number | null }>; errors: string[] } {
  const c = renderContext(), r = c.renderer;
  const options = { nFilm: 1.33, nSubstrate: 1.5, thicknessMap: buildThicknessMap('swirl', { size: 128, thicknessMaxNm: 1400 }), thicknessMaxNm: 1400, illuminant: 'D65' };
  const film = createPhysicalFilmMaterial(options);
  const bareFilm = createPhysicalFilmMaterial({ ...options, thicknessMap: thicknessMapFromGrey(4, 4, new Array(16).fill(0), 'zeros'), thicknessMinNm: 0 });
  const beetle = createJewelBeetleMaterial({ amplitudes: 'physical' });
  const geo = new THREE.SphereGeometry(0.9, 64, 32);
  const draw = (structure: StructuralColorMaterial, perLightOpd: boolean, readR: boolean): { px: Float32Array; change: boolean } => {
    const mat = new StructuralPhysicalMaterial({ color: 0xffffff, roughness: 0.2, metalness: 0, structure, perLightOpd });
    if (readR) {
      const compile = mat.onBeforeCompile.bind(mat), key = mat.customProgramCacheKey.bind(mat);
      mat.customProgramCacheKey = () => `${key()}:reads R and R_bare`;
      mat.onBeforeCompile = (shader: THREE.WebGLProgramParametersWithUniforms) => {
        compile(shader);
        const d = { ...shader.defines };
        delete d.REFLECTANCE_CHANGE;
        shader.defines = d;
        for (const name of ['uReflectance', 'uReflectancePrefiltered', 'uReflectancePrefiltered3D']) shader.uniforms[name] = structure.structure.uniforms[name];
      };
    }
    const point = new THREE.PointLight(0xffffff, 8);
    point.position.set(2, -1, 2);
    const px = renderLitSphere(r, c.envMap, geo, mat, size, [point]);
    const change = 'REFLECTANCE_CHANGE' in (mat.defines ?? {});
    mat.dispose();
    return { px, change };
  };
  const compare = (a: Float32Array, b: Float32Array): { max: number; mean: number } => {
    let max = 0, sum = 0, covered = 0;
    for (let i = 0; i < size * size; i++) {
      if (a[4 * i + 3] <= 0) continue;
      covered++;
      for (let k = 0; k < 3; k++) { const d = Math.abs(a[4 * i + k] - b[4 * i + k]); max = Math.max(max, d); sum += d; }
    }
    return { max, mean: sum / (3 * Math.max(covered, 1)) };
  };
  try {
    const cases = ([['film, mirror value', film, false], ['film, each light its own OPD', film, true], ['jewel beetle', beetle, false]] as const).map(([name, m, perLight]) => {
      const shipped = draw(m, perLight, false), reads = draw(m, perLight, true);
      const diff = compare(shipped.px, reads.px);
      const structure = m === beetle ? null : compare(shipped.px, draw(bareFilm, perLight, false).px).mean;
      return { name, change: shipped.change, maxDiff: diff.max, meanDiff: diff.mean, meanStructure: structure };
    });
    checkGlError(c);
    return { cases, errors: [...c.errors] };
  } finally {
    film.dispose(); bareFilm.dispose(); beetle.dispose(); geo.dispose();
  }
}

/**
 * A physically based CD (createCompactDiscMaterial's default amplitudes) on physical shading
 * under the page's PMREM as scene.environment, drawn three times on the ring: the first draw
 * binds the PMREM itself (three.js resolves it during that draw), later draws its float32 copy
 * with the whole mip chain (mirror-environment.ts floatEnvironment). Returns the largest and
 * mean |Δrgb| of the third frame against the first, the mean of the first, the GPU texture count
 * after each frame, and after a second material under the same environment (the copy is shared).
 */
export function pbrGratingEnvironmentCopy(size = 96): { maxDiff: number; meanDiff: number; mean: number; textures: number[]; errors: string[] } {
  const c = renderContext();
  const r = c.renderer;
  const structure = createCompactDiscMaterial();
  const opts = { color: 0xffffff, metalness: 1, roughness: 0.3, structureDirection: 'circular' as const, side: THREE.DoubleSide };
  const mat = new StructuralPhysicalMaterial({ structure, ...opts });
  const other = new StructuralPhysicalMaterial({ structure, ...opts, roughness: 0.5 });
  const { scene, cam, mesh, geo } = ringScene(mat, false);
  scene.environment = c.envMap;
  const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
  const frames: Float32Array[] = [];
  const textures: number[] = [];
  try {
    r.setRenderTarget(rt);
    for (let f = 0; f < 3; f++) {
      r.clear();
      r.render(scene, cam);
      const px = new Float32Array(size * size * 4);
      r.readRenderTargetPixels(rt, 0, 0, size, size, px);
      frames.push(px);
      textures.push(r.info.memory.textures);
    }
    mesh.material = other;
    r.render(scene, cam);
    r.render(scene, cam);
    textures.push(r.info.memory.textures);
  } finally {
    r.setRenderTarget(null);
    rt.dispose(); geo.dispose(); mat.dispose(); other.dispose(); structure.dispose();
  }
  let maxDiff = 0, sum = 0, mean = 0, n = 0;
  for (let i = 0; i < frames[0].length; i++) {
    if (i % 4 === 3) continue;
    const d = Math.abs(frames[2][i] - frames[0][i]);
    maxDiff = Math.max(maxDiff, d); sum += d; mean += frames[0][i]; n++;
  }
  checkGlError(c);
  return { maxDiff, meanDiff: sum / n, mean: mean / n, textures, errors: [...c.errors] };
}
