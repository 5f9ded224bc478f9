/**
 * The texture upload helpers (structure-textures.ts) bound to three.js's 'three' entry, and the
 * renderer's 3D texture limit: the public `toDataTexture` / `toDataTexture3D` of
 * `structural-color/three`.
 */
import * as THREE from 'three';
import type { TextureData } from '../core/index.js';
import type { ReflectanceSource, Structure } from './structure.js';
import { dataTexture3DOf, dataTextureOf, sharedReflectanceFor } from './structure-textures.js';

export { sharedReflectanceFor, sharedReflectanceData, spectralWeightsData, illuminantRatio, isIsotropic } from './structure-textures.js';

/**
 * A DataTexture (32-bit float) of a TextureData's first `channels` channels (1, 2 or 4; the data
 * is shared when all 4 are kept), `filter` for magnification and minification, wrapS as given,
 * wrapT clamp to edge, no mipmaps, no colour space, no flip.
 */
export function toDataTexture(tex: TextureData, filter: THREE.MagnificationTextureFilter = THREE.LinearFilter, wrapS: THREE.Wrapping = THREE.ClampToEdgeWrapping, channels: 1 | 2 | 4 = 4): THREE.DataTexture {
  return dataTextureOf(THREE, tex, filter, wrapS, channels);
}

/** A Data3DTexture of a TextureData whose rows are `depth` equal slices stacked along v (see structure-textures.ts dataTexture3DOf). */
export function toDataTexture3D(tex: TextureData, depth: number): THREE.Data3DTexture {
  return dataTexture3DOf(THREE, tex, depth);
}

/**
 * The largest 3D texture a renderer's context takes (GL MAX_3D_TEXTURE_SIZE, texels per axis;
 * WebGL2 guarantees 256, desktop and mobile GPUs report 2048 or more), read once per context.
 */
export function max3DTextureSize(renderer: THREE.WebGLRenderer): number {
  const gl = renderer.getContext() as WebGL2RenderingContext;
  let n = max3DSizeByContext.get(gl);
  if (n === undefined) { n = Number(gl.getParameter(gl.MAX_3D_TEXTURE_SIZE)) || 0; max3DSizeByContext.set(gl, n); }
  return n;
}
const max3DSizeByContext = new WeakMap<WebGL2RenderingContext, number>();

/**
 * True when a renderer filters 32-bit float textures linearly: WebGL2 with the
 * OES_texture_float_linear extension (three.js enables it when the context has it). Without
 * it a float texture with a linear filter is incomplete and reads as black, so the materials
 * filter their float tables by hand (the MANUAL_FILTER define, glsl/table-sample.glsl) and
 * bind three.js's half-float PMREM instead of a float32 copy (mirror-environment.ts).
 * SwiftShader and desktop GPUs have the extension; some mobile GPUs do not.
 */
export function filtersFloatTextures(renderer: THREE.WebGLRenderer): boolean {
  return renderer.extensions?.has?.('OES_texture_float_linear') === true;
}

/**
 * For a renderer that does not filter float textures (filtersFloatTextures false): sets every
 * 32-bit float data texture among `uniforms`' values (the structure's tables, a float global
 * texture) to nearest filtering and marks it for upload. An unfilterable float texture with a
 * linear filter is incomplete, and an incomplete texture reads as black even through texelFetch;
 * with MANUAL_FILTER the shader does the linear filter itself. Textures already nearest and
 * render targets' textures are left alone. Cheap enough to run before every draw: a new table
 * (a slider's rebuild) is caught on its first draw.
 */
export function makeFloatTablesComplete(uniforms: Record<string, { value: unknown }>): void {
  for (const k in uniforms) {
    const t = uniforms[k].value as THREE.Texture | null;
    if (!t || (t as { isTexture?: boolean }).isTexture !== true || t.type !== THREE.FloatType || t.isRenderTargetTexture) continue;
    if (t.magFilter === THREE.NearestFilter && t.minFilter === THREE.NearestFilter) continue;
    t.magFilter = THREE.NearestFilter;
    t.minFilter = THREE.NearestFilter;
    t.needsUpdate = true;
  }
}

/** The default reflectance source narrowed to a width (fitReflectanceToRenderer), one function per width so that a structure sees the same source on every draw. */
const narrowSources = new Map<number, ReflectanceSource>();
const warnedTooWide = new WeakSet<Structure>();

/**
 * Fits a structure's reflectance texture to a renderer's MAX_TEXTURE_SIZE
 * (renderer.capabilities.maxTextureSize; WebGL2 guarantees 2048, most GPUs give 8192 or more). A
 * texture wider than it cannot be uploaded: three.js warns and the structure draws black. Where
 * the structure reads the library's own paper table (the default source, sharedReflectanceFor:
 * 6144 Δ samples), it is given the same table built with maxTextureSize samples instead
 * (approximation: the same Δ range sampled more coarsely). A structure with a source or texture
 * of its own that is too wide is left as it is, with one console error naming its width and the limit.
 */
export function fitReflectanceToRenderer(structure: Structure, renderer: THREE.WebGLRenderer): void {
  const max = renderer.capabilities?.maxTextureSize;
  if (!max) return;
  const width = structure.reflectanceTexture.width;
  if (width <= max) return;
  const source = structure.reflectanceSource;
  if (source === sharedReflectanceFor || (source && [...narrowSources.values()].includes(source))) {
    let narrow = narrowSources.get(max);
    if (!narrow) {
      narrow = (illuminant: string) => sharedReflectanceFor(illuminant, max);
      narrowSources.set(max, narrow);
    }
    structure.setReflectanceSource(narrow);
  } else if (!warnedTooWide.has(structure)) {
    warnedTooWide.add(structure);
    console.error(`structural-color: the structure's reflectance texture is ${width} texels wide, more than this renderer's MAX_TEXTURE_SIZE of ${max}: it cannot be uploaded (give the structure a reflectance source of at most ${max} Δ samples)`);
  }
}
