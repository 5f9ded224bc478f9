/**
 * Plain-data textures: a Float32Array of RGBA texels plus a descriptor of its axes, ranges,
 * units and normalisation. The renderer uploads these as they are; the CLI writes them to
 * disk with the descriptor as JSON.
 *
 * Sampling convention (all textures): texel i of an axis with n samples sits at
 *   x_i = min + i (max − min) / (n − 1),
 * i.e. texel centres on the end points, so a bilinear lookup at
 *   u = ((x − min) / (max − min) · (n − 1) + 0.5) / n
 * is exact at both ends and never reads past them.
 */

export interface TextureAxis {
  /** What the axis is, e.g. 'opd_nm', 'waves', 'L·N'. */
  readonly quantity: string;
  readonly unit: string;
  readonly min: number;
  readonly max: number;
  readonly samples: number;
  /** Short human text for previews and manifests. */
  readonly label: string;
}

export interface TextureData {
  readonly name: string;
  readonly description: string;
  readonly width: number;
  readonly height: number;
  /** RGBA, row-major, row 0 first (v = axis min), width·height·4 floats. */
  readonly data: Float32Array;
  readonly uAxis: TextureAxis;
  readonly vAxis: TextureAxis;
  /** What each channel stores. */
  readonly channels: readonly [string, string, string, string];
  /** Extra facts: normalisation constants, structure parameters, units of the values. */
  readonly meta: Readonly<Record<string, unknown>>;
}

/** Coordinate of sample i on an axis, by the convention above. */
export function axisValue(axis: TextureAxis, i: number): number {
  return axis.samples === 1 ? axis.min : axis.min + (i * (axis.max - axis.min)) / (axis.samples - 1);
}

/**
 * CPU bilinear lookup (what the GPU's LINEAR filter does, in double precision) at axis
 * coordinates (x, y), clamped to the axes' ranges. Returns RGBA.
 */
export function sampleBilinear(tex: TextureData, x: number, y: number): [number, number, number, number] {
  const fx = tex.uAxis.samples === 1 ? 0 : ((x - tex.uAxis.min) / (tex.uAxis.max - tex.uAxis.min)) * (tex.uAxis.samples - 1);
  const fy = tex.vAxis.samples === 1 ? 0 : ((y - tex.vAxis.min) / (tex.vAxis.max - tex.vAxis.min)) * (tex.vAxis.samples - 1);
  const cx = Math.min(Math.max(fx, 0), tex.width - 1), cy = Math.min(Math.max(fy, 0), tex.height - 1);
  const x0 = Math.min(Math.floor(cx), tex.width - 2 < 0 ? 0 : tex.width - 2), y0 = Math.min(Math.floor(cy), tex.height - 2 < 0 ? 0 : tex.height - 2);
  const x1 = Math.min(x0 + 1, tex.width - 1), y1 = Math.min(y0 + 1, tex.height - 1);
  const tx = cx - x0, ty = cy - y0;
  const out: [number, number, number, number] = [0, 0, 0, 0];
  for (let c = 0; c < 4; c++) {
    const a = tex.data[(y0 * tex.width + x0) * 4 + c], b = tex.data[(y0 * tex.width + x1) * 4 + c];
    const d = tex.data[(y1 * tex.width + x0) * 4 + c], e = tex.data[(y1 * tex.width + x1) * 4 + c];
    out[c] = (a * (1 - tx) + b * tx) * (1 - ty) + (d * (1 - tx) + e * tx) * ty;
  }
  return out;
}

/**
 * A fingerprint of a texture's texels, size and the meta values named (a number; equal inputs
 * give equal numbers): lets a builder recognise its own output unchanged later, after edits in
 * place would have changed it. Not a cryptographic hash: two FNV-1a-style lanes over the
 * texels' float32 bit patterns (each step is a bijection of the lane's state, so changing any
 * one value hashed always changes the result). `channels` (1–4, default 4) hashes each texel's
 * first channels only: the ones a reader uses. One pass, about 1 ns per value.
 */
export function textureFingerprint(t: TextureData, metaKeys: readonly string[] = [], channels: 1 | 2 | 3 | 4 = 4): number {
  const d = t.data;
  const bits = new Uint32Array(d.buffer, d.byteOffset, d.length);
  let a = (0x811c9dc5 ^ t.width) | 0, b = (0x9747b28c ^ t.height) | 0;
  if (channels === 4) {
    for (let k = 0; k < bits.length; k++) {
      const v = bits[k];
      a = Math.imul(a ^ v, 16777619);
      b = Math.imul(b ^ v, 0x5bd1e995) ^ k;
    }
  } else if (channels === 2) {
    // the same steps as the general loop below, without its inner loop (the micro OPD tables' case)
    for (let i = 0; i < bits.length; i += 4) {
      const v0 = bits[i], v1 = bits[i + 1];
      a = Math.imul(a ^ v0, 16777619);
      b = Math.imul(b ^ v0, 0x5bd1e995) ^ i;
      a = Math.imul(a ^ v1, 16777619);
      b = Math.imul(b ^ v1, 0x5bd1e995) ^ (i + 1);
    }
  } else {
    for (let i = 0; i < bits.length; i += 4) {
      for (let c = 0; c < channels; c++) {
        const k = i + c, v = bits[k];
        a = Math.imul(a ^ v, 16777619);
        b = Math.imul(b ^ v, 0x5bd1e995) ^ k;
      }
    }
  }
  const meta = new Float64Array(1), metaBits = new Uint32Array(meta.buffer);
  for (const key of metaKeys) {
    meta[0] = Number(t.meta[key]);
    a = Math.imul(a ^ metaBits[0], 16777619); a = Math.imul(a ^ metaBits[1], 16777619);
    b = Math.imul(b ^ metaBits[0], 0x5bd1e995); b = Math.imul(b ^ metaBits[1], 0x5bd1e995);
  }
  // 32 + 21 bits: an exact integer in a double
  return (a >>> 0) * 2097152 + (b >>> 11);
}
