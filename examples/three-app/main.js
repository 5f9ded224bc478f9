// A three.js app using structural-color as an installed package: a soap bubble under a sun and a
// lamp. The same file is bundled by esbuild, vite, webpack and rollup, and loaded unbundled
// through an import map (import-map.html). It reports what it drew on window.structuralColorExample.
import * as THREE from 'three';
import { buildThicknessMap } from 'structural-color';
import { createThinFilmMaterial } from 'structural-color/three';

const size = 128;
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setSize(size, size);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x000000);
const camera = new THREE.PerspectiveCamera(35, 1, 0.1, 100);
camera.position.set(0, 0, 4);

// a soap film, 0–1400 nm thick, thinning towards the top (the 'drainage' thickness map)
const bubble = new THREE.Mesh(
  new THREE.SphereGeometry(1, 64, 32),
  createThinFilmMaterial({ thicknessMap: buildThicknessMap('drainage'), shininess: 8, strength: 2 }),
);
scene.add(bubble);
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(1, 1, 2);
scene.add(sun);
const lamp = new THREE.PointLight(0xffffff, 6);
lamp.position.set(-2, 1, 2);
scene.add(lamp);

renderer.render(scene, camera);

// what a test (or a curious user) can read back: how many pixels are coloured, and how many hues
const gl = renderer.getContext();
const pixels = new Uint8Array(size * size * 4);
gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
let lit = 0, coloured = 0;
const hues = new Set();
for (let i = 0; i < size * size; i++) {
  const r = pixels[4 * i], g = pixels[4 * i + 1], b = pixels[4 * i + 2];
  const max = Math.max(r, g, b), min = Math.min(r, g, b);
  if (max < 24) continue;
  lit++;
  if ((max - min) / max < 0.2) continue;
  coloured++;
  const h = max === r ? ((g - b) / (max - min) + 6) % 6 : max === g ? (b - r) / (max - min) + 2 : (r - g) / (max - min) + 4;
  hues.add(Math.floor(h * 2)); // 30° bins
}
// three.js conventions: clone() and dispose()
const copy = bubble.material.clone();
const cloneOk = copy instanceof bubble.material.constructor && copy !== bubble.material;
copy.dispose();
window.structuralColorExample = { lit, coloured, hueBins: hues.size, cloneOk, threeRevision: THREE.REVISION };
