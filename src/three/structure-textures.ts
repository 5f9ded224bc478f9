/**
 * Upload of the core's plain-data textures (TextureData) as three.js DataTextures, and the
 * small light-dependent data a structure needs (illuminant ratio, spectral weights).
 * Float32 textures (R, RG or RGBA), linear filtering (WebGL2 + OES_texture_float_linear, which SwiftShader and
 * desktop GPUs provide), clamp to edge, no mipmaps, no colour-space conversion (data, not colour).
 *
 * Renderer-independent: three.js is imported for its types only. The classes and constants come
 * from the caller's `ThreeRuntime` (the namespace of 'three' or 'three/webgpu', which export the
 * same classes), so the WebGPU entry can use this module without importing 'three'.
 */
import type * as THREE from 'three';
import {
  buildReflectanceTexture, CMF_XBAR, DEFAULT_OPD_SAMPLES, CMF_YBAR, CMF_ZBAR, illuminantToLinearSRGB, parseIlluminant,
  SAMPLE_COUNT, WAVELENGTHS_NM, checkInteger, ParameterError, type Illuminant, type MicroOpdTables, type TextureData,
} from '../core/index.js';

/** The three.js classes and constants a structure creates its GPU objects with ('three' or 'three/webgpu'). */
export type ThreeRuntime = Pick<typeof THREE,
  'DataTexture' | 'Data3DTexture' | 'Vector2' | 'Vector3' | 'Vector4' |
  'RedFormat' | 'RGFormat' | 'RGBAFormat' | 'FloatType' | 'LinearFilter' | 'NearestFilter' | 'ClampToEdgeWrapping' | 'RepeatWrapping' | 'NoColorSpace'>;

/**
 * A DataTexture (32-bit float) of a TextureData's first `channels` channels (1, 2 or 4; the data
 * is shared when all 4 are kept). Fewer channels = less for a software rasteriser to filter.
 * (Half floats were tried: slower on SwiftShader, which converts them per fetch.)
 */
export function dataTextureOf(T: ThreeRuntime, tex: TextureData, filter: THREE.MagnificationTextureFilter = T.LinearFilter, wrapS: THREE.Wrapping = T.ClampToEdgeWrapping, channels: 1 | 2 | 4 = 4): THREE.DataTexture {
  const n = tex.width * tex.height;
  let data = tex.data;
  if (channels !== 4) {
    data = new Float32Array(n * channels);
    for (let i = 0; i < n; i++) for (let c = 0; c < channels; c++) data[i * channels + c] = tex.data[4 * i + c];
  }
  const format = channels === 1 ? T.RedFormat : channels === 2 ? T.RGFormat : T.RGBAFormat;
  return floatTexture(T, data, tex.width, tex.height, format, filter, wrapS, tex.name);
}

/**
 * The module's float DataTexture: `filter` for magnification and minification, wrapS as given
 * (clamp to edge by default), wrapT clamp to edge, no mipmaps, no colour space, no flip.
 */
function floatTexture(T: ThreeRuntime, data: Float32Array, width: number, height: number, format: THREE.PixelFormat, filter: THREE.MagnificationTextureFilter, wrapS: THREE.Wrapping = T.ClampToEdgeWrapping, name = ''): THREE.DataTexture {
  const t = new T.DataTexture(data, width, height, format, T.FloatType);
  t.magFilter = filter;
  t.minFilter = filter;
  t.wrapS = wrapS;
  t.wrapT = T.ClampToEdgeWrapping;
  t.generateMipmaps = false;
  t.colorSpace = T.NoColorSpace;
  t.flipY = false;
  t.name = name;
  t.needsUpdate = true;
  return t;
}

