/**
 * Loading back a folder written by `structural-color textures` (manifest.json + per texture a
 * raw float32 `.f32`, an OpenEXR `.exr` and a PNG preview): the paper's claim that textures
 * with a physical meaning can be edited one by one (§6) made usable. Browser-safe: it takes the
 * folder as a map of file name → bytes (the Node helper src/node/texture-folder-reader.ts
 * reads a directory; the viewer takes dropped files), and decoders for the image formats it
 * does not read itself (EXR, PNG) from the caller.
 *
 * Per manifest entry the data comes from, in this order: the `.f32` (exact; little-endian
 * float32 RGBA, row 0 = v minimum) when the manifest lists it and the file is present, else the
 * `.exr`, else a PNG of exactly the texture's size (8-bit or 16-bit, channel / max; the
 * `textures` previews are plots with axes, larger than the texture, and are refused). To use an
 * edited EXR, delete the `.f32` or its `raw_float32` field.
 *
 * Everything is validated, and every error names the file (and entry) and what is wrong:
 * manifest fields (name, width, height, channels, axes with samples = size, meta), byte
 * sizes, finite texels, and each slot's ranges: micro OPD tables (meta opdPerNmOffset and
 * opdPerNmRange finite, range > 0; channel G ("couples") in [0, 1]; axes D·N ∈ [0, 1], D·U ∈
 * [−1, 1]), the reflectance texture (u axis opd_nm from 0, v axis waves 1 … M, or cosθi in
 * [0, 1]), the intensity texture (values ≥ 0), global textures (R ≥ 0, finite meta
 * thicknessMaxNm > 0 when given). A pair of micro tables must share size and axes.
 */
import type { MicroOpdTables } from './micro-opd-texture.js';
import type { TextureAxis, TextureData } from './texture-data.js';

/** An error in a texture folder: `file` names the file, the message says what is wrong. */
export class TextureFolderError extends Error {
  readonly file: string;
  constructor(file: string, message: string) {
    super(`${file}: ${message}`);
    this.name = 'TextureFolderError';
    this.file = file;
  }
}

/** A decoded image: width × height texels, `channels` values each (1–4), row 0 first. */
export interface DecodedImage {
  width: number;
  height: number;
  channels: number;
  data: Float32Array | Uint8Array | Uint16Array;
  /** Largest code value for integer data (255, 65535); omitted for float data. */
  maxValue?: number;
  /** Whether row 0 of `data` is the image's top row (a PNG: true; then it is flipped to v minimum first). */
  topRowFirst?: boolean;
}

export interface TextureFolderDecoders {
  exr?: (bytes: Uint8Array) => DecodedImage | Promise<DecodedImage>;
  png?: (bytes: Uint8Array) => DecodedImage | Promise<DecodedImage>;
}

/** What a texture of the folder is used as. */
export type TextureSlot = 'reflectance' | 'micro-opd' | 'intensity' | 'global';
export const TEXTURE_SLOTS: readonly TextureSlot[] = ['reflectance', 'micro-opd', 'intensity', 'global'];

export interface LoadedTexture {
  texture: TextureData;
  slot: TextureSlot;
  /** The file its texels came from. */
  source: string;
}

export interface TextureFolder {
  /** Every texture of the manifest, in its order. */
  textures: LoadedTexture[];
  /** The reflectance texture, if the folder has one. */
  reflectance: TextureData | null;
  /** Micro OPD table pairs by structure name ('thin-film', 'grating', …: the name before -opd-in / -opd-out). */
  microTables: Record<string, MicroOpdTables>;
  intensity: TextureData | null;
  /** Global textures (thickness maps) by texture name. */
  global: Record<string, TextureData>;
}

/** Largest texture side accepted (WebGL2's common MAX_TEXTURE_SIZE). */
export const TEXTURE_FOLDER_MAX_SIZE = 8192;

type Files = ReadonlyMap<string, Uint8Array> | Readonly<Record<string, Uint8Array>>;

