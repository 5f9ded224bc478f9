/**
 * Measures the foundation's figures quoted in the README:
 *  - the largest ΔE2000 between a bilinear lookup of the default reflectance texture and the
 *    direct evaluation, over every texel interval's midpoint of every row;
 *  - build times (median of 9 runs, after a warm-up) of each default texture.
 * Run: npx tsx scripts/measure-foundation.ts [--json]
 */
import {
  buildGratingOpdTables, buildIntensityTexture, buildReflectanceTexture, buildThicknessMap, buildThinFilmOpdTables,
  deltaE2000, equalWavesSpectrum, linearSRGBToXYZ, sampleBilinear, spectrumToXYZ, xyzToLab, SAMPLE_COUNT, THICKNESS_MAP_NAMES,
} from '../src/core/index.js';

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}
function time(fn: () => unknown, runs = 9): number {
  fn();
  const t: number[] = [];
  for (let i = 0; i < runs; i++) { const t0 = performance.now(); fn(); t.push(performance.now() - t0); }
  return median(t);
}

const tex = buildReflectanceTexture();
const white = spectrumToXYZ(new Float64Array(SAMPLE_COUNT).fill(1));
const step = tex.uAxis.max / (tex.width - 1);
const perRow: number[] = [];
for (let m = 1; m <= tex.height; m++) {
  let worst = 0;
  for (let i = 0; i < tex.width - 1; i++) {
    const opd = (i + 0.5) * step;
    const de = deltaE2000(xyzToLab(spectrumToXYZ(equalWavesSpectrum(opd, m)), white), xyzToLab(linearSRGBToXYZ(sampleBilinear(tex, opd, m)), white));
    if (de > worst) worst = de;
  }
  perRow.push(worst);
}
const times = {
  thin_film_tables_ms: time(() => buildThinFilmOpdTables(1.33, 1)),
  grating_tables_ms: time(() => buildGratingOpdTables()),
  intensity_ms: time(() => buildIntensityTexture()),
  thickness_maps_ms: time(() => THICKNESS_MAP_NAMES.map((n) => buildThicknessMap(n))),
  reflectance_ms: time(() => buildReflectanceTexture(), 3),
};
const live = times.thin_film_tables_ms + times.grating_tables_ms + times.intensity_ms;
const result = {
  reflectance_texture: { width: tex.width, height: tex.height, opd_max_nm: tex.uAxis.max, opd_step_nm: step },
  lookup_max_delta_e2000: Math.max(...perRow),
  lookup_max_delta_e2000_by_waves: Object.fromEntries(perRow.map((d, i) => [i + 1, Number(d.toFixed(3))])),
  build_ms: { ...times, slider_textures_ms: live },
};
if (process.argv.includes('--json')) console.log(JSON.stringify(result, null, 2));
else {
  console.log(`reflectance texture ${tex.width}×${tex.height}, Δ 0…${tex.uAxis.max} nm, step ${step.toFixed(3)} nm`);
  console.log(`max ΔE2000 lookup vs direct: ${result.lookup_max_delta_e2000.toFixed(3)} (m=1: ${perRow[0].toFixed(3)}, m=2: ${perRow[1].toFixed(3)}, m=8: ${perRow[7].toFixed(3)}, m=32: ${perRow[31]?.toFixed(3)})`);
  for (const [k, v] of Object.entries(result.build_ms)) console.log(`${k.padEnd(22)} ${v.toFixed(2)} ms (median)`);
}
