/**
 * glTF KHR_materials_iridescence → StructuralColorMaterial (physical mode): a two-mesh asset
 * written by three.js's GLTFExporter in the page (one iridescent material with a thickness
 * texture, one plain), saved to a temporary .glb and loaded back through loadIridescentGltf;
 * the iridescent mesh's material, its film parameters and its rendered colour (against the CPU
 * Airy model), the plain mesh left alone, and the bad-input paths.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { airyFilmReflectanceSpectrum, fresnelPower, parseIlluminant, spectrumToXYZ, xyzToLinearSRGB } from '../../src/core/index.js';
import { call, decodePng, deltaE, pixel, session } from './helpers.js';

let s: HarnessSession;
let glbB64: string;
const dir = mkdtempSync(join(tmpdir(), 'sc-gltf-'));
before(async () => {
  s = await session();
  // the fixture: written by the page's GLTFExporter, stored as a file, read back from disk
  const b64 = await call<string>(s, 'exportIridescentFixture', { nFilm: 1.9, thicknessMinNm: 200, thicknessMaxNm: 600, thicknessG: 128, ior: 1.5 });
  writeFileSync(join(dir, 'iridescent-pair.glb'), Buffer.from(b64, 'base64'));
  glbB64 = readFileSync(join(dir, 'iridescent-pair.glb')).toString('base64');
});
after(async () => { await s?.close(); });

const G = 128 / 255;

test('the iridescent mesh gets a StructuralColorMaterial with the extension\'s n_film and thickness range; the plain mesh is left alone', async () => {
  const bytes = Buffer.from(glbB64, 'base64');
  assert.equal(bytes.subarray(0, 4).toString('latin1'), 'glTF');
  const json = JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString('utf8'));
  assert.ok(json.extensionsUsed.includes('KHR_materials_iridescence'));
  const r = await call<any>(s, 'inspectIridescentGltf', glbB64);
  assert.equal(r.error, null);
  const film = r.meshes.find((m: any) => m.name === 'film'), plain = r.meshes.find((m: any) => m.name === 'plain');
  assert.equal(film.structural, true);
  assert.equal(film.thicknessMinNm, 200);
  assert.equal(film.thicknessMaxNm, 600);
  assert.equal(plain.structural, false);
  assert.equal(plain.type, 'MeshStandardMaterial');
  assert.equal(r.untouched, 1);
  assert.equal(r.replaced.length, 1);
  const x = r.replaced[0];
  assert.ok(Math.abs(x.nFilm - 1.9) < 1e-6);
  assert.deepEqual([x.thicknessMinNm, x.thicknessMaxNm], [200, 600]);
  assert.deepEqual(x.substrate, { kind: 'dielectric', n: 1.5 });
  // the thickness texture's G channel (R = 0 and B = 255 are decoys) became the map
  assert.deepEqual(x.mapSize, [4, 4]);
  assert.ok(Math.abs(x.mapFirstTexel[1] - G) < 1e-6, `map G ${x.mapFirstTexel[1]}`);
  assert.match(r.notes[0], /1 iridescent mesh material/);
  assert.deepEqual(s.pageErrors, []);
});

test('the replaced material renders the thin film: flat-patch read-back within ΔE2000 1 of the CPU Airy model', async () => {
  const d = 200 + G * (600 - 200);
  for (const thetaDeg of [0, 40]) {
    const r = await call<{ rgb: number[]; errors: string[] }>(s, 'renderGltfMeshPatch', glbB64, 'film', thetaDeg, { illuminant: 'E', materialOverrides: { unclipped: true, lightPath: 'exact' } });
    assert.deepEqual(r.errors, []);
    const cos = Math.cos((thetaDeg * Math.PI) / 180);
    const gpu = r.rgb.map((v) => v / cos);
    const cpu = xyzToLinearSRGB(spectrumToXYZ(airyFilmReflectanceSpectrum({ nOutside: 1, nFilm: 1.9, nSubstrate: 1.5, thicknessNm: d }, cos), parseIlluminant('E')));
    const de = deltaE(gpu, cpu, 'E');
    console.log(`# glTF film ${d.toFixed(1)} nm at ${thetaDeg}°: GPU ${gpu.map((v) => v.toFixed(4))} CPU ${cpu.map((v) => v.toFixed(4))} ΔE2000 ${de.toFixed(3)}`);
    assert.ok(de < 1, `ΔE ${de}`);
    // and it is coloured (a grey would mean the film was lost)
    assert.ok((Math.max(...gpu) - Math.min(...gpu)) / Math.max(...gpu) > 0.2, `chroma ${gpu}`);
  }
});

test('metallic base: the substrate becomes a complex index that keeps the base colour\'s F0', async () => {
  const b64 = await call<string>(s, 'exportIridescentFixture', { metalF0: 0.5, thicknessG: null, thicknessMaxNm: 300 });
  const r = await call<any>(s, 'inspectIridescentGltf', b64);
  assert.equal(r.error, null);
  const sub = r.replaced[0].substrate;
  assert.equal(sub.kind, 'metal');
  assert.ok(Math.abs(sub.f0 - 0.5) < 1e-3);
  assert.ok(sub.n.im > 0);
  assert.ok(Math.abs(fresnelPower(1, sub.n, 1).R - 0.5) < 1e-3, 'F0 of the chosen index');
  // no thickness texture: a uniform film of the maximum (spec), no map
  assert.equal(r.replaced[0].mapSize, null);
  assert.equal(r.meshes.find((m: any) => m.name === 'film').thicknessMaxNm, 300);
});

test('bad input: not glTF, no iridescent material, out-of-range extension values name the parameter', async () => {
  const notGltf = await call<any>(s, 'inspectIridescentGltf', Buffer.from('solid cube\nendsolid\n').toString('base64'));
  assert.equal(notGltf.parameter, 'file');
  assert.match(notGltf.error, /not a glTF asset/);
  const png = await call<any>(s, 'inspectIridescentGltf', Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0]).toString('base64'));
  assert.equal(png.parameter, 'file');
  const wrongVersion = await call<any>(s, 'inspectIridescentGltf', Buffer.from(JSON.stringify({ asset: { version: '1.0' } })).toString('base64'));
  assert.match(wrongVersion.error, /asset\.version/);
  // a plain asset loads, unchanged, and says so
  const plain = await call<any>(s, 'inspectIridescentGltf', await call<string>(s, 'exportIridescentFixture', { iridescent: false }));
  assert.equal(plain.error, null);
  assert.equal(plain.replaced.length, 0);
  assert.equal(plain.meshes.length, 1);
  assert.match(plain.notes.join(' '), /no material uses KHR_materials_iridescence/);
  // out-of-range values, edited into the .gltf JSON
  const gltf = JSON.parse(Buffer.from(await call<string>(s, 'exportIridescentFixture', { binary: false }), 'base64').toString('utf8'));
  const i = gltf.materials.findIndex((m: any) => m.extensions?.KHR_materials_iridescence);
  assert.ok(i >= 0);
  for (const [field, value] of [['iridescenceIor', 0.5], ['iridescenceThicknessMaximum', -10], ['iridescenceFactor', 2], ['iridescenceThicknessMinimum', 'thin']] as const) {
    const edited = structuredClone(gltf);
    edited.materials[i].extensions.KHR_materials_iridescence[field] = value;
    const r = await call<any>(s, 'inspectIridescentGltf', Buffer.from(JSON.stringify(edited)).toString('base64'));
    assert.equal(r.parameter, `materials[${i}].extensions.KHR_materials_iridescence.${field}`, JSON.stringify(r));
    assert.match(r.error, /must be a number in/);
  }
  assert.deepEqual(s.pageErrors, []);
});

test('viewer: a .glb chosen through the file input is shown and reported; a non-glTF file gives a clear error', async () => {
  const page = await s.browser.newPage({ viewport: { width: 320, height: 240 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  try {
    await page.goto(`${s.server.url}viewer/index.html`);
    await page.waitForFunction(() => /soap-bubble/.test(document.getElementById('status')?.textContent ?? ''), undefined, { timeout: 120_000 });
    const labels = await page.$$eval('.lil-gui .lil-name', (els) => els.map((e) => e.textContent));
    assert.ok(labels.includes('open .glb (or drop one)'));
    await page.setInputFiles('input[type=file]', join(dir, 'iridescent-pair.glb'));
    await page.waitForFunction(() => /iridescent-pair\.glb: 1 iridescent mesh material/.test(document.getElementById('status')?.textContent ?? ''), undefined, { timeout: 60_000 });
    // a few frames of the asset (a shader error would show up as a console error)
    await page.waitForTimeout(300);
    if (process.env.SC_GLTF_SHOT) await page.screenshot({ path: process.env.SC_GLTF_SHOT });
    await page.setInputFiles('input[type=file]', { name: 'notes.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('hello') });
    await page.waitForFunction(() => document.getElementById('status')?.className === 'error', undefined, { timeout: 60_000 });
    assert.match(await page.textContent('#status') ?? '', /^file: "notes\.glb": file is not a glTF asset/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('thickness minimum above the maximum (allowed by the spec\'s mix): the texture runs backwards, same thicknesses', async () => {
  const r = await call<any>(s, 'inspectIridescentGltf', await call<string>(s, 'exportIridescentFixture', { nFilm: 1.9, thicknessMinNm: 600, thicknessMaxNm: 200, thicknessG: 64 }));
  assert.equal(r.error, null);
  const film = r.meshes.find((m: any) => m.name === 'film');
  assert.deepEqual([film.thicknessMinNm, film.thicknessMaxNm], [200, 600]);
  // d = mix(600, 200, 64/255) = 200 + (1 − 64/255) · 400: stored t = 1 − 64/255
  assert.ok(Math.abs(r.replaced[0].mapFirstTexel[1] - (1 - 64 / 255)) < 1e-6);
});

test('renderGltf (page side of render --gltf): the asset framed in a PNG, the film plane coloured, the plain plane red', async () => {
  const r = await call<{ pngBase64: string; width: number; height: number; notes: string[]; errors: string[] }>(s, 'renderGltf', glbB64, { width: 128, height: 64, cameraAzimuthDeg: 0, cameraElevationDeg: 0 });
  assert.deepEqual(r.errors, []);
  const img = decodePng(r.pngBase64);
  assert.deepEqual([img.width, img.height], [128, 64]);
  // film at x = −1.5 (left half), plain red at x = +1.5 (right half), camera on +z
  const [lr, lg, lb] = pixel(img, 36, 32), [rr, rg, rb] = pixel(img, 92, 32);
  assert.ok(rr > 150 && rr - rg > 60 && rr - rb > 60, `plain plane red: ${[rr, rg, rb]}`);
  const bg = pixel(img, 64, 2);
  assert.ok(Math.abs(lr - bg[0]) + Math.abs(lg - bg[1]) + Math.abs(lb - bg[2]) > 20, `film plane drawn: ${[lr, lg, lb]} vs background ${bg}`);
});
