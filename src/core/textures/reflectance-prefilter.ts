/**
 * Anti-aliasing of the reflectance lookup (an extension of the paper): where the OPD changes
 * faster than a pixel — thick films, grazing angles, gratings — the colour must be the average
 * of R(Δ, m) over the pixel's OPD footprint [Δ − w/2, Δ + w/2], not R at its centre.
 *
 * Per row m, the running integral of R along Δ (a 1-D summed-area table):
 *   I(Δ_i, m) = ∫_0^{Δ_i} R(Δ', m) dΔ'   (trapezoidal rule on the texture's own samples),
 * gives any footprint's mean in two lookups: R̄ = (I(Δ + w/2) − I(Δ − w/2)) / w, with w the
 * screen-space derivative of Δ. Because R is even in Δ, I is odd: I(−Δ) = −I(Δ).
 * The renderer reads R̄ in one lookup instead: buildPrefilteredReflectanceTexture stores R̄ at
 * the texels for a ladder of widths (footprint levels), and the GPU's bilinear filter blends
 * the two levels nearest the pixel's w (on SwiftShader, one fetch per lookup instead of two).
 * Approximation: a box filter (not a pixel-shaped one), and I between texels is linear (what
 * the GPU's bilinear filter gives), i.e. R is taken piecewise-constant at scales below a texel —
 * so footprints under about two texels use the plain lookup.
 * Values are stored relative to the row's start (float32: the integral reaches ~Δmax, its
 * differences stay accurate to ~1e-7 relative, about 5e-4 in colour for w of one texel).
 */
import type { TextureData } from './texture-data.js';
import { ParameterError } from '../errors.js';
import { BOX_LEVEL_ROW_WASM_BASE64 } from './box-level-row-wasm.generated.js';
import { instantiateKernel, kernelView } from './wasm-kernel.js';

interface BoxLevelKernel {
  boxLevelRow(I: number, out: number, n: number, kH: number, fH: number, kL: number, fL: number, inv: number): void;
  memory: WebAssembly.Memory;
}
let boxKernel: BoxLevelKernel | null | undefined;
let boxView: Float32Array | null = null;
let boxKernelAllowed = true;
/** The box-level kernel (box-level-row.wat, WebAssembly SIMD, float64 lanes), or null where it cannot run or is switched off. */
function boxLevelKernel(): BoxLevelKernel | null {
  if (!boxKernelAllowed) return null;
  if (boxKernel === undefined) {
    const e = instantiateKernel(BOX_LEVEL_ROW_WASM_BASE64) as unknown as BoxLevelKernel | null;
    boxKernel = e ? { boxLevelRow: e.boxLevelRow, memory: e.memory } : null;
  }
  return boxKernel;
}
/**
 * Internal (not in the package's exports; for tests and benchmarks): whether
 * buildPrefilteredReflectanceTexture may use its WebAssembly kernel. Both paths give the same
 * texels, bit for bit. Returns whether the kernel now runs (false where WebAssembly SIMD does not).
 */
export function setPrefilterKernelEnabled(enabled: boolean): boolean { boxKernelAllowed = enabled; return boxLevelKernel() !== null; }

/** Builds I(Δ, m) from a reflectance texture (u axis Δ in nm from 0, rows m). Channels as the source; units colour·nm. */
export function buildReflectanceIntegralTexture(reflectance: TextureData): TextureData {
  if (reflectance.uAxis.quantity !== 'opd_nm' || reflectance.uAxis.min !== 0) {
    throw new ParameterError('reflectance', 'must be a reflectance texture with an OPD axis starting at 0 nm');
  }
  const { width: w, height: h } = reflectance;
  const step = (reflectance.uAxis.max - reflectance.uAxis.min) / (w - 1);
  const data = new Float32Array(w * h * 4);
  for (let j = 0; j < h; j++) {
    for (let c = 0; c < 4; c++) {
      let acc = 0;
      for (let i = 0; i < w; i++) {
        const o = (j * w + i) * 4 + c;
        if (i > 0) acc += 0.5 * step * (reflectance.data[o - 4] + reflectance.data[o]);
        data[o] = acc;
      }
    }
  }
  return {
    ...reflectance,
    name: `${reflectance.name}-integral`,
    description: `Running integral ∫_0^Δ R dΔ' of ${reflectance.name} along Δ, for footprint filtering`,
    data,
    channels: reflectance.channels.map((c) => `integral_${c}_nm`) as unknown as [string, string, string, string],
    meta: { ...reflectance.meta, integralOf: reflectance.name, filtered: 'R̄(Δ, w) = (I(|Δ| + w/2) − I(|Δ| − w/2)) / w, I odd in Δ' },
  };
}

