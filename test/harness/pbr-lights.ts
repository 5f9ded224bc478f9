/**
 * Page function of the physical-shading light test (window.structuralColor): structures that
 * StructuralPhysicalMaterial looks up once per light, on a sphere (64², float read-back, linear,
 * no environment, no tone mapping), under one spot, two point and one directional light, each
 * alone and all four together. three.js's direct lighting adds up over lights, so the render
 * with all four equals the sum of the four single-light renders, to float rounding, only if
 * every light is shaded with its own structure term.
 */
import * as THREE from 'three';
import { renderContext } from '../../src/apps/harness/harness.js';
import { StructuralPhysicalMaterial, createCompactDiscMaterial, createPhysicalFilmMaterial } from '../../src/three/index.js';
import type { StructuralColorMaterial } from '../../src/three/index.js';

export function pbrLightsAddUp(size = 64): { cases: Array<{ name: string; maxSumDiff: number; maxValue: number; lightsDiffer: number }>; errors: string[] } {
  const c = renderContext(), r = c.renderer;
  const before = c.errors.length;
  const geo = new THREE.SphereGeometry(1, 48, 24);
  const lights = (): THREE.Light[] => {
    const spot = new THREE.SpotLight(0xffe0c0, 30, 0, 0.9, 0.3, 2);
    spot.position.set(-1.8, 1.6, 2.4);
    const p1 = new THREE.PointLight(0xc0d0ff, 12, 0, 2);
    p1.position.set(1.7, -0.8, 2.2);
    const p2 = new THREE.PointLight(0xffffff, 8, 0, 2);
    p2.position.set(0.3, 2.2, 1.6);
    const d = new THREE.DirectionalLight(0xfff0e0, 1.5);
    d.position.set(1.2, 0.4, 2.5);
    return [spot, p1, p2, d];
  };
  const render = (mat: THREE.Material, on: boolean[]): Float32Array => {
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(geo, mat));
    lights().forEach((l, i) => { if (on[i]) scene.add(l); });
    const cam = new THREE.PerspectiveCamera(40, 1, 0.1, 10);
    cam.position.set(0, 0, 3.2);
    cam.lookAt(0, 0, 0);
    const rt = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, format: THREE.RGBAFormat });
    const px = new Float32Array(size * size * 4);
    try { r.setRenderTarget(rt); r.clear(); r.render(scene, cam); r.readRenderTargetPixels(rt, 0, 0, size, size, px); } finally { r.setRenderTarget(null); rt.dispose(); }
    return px;
  };
  const entries: Array<[string, () => StructuralColorMaterial, THREE.MeshPhysicalMaterialParameters]> = [
    ['CD, paper model (its own lobe per light)', () => createCompactDiscMaterial({ amplitudes: 'paper' }), { metalness: 1, roughness: 0.3 }],
    ['CD, physically based gratings (orders per light)', () => createCompactDiscMaterial(), { metalness: 1, roughness: 0.3 }],
    ['physical film, perLightOpd (F per light)', () => createPhysicalFilmMaterial({ nFilm: 1.33, thicknessMaxNm: 500 }), { color: 0x202020, roughness: 0.25 }],
  ];
  const cases: Array<{ name: string; maxSumDiff: number; maxValue: number; lightsDiffer: number }> = [];
  for (const [name, make, base] of entries) {
    const structureMaterial = make();
    const m = new StructuralPhysicalMaterial({ ...base, structure: structureMaterial, perLightOpd: true });
    const all = render(m, [true, true, true, true]);
    const singles = [0, 1, 2, 3].map((k) => render(m, [0, 1, 2, 3].map((j) => j === k)));
    let maxSumDiff = 0, maxValue = 0, lightsDiffer = 0;
    for (let i = 0; i < all.length; i++) {
      if (i % 4 === 3) continue;
      const sum = singles[0][i] + singles[1][i] + singles[2][i] + singles[3][i];
      maxSumDiff = Math.max(maxSumDiff, Math.abs(all[i] - sum));
      maxValue = Math.max(maxValue, all[i]);
      // the two point lights draw different pixels: their terms are not one light's
      lightsDiffer = Math.max(lightsDiffer, Math.abs(singles[1][i] - singles[2][i]));
    }
    cases.push({ name, maxSumDiff, maxValue, lightsDiffer });
    m.dispose(); structureMaterial.dispose();
  }
  geo.dispose();
  return { cases, errors: c.errors.slice(before) };
}
