/**
 * Check of a glTF 2.0 asset (.glb or self-contained .gltf) before three.js's GLTFLoader sees
 * it, in Node (the CLI's `render --gltf`) and in the browser (the viewer's .glb opener): plain
 * TypeScript on the bytes, no three.js, no Node API (glTF 2.0 specification, Khronos, §4 binary format, §5 properties;
 * KHR_materials_iridescence). It refuses, with a ParameterError naming the option, the file and
 * the JSON field:
 *  - anything that is not glTF 2.0, a truncated or inconsistent .glb (header length, chunk
 *    lengths, chunk types);
 *  - every URI that is not an embedded `data:` URI: relative paths (inside or outside the
 *    asset's folder), absolute paths, `file:`, `http(s):` and any other scheme. An asset never
 *    makes us read another file or reach the network; a multi-file glTF must be packed as .glb;
 *  - buffers without data (no uri outside the .glb's BIN chunk, or a BIN chunk shorter than
 *    byteLength), buffer views and accessors reaching past their buffer, accessor counts beyond
 *    GLTF_MAX_ACCESSOR_COUNT, dangling indices (bufferView, buffer, image, texture, source);
 *  - images that are not PNG or JPEG, or whose header claims more than GLTF_MAX_TEXTURE_SIDE
 *    per side or GLTF_MAX_TEXTURE_PIXELS (read from the PNG IHDR / JPEG SOF, before any decode);
 *  - non-finite numbers anywhere (JSON's 1e999 parses to Infinity), extension values outside
 *    their ranges (KHR_materials_iridescence: factor [0, 1], IOR [1, 5], thicknesses
 *    [0, 100000] nm: GLTF_FILM_IOR_RANGE and GLTF_THICKNESS_MAX_NM of gltf-iridescence.ts, the
 *    ranges its loader applies;
 *    KHR_materials_ior: 0 or [1, 10]; strengths and factors ≥ 0), and required extensions the
 *    renderer does not support.
 */
import { ParameterError } from '../core/index.js';
import { GLTF_FILM_IOR_RANGE, GLTF_THICKNESS_MAX_NM } from './gltf-iridescence.js';

/** Largest accessor element count (2^24: 16.8 M vertices or indices per accessor). */
export const GLTF_MAX_ACCESSOR_COUNT = 1 << 24;
/** Largest texture side and pixel count accepted from an asset's image headers. */
export const GLTF_MAX_TEXTURE_SIDE = 8192;
export const GLTF_MAX_TEXTURE_PIXELS = 4096 * 4096;
/** Largest number of entries in any top-level array (nodes, meshes, accessors, …). */
export const GLTF_MAX_ARRAY = 100000;
/** Extensions an asset may list in extensionsRequired (what three's GLTFLoader handles without decoders). */
export const GLTF_SUPPORTED_REQUIRED = [
  'KHR_materials_iridescence', 'KHR_materials_ior', 'KHR_materials_specular', 'KHR_materials_emissive_strength',
  'KHR_materials_clearcoat', 'KHR_materials_sheen', 'KHR_materials_transmission', 'KHR_materials_volume',
  'KHR_materials_unlit', 'KHR_texture_transform', 'KHR_mesh_quantization',
] as const;

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

type Fail = (field: string, why: string) => never;

/** A data: URI's payload as bytes (base64 or percent-encoded); null when it is not a data: URI. */
function dataUriBytes(uri: string, field: string, fail: Fail): Uint8Array | null {
  if (!/^data:/i.test(uri)) return null;
  const comma = uri.indexOf(',');
  if (comma < 0) fail(field, 'is a malformed data: URI (no comma)');
  const meta = uri.slice(5, comma), payload = uri.slice(comma + 1);
  if (/;base64$/i.test(meta)) {
    if (!/^[A-Za-z0-9+/]*={0,2}$/.test(payload)) fail(field, 'is a data: URI with invalid base64');
    let binary: string;
    try { binary = atob(payload); } catch { return fail(field, 'is a data: URI with invalid base64'); }
    return latin1Bytes(binary);
  }
  try { return latin1Bytes(decodeURIComponent(payload)); } catch { return fail(field, 'is a data: URI with invalid percent-encoding'); }
}