function getFile(files: Files, name: string): Uint8Array | undefined {
  return files instanceof Map ? files.get(name) : (files as Record<string, Uint8Array>)[name];
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function checkAxis(file: string, field: string, v: unknown, samples: number): TextureAxis {
  if (!isObject(v)) throw new TextureFolderError(file, `${field} must be an object {quantity, unit, min, max, samples, label}`);
  const { quantity, unit, min, max, label } = v;
  if (typeof quantity !== 'string' || quantity === '') throw new TextureFolderError(file, `${field}.quantity must be a non-empty string, got ${JSON.stringify(quantity)}`);
  if (typeof unit !== 'string') throw new TextureFolderError(file, `${field}.unit must be a string, got ${JSON.stringify(unit)}`);
  // one sample: a degenerate axis (min = max allowed); more: min < max
  if (typeof min !== 'number' || !Number.isFinite(min) || typeof max !== 'number' || !Number.isFinite(max) || !(max > min || (samples === 1 && max === min))) {
    throw new TextureFolderError(file, `${field} must have finite min < max${samples === 1 ? ' (or min = max for one sample)' : ''}, got min ${JSON.stringify(min)}, max ${JSON.stringify(max)}`);
  }
  if (v.samples !== samples) throw new TextureFolderError(file, `${field}.samples must equal the texture's size ${samples}, got ${JSON.stringify(v.samples)}`);
  return { quantity, unit, min, max, samples, label: typeof label === 'string' ? label : quantity };
}

function checkSize(file: string, field: string, v: unknown): number {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > TEXTURE_FOLDER_MAX_SIZE) throw new TextureFolderError(file, `${field} must be an integer in [1, ${TEXTURE_FOLDER_MAX_SIZE}], got ${JSON.stringify(v)}`);
  return v;
}

/** A manifest texture entry's descriptor (everything but the texels), validated. */
interface EntryHead {
  name: string; description: string; width: number; height: number; channels: [string, string, string, string];
  uAxis: TextureAxis; vAxis: TextureAxis; meta: Record<string, unknown>;
  files: { raw_float32?: string; exr?: string; preview_png?: string };
}

function checkEntry(e: unknown, i: number): EntryHead {
  if (!isObject(e)) throw new TextureFolderError('manifest.json', `textures[${i}] must be an object`);
  const name = e.name;
  if (typeof name !== 'string' || !/^[\w.-]+$/.test(name)) throw new TextureFolderError('manifest.json', `textures[${i}].name must be a file-name-safe string, got ${JSON.stringify(name)}`);
  const file = `manifest.json (texture ${name})`;
  const width = checkSize(file, 'width', e.width), height = checkSize(file, 'height', e.height);
  const ch = e.channels;
  if (!Array.isArray(ch) || ch.length !== 4 || !ch.every((c) => typeof c === 'string')) throw new TextureFolderError(file, `channels must be 4 strings (R, G, B, A), got ${JSON.stringify(ch)}`);
  const uAxis = checkAxis(file, 'u_axis', e.u_axis, width), vAxis = checkAxis(file, 'v_axis', e.v_axis, height);
  if (!isObject(e.meta)) throw new TextureFolderError(file, 'meta must be an object');
  const f = e.files;
  if (!isObject(f)) throw new TextureFolderError(file, 'files must be an object {raw_float32, exr, preview_png}');
  for (const k of ['raw_float32', 'exr', 'preview_png'] as const) {
    if (f[k] !== undefined && (typeof f[k] !== 'string' || !/^[\w.-]+$/.test(f[k] as string))) throw new TextureFolderError(file, `files.${k} must be a file name in the folder, got ${JSON.stringify(f[k])}`);
  }
  return {
    name, description: typeof e.description === 'string' ? e.description : name, width, height,
    channels: ch as [string, string, string, string], uAxis, vAxis, meta: e.meta,
    files: f as EntryHead['files'],
  };
}

