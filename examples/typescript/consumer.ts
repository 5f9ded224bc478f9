// Type-checked against the shipped declarations (tsc --noEmit -p .): the public API as a
// TypeScript user sees it.
import * as THREE from 'three';
import { buildFresnelFilmReflectanceTexture, buildReflectanceTexture, buildThicknessMap, ParameterError, type AmplitudeModel, type TextureData } from 'structural-color';
import {
  StructuralColorMaterial, createCompactDiscMaterial, createPhysicalFilmMaterial, createThinFilmMaterial, createMorphoWingMaterial,
  type StructuralColorMaterialOptions,
} from 'structural-color/three';

const r: TextureData = buildReflectanceTexture({ illuminant: 'D65' });
const f: TextureData = buildFresnelFilmReflectanceTexture({ nFilm: 1.33, nOutside: 1, nSubstrate: 1, opdMaxNm: 5000, illuminant: 'D65' });
const map: TextureData = buildThicknessMap('swirl');
const amplitudes: AmplitudeModel = 'physical';
const options: StructuralColorMaterialOptions = { illuminant: 'D65', mirrorLights: true };
const film: StructuralColorMaterial = createThinFilmMaterial({ thicknessMap: map, nFilm: 1.33 });
const fromTexture = new THREE.DataTexture(new Float32Array(16 * 16 * 4).fill(0.5), 16, 16, THREE.RGBAFormat, THREE.FloatType);
film.globalMap = fromTexture;
const materials: THREE.Material[] = [film.clone(), new StructuralColorMaterial(options), createCompactDiscMaterial(), createPhysicalFilmMaterial({ thicknessMaxNm: 400 }), createMorphoWingMaterial()];
const mesh = new THREE.Mesh(new THREE.SphereGeometry(), film);
try { film.strength = -1; } catch (e) { if (e instanceof ParameterError) console.log(e.parameter); }
export { r, f, amplitudes, materials, mesh };