/**
 * A Data3DTexture (32-bit float RGBA, the same data, no copy) of a TextureData whose rows are
 * `depth` equal slices stacked along v: row j · (height / depth) + k is slice j's row k, so the
 * texture is width × (height / depth) × depth. Linear filtering on all three axes (one
 * trilinear fetch blends two neighbouring rows within a slice and two neighbouring slices),
 * clamp to edge on all three, no mipmaps, no colour space, no flip. A physical-amplitude
 * table's footprint levels (core buildPrefilteredReflectanceTexture, level-major) are such a
 * stack: one slice per level, one row per cosθi row.
 */
export function dataTexture3DOf(T: ThreeRuntime, tex: TextureData, depth: number): THREE.Data3DTexture {
  checkInteger('depth', depth, 1, tex.height);
  if (tex.height % depth !== 0) throw new ParameterError('depth', `must divide the texture's ${tex.height} rows, got ${depth}`);
  const t = floatTexture3D(T, new T.Data3DTexture(tex.data, tex.width, tex.height / depth, depth), tex.name);
  t.needsUpdate = true;
  return t;
}

/** The module's 3D settings: 32-bit float RGBA, linear on all three axes, clamp to edge, no mipmaps, no colour space, no flip. */
function floatTexture3D(T: ThreeRuntime, t: THREE.Data3DTexture, name: string): THREE.Data3DTexture {
  t.format = T.RGBAFormat;
  t.type = T.FloatType;
  t.magFilter = T.LinearFilter;
  t.minFilter = T.LinearFilter;
  t.wrapS = t.wrapT = t.wrapR = T.ClampToEdgeWrapping;
  t.generateMipmaps = false;
  t.colorSpace = T.NoColorSpace;
  t.flipY = false;
  t.unpackAlignment = 1;
  t.name = name;
  return t;
}

/**
 * A Data3DTexture as dataTexture3DOf's, width × rowsPerSlice × depth, whose texels are built
 * by `build` when three.js first reads them (its upload, when a shader samples the texture):
 * a view no shader reads costs no memory. setLazyTexels gives it new texels the same way.
 */
export function lazyDataTexture3D(T: ThreeRuntime, width: number, rowsPerSlice: number, depth: number, name: string, build: () => Float32Array): THREE.Data3DTexture {
  const t = floatTexture3D(T, new T.Data3DTexture(null, width, rowsPerSlice, depth), name);
  setLazyTexels(t, build);
  return t;
}

/** A 32-bit float RGBA DataTexture as dataTextureOf's (linear, clamp to edge), width × height, whose texels `build` makes when three.js first reads them. */
export function lazyDataTexture(T: ThreeRuntime, width: number, height: number, name: string, build: () => Float32Array): THREE.DataTexture {
  const t = floatTexture(T, null as unknown as Float32Array, width, height, T.RGBAFormat, T.LinearFilter, T.ClampToEdgeWrapping, name);
  setLazyTexels(t, build);
  return t;
}

/** Gives a lazy texture (or any DataTexture or Data3DTexture) texels that `build` makes on their first read, and marks it for upload. */
export function setLazyTexels(t: THREE.DataTexture | THREE.Data3DTexture, build: () => Float32Array): void {
  let data: Float32Array | null = null;
  Object.defineProperty(t.image, 'data', {
    configurable: true, enumerable: true,
    get: () => (data ??= build()),
    set: (v: Float32Array) => { data = v; },
  });
  t.needsUpdate = true;
}

/**
 * Packs a component's two micro OPD tables into one RGBA float texture, (in R, in couples,
 * out R, out couples), so one fetch at (D·N, D·U) gives a direction's value both as the light
 * and as the eye. The tables must share their size and axes (the core builds them so).
 */