/** RGBA float32 texels of a decoded image (missing channels: G = B = R for grey, A = 1), row 0 = v minimum. */
function toRgba(file: string, img: DecodedImage, w: number, h: number): Float32Array {
  if (!img || img.width !== w || img.height !== h) {
    throw new TextureFolderError(file, `is ${img?.width}×${img?.height}, the manifest says ${w}×${h}${/\.png$/i.test(file) ? ' (a texture preview is a plot with axes, not the texture: edit the .exr or .f32)' : ''}`);
  }
  const c = img.channels;
  if (!(c >= 1 && c <= 4) || img.data.length !== w * h * c) throw new TextureFolderError(file, `decoded to ${img.data.length} values, expected ${w}×${h}×${c}`);
  const scale = img.maxValue ? 1 / img.maxValue : 1;
  const out = new Float32Array(w * h * 4);
  for (let j = 0; j < h; j++) {
    const src = img.topRowFirst ? h - 1 - j : j;
    for (let i = 0; i < w; i++) {
      const s = (src * w + i) * c, d = (j * w + i) * 4;
      const v = (k: number) => img.data[s + k] * scale;
      if (c === 1) { out[d] = out[d + 1] = out[d + 2] = v(0); out[d + 3] = 1; }
      else if (c === 2) { out[d] = out[d + 1] = out[d + 2] = v(0); out[d + 3] = v(1); }
      else { out[d] = v(0); out[d + 1] = v(1); out[d + 2] = v(2); out[d + 3] = c === 4 ? v(3) : 1; }
    }
  }
  return out;
}

async function texels(files: Files, e: EntryHead, decoders: TextureFolderDecoders): Promise<{ data: Float32Array; source: string }> {
  const raw = e.files.raw_float32 !== undefined ? getFile(files, e.files.raw_float32) : undefined;
  if (raw) {
    const expected = e.width * e.height * 16;
    if (raw.byteLength !== expected) throw new TextureFolderError(e.files.raw_float32!, `is ${raw.byteLength} bytes, expected ${expected} (${e.width} × ${e.height} RGBA float32)`);
    const data = new Float32Array(e.width * e.height * 4);
    const view = new DataView(raw.buffer, raw.byteOffset, raw.byteLength);
    for (let k = 0; k < data.length; k++) data[k] = view.getFloat32(4 * k, true);
    return { data, source: e.files.raw_float32! };
  }
  for (const [kind, key] of [['exr', 'exr'], ['png', 'preview_png']] as const) {
    const name = e.files[key];
    const bytes = name !== undefined ? getFile(files, name) : undefined;
    if (!bytes) continue;
    const decode = decoders[kind];
    if (!decode) throw new TextureFolderError(name!, `no ${kind.toUpperCase()} decoder was given (and no ${e.files.raw_float32 ?? `${e.name}.f32`} is present)`);
    let img: DecodedImage;
    try { img = await decode(bytes); } catch (err) { throw new TextureFolderError(name!, `is not a readable ${kind.toUpperCase()} (${(err as Error)?.message ?? err})`); }
    return { data: toRgba(name!, img, e.width, e.height), source: name! };
  }
  const listed = [e.files.raw_float32, e.files.exr, e.files.preview_png].filter((x) => x !== undefined);
  throw new TextureFolderError(listed[0] ?? `${e.name}.f32`, `missing: texture ${e.name} has none of its files ${listed.join(', ') || '(none listed)'} in the folder`);
}

/** The slot a texture fills, from its axes and meta (what `textures` writes). */
export function textureSlot(t: Pick<TextureData, 'name' | 'uAxis' | 'vAxis' | 'meta'>): TextureSlot | null {
  if (t.uAxis.quantity === 'opd_nm') return 'reflectance';
  if (t.meta.opdPerNmOffset !== undefined || /-opd-(in|out)$/.test(t.name)) return 'micro-opd';
  if (t.uAxis.quantity === 'slit_opd_per_lambda') return 'intensity';
  if (t.uAxis.quantity === 'u' && t.vAxis.quantity === 'v') return 'global';
  return null;
}

function finiteNumber(file: string, field: string, v: unknown): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new TextureFolderError(file, `${field} must be a finite number, got ${JSON.stringify(v)}`);
  return v;
}

