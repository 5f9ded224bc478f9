// Fresnel coefficients (complex indices, TIR) and the exact single-film Airy sum: identities,
// limits and published values, each computed here independently of the code under test.
import test from 'node:test';
import assert from 'node:assert/strict';
import {
  cAbs, cAbs2, cAdd, cDiv, cExp, cMul, cSqrtUpper, cSub, parseComplexIndex, checkComplexIndex, type Complex,
} from '../../src/core/optics/complex.js';
import { brewsterAngleRad, complexCosTheta, fresnelAmplitudes, fresnelPower, INDEX_550NM } from '../../src/core/optics/fresnel.js';
import { airyFilmAmplitudes, airyFilmOpdNm, airyFilmPower, airyFilmSpectra, rouardStackPower } from '../../src/core/optics/thin-film-airy.js';
import { ParameterError } from '../../src/core/errors.js';
import { equalWavesSpectrum } from '../../src/core/optics/interference.js';

const close = (a: number, b: number, tol: number, what = '') => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (tol ${tol})`);
const throwsParam = (fn: () => unknown, param: RegExp | string) =>
  assert.throws(fn, (e: unknown) => {
    assert.ok(e instanceof ParameterError, `expected ParameterError, got ${String(e)}`);
    if (typeof param === 'string') assert.equal(e.parameter, param);
    else assert.match(e.parameter, param);
    assert.match(e.message, /\[|\(|must/);
    return true;
  });

test('complex: sqrt on the decaying branch, parse / validate indices', () => {
  for (const z of [{ re: -4, im: 0 }, { re: -4, im: -0 }]) {
    const r = cSqrtUpper(z);
    close(r.re, 0, 1e-15, 're'); close(r.im, 2, 1e-15, 'im');
  }
  for (const z of [{ re: 3, im: 4 }, { re: -3, im: 4 }, { re: -44.0, im: 12.8 }, { re: 2, im: -1 }]) {
    const r = cSqrtUpper(z);
    const sq = cMul(r, r);
    close(sq.re, z.re, 1e-12, 'square re'); close(sq.im, z.im, 1e-12, 'square im');
    assert.ok(r.im >= 0, 'Im ≥ 0');
  }
  const q = cDiv({ re: 1, im: 2 }, { re: 3, im: -4 });
  const back = cMul(q, { re: 3, im: -4 });
  close(back.re, 1, 1e-15, 'div'); close(back.im, 2, 1e-15, 'div');
  assert.deepEqual(parseComplexIndex('n', '0.96+6.69i'), { re: 0.96, im: 6.69 });
  assert.deepEqual(parseComplexIndex('n', ' 2.54 + 3.43 i '), { re: 2.54, im: 3.43 });
  assert.deepEqual(parseComplexIndex('n', '1.5'), { re: 1.5, im: 0 });
  assert.deepEqual(parseComplexIndex('n', '1e0+2e-1j'), { re: 1, im: 0.2 });
  for (const bad of ['', 'abc', '1.5+', '0.96-6.69i', '0', '-1.5', 'NaN', '1.5+xi', '11', '1.5+11i', '6.69i']) throwsParam(() => parseComplexIndex('--n-substrate', bad), '--n-substrate');
  for (const bad of [NaN, 0, -1, Infinity, { re: 1, im: -0.1 }, { re: NaN, im: 0 }, { re: 1, im: NaN }, 'x', null]) throwsParam(() => checkComplexIndex('nFilm', bad), 'nFilm');
});

test('normal incidence: r = (n1 − n2)/(n1 + n2) for s and p, t = 2 n1/(n1 + n2)', () => {
  for (const [n1, n2] of [[1, 1.5], [1.5, 1], [1.33, 2.4], [1, 1]]) {
    const f = fresnelAmplitudes(n1, n2, 1);
    const r = (n1 - n2) / (n1 + n2), t = (2 * n1) / (n1 + n2);
    close(f.rs.re, r, 1e-15, 'rs'); close(f.rp.re, r, 1e-15, 'rp');
    close(f.rs.im, 0, 1e-15, 'rs im'); close(f.ts.re, t, 1e-15, 'ts'); close(f.tp.re, t, 1e-15, 'tp');
  }
});

test('oblique dielectric interface: Snell cosθt, Fresnel formulas written out, R + T = 1', () => {
  for (const [n1, n2] of [[1, 1.5], [1, 2.4], [1.5, 1.33]]) {
    for (let deg = 0; deg < 90; deg += 7.5) {
      const ci = Math.cos((deg * Math.PI) / 180), si = Math.sin((deg * Math.PI) / 180);
      const st = (n1 / n2) * si;
      if (st >= 1) continue;
      const ct = Math.sqrt(1 - st * st);
      const rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
      const rpBornWolf = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct); // Born & Wolf 1.5.20 (opposite sign convention)
      const f = fresnelAmplitudes(n1, n2, ci);
      close(f.cosTheta2.re, ct, 1e-14, 'cosθt'); close(f.cosTheta2.im, 0, 1e-14, 'cosθt im');
      close(f.rs.re, rs, 1e-14, 'rs'); close(f.rp.re, -rpBornWolf, 1e-14, 'rp');
      const p = fresnelPower(n1, n2, ci);
      close(p.Rs + p.Ts, 1, 1e-13, 's energy'); close(p.Rp + p.Tp, 1, 1e-13, 'p energy');
    }
  }
});

test('Brewster angle: Rp = 0 at atan(n2/n1), Rs > 0', () => {
  for (const [n1, n2] of [[1, 1.5], [1, 1.33], [1.5, 1], [1, 2.4]]) {
    const thetaB = Math.atan(n2 / n1);
    close(brewsterAngleRad(n1, n2), thetaB, 1e-15, 'brewster');
    const p = fresnelPower(n1, n2, Math.cos(thetaB));
    assert.ok(p.Rp < 1e-28, `Rp = ${p.Rp}`);
    assert.ok(p.Rs > 0.01, `Rs = ${p.Rs}`);
    // and away from it Rp > 0
    assert.ok(fresnelPower(n1, n2, Math.cos(thetaB * 0.8)).Rp > 1e-4);
  }
});

test('total internal reflection: |rs| = |rp| = 1, cosθt purely imaginary (evanescent, decaying), T = 0', () => {
  const n1 = 1.5, n2 = 1;
  const critical = Math.asin(n2 / n1);
  for (const deg of [42, 45, 60, 80, 89.9]) {
    const th = (deg * Math.PI) / 180;
    assert.ok(th > critical);
    const f = fresnelAmplitudes(n1, n2, Math.cos(th));
    close(cAbs(f.rs), 1, 1e-14, '|rs|'); close(cAbs(f.rp), 1, 1e-14, '|rp|');
    close(f.cosTheta2.re, 0, 1e-14, 'Re cosθt');
    // independent: cosθt = i √((n1/n2)² sin² − 1)
    close(f.cosTheta2.im, Math.sqrt((n1 / n2) ** 2 * Math.sin(th) ** 2 - 1), 1e-14, 'Im cosθt');
    const p = fresnelPower(n1, n2, Math.cos(th));
    close(p.Ts, 0, 1e-15, 'Ts'); close(p.Tp, 0, 1e-15, 'Tp');
  }
  const cos = complexCosTheta(1, 1.5 * Math.sin(1));
  assert.ok(cos.im > 0 && Math.abs(cos.re) < 1e-15);
});

test('aluminium n = 1.015 + 6.627i: normal reflectance ((n−1)²+κ²)/((n+1)²+κ²) ≈ 0.92; energy enters the metal', () => {
  const n = 1.015, k = 6.627;
  const published = ((n - 1) ** 2 + k ** 2) / ((n + 1) ** 2 + k ** 2);
  assert.ok(published > 0.91 && published < 0.93, String(published));
  const p = fresnelPower(1, INDEX_550NM.aluminium, 1);
  close(p.Rs, published, 1e-14, 'Rs'); close(p.Rp, published, 1e-14, 'Rp');
  // At oblique incidence: R + T = 1 (T is what enters and is absorbed), Rp dips below Rs (pseudo-Brewster)
  for (const c of [0.9, 0.5, 0.2]) {
    const q = fresnelPower(1, { re: n, im: k }, c);
    close(q.R + q.T, 1, 1e-12, 'metal energy');
    assert.ok(q.Rp < q.Rs);
  }
  // cosθ in the metal is complex with Im(N cosθ) > 0 (the wave decays into the metal)
  const f = fresnelAmplitudes(1, { re: n, im: k }, 0.5);
  const q = cMul({ re: n, im: k }, f.cosTheta2);
  assert.ok(q.im > 0);
});

test('bad input to the Fresnel functions names the parameter', () => {
  throwsParam(() => fresnelAmplitudes(NaN, 1.5, 1), 'n1');
  throwsParam(() => fresnelAmplitudes(1, 0, 1), 'n2');
  throwsParam(() => fresnelAmplitudes(1, -1.5, 1), 'n2');
  throwsParam(() => fresnelAmplitudes(1, { re: 1.5, im: -0.1 }, 1), 'n2');
  throwsParam(() => fresnelAmplitudes(1, 1.5, 1.2), 'cosThetaI');
  throwsParam(() => fresnelAmplitudes(1, 1.5, NaN), 'cosThetaI');
  throwsParam(() => fresnelAmplitudes({ re: 1, im: 0.5 }, 1.5, 1), /n1/);
});

/** Airy sum written as the explicit series of multiple reflections (Born & Wolf §7.6.1). */
function seriesReflection(n0: number, nf: Complex, ns: Complex, d: number, cosThetaI: number, lambda: number, pol: 's' | 'p'): Complex {
  const f12 = fresnelAmplitudes(n0, nf, cosThetaI);
  const f21 = fresnelAmplitudes(nf.re, { re: n0, im: 0 }, f12.cosTheta2.re); // nf real here
  const f23 = fresnelAmplitudes(nf.re, ns, f12.cosTheta2.re);
  const pick = (f: ReturnType<typeof fresnelAmplitudes>) => (pol === 's' ? { r: f.rs, t: f.ts } : { r: f.rp, t: f.tp });
  const a = pick(f12), b = pick(f21), c = pick(f23);
  const beta = (2 * Math.PI * nf.re * d * f12.cosTheta2.re) / lambda;
  const e2 = cExp({ re: 0, im: 2 * beta });
  let sum = a.r;
  let term = cMul(cMul(cMul(a.t, b.t), c.r), e2); // t12 t21 r23 e^{2iβ}
  const ratio = cMul(cMul(b.r, c.r), e2); // r21 r23 e^{2iβ}
  for (let k = 0; k < 4000; k++) { sum = cAdd(sum, term); term = cMul(term, ratio); if (cAbs2(term) < 1e-40) break; }
  return sum;
}

test('Airy closed form = explicit sum of multiple reflections (t12 t21 r23 e^{2iβ} Σ (r21 r23 e^{2iβ})^k)', () => {
  for (const [nf, ns] of [[1.33, 1], [1.5, 1.33], [2.5, 1.5], [2.5, 1]] as const) {
    for (const c of [1, 0.7, 0.3]) {
      for (const [d, l] of [[300, 550], [123, 400], [1000, 700]]) {
        const a = airyFilmAmplitudes({ nFilm: nf, nSubstrate: ns, thicknessNm: d }, c, l);
        for (const pol of ['s', 'p'] as const) {
          const s = seriesReflection(1, { re: nf, im: 0 }, { re: ns, im: 0 }, d, c, l, pol);
          const r = pol === 's' ? a.rs : a.rp;
          close(cAbs(cSub(r, s)), 0, 1e-12, `${pol} nf=${nf} ns=${ns} c=${c}`);
        }
      }
    }
  }
});

test('d → 0: the film disappears, leaving the bare interface outside → substrate', () => {
  const subs: (number | Complex)[] = [1.5, 1.33, INDEX_550NM.aluminium, INDEX_550NM.titanium];
  for (const ns of subs) {
    for (const c of [1, 0.6, 0.2]) {
      const film = airyFilmPower({ nFilm: 2.5, nSubstrate: ns, thicknessNm: 0 }, c, 550);
      const bare = fresnelPower(1, ns, c);
      close(film.Rs, bare.Rs, 1e-14, 'Rs'); close(film.Rp, bare.Rp, 1e-14, 'Rp');
      close(film.T, bare.T, 1e-13, 'T');
    }
  }
});

test('a very thin soap film in air is black: R → 0 as d → 0 (the half-wave loss), unlike the paper mode', () => {
  const film = { nFilm: 1.33, nSubstrate: 1, thicknessNm: 0 };
  const r0 = airyFilmSpectra(film, 1).reflectance;
  assert.ok(r0.every((r) => r < 1e-30), 'd = 0: R = 0 exactly');
  let prevMax = 0;
  for (const d of [1, 3, 10, 20]) {
    const r = airyFilmSpectra({ ...film, thicknessNm: d }, 1).reflectance;
    const max = Math.max(...r);
    // small-d limit: R ≈ (2πd(n²−1)/(nλ)·n/ ... ) grows as d²; compare with the lowest-order estimate
    const lambda = 360;
    const estimate = ((Math.PI * d * (1.33 ** 2 - 1)) / lambda) ** 2; // |r12 (1 − e^{2iβ})|² ≈ r12² (2β)² with r12 = (1−n)/(1+n)
    assert.ok(max > prevMax, 'grows with d');
    assert.ok(max < 2 * estimate + 1e-12, `d=${d}: ${max} vs ~${estimate}`);
    prevMax = max;
  }
  assert.ok(Math.max(...airyFilmSpectra({ ...film, thicknessNm: 5 }, 1).reflectance) < 0.01);
  // the paper's equal-amplitude model has every wave in phase at Δ → 0: white, R = 1
  assert.ok(equalWavesSpectrum(0, 2).every((r) => r === 1));
});

test('R + T = 1 for transparent films, T from the t coefficients and n cosθ factors (not 1 − R)', () => {
  for (const [n0, nf, ns] of [[1, 1.33, 1], [1, 1.5, 1.33], [1, 2.5, 1.5], [1.33, 1.5, 1], [1.5, 1.2, 1.7]] as const) {
    for (const c of [1, 0.8, 0.5, 0.1]) {
      for (const [d, l] of [[100, 400], [537, 550], [1400, 777]]) {
        const p = airyFilmPower({ nOutside: n0, nFilm: nf, nSubstrate: ns, thicknessNm: d }, c, l);
        // Ts, Tp straight from the amplitudes, with this test's own factors
        const a = airyFilmAmplitudes({ nOutside: n0, nFilm: nf, nSubstrate: ns, thicknessNm: d }, c, l);
        const sinS2 = ((n0 / ns) ** 2) * (1 - c * c);
        if (sinS2 >= 1) { close(p.Rs, 1, 1e-12, 'TIR at the substrate'); continue; }
        const cs = Math.sqrt(1 - sinS2);
        const factor = (ns * cs) / (n0 * c);
        close(p.Ts, factor * cAbs2(a.ts), 1e-13, 'Ts'); close(p.Tp, factor * cAbs2(a.tp), 1e-13, 'Tp');
        close(p.Rs + p.Ts, 1, 1e-12, 's'); close(p.Rp + p.Tp, 1, 1e-12, 'p');
      }
    }
  }
});

test('published single-layer values: quarter-wave AR coating and absentee half-wave layer', () => {
  // Quarter-wave layer at normal incidence: R = ((n0 ns − nf²)/(n0 ns + nf²))² (Macleod §3.2; Hecht §9.7)
  for (const [nf, ns] of [[1.38, 1.52], [Math.sqrt(1.52), 1.52], [2.1, 1.52]]) {
    const l = 550;
    const R = airyFilmPower({ nFilm: nf, nSubstrate: ns, thicknessNm: l / (4 * nf) }, 1, l).R;
    close(R, ((ns - nf * nf) / (ns + nf * nf)) ** 2, 1e-14, `quarter wave nf=${nf}`);
  }
  // MgF2 on crown glass: about 1.3 % (textbook value)
  const mgf2 = airyFilmPower({ nFilm: 1.38, nSubstrate: 1.52, thicknessNm: 550 / (4 * 1.38) }, 1, 550).R;
  assert.ok(mgf2 > 0.012 && mgf2 < 0.0135, String(mgf2));
  // Half-wave layer: absentee, R equals the bare substrate
  const half = airyFilmPower({ nFilm: 2.2, nSubstrate: 1.52, thicknessNm: 550 / (2 * 2.2) }, 1, 550).R;
  close(half, ((1 - 1.52) / (1 + 1.52)) ** 2, 1e-14, 'half wave');
});

test('Rouard for one layer = Airy; an absorbing film on a metal loses energy (R + T < 1)', () => {
  const f = { nFilm: { re: 2.5, im: 0.2 }, nSubstrate: INDEX_550NM.titanium, thicknessNm: 80 };
  for (const c of [1, 0.5]) {
    const a = airyFilmPower(f, c, 480), r = rouardStackPower(1, [{ n: f.nFilm, thicknessNm: 80 }], f.nSubstrate, c, 480);
    close(a.R, r.R, 1e-14, 'R'); close(a.T, r.T, 1e-14, 'T');
    assert.ok(a.R + a.T < 0.999);
  }
  // the OPD of the film is paper eq. 8: 2 d √(n_f² − n0² sin²θ)
  close(airyFilmOpdNm({ nFilm: 1.33, thicknessNm: 500 }, Math.cos(0.5)), 2 * 500 * Math.sqrt(1.33 ** 2 - Math.sin(0.5) ** 2), 1e-9, 'opd');
});

test('bad film input throws a ParameterError naming the parameter', () => {
  throwsParam(() => airyFilmPower({ nFilm: 1.33, thicknessNm: NaN }, 1, 550), 'thicknessNm');
  throwsParam(() => airyFilmPower({ nFilm: 1.33, thicknessNm: -1 }, 1, 550), 'thicknessNm');
  throwsParam(() => airyFilmPower({ nFilm: 0, thicknessNm: 100 }, 1, 550), 'nFilm');
  throwsParam(() => airyFilmPower({ nFilm: { re: 1.5, im: -1 }, thicknessNm: 100 }, 1, 550), 'nFilm');
  throwsParam(() => airyFilmPower({ nFilm: 1.5, nSubstrate: -2, thicknessNm: 100 }, 1, 550), 'nSubstrate');
  throwsParam(() => airyFilmPower({ nFilm: 1.5, nOutside: 0, thicknessNm: 100 }, 1, 550), 'nOutside');
  throwsParam(() => airyFilmPower({ nFilm: 1.5, thicknessNm: 100 }, -0.1, 550), 'cosThetaI');
  throwsParam(() => airyFilmPower({ nFilm: 1.5, thicknessNm: 100 }, 1, 0), 'lambdaNm');
  throwsParam(() => rouardStackPower(1, [{ n: 1.5, thicknessNm: -3 }], 1, 1, 500), 'layers[0].thicknessNm');
});

test('frustrated total internal reflection: an air gap in glass beyond the critical angle reflects R < 1, → 1 as the gap grows', () => {
  const cosThetaI = Math.cos((60 * Math.PI) / 180); // 60° > 41.8° in glass 1.5
  let prev = 0;
  for (const d of [0, 20, 50, 100, 200, 400, 1000]) {
    const p = airyFilmPower({ nOutside: 1.5, nFilm: 1, nSubstrate: 1.5, thicknessNm: d }, cosThetaI, 550);
    assert.ok(p.R >= prev - 1e-15, `monotonic at d=${d}`);
    close(p.R + p.T, 1, 1e-12, 'energy through the evanescent gap');
    prev = p.R;
  }
  assert.ok(airyFilmPower({ nOutside: 1.5, nFilm: 1, nSubstrate: 1.5, thicknessNm: 50 }, cosThetaI, 550).R < 0.9, 'thin gap tunnels');
  assert.ok(prev > 0.999999, 'thick gap: total reflection');
});
