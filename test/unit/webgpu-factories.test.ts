// structural-color/webgpu's structure factories without a GPU: the entry's built module graph
// imports only 'three/webgpu' and 'three/tsl' at run time; each factory builds the structure
// structural-color/three's does, drawn by a StructuralColorNodeMaterial that owns it;
// StructuralPhysicalNodeMaterial co-owns it; the setters take either entry's materials.
import test from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import * as gpu from '../../src/webgpu/index.js';
import * as three from '../../src/three/index.js';
import { buildOpalDomainMap, JEWEL_BEETLE_STACK, OIL_SLICK_FILM, ParameterError, thicknessMapFromGrey } from '../../src/core/index.js';

const refuses = (fn: () => unknown, parameter: string) => assert.throws(fn, (e: unknown) => e instanceof ParameterError && e.parameter === parameter, parameter);

/** The bare module names a built entry imports at run time (its whole module graph bundled, every 'three' module external). */
async function runtimeImports(entry: string): Promise<string[]> {
  const file = fileURLToPath(new URL(`../../dist/${entry}`, import.meta.url));
  assert.ok(existsSync(file), `${file} is missing: run \`npm run build\` first`);
  const r = await build({ entryPoints: [file], bundle: true, write: false, metafile: true, format: 'esm', platform: 'browser', logLevel: 'silent', external: ['three', 'three/*'] });
  const out = new Set<string>();
  for (const input of Object.values(r.metafile.inputs)) for (const i of input.imports) if (i.external) out.add(i.path);
  return [...out].sort();
}

test("the built structural-color/webgpu imports only 'three/webgpu' and 'three/tsl' at run time (structural-color/three imports 'three')", async () => {
  const imports = await runtimeImports('webgpu/index.js');
  console.log(`# dist/webgpu/index.js imports ${imports.join(', ')}`);
  assert.deepEqual(imports, ['three/tsl', 'three/webgpu']);
  // the same walk finds 'three' where it is imported
  assert.ok((await runtimeImports('three/index.js')).includes('three'));
});

/** Options for the factories that need some. */
const ARGS: Record<string, unknown[]> = {
  createPhysicalMultilayerMaterial: [{ stack: JEWEL_BEETLE_STACK }],
  createCombinedMaterial: [{ element: { kind: 'film', film: { nFilm: 1.5, nSubstrate: 1, thicknessNm: 300 } }, waves: 2 }],
  createMultilayerPresetMaterial: [JEWEL_BEETLE_STACK],
  createSubstrateFilmMaterial: [OIL_SLICK_FILM],
  createOpalMaterial: [{ domainMap: buildOpalDomainMap({ size: 16, domains: 4 }) }],
};

test("every factory of the webgpu entry is structural-color/three's (same name, options, structure), drawn by a StructuralColorNodeMaterial that owns it", () => {
  const names = Object.keys(gpu).filter((k) => /^create\w+Material$/.test(k));
  assert.ok(names.length >= 16, names.join());
  for (const name of names) {
    const make = (entry: Record<string, unknown>) => (entry[name] as (...a: unknown[]) => { structure: three.Structure; ownsStructure: boolean; dispose(): void })(...(ARGS[name] ?? []));
    assert.equal(typeof (three as Record<string, unknown>)[name], 'function', `structural-color/three has ${name}`);
    const n = make(gpu), w = make(three);
    try {
      assert.ok(n instanceof gpu.StructuralColorNodeMaterial, name);
      assert.equal(n.ownsStructure, true, name);
      const a = n.structure, b = w.structure;
      assert.equal(a.kind, b.kind, name);
      assert.deepEqual(a.defines, b.defines, name);
      assert.deepEqual(a.components.map((c) => [c.scaleNm, c.waves, c.axis, c.useGlobalMap]), b.components.map((c) => [c.scaleNm, c.waves, c.axis, c.useGlobalMap]), name);
      assert.deepEqual([a.reflectanceTexture.name, a.reflectanceTexture.width, a.reflectanceTexture.height], [b.reflectanceTexture.name, b.reflectanceTexture.width, b.reflectanceTexture.height], name);
      assert.equal(a.illuminant, b.illuminant, name);
    } finally { n.dispose(); w.dispose(); }
  }
});