/** Range checks of one texture for its slot; `file` is where its texels came from. */
function checkSlot(t: TextureData, slot: TextureSlot, file: string, manifest: string): void {
  const n = t.width * t.height;
  const texel = (k: number) => `texel (${k % t.width}, ${Math.floor(k / t.width)})`;
  for (let k = 0; k < n; k++) for (let c = 0; c < 4; c++) {
    if (!Number.isFinite(t.data[4 * k + c])) throw new TextureFolderError(file, `${texel(k)} channel ${'RGBA'[c]} is ${t.data[4 * k + c]}, must be finite`);
  }
  if (slot === 'micro-opd') {
    finiteNumber(manifest, 'meta.opdPerNmOffset', t.meta.opdPerNmOffset);
    const range = finiteNumber(manifest, 'meta.opdPerNmRange', t.meta.opdPerNmRange);
    if (!(range > 0)) throw new TextureFolderError(manifest, `meta.opdPerNmRange must be > 0, got ${range}`);
    if (t.uAxis.min !== 0 || t.uAxis.max !== 1) throw new TextureFolderError(manifest, `u_axis (D·N) must span [0, 1], got [${t.uAxis.min}, ${t.uAxis.max}]`);
    if (t.vAxis.min !== -1 || t.vAxis.max !== 1) throw new TextureFolderError(manifest, `v_axis (D·U) must span [−1, 1], got [${t.vAxis.min}, ${t.vAxis.max}]`);
    if (t.width < 2 || t.height < 2) throw new TextureFolderError(manifest, `a micro OPD table needs at least 2 × 2 texels, got ${t.width} × ${t.height}`);
    for (let k = 0; k < n; k++) {
      const g = t.data[4 * k + 1];
      if (g < 0 || g > 1) throw new TextureFolderError(file, `${texel(k)} channel G (couples) is ${g}, must be in [0, 1]`);
    }
  } else if (slot === 'reflectance') {
    if (t.uAxis.min !== 0) throw new TextureFolderError(manifest, `u_axis (opd_nm) must start at 0, got ${t.uAxis.min}`);
    const waves = t.vAxis.quantity === 'waves';
    if (waves && (t.vAxis.min !== 1 || t.vAxis.max !== t.height)) throw new TextureFolderError(manifest, `v_axis (waves) must run 1 … ${t.height} (one row per m), got ${t.vAxis.min} … ${t.vAxis.max}`);
    if (!waves && (t.vAxis.min < 0 || t.vAxis.max > 1)) throw new TextureFolderError(manifest, `v_axis must be waves (1 … M) or cosθi in [0, 1], got ${t.vAxis.quantity} ${t.vAxis.min} … ${t.vAxis.max}`);
    for (let k = 0; k < n; k++) for (let c = 0; c < 3; c++) {
      const v = t.data[4 * k + c];
      if (Math.abs(v) > 100) throw new TextureFolderError(file, `${texel(k)} channel ${'RGB'[c]} is ${v}, must be a linear sRGB reflectance colour in [−100, 100]`);
    }
  } else if (slot === 'intensity') {
    for (let k = 0; k < n; k++) if (t.data[4 * k] < 0) throw new TextureFolderError(file, `${texel(k)} channel R (intensity) is ${t.data[4 * k]}, must be ≥ 0`);
  } else {
    if (t.meta.thicknessMaxNm !== undefined) {
      const m = finiteNumber(manifest, 'meta.thicknessMaxNm', t.meta.thicknessMaxNm);
      if (!(m > 0)) throw new TextureFolderError(manifest, `meta.thicknessMaxNm must be > 0, got ${m}`);
    }
    for (let k = 0; k < n; k++) if (t.data[4 * k] < 0) throw new TextureFolderError(file, `${texel(k)} channel R (global value) is ${t.data[4 * k]}, must be ≥ 0`);
  }
}

function sameAxes(a: TextureData, b: TextureData): boolean {
  return a.width === b.width && a.height === b.height && a.uAxis.min === b.uAxis.min && a.uAxis.max === b.uAxis.max && a.vAxis.min === b.vAxis.min && a.vAxis.max === b.vAxis.max;
}

/**
 * Parses a texture folder (file name → bytes; must hold manifest.json) into TextureData by
 * slot. `decoders` supplies EXR / PNG decoding where a texture has no .f32. Throws
 * TextureFolderError naming the file and the problem.
 */
