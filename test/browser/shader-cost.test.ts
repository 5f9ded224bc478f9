/**
 * `bench --only cost` on a few rows (the page's final shaders through glslang and spirv-opt):
 * every row samples a texture and does arithmetic, three.js's plain physical shader has about
 * the instruction count measured, its iridescence costs more, the structural rows on three.js's
 * physical shading cost more than the shading alone, and the per-light film counts a fetch per
 * light once its light loops are written out. The same programs compiled for an Adreno 630 by
 * Mesa's ir3 compiler and for a Mali-G52 by its Bifrost compiler: three.js's iridescence costs
 * about twice its plain shading on both, a film through three.js's physical shading stays below
 * that on the Adreno, and the default physical film (one lookup per pixel) on the Mali too,
 * without spilling. Needs the harness build (npm run build), glslang-tools and spirv-tools
 * (scripts/ensure-shader-tools.sh) and Mesa's compilers (scripts/ensure-gpu-compilers.sh), all of
 * which `npm test` sets up.
 */
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { HarnessSession } from '../../src/apps/node/browser.js';
import { benchShaderCost, type ShaderCostRow } from '../../src/apps/cli/bench-cost.js';
import { session } from './helpers.js';

let s: HarnessSession;
let rows: ShaderCostRow[];
const row = (name: string) => { const r = rows.find((x) => x.row === name); assert.ok(r, `row ${name}`); return r; };

before(async () => {
  s = await session();
  rows = await benchShaderCost(s, { rows: ['film paper, per-light OPD', 'physical shading: film physical', 'cd', 'physical shading: film physical, mirror value'], gpu: true });
});
after(async () => { await s?.close(); });

test('the chosen rows and the two three.js baselines, each with samples and arithmetic', () => {
  assert.deepEqual(rows.map((r) => r.row), ['three-physical', 'three-iridescence', 'film paper, per-light OPD', 'cd', 'physical shading: film physical', 'physical shading: film physical, mirror value']);
  for (const r of rows) {
    assert.ok(r.fragment.samples >= 1, `${r.row}: samples ${r.fragment.samples}`);
    assert.ok(r.fragment.arithmetic > 50 && r.fragment.total > r.fragment.arithmetic + r.fragment.samples, `${r.row}: arithmetic ${r.fragment.arithmetic}, total ${r.fragment.total}`);
    assert.equal(r.fragment.loops, 0, `${r.row}: every loop of these shaders has a constant trip count`);
    assert.ok(r.vertex.total > 10, `${r.row}: vertex shader counted`);
    assert.equal(Object.values(r.fragment.samplesByTexture).reduce((x, y) => x + y, 0), r.fragment.samples, `${r.row}: every sample traced to its texture`);
  }
});

test('three.js plain physical near the measured count; its iridescence costs more', () => {
  const base = row('three-physical').fragment, irid = row('three-iridescence').fragment;
  // measured: plain 3 samples, 262 arithmetic, 380 total; iridescence 4, 476, 689
  assert.ok(base.arithmetic >= 130 && base.arithmetic <= 530, `plain physical arithmetic ${base.arithmetic}`);
  assert.ok(base.total >= 190 && base.total <= 760, `plain physical total ${base.total}`);
  assert.ok(base.samples >= 2 && base.samples <= 6, `plain physical samples ${base.samples}`);
  assert.ok(irid.arithmetic > 1.3 * base.arithmetic, `iridescence ${irid.arithmetic} vs plain ${base.arithmetic}`);
  assert.equal(irid.samplesByTexture.iridescenceThicknessMap, 1, 'iridescence reads its thickness map once');
  assert.ok((base.samplesByTexture.envMap ?? 0) >= 1, 'the environment map is read');
  assert.equal(row('three-physical').arithmetic_ratio_to_three_physical, 1);
  assert.equal(row('three-iridescence').arithmetic_ratio_to_three_physical, Math.round((1000 * irid.arithmetic) / base.arithmetic) / 1000);
});