/**
 * CPU version of the filtered lookup (what the shader does), for tests and the CPU model:
 * average of R over [Δ − w/2, Δ + w/2] from the integral texture, w > 0 in nm. `sample` is a
 * bilinear lookup of the integral texture at (Δ ≥ 0, m).
 */
export function filteredReflectance(sample: (opdNm: number) => number, opdNm: number, footprintNm: number): number {
  const odd = (x: number) => (x < 0 ? -sample(-x) : sample(x));
  return (odd(opdNm + footprintNm / 2) - odd(opdNm - footprintNm / 2)) / footprintNm;
}

/**
 * The piecewise-linear log₂ that picks a footprint level in the shader: e + x / 2^e − 1 for
 * 2^e ≤ x < 2^(e+1), i.e. a float's exponent plus its mantissa (one integer conversion, where a
 * true log₂ costs a polynomial per lookup on a software rasteriser). Exact at powers of two,
 * continuous, increasing; within 0.086 of log₂. x > 0.
 */
export function piecewiseLog2(x: number): number {
  const e = Math.floor(Math.log2(x));
  return e + x / 2 ** e - 1;
}

/** The inverse of piecewiseLog2: 2^⌊y⌋ (1 + y − ⌊y⌋). */
export function inversePiecewiseLog2(y: number): number {
  const e = Math.floor(y);
  return 2 ** e * (1 + y - e);
}

/** Footprint levels per octave of width in the prefiltered texture. */
export const PREFILTER_LEVELS_PER_OCTAVE = 2;

/**
 * The footprint width (nm) of level l ≥ 1 for a row whose first width is w₁ (nm):
 * w_l = w₁ · inversePiecewiseLog2((l − 1) / PREFILTER_LEVELS_PER_OCTAVE) — w₁, 1.5 w₁, 2 w₁, 3 w₁, 4 w₁, …
 */
export function prefilterLevelWidthNm(firstFootprintNm: number, level: number): number {
  return firstFootprintNm * inversePiecewiseLog2((level - 1) / PREFILTER_LEVELS_PER_OCTAVE);
}

/**
 * The (fractional) level a footprint of w nm reads, what the shader computes:
 * ℓ = 1 + PREFILTER_LEVELS_PER_OCTAVE · piecewiseLog2(w / w₁), clamped to [0, levels − 1]; 0 for
 * w ≤ 0. The GPU's bilinear filter blends levels ⌊ℓ⌋ and ⌊ℓ⌋ + 1.
 */
export function prefilterLevel(footprintNm: number, firstFootprintNm: number, levels: number): number {
  if (!(footprintNm > 0)) return 0;
  return Math.min(levels - 1, Math.max(0, 1 + PREFILTER_LEVELS_PER_OCTAVE * piecewiseLog2(footprintNm / firstFootprintNm)));
}

/**
 * The narrowest footprint (nm) the prefiltered texture filters, for a table of Δ step `stepNm`
 * and, with the paper's equal waves, m = `waves`: 2 texels (the integral is linear between
 * texels, a narrower box adds nothing) and λmin / (8 m) = 47.5 nm / m, an eighth of the
 * narrowest feature of R(Δ) (its peaks are ~λ/m wide), below which a box changes the colour by
 * ≪ 1 ΔE (our choice). Physical tables (no m): 2 texels.
 */
