// Footprint filtering of R(Δ, m) by its running integral: the filtered value is the average of
// the direct evaluation over the footprint.
import test from 'node:test';
import assert from 'node:assert/strict';
import { buildReflectanceIntegralTexture, filteredReflectance } from '../../src/core/textures/reflectance-prefilter.js';
import { buildReflectanceTexture, equalWavesSpectrum, sampleBilinear, spectrumToXYZ, xyzToLinearSRGB, ParameterError, buildIntensityTexture } from '../../src/core/index.js';

const tex = buildReflectanceTexture({ opdSamples: 4096, maxWaves: 8 });
const integral = buildReflectanceIntegralTexture(tex);

/** Independent average of the direct colour over [a, b] by the midpoint rule with n points. */
function directAverage(a: number, b: number, m: number, n = 400): number[] {
  const acc = [0, 0, 0];
  for (let k = 0; k < n; k++) {
    const rgb = xyzToLinearSRGB(spectrumToXYZ(equalWavesSpectrum(Math.abs(a + ((k + 0.5) * (b - a)) / n), m)));
    for (let c = 0; c < 3; c++) acc[c] += rgb[c] / n;
  }
  return acc;
}

test('filtered lookup equals the average of the direct colour over the footprint', () => {
  for (const [opd, w, m] of [[800, 40, 2], [2500, 300, 2], [1200, 120, 8], [30, 100, 2], [4000, 900, 4]] as const) {
    const want = directAverage(opd - w / 2, opd + w / 2, m);
    for (let c = 0; c < 3; c++) {
      const got = filteredReflectance((x) => sampleBilinear(integral, x, m)[c], opd, w);
      assert.ok(Math.abs(got - want[c]) < 2e-3, `Δ=${opd} w=${w} m=${m} c=${c}: ${got} vs ${want[c]}`);
    }
  }
});

test('a wide footprint averages two waves to half the white (incoherent limit)', () => {
  const got = filteredReflectance((x) => sampleBilinear(integral, x, 2)[3], 3000, 3000);
  assert.ok(Math.abs(got - 0.5) < 0.02, `Y = ${got}`);
});

test('a narrow footprint tends to the plain lookup', () => {
  const plain = sampleBilinear(tex, 1500.3, 2)[1];
  const got = filteredReflectance((x) => sampleBilinear(integral, x, 2)[1], 1500.3, 0.5);
  assert.ok(Math.abs(got - plain) < 5e-3);
});

test('only reflectance textures can be integrated', () => {
  assert.throws(() => buildReflectanceIntegralTexture(buildIntensityTexture()), (e: unknown) => e instanceof ParameterError && /reflectance/.test(e.message));
});