export function packedOpdTexture(T: ThreeRuntime, tables: MicroOpdTables): THREE.DataTexture {
  const a = tables.opdIn, b = tables.opdOut;
  if (a.width !== b.width || a.height !== b.height || a.uAxis.min !== b.uAxis.min || a.uAxis.max !== b.uAxis.max || a.vAxis.min !== b.vAxis.min || a.vAxis.max !== b.vAxis.max) {
    throw new ParameterError('tables', 'opdIn and opdOut must have the same size and axes');
  }
  const n = a.width * a.height;
  const data = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) { data[4 * i] = a.data[4 * i]; data[4 * i + 1] = a.data[4 * i + 1]; data[4 * i + 2] = b.data[4 * i]; data[4 * i + 3] = b.data[4 * i + 1]; }
  return floatTexture(T, data, a.width, a.height, T.RGBAFormat, T.LinearFilter, T.ClampToEdgeWrapping, `${a.name}+${b.name}`);
}

/** True when a table does not vary along D·U (every row equal): an isotropic structure (a film). */
export function isIsotropic(tex: TextureData): boolean {
  const w = tex.width * 4;
  for (let j = 1; j < tex.height; j++) for (let i = 0; i < w; i++) if (tex.data[j * w + i] !== tex.data[i]) return false;
  return true;
}

/** (offset, range, width, height) of a micro OPD table, as the shader's meta uniform. */
export function opdTableMeta(tex: TextureData): [number, number, number, number] {
  return [Number(tex.meta.opdPerNmOffset), Number(tex.meta.opdPerNmRange), tex.width, tex.height];
}

const reflectanceBySamples = new Map<number, TextureData>();

/**
 * The reflectance texture R(Δ, m) under E, built once per page and Δ sample count (~0.7 s at
 * the default 6144) and shared by every material: light spectra are applied by the per-channel
 * ratio (illuminantRatio), so it never needs rebuilding when the light changes.
 * `opdSamples`: texels along Δ, 2 … 8192 (core buildReflectanceTexture); default
 * DEFAULT_OPD_SAMPLES. Fewer samples (a renderer whose MAX_TEXTURE_SIZE is smaller,
 * fitReflectanceToRenderer) cover the same Δ range more coarsely.
 */
export function sharedReflectanceData(opdSamples: number = DEFAULT_OPD_SAMPLES): TextureData {
  let t = reflectanceBySamples.get(opdSamples);
  if (!t) {
    t = buildReflectanceTexture({ illuminant: 'E', opdSamples });
    reflectanceBySamples.set(opdSamples, t);
  }
  return t;
}

/** Lights whose R(Δ, m) stays cached (oldest dropped first). */
const REFLECTANCE_LIGHT_CACHE = 8;
const reflectanceByLight = new Map<string, TextureData>();
/**
 * The paper's reflectance texture R(Δ, m) built under a light spectrum (the 'exact' light path),
 * ~10 ms on first use per light, then cached for the last REFLECTANCE_LIGHT_CACHE
 * lights: switching back among them is free. 'E' is the shared texture above.
 * `opdSamples`: texels along Δ, 2 … 8192; default DEFAULT_OPD_SAMPLES (as sharedReflectanceData).
 */
export function sharedReflectanceFor(illuminant: string, opdSamples: number = DEFAULT_OPD_SAMPLES): TextureData {
  const name = parseIlluminant(illuminant, 'illuminant').name;
  if (name === 'E') return sharedReflectanceData(opdSamples);
  const key = `${name} ${opdSamples}`;
  let t = reflectanceByLight.get(key);
  if (!t) {
    t = buildReflectanceTexture({ illuminant: name, opdSamples });
    // a bounded cache: a dragged temperature slider makes a new light per step (3 MB each)
    if (reflectanceByLight.size >= REFLECTANCE_LIGHT_CACHE) reflectanceByLight.delete(reflectanceByLight.keys().next().value as string);
    reflectanceByLight.set(key, t);
  }
  return t;
}

/**
 * illuminantToLinearSRGB(light) / illuminantToLinearSRGB(E), per channel: multiplying a texel
 * built under E by it is exact for a white (spectrally flat) reflectance and an approximation
 * for coloured ones — the paper's "reflectance × light colour" (§3.2).
 */