export function firstFilterFootprintNm(stepNm: number, waves?: number): number {
  return Math.max(2 * stepNm, waves === undefined ? 0 : 47.5 / waves);
}

/**
 * Footprint levels for a table of Δmax `opdMaxNm` whose narrowest first width is
 * `firstFootprintNm` (nm): the widest level spans at least Δmax (wider boxes only average the
 * zeros beyond it). At least 2, at most 64.
 */
export function prefilterLevelCount(opdMaxNm: number, firstFootprintNm: number): number {
  let levels = 2;
  while (levels < 64 && prefilterLevelWidthNm(firstFootprintNm, levels - 1) < opdMaxNm) levels++;
  return levels;
}

/** out[4i + c] = I at texel a/4 + i + f (linear between texels; RGBA), for i in [0, count), from out index o0. */
function interpolateRun(out: Float64Array, o0: number, I: Float32Array, a: number, count: number, f: number): void {
  for (let o = o0, end = o0 + count * 4; o < end; o += 4, a += 4) {
    out[o] = I[a] + (I[a + 4] - I[a]) * f;
    out[o + 1] = I[a + 1] + (I[a + 5] - I[a + 1]) * f;
    out[o + 2] = I[a + 2] + (I[a + 6] - I[a + 2]) * f;
    out[o + 3] = I[a + 3] + (I[a + 7] - I[a + 3]) * f;
  }
}

/**
 * The box means of one level's texels d in [d0, d1) (RGBA) whose lower end i − half ≥ 0:
 * out[d] = (upper[u] − I(i − kL + fL)) · inv, u stepping from u0 with d, the lower texel b from
 * row + (u0/4 − kL)·4, where the texel of d0 is i = u0/4 and kL = ceil(half).
 */
function boxMeans(out: Float32Array, upper: Float64Array, I: Float32Array, d0: number, d1: number, u0: number, row: number, fL: number, inv: number): void {
  // i0 = u0 / 4 ≥ kL at the first texel; its lower texel is i0 − kL (the caller's mirrorEnd = kL)
  for (let d = d0, u = u0, b = row; d < d1; d += 4, u += 4, b += 4) {
    out[d] = (upper[u] - (I[b] + (I[b + 4] - I[b]) * fL)) * inv;
    out[d + 1] = (upper[u + 1] - (I[b + 1] + (I[b + 5] - I[b + 1]) * fL)) * inv;
    out[d + 2] = (upper[u + 2] - (I[b + 2] + (I[b + 6] - I[b + 2]) * fL)) * inv;
    out[d + 3] = (upper[u + 3] - (I[b + 3] + (I[b + 7] - I[b + 3]) * fL)) * inv;
  }
}

/**
 * How buildPrefilteredReflectanceTexture stacks its rows: 'row-major', row j·levels + l (a
 * source row's levels together: a bilinear fetch blends two neighbouring levels of one row);
 * 'level-major', row l·height + j (a level's source rows together: a bilinear fetch blends two
 * neighbouring source rows, e.g. cosθi, of one level, and level 0 is the source table itself).
 */
export type PrefilterLayout = 'row-major' | 'level-major';

/**
 * The box-filtered reflectance at footprint levels, for a one-fetch filtered lookup. Row j of
 * the source becomes `levels` rows, at j·levels + l ('row-major', the default) or l·height + j
 * ('level-major', see PrefilterLayout): l = 0 is R itself, l ≥ 1 the box mean
 * R̄(Δ, w_l) = (I(Δ + w_l/2) − I(Δ − w_l/2)) / w_l of the running integral (I odd in Δ, linear
 * between texels, held beyond Δmax: the two-lookup filter's values at the texels), with
 * w_l = prefilterLevelWidthNm(firstFootprintNm[j], l). The shader reads level prefilterLevel(w)
 * and the GPU's bilinear filter blends the two nearest levels.
 * Approximation (labelled): between levels, the linear blend of the neighbouring widths' means
 * (a trilinear mipmap's approximation at a finer width step: ×1.5 and ×1.33 alternately), and
 * between w₁/2 and w₁ a blend of the plain lookup and the box of w₁.
 * Sizes: levels in [2, 64]; firstFootprintNm has one positive width (nm) per row.
 * Cost: width × rows × levels texels (a few ms for the two rows of a paper-model material; a
 * 1024 × 32 physical film table's 20 levels about 7 ms in Node). The levels are summed in a
 * WebAssembly SIMD kernel (box-level-row.wat, float64 lanes, the same operations in the same
 * order, so the same texels bit for bit), or by the JavaScript loops below where WebAssembly
 * SIMD is missing or a page's policy forbids compiling it.
 */
