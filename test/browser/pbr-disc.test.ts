/**
 * StructuralPhysicalMaterial beyond glTF: a compact disc (createCompactDiscMaterial: two
 * gratings × sinc²) on a plain RingGeometry with no tangents, its tracks from the circular
 * direction option (point light and camera above the disc on opposite sides, 128², float
 * read-back); clone()/copy(); bad parameters; the physically based CD's float32 copy of the PMREM.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { call, hsv, session } from './helpers.js';

interface Render { width: number; height: number; rgba: number[]; errors: string[] }
let s: HarnessSession;
before(async () => { s = await session(); });
after(async () => { await s?.close(); });

function stats(r: Render): { covered: number; saturated: number; hueBins: number; asymmetry: number } {
  const W = r.width, H = r.height;
  const rgb = (i: number) => [0, 1, 2].map((k) => Math.min(1, Math.max(0, r.rgba[4 * i + k])));
  let covered = 0, saturated = 0, diff = 0, pairs = 0;
  const bins = new Set<number>();
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
    const i = y * W + x;
    if (r.rgba[4 * i + 3] < 0.5) continue;
    covered++;
    const c = rgb(i);
    const [h, sat, v] = hsv(c[0] * 255, c[1] * 255, c[2] * 255);
    if (v > 0.1 && sat > 0.5) { saturated++; bins.add(Math.floor(h / 30)); }
    const j = y * W + (W - 1 - x); // the mirror image: light, camera and disc are symmetric about x = 0
    if (r.rgba[4 * j + 3] >= 0.5) { const d = rgb(j); diff += Math.abs(c[0] - d[0]) + Math.abs(c[1] - d[1]) + Math.abs(c[2] - d[2]); pairs++; }
  }
  return { covered, saturated, hueBins: bins.size, asymmetry: diff / pairs / 3 };
}

test('a CD material on a plain RingGeometry shows its tracks with the circular direction (no hand-made tangents)', async (t) => {
  const circular = stats(await call<Render>(s, 'pbrDiscRing', { direction: 'circular', size: 128 }));
  const none = stats(await call<Render>(s, 'pbrDiscRing', { direction: 'tangent', size: 128 })); // the ring has no tangent attribute
  t.diagnostic(`circular: ${JSON.stringify(circular)}; without tangents: ${JSON.stringify(none)}`);
  // measured: circular 1549 saturated pixels of 9014 in 12 hue bins of 30°, mirror asymmetry 0.0001; without tangents 781
  assert.ok(circular.saturated > 0.1 * circular.covered, `diffraction colours on ${circular.saturated} of ${circular.covered} pixels`);
  assert.ok(circular.hueBins >= 9, `${circular.hueBins} hue bins`);
  assert.ok(circular.saturated > 1.4 * none.saturated, `circular tracks ${circular.saturated} vs the tangent-less fallback ${none.saturated}`);
  assert.ok(circular.asymmetry < 0.0003, `circular tracks are symmetric about the light's plane: ${circular.asymmetry.toFixed(4)}`);
  // the uv direction (the ring's planar uvs: straight tracks along u) compiles and draws too
  const uv = await call<Render>(s, 'pbrDiscRing', { direction: 'uv', size: 64 });
  assert.deepEqual(uv.errors, []);
  const u = stats(uv);
  assert.ok(u.covered > 1000 && u.saturated > 0, `uv direction: ${JSON.stringify(u)}`);
  assert.deepEqual(s.pageErrors, []);
});

test('clone() (three.js: constructor without arguments, then copy()) keeps the structure, strength and direction', async () => {
  const r = await call<any>(s, 'pbrCloneCheck');
  assert.equal(r.isStructural, true);
  assert.equal(r.type, 'MeshPhysicalMaterial');
  assert.equal(r.sameStructure, true);
  assert.ok(Math.abs(r.strength - 0.7) < 1e-9);
  assert.equal(r.direction, 'circular');
  assert.deepEqual(r.center, [1, 2, 3]);
  assert.ok(r.defines.includes('STRUCTURAL_COLOR') && r.defines.includes('STRUCTURE_DIR_CIRCULAR') && r.defines.includes('STRUCTURE_OWN_LOBE'), r.defines.join());
});

test('bad parameters throw ParameterError naming the parameter and its range', async () => {
  const r = await call<Record<string, string>>(s, 'pbrBadParameters');
  assert.match(r.structureStrength, /structureStrength.*\[0, 1\].*1\.5/);
  assert.match(r.structureDirection, /structureDirection/);
  assert.match(r.structure, /structure.*StructuralColorMaterial/);
  assert.match(r.structureAxis, /structureAxis.*non-zero/);
});

test('replacing the structure of a drawn material rebinds it: CD → DVD renders as a fresh DVD material', async (t) => {
  const r = await call<{ vsBefore: number; vsFresh: number }>(s, 'pbrStructureSwap', 64);
  t.diagnostic(JSON.stringify(r));
  assert.ok(r.vsBefore > 1e-3, `the swap changes the render: ${r.vsBefore}`);
  assert.ok(r.vsFresh < 1e-6, `and equals a fresh DVD material's: ${r.vsFresh}`);
});

test('StructuralColorMaterial takes the circular direction too: its CD on the RingGeometry shows the tracks', async (t) => {
  const circular = stats(await call<Render>(s, 'colorMaterialDiscRing', { direction: 'circular', size: 128 }));
  const none = stats(await call<Render>(s, 'colorMaterialDiscRing', { direction: 'tangent', size: 128 }));
  t.diagnostic(`circular: ${JSON.stringify(circular)}; without tangents: ${JSON.stringify(none)}`);
  assert.ok(circular.saturated > 0.1 * circular.covered, `diffraction colours on ${circular.saturated} of ${circular.covered} pixels`);
  assert.ok(circular.hueBins >= 9, `${circular.hueBins} hue bins`);
  assert.ok(circular.saturated > 1.4 * none.saturated, `circular tracks ${circular.saturated} vs the tangent-less fallback ${none.saturated}`);
});

test('the glTF plugin reads iridescenceFactor and texture as the blend, the thickness range, the base, and KHR_materials_anisotropy as the direction', async () => {
  for (const metal of [false, true]) {
    const r = await call<any>(s, 'pbrPluginInspect', { metal });
    assert.equal(r.isStructural, true);
    assert.equal(r.hasStructure, true);
    assert.equal(r.name, 'aniso-film');
    assert.ok(Math.abs(r.strength - 0.8) < 1e-6, `strength ${r.strength}`);
    assert.equal(r.strengthMap, true);
    assert.equal(r.threeIridescence, 0, "three.js's own film is off");
    assert.equal(r.direction, 'uv');
    assert.ok(Math.abs(r.rotation - 0.3) < 1e-6, `rotation ${r.rotation}`);
    assert.equal(r.directionMap, true);
    assert.ok(Math.abs(r.anisotropy - 0.5) < 1e-6, 'the glTF anisotropy itself is kept');
    assert.equal(r.metalness, metal ? 1 : 0);
    assert.ok(Math.abs(r.roughness - 0.3) < 1e-6);
    assert.equal(r.thicknessMaxNm, 450);
    const c = r.converted[0];
    assert.deepEqual([c.thicknessMinNm, c.thicknessMaxNm], [150, 450]);
    assert.ok(Math.abs(c.nFilm - 1.45) < 1e-6);
    if (metal) assert.equal(c.substrate.kind, 'metal');
    else { assert.equal(c.substrate.kind, 'dielectric'); assert.ok(Math.abs(c.substrate.n - 1.6) < 1e-6); }
  }
});

test("a physically based CD's environment orders read a float32 copy of the PMREM from the second draw on: the same pixels, one texture more, shared by a second material", async (t) => {
  const r = await call<{ maxDiff: number; meanDiff: number; mean: number; textures: number[]; errors: string[] }>(s, 'pbrGratingEnvironmentCopy', 96);
  t.diagnostic(JSON.stringify(r));
  assert.deepEqual(r.errors, []);
  assert.ok(r.mean > 0.02, `the disc is lit: mean ${r.mean}`);
  // the copy holds the PMREM's texels at every level and is sampled with the same filter (measured 9.5e-7: float rounding)
  assert.ok(r.maxDiff <= 3e-6, `frame 3 against frame 1: max |Δrgb| ${r.maxDiff}`);
  const [first, second, third, shared] = r.textures;
  assert.equal(second, first + 1, `the copy is made on the second draw: textures ${r.textures}`);
  assert.equal(third, second);
  assert.equal(shared, third, 'a second material under the same environment binds the same copy');
});