/** The low byte of each UTF-16 code unit (what atob returns; latin1 for a percent-decoded payload). */
function latin1Bytes(text: string): Uint8Array {
  const b = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) b[i] = text.charCodeAt(i) & 0xff;
  return b;
}

/** Width and height from a PNG IHDR or a JPEG SOF marker; null when the bytes are neither. */
export function imageHeaderSize(b: Uint8Array): { kind: 'png' | 'jpeg'; width: number; height: number } | null {
  if (b.length >= 24 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) {
    const u32 = (o: number) => ((b[o] << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3]) >>> 0;
    return { kind: 'png', width: u32(16), height: u32(20) };
  }
  if (b.length >= 4 && b[0] === 0xff && b[1] === 0xd8) {
    let o = 2;
    while (o + 9 < b.length) {
      if (b[o] !== 0xff) return null;
      const marker = b[o + 1];
      if (marker === 0xff) { o++; continue; }
      const len = (b[o + 2] << 8) | b[o + 3];
      if (marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc) {
        return { kind: 'jpeg', height: (b[o + 5] << 8) | b[o + 6], width: (b[o + 7] << 8) | b[o + 8] };
      }
      o += 2 + len;
    }
    return { kind: 'jpeg', width: 0, height: 0 };
  }
  return null;
}

/** Every number in the document finite; returns the path of the first that is not. */
function firstNonFinite(v: unknown, path: string, depth = 0): string | null {
  if (depth > 64) return `${path} (nested deeper than 64 levels)`;
  if (typeof v === 'number') return Number.isFinite(v) ? null : path;
  if (Array.isArray(v)) {
    for (let i = 0; i < v.length; i++) { const p = firstNonFinite(v[i], `${path}[${i}]`, depth + 1); if (p) return p; }
  } else if (v && typeof v === 'object') {
    for (const [k, x] of Object.entries(v)) { const p = firstNonFinite(x, path ? `${path}.${k}` : k, depth + 1); if (p) return p; }
  }
  return null;
}

/**
 * Checks the bytes of a glTF asset read from `source` (named in errors, with `parameter`).
 * Returns the parsed JSON document; throws a ParameterError for every fault listed in the file
 * comment.
 */