test('structure on three.js physical shading adds to it; per-light films fetch per light; targets marked', () => {
  const base = row('three-physical').fragment;
  const phys = row('physical shading: film physical');
  assert.equal(phys.material, 'StructuralPhysicalMaterial');
  assert.ok(phys.fragment.arithmetic > base.arithmetic && phys.fragment.samples > base.samples);
  const film = row('film paper, per-light OPD');
  assert.equal(film.material, 'StructuralColorMaterial');
  // 1 directional + 2 point lights: written out, each light's OPD fetch counts (measured 6 samples against 5 rolled)
  assert.ok(film.fragment.samples > film.fragment_rolled.samples, `samples ${film.fragment.samples} unrolled, ${film.fragment_rolled.samples} rolled`);
  assert.ok(film.fragment.arithmetic > film.fragment_rolled.arithmetic);
  assert.equal(film.target, 'iridescence');
  assert.equal(row('cd').target, '1.5x-physical');
  // the paper-model CD meets its target: measured 319 arithmetic, 1.22× plain physical (target 1.5×)
  assert.equal(row('cd').meets_target, true);
  assert.ok(row('cd').arithmetic_ratio_to_three_physical <= 1.35, `cd: ${row('cd').arithmetic_ratio_to_three_physical}× plain physical`);
  assert.equal(row('three-physical').target, null);
  assert.equal(row('three-physical').meets_target, null);
  for (const r of rows) if (r.target) assert.equal(typeof r.meets_target, 'boolean');
});

test('GPU compilers: every row compiled; iridescence about twice plain physical; physical-shading films below iridescence', () => {
  for (const r of rows) {
    assert.ok(r.adreno630 && r.maliG52, `${r.row}: GPU counts`);
    assert.ok(r.adreno630.instructions > 100 && r.adreno630.samples >= 1 && r.adreno630.fullRegisters >= 1, `${r.row}: ${JSON.stringify(r.adreno630)}`);
    assert.ok(r.maliG52.instructions > 100 && r.maliG52.textureCycles > 0 && r.maliG52.cycles >= r.maliG52.arithmeticCycles, `${r.row}: ${JSON.stringify(r.maliG52)}`);
  }
  const a = (name: string) => row(name).adreno630!, m = (name: string) => row(name).maliG52!;
  // measured: plain physical 521 Adreno instructions, 3 samples, 119 in the preamble; 20.7 Mali cycles, no spills
  assert.ok(a('three-physical').instructions >= 300 && a('three-physical').instructions <= 1000, `plain physical ${a('three-physical').instructions}`);
  assert.equal(a('three-physical').samples, 3);
  assert.ok(a('three-physical').preamble > 20, 'three.js\'s uniform-only work is hoisted into the preamble');
  assert.ok(m('three-physical').cycles >= 10 && m('three-physical').cycles <= 40, `plain physical ${m('three-physical').cycles} Mali cycles`);
  assert.equal(m('three-physical').spills, 0);
  assert.equal(row('three-physical').adreno630_instructions_ratio_to_three_physical, 1);
  assert.equal(row('three-physical').maliG52_cycles_ratio_to_three_physical, 1);
  for (const [k, v] of [['Adreno', row('three-iridescence').adreno630_instructions_ratio_to_three_physical!], ['Mali', row('three-iridescence').maliG52_cycles_ratio_to_three_physical!]] as const)
    assert.ok(v >= 1.5 && v <= 2.5, `iridescence ${v}× plain physical on the ${k} (measured 1.95)`);
  // Adreno: the per-light physical-shading film, measured 690 against iridescence's 1018 (0.68)
  const film = a('physical shading: film physical').instructions / a('three-iridescence').instructions;
  assert.ok(film <= 0.85, `physical-shading film ${film.toFixed(2)}× iridescence on the Adreno`);
  // Mali: the default physical film (one lookup per pixel), measured 25.5 cycles against 40.4 (0.63), nothing spilled
  const mirror = m('physical shading: film physical, mirror value');
  assert.equal(mirror.spills, 0);
  assert.ok(mirror.cycles / m('three-iridescence').cycles <= 0.85, `default physical film ${mirror.cycles} Mali cycles against iridescence's ${m('three-iridescence').cycles}`);
  // a grating's computed micro OPD texel is not encoded and decoded again (component-texel.glsl):
  // the paper-model CD measured 618 Adreno instructions, 656 with the round trip
  assert.ok(a('cd').instructions <= 635, `paper-model CD ${a('cd').instructions} Adreno instructions`);
  // the per-light film reads its table once per light, as in the SPIR-V counts (measured 6)
  assert.equal(a('film paper, per-light OPD').samples, row('film paper, per-light OPD').fragment.samples);
});
