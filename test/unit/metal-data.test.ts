// The constant indices at 550 nm and the noble-metal tables against their published sources.
import test from 'node:test';
import assert from 'node:assert/strict';
import { INDEX_550NM } from '../../src/core/optics/fresnel.js';
import { material } from '../../src/core/optics/dispersion.js';
import { GOLD_JOHNSON_CHRISTY_1972, SILVER_JOHNSON_CHRISTY_1972 } from '../../src/data/noble-metals-johnson-christy-1972.js';

test('INDEX_550NM.aluminium is Rakić 1995 (Appl. Opt. 34, 4755) interpolated to 550 nm', () => {
  // published rows at 516.60 nm and 563.57 nm
  const t = (550 - 516.6) / (563.57 - 516.6);
  const n = 0.8734 + t * (1.0728 - 0.8734), k = 6.2418 + t * (6.7839 - 6.2418);
  assert.ok(Math.abs(INDEX_550NM.aluminium.re - n) < 1e-3 && Math.abs(INDEX_550NM.aluminium.im - k) < 1e-3, `${JSON.stringify(INDEX_550NM.aluminium)} vs ${n} + ${k}i`);
});

test('Johnson & Christy 1972 tables: shape and published rows', () => {
  for (const t of [GOLD_JOHNSON_CHRISTY_1972, SILVER_JOHNSON_CHRISTY_1972]) {
    assert.equal(t.length, 49);
    assert.equal(t[0][0], 0.1879); assert.equal(t[48][0], 1.937);
    for (let i = 1; i < t.length; i++) assert.ok(t[i][0] > t[i - 1][0]);
  }
  // Phys. Rev. B 6, 4370 (1972), Table I: at 1.77 eV (0.7045 µm)
  assert.deepEqual(material('gold').at(704.5), { re: 0.13, im: 4.103 });
  assert.deepEqual(material('silver').at(704.5), { re: 0.04, im: 4.838 });
  // gold's absorption edge: n falls from 1.04 at 495.9 nm to 0.62 at 520.9 nm
  const near = (l: number, n: number, k: number) => { const v = material('gold').at(l); assert.ok(Math.abs(v.re - n) < 1e-12 && Math.abs(v.im - k) < 1e-12, `${l}: ${JSON.stringify(v)}`); };
  near(495.9, 1.04, 1.833); near(520.9, 0.62, 2.081);
});
