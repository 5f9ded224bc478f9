/**
 * The change a structure makes to its bare base: for a physical-amplitude reflectance table
 * R(Δ, cosθi) (rows cosθi, Δ from 0; or a multilayer's R(s, cosθi), thickness scale s from 0),
 * the table
 *   C(Δ, cosθi) = max(R(Δ, cosθi), 0) − max(R(0, cosθi), 0)   (per RGB channel),
 * the structure's reflectance less that of its bare base R_bare(cosθi) = R(0, cosθi), the same
 * table at Δ = 0 (no film, or no stack: the substrate under the ambient medium).
 *
 * Three.js's physical shading takes a structure as a change to its own Fresnel F:
 * F' = F + s (R − R_bare) tint (glsl/structural-light-reflectance.glsl). R_bare does not depend on
 * Δ, so C has the same footprint levels as R less R_bare (a box mean is linear), and one lookup
 * of C gives R − R_bare where two lookups (R, and R_bare at Δ = 0) gave it before. Bilinear
 * interpolation is linear too, so between texels C is R − R_bare exactly.
 *
 * Approximations (labelled):
 * - the clamp at 0 of an out-of-gamut reflectance (a negative linear sRGB channel) is taken at
 *   the texels, before the footprint means and the GPU's interpolation, where a lookup of R
 *   clamps after them: a footprint's mean of the clamped colours instead of the clamped mean.
 *   At the texel centres of level 0 the two agree;
 * - the footprint levels take R as 0 beyond Δmax (reflectance-prefilter.ts), so a wide box
 *   reaching past the table's end falls towards half of R there; the levels of C take the change
 *   as 0 there, so the same box fades towards the bare base.
 * test/unit/reflectance-change.test.ts measures both.
 */
import { ParameterError } from '../errors.js';
import type { TextureData } from './texture-data.js';

/**
 * C(Δ, cosθi) = max(R, 0) − max(R(0, cosθi), 0) of a physical-amplitude reflectance table
 * (see the module comment). `table`: RGBA float texels, uAxis the OPD Δ in nm from 0
 * (quantity 'opd_nm') or a thickness scale from 0 ('thickness_scale'), vAxis cosθi in [0, 1]
 * (quantity 'cos_theta_i'). Returns a table of the
 * same size and axes, RGB the change (linear sRGB, relative to the same white as R, can be
 * negative), A copied from R.
 */
export function reflectanceChangeFromBare(table: TextureData): TextureData {
  if (!table || !(table.data instanceof Float32Array)) throw new ParameterError('table', 'must be a TextureData with Float32Array texels');
  if ((table.uAxis.quantity !== 'opd_nm' && table.uAxis.quantity !== 'thickness_scale') || table.uAxis.min !== 0) {
    throw new ParameterError('table', `must start at its bare base along u: the OPD Δ or the thickness scale from 0 (uAxis.quantity 'opd_nm' or 'thickness_scale', min 0), got ${table.uAxis.quantity} from ${table.uAxis.min}`);
  }
  if (table.vAxis.quantity !== 'cos_theta_i') throw new ParameterError('table', `must have cosθi rows (vAxis.quantity 'cos_theta_i', the physical amplitude model), got ${table.vAxis.quantity}`);
  const { width, height } = table;
  if (table.data.length !== width * height * 4) throw new ParameterError('table', `must hold width × height × 4 = ${width * height * 4} floats, got ${table.data.length}`);
  const r = table.data, c = new Float32Array(r.length);
  for (let row = 0; row < height; row++) {
    const o = row * width * 4;
    const b0 = Math.max(r[o], 0), b1 = Math.max(r[o + 1], 0), b2 = Math.max(r[o + 2], 0);
    for (let i = o, end = o + width * 4; i < end; i += 4) {
      c[i] = Math.max(r[i], 0) - b0;
      c[i + 1] = Math.max(r[i + 1], 0) - b1;
      c[i + 2] = Math.max(r[i + 2], 0) - b2;
      c[i + 3] = r[i + 3];
    }
  }
  return {
    name: `${table.name}-change`,
    description: `${table.description} Less its bare base: RGB = max(R, 0) − max(R(Δ = 0, cosθi), 0) per row.`,
    width, height, data: c, uAxis: table.uAxis, vAxis: table.vAxis,
    channels: ['R − R_bare (linear sRGB)', 'G − G_bare (linear sRGB)', 'B − B_bare (linear sRGB)', table.channels[3]],
    meta: { ...table.meta, changeFromBare: true },
  };
}