export function buildPrefilteredReflectanceTexture(reflectance: TextureData, firstFootprintNm: readonly number[], levels: number, layout: PrefilterLayout = 'row-major'): TextureData {
  const { data } = prefilteredLevelTexels(reflectance, firstFootprintNm, levels, layout, 0);
  const h = reflectance.height;
  return {
    ...reflectance,
    name: `${reflectance.name}-prefiltered`,
    description: `${reflectance.name} box-filtered along Δ at ${levels} footprint levels per row`,
    height: h * levels,
    data,
    vAxis: { quantity: 'row', unit: '1', min: 0, max: h * levels - 1, samples: h * levels, label: layout === 'row-major' ? `row j · ${levels} + footprint level l` : `footprint level l · ${h} + row j` },
    meta: { ...reflectance.meta, prefilteredOf: reflectance.name, levels, firstFootprintNm: firstFootprintNm.join(','), levelsPerOctave: PREFILTER_LEVELS_PER_OCTAVE, layout },
  };
}

/**
 * Internal (not in the package's exports; for footprint-level-atlas.ts): the texels of
 * buildPrefilteredReflectanceTexture in a new array with `extraBlocks` more blocks of the
 * table's rows after them (zero), and the running integral it summed. Same checks, same texels.
 */
export function prefilteredLevelTexels(reflectance: TextureData, firstFootprintNm: readonly number[], levels: number, layout: PrefilterLayout, extraBlocks: number): { data: Float32Array; integral: TextureData } {
  const integral = buildReflectanceIntegralTexture(reflectance);
  const { width: n, height: h } = reflectance;
  if (firstFootprintNm.length !== h) throw new ParameterError('firstFootprintNm', `must have one width per row (${h}), got ${firstFootprintNm.length}`);
  if (!Number.isInteger(levels) || levels < 2 || levels > 64) throw new ParameterError('levels', `must be a whole number in [2, 64], got ${levels}`);
  if (layout !== 'row-major' && layout !== 'level-major') throw new ParameterError('layout', `must be 'row-major' or 'level-major', got ${String(layout)}`);
  // the output row of source row j's level l
  const rowOf = layout === 'row-major' ? (j: number, l: number) => j * levels + l : (j: number, l: number) => l * h + j;
  const stepNm = (reflectance.uAxis.max - reflectance.uAxis.min) / (n - 1);
  const src = reflectance.data, I = integral.data;
  const data = new Float32Array(n * h * (levels + extraBlocks) * 4);
  const kernel = n >= 2 ? boxLevelKernel() : null;
  if (kernel) {
    // per source row: its integral at byte 0, its levels after it (bounded memory: one row's levels)
    const levelFloats = n * 4, outFloat = levelFloats;
    const f = (boxView = kernelView(kernel.memory, (levelFloats + levels * levelFloats) * 4, boxView));
    for (let j = 0; j < h; j++) {
      const w1 = firstFootprintNm[j];
      if (!(w1 > 0)) throw new ParameterError('firstFootprintNm', `must be positive widths in nm, got ${w1}`);
      f.set(I.subarray(j * levelFloats, (j + 1) * levelFloats), 0);
      f.set(src.subarray(j * levelFloats, (j + 1) * levelFloats), outFloat);
      for (let l = 1; l < levels; l++) {
        const wNm = prefilterLevelWidthNm(w1, l), half = (0.5 * wNm) / stepNm;
        const kH = Math.floor(half), kL = Math.ceil(half);
        kernel.boxLevelRow(0, (outFloat + l * levelFloats) * 4, n, Math.min(kH, 0x3fffffff), half - kH, Math.min(kL, 0x3fffffff), kL - half, 1 / wNm);
      }
      if (layout === 'row-major') data.set(f.subarray(outFloat, outFloat + levels * levelFloats), j * levels * levelFloats);
      else for (let l = 0; l < levels; l++) data.set(f.subarray(outFloat + l * levelFloats, outFloat + (l + 1) * levelFloats), rowOf(j, l) * levelFloats);
    }
  } else {
    // I(Δ + w/2) of one level's row, in double: the box mean is a difference of two values near
    // ∫R up to Δmax, which float32 would round before the subtraction
    const upper = new Float64Array(n * 4);
    for (let j = 0; j < h; j++) {
      const w1 = firstFootprintNm[j];
      if (!(w1 > 0)) throw new ParameterError('firstFootprintNm', `must be positive widths in nm, got ${w1}`);
      data.set(src.subarray(j * n * 4, (j + 1) * n * 4), rowOf(j, 0) * n * 4);
      const row = j * n * 4, last = row + (n - 1) * 4;
      for (let l = 1; l < levels; l++) {
        const wNm = prefilterLevelWidthNm(w1, l), half = (0.5 * wNm) / stepNm, inv = 1 / wNm;
        const o = rowOf(j, l) * n * 4;
        // I at i ± half texels, linear between texels, held beyond the last, odd below 0. The
        // fractions are the same for every texel of a level: i + half lies kH texels past i at
        // fraction fH; i − half ≥ 0 lies kL texels before i at fraction fL; i − half < 0 mirrors
        // to half − i, kH − i texels from 0 at fraction fH. Each span of i is a loop without
        // branches.
        const kH = Math.floor(half), kL = Math.ceil(half), fH = half - kH, fL = kL - half;
        // I(i + half): between texels while i + kH ≤ n − 2, then held at I(n − 1)
        const upperEnd = Math.max(0, Math.min(n, n - 1 - kH));
        interpolateRun(upper, 0, I, row + kH * 4, upperEnd, fH);
        for (let i = upperEnd * 4; i < n * 4; i += 4) { upper[i] = I[last]; upper[i + 1] = I[last + 1]; upper[i + 2] = I[last + 2]; upper[i + 3] = I[last + 3]; }
        // minus I(i − half): mirrored (I odd) for i < kL, held where half − i reaches the last texel
        const mirrorEnd = Math.min(n, kL);
        for (let i = 0; i < mirrorEnd; i++) {
          const m = kH - i, d = o + i * 4, u = i * 4;
          if (m <= n - 2) {
            const b = row + m * 4;
            data[d] = (upper[u] + I[b] + (I[b + 4] - I[b]) * fH) * inv;
            data[d + 1] = (upper[u + 1] + I[b + 1] + (I[b + 5] - I[b + 1]) * fH) * inv;
            data[d + 2] = (upper[u + 2] + I[b + 2] + (I[b + 6] - I[b + 2]) * fH) * inv;
            data[d + 3] = (upper[u + 3] + I[b + 3] + (I[b + 7] - I[b + 3]) * fH) * inv;
          } else {
            data[d] = (upper[u] + I[last]) * inv; data[d + 1] = (upper[u + 1] + I[last + 1]) * inv;
            data[d + 2] = (upper[u + 2] + I[last + 2]) * inv; data[d + 3] = (upper[u + 3] + I[last + 3]) * inv;
          }
        }
        if (mirrorEnd < n) boxMeans(data, upper, I, o + mirrorEnd * 4, o + n * 4, mirrorEnd * 4, row, fL, inv);
      }
    }
  }
  return { data, integral };
}
