/**
 * The rows of a paper-model reflectance texture R(Δ, m) that one material reads: a structure's
 * components use only their own wave counts m (one row each), so the shader samples a texture
 * of just those rows (and its running integral) instead of the whole table: a few hundred kB
 * rather than megabytes, which keeps a software rasteriser's scattered Δ lookups in the CPU's
 * caches (measured on SwiftShader in the client bench; a GPU's texture cache gains the same way).
 */
import { ParameterError, type TextureData } from '../core/index.js';

/**
 * A copy of rows `waves[k]` (m, whole numbers in [1, t.height]; row m − 1 of t) of a
 * reflectance texture with a waves axis, as a texture of waves.length rows in that order
 * (row k holds m = waves[k]); the Δ axis, channels and meta are t's, the v axis is the row index.
 */
export function cropReflectanceRows(t: TextureData, waves: readonly number[]): TextureData {
  if (t.vAxis.quantity !== 'waves') throw new ParameterError('reflectance', `must have a waves axis (rows m) to crop rows, got ${t.vAxis.quantity}`);
  const w = t.width;
  const data = new Float32Array(w * 4 * waves.length);
  waves.forEach((m, k) => {
    if (!Number.isInteger(m) || m < 1 || m > t.height) throw new ParameterError('waves', `must be whole numbers in [1, ${t.height}], got ${m}`);
    data.set(t.data.subarray((m - 1) * w * 4, m * w * 4), k * w * 4);
  });
  return {
    ...t,
    name: `${t.name}-rows-${waves.join('-')}`,
    description: `Rows m = ${waves.join(', ')} of ${t.name}`,
    height: waves.length,
    data,
    vAxis: { quantity: 'row', unit: '1', min: 0, max: waves.length - 1, samples: waves.length, label: `row k: m = ${waves.join(', ')}` },
    meta: { ...t.meta, rowsOf: t.name, waves: waves.join(',') },
  };
}