test("the node factory material's shading: the factory's defaults, its options checked, an opal blended as StructuralColorMaterial blends it", () => {
  const disc = gpu.createCompactDiscMaterial({ strength: 2 });
  assert.equal(disc.strength, 2);
  assert.equal(disc.envMapIntensity, 1);
  disc.dispose();
  const film = gpu.createThinFilmMaterial({ shininess: 40, mirrorLights: true, opacity: 0.5, transparent: true, side: 2, unclipped: true });
  assert.deepEqual([film.shininess, film.mirrorLights, film.opacity, film.transparent, film.side, film.unclipped], [40, true, 0.5, true, 2, true]);
  // premultiplied, as StructuralColorMaterial: colour + what is behind × (1 − opacity)
  assert.deepEqual([film.blending, film.blendSrc, film.blendDst], [5, 201, 205]); // CustomBlending, OneFactor, OneMinusSrcAlphaFactor
  film.dispose();
  const opal = gpu.createOpalMaterial({ domainMap: buildOpalDomainMap({ size: 16, domains: 4 }) });
  assert.deepEqual([opal.transparent, opal.opacity, opal.depthWrite, opal.shininess, opal.mirrorLights], [true, 0, false, 80, true]);
  opal.dispose();
  refuses(() => gpu.createThinFilmMaterial({ shading: 'per-vertex' }), 'shading');
  refuses(() => gpu.createThinFilmMaterial({ opacity: 2 }), 'opacity');
  refuses(() => gpu.createThinFilmMaterial({ side: 7 as never }), 'side');
  refuses(() => gpu.createThinFilmMaterial({ envMapIntensity: -1 }), 'envMapIntensity');
  refuses(() => gpu.createThinFilmMaterial({ strength: 1000 }), 'strength');
  refuses(() => gpu.createThinFilmMaterial({ amplitudes: 'paper', mode: 'spectral' }), 'structure');
  refuses(() => gpu.createThinFilmMaterial({ mode: 'spectral' }), 'mode'); // the physical film (the default) has no spectral mode option
});

/** Counts 'dispose' events of every texture among a structure's uniforms. */
function disposals(s: three.Structure): () => number {
  let n = 0;
  for (const u of Object.values(s.uniforms)) if ((u.value as { isTexture?: boolean })?.isTexture) (u.value as { addEventListener(t: string, f: () => void): void }).addEventListener('dispose', () => { n++; });
  return () => n;
}

test('ownership: the factory material frees its structure; StructuralPhysicalNodeMaterial co-owns it; a Structure given is the caller\'s', () => {
  const film = gpu.createPhysicalFilmMaterial({ thicknessMaxNm: 500 });
  const freed = disposals(film.structure!);
  const physical = new gpu.StructuralPhysicalNodeMaterial({ structure: film });
  assert.equal(physical.structure, film.structure);
  assert.equal(physical.ownsStructure, true);
  physical.dispose();
  assert.ok(freed() > 0, 'the co-owner frees the structure');
  film.dispose();
  const alone = gpu.createPhysicalFilmMaterial({ thicknessMaxNm: 500 });
  const freedAlone = disposals(alone.structure!);
  alone.dispose();
  assert.ok(freedAlone() > 0, 'the factory material frees its structure');
  // the paper's shading on a factory material takes its shading and shares its ownership
  const disc = gpu.createCompactDiscMaterial();
  disc.strength = 3;
  const twin = new gpu.StructuralColorNodeMaterial({ structure: disc });
  assert.deepEqual([twin.structure === disc.structure, twin.ownsStructure, twin.strength], [true, true, 3]);
  twin.dispose(); disc.dispose();
  const bare = gpu.createThinFilmMaterial();
  const held = new gpu.StructuralPhysicalNodeMaterial({ structure: bare.structure });
  assert.equal(held.ownsStructure, false);
  held.dispose(); bare.dispose();
});

