/**
 * Page functions for the three.js conventions of the material (test/browser/three-api.test.ts):
 * a THREE.Texture as the global map against the same values as TextureData, and clone() /
 * copy() / dispose() against the source material. Each renders a film-covered sphere at 64²
 * into a float target and returns the linear RGB.
 */
import * as THREE from 'three';
import { buildThicknessMap, type TextureData } from '../../core/index.js';
import { checkGlError, createThinFilmMaterial, StructuralColorMaterial } from '../../three/index.js';
import { renderContext } from './harness.js';

const SIZE = 64;

function rig(): { draw(m: THREE.Material): number[]; dispose(): void } {
  const c = renderContext();
  const target = new THREE.WebGLRenderTarget(SIZE, SIZE, { type: THREE.FloatType });
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, 1, 0.1, 10);
  camera.position.set(0, 0, 3.4);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(1, 1, 2);
  scene.add(sun);
  const lamp = new THREE.PointLight(0xffffff, 6);
  lamp.position.set(-2, 1, 2);
  scene.add(lamp);
  const mesh = new THREE.Mesh<THREE.BufferGeometry, THREE.Material>(new THREE.SphereGeometry(1, 48, 24), new THREE.MeshBasicMaterial());
  scene.add(mesh);
  const px = new Float32Array(SIZE * SIZE * 4);
  return {
    draw(m) {
      mesh.material = m;
      c.renderer.setRenderTarget(target);
      c.renderer.render(scene, camera);
      c.renderer.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, px);
      c.renderer.setRenderTarget(null);
      const out: number[] = [];
      for (let i = 0; i < SIZE * SIZE; i++) out.push(px[4 * i], px[4 * i + 1], px[4 * i + 2]);
      return out;
    },
    dispose() { target.dispose(); mesh.geometry.dispose(); (mesh.material as THREE.Material).dispose(); },
  };
}

/** The global map's R channel as an 8-bit RGBA DataTexture (three's convention: row 0 = v 0). */
function asByteTexture(map: TextureData): THREE.DataTexture {
  const data = new Uint8Array(map.width * map.height * 4);
  for (let i = 0; i < map.width * map.height; i++) {
    const v = Math.round(Math.min(1, Math.max(0, map.data[4 * i])) * 255);
    data[4 * i] = v; data[4 * i + 1] = v; data[4 * i + 2] = v; data[4 * i + 3] = 255;
  }
  const t = new THREE.DataTexture(data, map.width, map.height, THREE.RGBAFormat);
  t.needsUpdate = true;
  return t;
}

export interface TextureMapComparison { asData: number[]; asFloatTexture: number[]; asByteTexture: number[]; uniform: number[]; errors: string[] }

/**
 * One film drawn with the 'swirl' map given as TextureData, as a float THREE.DataTexture of the
 * same texels, as an 8-bit THREE.DataTexture of them, and with no map (uniform thickness).
 */
export function compareTextureMaps(): TextureMapComparison {
  const r = rig();
  const map = buildThicknessMap('swirl');
  const floatTex = new THREE.DataTexture(new Float32Array(map.data), map.width, map.height, THREE.RGBAFormat, THREE.FloatType);
  floatTex.needsUpdate = true;
  const m = createThinFilmMaterial({ thicknessMap: map, thicknessScale: 0.6, shininess: 8, strength: 2 });
  const asData = r.draw(m);
  m.globalMap = floatTex;
  const asFloatTexture = r.draw(m);
  m.globalMap = asByteTexture(map);
  const asBytes = r.draw(m);
  m.globalMap = null;
  const uniform = r.draw(m);
  m.dispose();
  floatTex.dispose();
  r.dispose();
  const c = renderContext();
  checkGlError(c);
  return { asData, asFloatTexture, asByteTexture: asBytes, uniform, errors: [...c.errors] };
}

export interface CloneComparison {
  source: number[]; clone: number[]; copied: number[]; fresh: number[]; cloneAfterSourceChange: number[];
  texturesBefore: number; texturesWithClone: number; texturesAfterDispose: number; isStructural: boolean; errors: string[];
}

/**
 * A film with non-default parameters (map, scale, index, light, strength), its clone(), a
 * default material that copy()s it, and a default material; then the source is changed and the
 * clone drawn again (it must not follow); renderer.info textures before, with and after the clone.
 */
export function compareClones(): CloneComparison {
  const r = rig();
  const c = renderContext();
  const source = createThinFilmMaterial({ thicknessMap: buildThicknessMap('rings'), thicknessScale: 0.45, nFilm: 1.45, illuminant: 'F11', strength: 2, shininess: 12 });
  source.lightPath = 'exact';
  const src = r.draw(source);
  const texturesBefore = c.renderer.info.memory.textures;
  const clone = source.clone();
  const cl = r.draw(clone);
  const texturesWithClone = c.renderer.info.memory.textures;
  const copied = new StructuralColorMaterial().copy(source);
  const cp = r.draw(copied);
  const fresh = new StructuralColorMaterial();
  const fr = r.draw(fresh);
  source.strength = 0.5;
  source.setScale(0, 300);
  const after = r.draw(clone);
  const isStructural = clone instanceof StructuralColorMaterial && clone.lightPath === 'exact' && clone.illuminant === 'F11';
  clone.dispose(); copied.dispose(); fresh.dispose();
  r.draw(source);
  const texturesAfterDispose = c.renderer.info.memory.textures;
  source.dispose();
  r.dispose();
  checkGlError(c);
  return { source: src, clone: cl, copied: cp, fresh: fr, cloneAfterSourceChange: after, texturesBefore, texturesWithClone, texturesAfterDispose, isStructural, errors: [...c.errors] };
}