export function checkGltfAsset(bytes: Uint8Array, source: string, parameter = '--gltf'): Record<string, any> {
  const fail: Fail = (field, why) => { throw new ParameterError(parameter, `${JSON.stringify(source)}: ${field} ${why}`); };
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let text: string;
  let bin: Uint8Array | undefined;
  const isGlb = bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46;
  if (isGlb) {
    if (bytes.length < 20) fail('header', `is truncated: a .glb needs at least 20 bytes, got ${bytes.length}`);
    const version = dv.getUint32(4, true), length = dv.getUint32(8, true);
    if (version !== 2) fail('header version', `must be 2, got ${version}`);
    if (length !== bytes.length) fail('header length', `says ${length} bytes, the file has ${bytes.length} (truncated or padded)`);
    let o = 12, chunkIndex = 0;
    text = '';
    while (o < length) {
      if (o + 8 > length) fail(`chunk ${chunkIndex}`, 'header is truncated');
      const clen = dv.getUint32(o, true), ctype = dv.getUint32(o + 4, true);
      if (o + 8 + clen > length) fail(`chunk ${chunkIndex}`, `declares ${clen} bytes, past the end of the file`);
      const data = bytes.subarray(o + 8, o + 8 + clen);
      if (chunkIndex === 0) {
        if (ctype !== 0x4e4f534a) fail('chunk 0', 'must be the JSON chunk');
        text = new TextDecoder('utf-8', { fatal: false }).decode(data);
      } else if (chunkIndex === 1 && ctype === 0x004e4942) {
        bin = data;
      }
      o += 8 + clen;
      chunkIndex++;
    }
    if (chunkIndex === 0) fail('chunk 0', 'is missing: no JSON chunk');
  } else {
    text = new TextDecoder('utf-8', { fatal: false }).decode(bytes);
    if (!/^\s*\{/.test(text)) fail('file', 'is not a glTF asset: neither a .glb (no "glTF" magic) nor glTF JSON');
  }
  let json: any;
  try { json = JSON.parse(text); } catch (e) { return fail('JSON', `does not parse (${(e as Error).message})`); }
  if (!json || typeof json !== 'object' || Array.isArray(json)) fail('JSON', 'must be an object');
  const v = json.asset?.version;
  if (typeof v !== 'string' || !/^2\.\d+$/.test(v)) fail('asset.version', `must be "2.x", got ${JSON.stringify(v)}`);
  const bad = firstNonFinite(json, '');
  if (bad) fail(bad, 'must be a finite number');

  const arr = (name: string): any[] => {
    const a = json[name];
    if (a === undefined) return [];
    if (!Array.isArray(a)) return fail(name, 'must be an array');
    if (a.length > GLTF_MAX_ARRAY) fail(name, `has ${a.length} entries, at most ${GLTF_MAX_ARRAY} are accepted`);
    a.forEach((x, i) => { if (!x || typeof x !== 'object' || Array.isArray(x)) fail(`${name}[${i}]`, 'must be an object'); });
    return a;
  };
  const index = (field: string, value: unknown, length: number, what: string): number => {
    if (!Number.isInteger(value) || (value as number) < 0 || (value as number) >= length) fail(field, `must be an index into ${what} (0 … ${length - 1}), got ${JSON.stringify(value)}`);
    return value as number;
  };
  const uint = (field: string, value: unknown, min = 0): number => {
    if (!Number.isInteger(value) || (value as number) < min) fail(field, `must be an integer ≥ ${min}, got ${JSON.stringify(value)}`);
    return value as number;
  };

  // Buffers: the BIN chunk or an embedded data: URI, nothing else.
  const buffers = arr('buffers');
  const bufferBytes = buffers.map((b, i) => {
    const byteLength = uint(`buffers[${i}].byteLength`, b.byteLength, 1);
    let data: Uint8Array | null;
    if (b.uri === undefined) {
      if (i !== 0 || !bin) fail(`buffers[${i}]`, 'has no uri and no .glb BIN chunk holds it: the buffer is missing');
      data = bin!;
    } else {
      if (typeof b.uri !== 'string') fail(`buffers[${i}].uri`, 'must be a string');
      data = dataUriBytes(b.uri, `buffers[${i}].uri`, fail);
      if (!data) fail(`buffers[${i}].uri`, `${JSON.stringify(b.uri.slice(0, 80))} refers to another file or the network; only embedded data: URIs are read (pack the asset as .glb)`);
    }
    if (data!.length < byteLength) fail(`buffers[${i}].byteLength`, `is ${byteLength}, but its data has only ${data!.length} bytes`);
    return data!;
  });
  const views = arr('bufferViews');
  views.forEach((bv, i) => {
    const b = index(`bufferViews[${i}].buffer`, bv.buffer, buffers.length, 'buffers');
    const off = bv.byteOffset === undefined ? 0 : uint(`bufferViews[${i}].byteOffset`, bv.byteOffset);
    const len = uint(`bufferViews[${i}].byteLength`, bv.byteLength, 1);
    if (off + len > buffers[b].byteLength) fail(`bufferViews[${i}]`, `reaches byte ${off + len}, past the ${buffers[b].byteLength} bytes of buffers[${b}]`);
    if (bv.byteStride !== undefined && (!Number.isInteger(bv.byteStride) || bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 !== 0)) fail(`bufferViews[${i}].byteStride`, `must be a multiple of 4 in [4, 252], got ${JSON.stringify(bv.byteStride)}`);
  });
  arr('accessors').forEach((a, i) => {
    const at = `accessors[${i}]`;
    const count = uint(`${at}.count`, a.count, 1);
    if (count > GLTF_MAX_ACCESSOR_COUNT) fail(`${at}.count`, `is ${count}, at most ${GLTF_MAX_ACCESSOR_COUNT} are accepted`);
    const cb = COMPONENT_BYTES[a.componentType];
    if (!cb) fail(`${at}.componentType`, `must be one of ${Object.keys(COMPONENT_BYTES).join(', ')}, got ${JSON.stringify(a.componentType)}`);
    const nc = TYPE_COMPONENTS[a.type];
    if (!nc) fail(`${at}.type`, `must be one of ${Object.keys(TYPE_COMPONENTS).join(', ')}, got ${JSON.stringify(a.type)}`);
    if (a.sparse !== undefined) fail(`${at}.sparse`, 'is not supported (sparse accessors are refused)');
    if (a.bufferView === undefined) return; // all zeros, allocated by the loader: bounded by count
    const v = index(`${at}.bufferView`, a.bufferView, views.length, 'bufferViews');
    const off = a.byteOffset === undefined ? 0 : uint(`${at}.byteOffset`, a.byteOffset);
    const elem = cb * nc, stride = views[v].byteStride ?? elem;
    const end = off + stride * (count - 1) + elem;
    if (end > views[v].byteLength) fail(at, `needs ${end} bytes of bufferViews[${v}], which has ${views[v].byteLength} (count ${count})`);
  });
  arr('meshes').forEach((m, i) => {
    if (!Array.isArray(m.primitives) || m.primitives.length === 0) fail(`meshes[${i}].primitives`, 'must be a non-empty array');
    m.primitives.forEach((p: any, j: number) => {
      const at = `meshes[${i}].primitives[${j}]`;
      if (!p || typeof p.attributes !== 'object') fail(`${at}.attributes`, 'must be an object');
      for (const [k, x] of Object.entries(p.attributes)) index(`${at}.attributes.${k}`, x, json.accessors?.length ?? 0, 'accessors');
      if (p.indices !== undefined) index(`${at}.indices`, p.indices, json.accessors?.length ?? 0, 'accessors');
      if (p.material !== undefined) index(`${at}.material`, p.material, json.materials?.length ?? 0, 'materials');
    });
  });

  // Images: embedded PNG or JPEG only, of a sane size.
  const images = arr('images');
  images.forEach((img, i) => {
    const at = `images[${i}]`;
    let data: Uint8Array | null = null;
    if (img.uri !== undefined) {
      if (typeof img.uri !== 'string') fail(`${at}.uri`, 'must be a string');
      data = dataUriBytes(img.uri, `${at}.uri`, fail);
      if (!data) fail(`${at}.uri`, `${JSON.stringify(img.uri.slice(0, 80))} refers to another file or the network; only embedded data: URIs are read (pack the asset as .glb)`);
    } else {
      const v = index(`${at}.bufferView`, img.bufferView, views.length, 'bufferViews');
      const bv = views[v];
      data = bufferBytes[bv.buffer].subarray(bv.byteOffset ?? 0, (bv.byteOffset ?? 0) + bv.byteLength);
    }
    const size = imageHeaderSize(data!);
    if (!size) fail(at, 'is neither a PNG nor a JPEG image');
    if (size!.width < 1 || size!.height < 1 || size!.width > GLTF_MAX_TEXTURE_SIDE || size!.height > GLTF_MAX_TEXTURE_SIDE || size!.width * size!.height > GLTF_MAX_TEXTURE_PIXELS) {
      fail(at, `is a ${size!.width} × ${size!.height} ${size!.kind.toUpperCase()}; textures must be 1 … ${GLTF_MAX_TEXTURE_SIDE} pixels per side and at most ${GLTF_MAX_TEXTURE_PIXELS} pixels`);
    }
  });
  const samplers = arr('samplers');
  const textures = arr('textures');
  textures.forEach((t, i) => {
    if (t.source !== undefined) index(`textures[${i}].source`, t.source, images.length, 'images');
    if (t.sampler !== undefined) index(`textures[${i}].sampler`, t.sampler, samplers.length, 'samplers');
    if (t.extensions && Object.keys(t.extensions).length) fail(`textures[${i}].extensions`, `${Object.keys(t.extensions).join(', ')} is not supported (PNG and JPEG textures only)`);
  });

  // Materials: texture references and extension values.
  const textureRefs = (o: any, path: string, depth = 0): void => {
    if (!o || typeof o !== 'object' || depth > 8) return;
    for (const [k, x] of Object.entries(o)) {
      if (/Texture$/.test(k) && x && typeof x === 'object') index(`${path}.${k}.index`, (x as any).index, textures.length, 'textures');
      else if (x && typeof x === 'object') textureRefs(x, `${path}.${k}`, depth + 1);
    }
  };
  arr('materials').forEach((m, i) => {
    const at = `materials[${i}]`;
    textureRefs(m, at);
    const range = (obj: any, f: string, lo: number, hi: number, path: string, unit = '') => {
      const x = obj?.[f];
      if (x === undefined) return;
      if (typeof x !== 'number' || x < lo || x > hi) fail(`${path}.${f}`, `must be a number in [${lo}, ${hi}]${unit}, got ${JSON.stringify(x)}`);
    };
    const pbr = m.pbrMetallicRoughness;
    if (pbr) { range(pbr, 'metallicFactor', 0, 1, `${at}.pbrMetallicRoughness`); range(pbr, 'roughnessFactor', 0, 1, `${at}.pbrMetallicRoughness`); }
    const ext = m.extensions ?? {};
    const ir = ext.KHR_materials_iridescence, irPath = `${at}.extensions.KHR_materials_iridescence`;
    if (ir) {
      range(ir, 'iridescenceFactor', 0, 1, irPath);
      range(ir, 'iridescenceIor', GLTF_FILM_IOR_RANGE[0], GLTF_FILM_IOR_RANGE[1], irPath);
      range(ir, 'iridescenceThicknessMinimum', 0, GLTF_THICKNESS_MAX_NM, irPath, ' nm');
      range(ir, 'iridescenceThicknessMaximum', 0, GLTF_THICKNESS_MAX_NM, irPath, ' nm');
    }
    const ior = ext.KHR_materials_ior?.ior;
    if (ior !== undefined && !(ior === 0 || (typeof ior === 'number' && ior >= 1 && ior <= 10))) fail(`${at}.extensions.KHR_materials_ior.ior`, `must be 0 or in [1, 10], got ${JSON.stringify(ior)}`);
    range(ext.KHR_materials_emissive_strength, 'emissiveStrength', 0, 1e6, `${at}.extensions.KHR_materials_emissive_strength`);
    range(ext.KHR_materials_specular, 'specularFactor', 0, 1, `${at}.extensions.KHR_materials_specular`);
    range(ext.KHR_materials_transmission, 'transmissionFactor', 0, 1, `${at}.extensions.KHR_materials_transmission`);
    range(ext.KHR_materials_clearcoat, 'clearcoatFactor', 0, 1, `${at}.extensions.KHR_materials_clearcoat`);
  });
  const required = json.extensionsRequired ?? [];
  if (!Array.isArray(required)) fail('extensionsRequired', 'must be an array');
  for (const r of required) if (!(GLTF_SUPPORTED_REQUIRED as readonly string[]).includes(r)) fail('extensionsRequired', `lists ${JSON.stringify(r)}, which the renderer does not support (supported: ${GLTF_SUPPORTED_REQUIRED.join(', ')})`);
  return json;
}