test("the setters act on either entry's factory materials and on structures, and refuse anything else naming it", () => {
  const a = gpu.createPhysicalFilmMaterial({ thicknessMaxNm: 500 }), b = three.createPhysicalFilmMaterial({ thicknessMaxNm: 500 });
  gpu.setPhysicalFilmThickness([a, b.structure], thicknessMapFromGrey(1, 1, [0.5], 'half'), 100, 300);
  assert.deepEqual([a.structure!.thicknessMaxNm, b.structure.thicknessMaxNm], [300, 300]);
  gpu.setPhysicalFilmIndices([a, b], { nFilm: 1.45 });
  assert.deepEqual([a.structure!.nFilm, b.structure.nFilm], [1.45, 1.45]);
  refuses(() => gpu.setPhysicalFilmIndices([{} as never], { nFilm: 1.4 }), 'materials[0]');
  const paper = gpu.createThinFilmMaterial({ amplitudes: 'paper' });
  gpu.setFilmIndex(paper, 1.5);
  assert.equal(paper.structure!.nFilm, 1.5);
  refuses(() => gpu.setFilmIndex({ structure: null } as never, 1.5), 'material');
  const stack = gpu.createPhysicalMultilayerMaterial({ stack: JEWEL_BEETLE_STACK });
  const thinner = { ...JEWEL_BEETLE_STACK, repeat: 4 };
  gpu.setPhysicalMultilayerStack([stack], thinner);
  assert.equal(stack.structure!.stack, thinner);
  const opal = gpu.createOpalMaterial({ domainMap: buildOpalDomainMap({ size: 16, domains: 4 }) });
  const scale = opal.structure!.components[0].scaleNm;
  gpu.setOpalLattice(opal, { sphereDiameterNm: 300, nSphere: 1.45, nMatrix: 1 });
  assert.ok(opal.structure!.components[0].scaleNm > scale);
  refuses(() => gpu.setOpalLattice(opal, { sphereDiameterNm: 20, nSphere: 1.45, nMatrix: 1 }), 'sphereDiameterNm');
  for (const m of [a, b, paper, stack, opal]) m.dispose();
});

test('physical shading reads a film\'s and a multilayer\'s change from the bare base: REFLECTANCE_CHANGE on WebGL, the change uniforms under the levels\' names on the node material; not for two components or a structure\'s own lobe', () => {
  const cases: Array<[string, () => three.StructuralColorMaterial, 'auto' | 'structure', boolean]> = [
    ['physical film', () => three.createPhysicalFilmMaterial({ nFilm: 1.33, nSubstrate: 1.5 }), 'auto', true],
    ['jewel beetle, physical (no footprint levels: the plain table)', () => three.createJewelBeetleMaterial({ amplitudes: 'physical' }), 'auto', true],
    ['physical film with the structure\'s own lobe', () => three.createPhysicalFilmMaterial({ nFilm: 1.33, nSubstrate: 1.5 }), 'structure', false],
    ['paper-model CD (two components)', () => three.createCompactDiscMaterial({ amplitudes: 'paper' }), 'auto', false],
    ['paper film (equal waves)', () => three.createThinFilmMaterial({ amplitudes: 'paper' }), 'auto', false],
  ];
  for (const [name, make, lobe, reads] of cases) {
    const gl = new three.StructuralPhysicalMaterial({ structure: make(), structureLobe: lobe });
    assert.equal('REFLECTANCE_CHANGE' in (gl.defines ?? {}), reads, `${name}: WebGL define`);
    const s = gl.structure!;
    const node = new gpu.StructuralPhysicalNodeMaterial({ structure: s, structureLobe: lobe });
    const u = node.structureUniforms;
    for (const [name2, change] of [['uReflectance', 'uReflectanceChange'], ['uReflectancePrefiltered', 'uReflectanceChangePrefiltered'], ['uReflectancePrefiltered3D', 'uReflectanceChangePrefiltered3D']]) {
      assert.equal(u[name2], reads ? s.uniforms[change] : s.uniforms[name2], `${name}: the node material's ${name2}`);
    }
    if (reads) assert.ok(s.uniforms.uReflectanceChange.value, `${name}: the change's table exists`);
    gl.dispose(); node.dispose(); s.dispose();
  }
});