export function illuminantRatio(light: Illuminant | string): [number, number, number] {
  const ill = typeof light === 'string' ? parseIlluminant(light, 'illuminant') : light;
  const a = illuminantToLinearSRGB(ill), e = illuminantWhite('E');
  return [a[0] / e[0], a[1] / e[1], a[2] / e[2]];
}

const whiteByName = new Map<string, readonly [number, number, number]>();
/**
 * illuminantToLinearSRGB of a light named by its string (parseIlluminant's syntax), kept per
 * name: a light's spectrum is a function of its name, and a scene's many structures under one
 * light would each parse it and sum its 471 samples again. Bounded (32 names, the oldest goes).
 */
export function illuminantWhite(name: string): readonly [number, number, number] {
  let w = whiteByName.get(name);
  if (!w) {
    w = illuminantToLinearSRGB(parseIlluminant(name, 'illuminant'));
    if (whiteByName.size >= 32) whiteByName.delete(whiteByName.keys().next().value as string);
    whiteByName.set(name, w);
  }
  return w;
}

/** illuminantRatio of a light named by its string, through illuminantWhite. */
export function illuminantRatioOf(name: string): [number, number, number] {
  const a = illuminantWhite(name), e = illuminantWhite('E');
  return [a[0] / e[0], a[1] / e[1], a[2] / e[2]];
}

/**
 * Spectral weights for the reference mode: `samples` wavelengths (81: 380–780 nm every 5 nm;
 * 471: the core's 360–830 nm 1 nm grid, where the mode reproduces the core exactly), each texel
 * (w_x, w_y, w_z, π/λ in 1/nm) with w = S(λ) x̄(λ) / Σ S ȳ over the same samples, so a perfect reflector
 * has Y = 1 exactly. Returned as plain data (samples × 1 RGBA).
 */
export function spectralWeightsData(light: Illuminant | string, samples: number): Float32Array {
  checkInteger('spectralSamples', samples, 2, SAMPLE_COUNT);
  const ill = typeof light === 'string' ? parseIlluminant(light, 'illuminant') : light;
  const lo = samples === SAMPLE_COUNT ? WAVELENGTHS_NM[0] : 380, hi = samples === SAMPLE_COUNT ? WAVELENGTHS_NM[SAMPLE_COUNT - 1] : 780;
  const at = (arr: ArrayLike<number>, lambda: number): number => {
    // linear interpolation on the 1 nm grid (exact at whole nm)
    const f = lambda - WAVELENGTHS_NM[0];
    const i = Math.min(Math.max(Math.floor(f), 0), SAMPLE_COUNT - 2);
    const t = f - i;
    return arr[i] * (1 - t) + arr[i + 1] * t;
  };
  const out = new Float32Array(samples * 4);
  let c = 0;
  for (let k = 0; k < samples; k++) {
    const l = lo + (k * (hi - lo)) / (samples - 1);
    c += at(ill.spd, l) * at(CMF_YBAR, l);
  }
  for (let k = 0; k < samples; k++) {
    const l = lo + (k * (hi - lo)) / (samples - 1);
    const s = at(ill.spd, l) / c;
    out[4 * k] = s * at(CMF_XBAR, l);
    out[4 * k + 1] = s * at(CMF_YBAR, l);
    out[4 * k + 2] = s * at(CMF_ZBAR, l);
    out[4 * k + 3] = Math.PI / l;
  }
  return out;
}

/** The spectral weights as a NEAREST-filtered float texture (read with texelFetch). */
export function spectralWeightsTexture(T: ThreeRuntime, light: Illuminant | string, samples: number): THREE.DataTexture {
  return floatTexture(T, spectralWeightsData(light, samples), samples, 1, T.RGBAFormat, T.NearestFilter);
}

/** A 1×1 texture holding `value` in every channel (a constant global texture). */
export function constantTexture(T: ThreeRuntime, value: number): THREE.DataTexture {
  const t = new T.DataTexture(new Float32Array([value, value, value, 1]), 1, 1, T.RGBAFormat, T.FloatType);
  t.needsUpdate = true;
  return t;
}
