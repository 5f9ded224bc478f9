// The exact `spectrum` commands at the numerical edges, run as a user runs them
// (bin/structural-color.js, built dist/): no null in the JSON, TIR flagged at the
// film/substrate interface, thick films refused with the option and its limit (exit 2).
import test from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';

const BIN = new URL('../../bin/structural-color.js', import.meta.url).pathname;
function run(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, 'spectrum', ...args], { encoding: 'utf8', maxBuffer: 64 << 20 });
  return { code: r.status, out: r.stdout, err: r.stderr };
}
const allFinite = (j: Record<string, unknown>, keys: string[]) => {
  for (const k of keys) {
    const v = j[k] as number[];
    assert.ok(Array.isArray(v) && v.length > 0 && v.every((x) => typeof x === 'number' && Number.isFinite(x)), `${k} has a null or non-finite entry`);
  }
};

test('exact critical angle: the film (Airy sum) and the substrate (transfer matrices) give finite numbers', () => {
  const film = run('--amplitudes', 'physical', '--n-outside', '1.5', '--n-film', '1.0', '--n-substrate', '1.5', '--thickness-nm', '100', '--theta-in-deg', '41.810314895778596');
  assert.equal(film.code, 0, film.err);
  const j = JSON.parse(film.out);
  allFinite(j, ['reflectance', 'reflectance_s', 'reflectance_p', 'transmittance', 'xyz', 'linear_srgb']);
  assert.ok(j.reflectance[190] > 0.1 && j.reflectance[190] < 0.3, `frustrated TIR through 100 nm: R(550) = ${j.reflectance[190]}`);
  const stack = run('--amplitudes', 'physical', '--structure', 'multilayer', '--layers', '1.2:50', '--repeat', '2', '--n-outside', '1.5', '--n-substrate', '1.0', '--theta-in-deg', '41.810314895778596');
  assert.equal(stack.code, 0, stack.err);
  const m = JSON.parse(stack.out);
  allFinite(m, ['reflectance', 'reflectance_s', 'reflectance_p', 'transmittance', 'xyz']);
  assert.ok(m.reflectance_p.every((r: number) => Math.abs(r - 1) < 1e-8));
  assert.equal(m.total_internal_reflection, true);
  assert.deepEqual(m.total_internal_reflection_at, ['layer 1/substrate']);
});

test('TIR at the film/substrate interface is flagged (R ≡ 1)', () => {
  const r = run('--amplitudes', 'physical', '--n-outside', '1.5', '--n-film', '1.33', '--n-substrate', '1.0', '--thickness-nm', '300', '--theta-in-deg', '50');
  assert.equal(r.code, 0, r.err);
  const j = JSON.parse(r.out);
  assert.ok(j.reflectance.every((x: number) => Math.abs(x - 1) < 1e-12));
  assert.equal(j.total_internal_reflection, true);
  assert.deepEqual(j.total_internal_reflection_at, ['film/substrate']);
  const none = JSON.parse(run('--amplitudes', 'physical', '--n-outside', '1.5', '--n-film', '1.33', '--n-substrate', '1.0', '--thickness-nm', '300', '--theta-in-deg', '30').out);
  assert.equal(none.total_internal_reflection, false);
});

test('thick films: refused beyond the grid limit with the option and the limit, exit 2, one line; accepted just below', () => {
  for (const extra of [[], ['--amplitudes', 'physical']]) {
    const r = run('--thickness-nm', '99000', '--illuminant', 'D65', ...extra);
    assert.equal(r.code, 2);
    assert.equal(r.out, '');
    assert.match(r.err, /^structural-color: error: --thickness-nm: must be at most 37594 nm here: .*100000 nm/);
    assert.equal(r.err.trim().split('\n').length, 1);
    const ok = run('--thickness-nm', '37500', '--illuminant', 'D65', ...extra);
    assert.equal(ok.code, 0, ok.err);
  }
  const stack = run('--structure', 'multilayer', '--layers', '1.56:80,1.0:120', '--repeat', '300', '--amplitudes', 'physical');
  assert.equal(stack.code, 2);
  assert.match(stack.err, /--layers × --repeat: must be at most 0\.68\d* × the given thicknesses/);
  const paperStack = run('--structure', 'multilayer', '--layers', '1.56:80,1.0:120', '--repeat', '300', '--waves', '4000');
  assert.equal(paperStack.code, 2);
  assert.match(paperStack.err, /--layers: must be at most/);
});