export async function loadTextureFolder(files: Files, decoders: TextureFolderDecoders = {}): Promise<TextureFolder> {
  const bytes = getFile(files, 'manifest.json');
  if (!bytes) throw new TextureFolderError('manifest.json', 'missing: a texture folder must hold the manifest.json written by `structural-color textures`');
  let manifest: unknown;
  try { manifest = JSON.parse(new TextDecoder().decode(bytes)); } catch (e) { throw new TextureFolderError('manifest.json', `is not valid JSON (${(e as Error).message})`); }
  if (!isObject(manifest) || !Array.isArray(manifest.textures)) throw new TextureFolderError('manifest.json', 'must be an object with a "textures" array');
  if (manifest.textures.length === 0) throw new TextureFolderError('manifest.json', '"textures" is empty');
  const out: TextureFolder = { textures: [], reflectance: null, microTables: {}, intensity: null, global: {} };
  const seen = new Set<string>();
  const halves: Record<string, { in?: TextureData; out?: TextureData; file: string }> = {};
  for (let i = 0; i < manifest.textures.length; i++) {
    const e = checkEntry(manifest.textures[i], i);
    const manifestWhere = `manifest.json (texture ${e.name})`;
    if (seen.has(e.name)) throw new TextureFolderError('manifest.json', `texture name ${e.name} appears twice`);
    seen.add(e.name);
    const { data, source } = await texels(files, e, decoders);
    const texture: TextureData = { name: e.name, description: e.description, width: e.width, height: e.height, data, uAxis: e.uAxis, vAxis: e.vAxis, channels: e.channels, meta: e.meta };
    const slot = textureSlot(texture);
    if (!slot) throw new TextureFolderError(manifestWhere, `is not a texture the material takes (axes ${e.uAxis.quantity} × ${e.vAxis.quantity}): expected a reflectance (opd_nm × waves|cos), micro OPD table (D·N × D·U with meta.opdPerNmOffset), intensity or global (u × v) texture`);
    checkSlot(texture, slot, source, manifestWhere);
    out.textures.push({ texture, slot, source });
    if (slot === 'reflectance') {
      if (out.reflectance) throw new TextureFolderError(manifestWhere, `a second reflectance texture (the first is ${out.reflectance.name})`);
      out.reflectance = texture;
    } else if (slot === 'intensity') out.intensity = texture;
    else if (slot === 'global') out.global[e.name] = texture;
    else {
      const m = /^(.*)-opd-(in|out)$/.exec(e.name);
      if (!m) throw new TextureFolderError(manifestWhere, 'a micro OPD table must be named <structure>-opd-in or <structure>-opd-out');
      const h = (halves[m[1]] ??= { file: source });
      h[m[2] as 'in' | 'out'] = texture;
    }
  }
  for (const [structure, h] of Object.entries(halves)) {
    if (!h.in || !h.out) throw new TextureFolderError(`manifest.json (texture ${structure}-opd-${h.in ? 'out' : 'in'})`, `missing: ${structure}-opd-${h.in ? 'in' : 'out'} has no partner (the micro tables come in pairs)`);
    if (!sameAxes(h.in, h.out)) throw new TextureFolderError(`manifest.json (texture ${structure}-opd-out)`, `${h.out.width}×${h.out.height} does not match ${structure}-opd-in ${h.in.width}×${h.in.height} (a pair must share size and axes)`);
    out.microTables[structure] = { opdIn: h.in, opdOut: h.out };
  }
  return out;
}

/** True for a TextureFolderError, also one that crossed a realm (page ↔ Node) as a plain Error. */
export function isTextureFolderError(e: unknown): e is TextureFolderError {
  return e instanceof TextureFolderError || (e instanceof Error && e.name === 'TextureFolderError');
}

/**
 * The files of a texture folder holding exactly these textures: manifest.json (the fields
 * `textures` writes) and one little-endian float32 `.f32` per texture. Loading them back with
 * loadTextureFolder gives the same textures; used to hand a loaded (validated) folder on.
 */
export function textureFolderFiles(textures: readonly TextureData[]): Map<string, Uint8Array> {
  const files = new Map<string, Uint8Array>();
  const entries = textures.map((t) => {
    const bytes = new Uint8Array(t.data.length * 4);
    const view = new DataView(bytes.buffer);
    for (let k = 0; k < t.data.length; k++) view.setFloat32(4 * k, t.data[k], true);
    files.set(`${t.name}.f32`, bytes);
    return { name: t.name, description: t.description, files: { raw_float32: `${t.name}.f32` }, width: t.width, height: t.height, channels: t.channels, u_axis: t.uAxis, v_axis: t.vAxis, meta: t.meta };
  });
  files.set('manifest.json', new TextEncoder().encode(JSON.stringify({ generator: 'structural-color texture folder', textures: entries })));
  return files;
}
