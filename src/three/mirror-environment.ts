/**
 * The environment a mirror-like structural surface reads: the sharpest level of a PMREM cube.
 *
 * three.js's PMREMGenerator (r187+; r180–r186 make a 2D atlas, cube-uv-environment.ts) makes a half-float cube render target with a mip chain
 * (LinearMipmapLinearFilter). StructuralColorMaterial reads only its level 0 (a film or a
 * disc's aluminium is a mirror), yet a fetch from that texture pays for the mip-filtered
 * path and the half-float conversion: measured on SwiftShader in the client bench scene, a
 * film's one environment fetch cost 0.18–0.38 of a plain MeshPhysicalMaterial frame, and 0.0–0.14
 * from a single-level float32 copy (`npx structural-color bench --only client`). The copy
 * holds level 0 exactly (half floats are exact in float32; blitted texel for texel, no
 * filtering), so the picture does not change.
 *
 * floatEnvironment makes the same copy with every level of the source's mip chain (the same
 * sizes, blitted level by level): StructuralPhysicalMaterial's physically based gratings read
 * the environment 18 times a pixel at the material's roughness, and on SwiftShader those
 * fetches from the half-float PMREM cost about 1.6 plain frames (docs/benchmarks.md). The
 * texels are the source's exactly and the sampler's filter is the same, so the picture does not
 * change. Memory: 4/3 of the level-0 copy's.
 *
 * One copy per source texture, renderer and kind, made on first use. It is freed when the texture is
 * disposed, or, when its render target is (PMREM's fromScene result; a cube target's texture is
 * not told), at the next call for that renderer. A lost WebGL context drops every copy (its GPU
 * objects are gone); the next call after the restore copies the restored source again. A
 * renderer without float filtering or float render targets (filtersFloatTextures,
 * EXT_color_buffer_float) gets the source itself. Memory: 6 faces × size² × 16 bytes (6.3 MB for three's default 256² faces). Other
 * textures (loaded cube maps, float cubes, textures not yet uploaded) are used as they are.
 */
import * as THREE from 'three';
import { filtersFloatTextures } from './gpu-textures.js';

type Copies = Map<THREE.Texture, THREE.WebGLCubeRenderTarget>;
/** Per renderer: the level-0 copies and the full-chain copies. */
const copies = new WeakMap<THREE.WebGLRenderer, { level0: Copies; chain: Copies }>();

const gpuHandle = (renderer: THREE.WebGLRenderer, t: THREE.Texture) => (renderer.properties.get(t) as { __webglTexture?: WebGLTexture }).__webglTexture;

/** True for a texture the copy applies to: a half-float cube render target with a mip chain (PMREM). */
function isMipmappedHalfFloatCube(t: THREE.Texture): boolean {
  const c = t as THREE.CubeTexture & { isRenderTargetTexture?: boolean };
  return c.isCubeTexture === true && c.isRenderTargetTexture === true && c.type === THREE.HalfFloatType
    && Array.isArray(c.mipmaps) && c.mipmaps.length > 1 && Array.isArray(c.image) && c.image.length === 6;
}

/**
 * The texture to bind for `source` when only its level 0 is read: a float32 single-level
 * copy of a PMREM-style cube (see the module header), else `source` itself.
 */
export function mirrorEnvironment(renderer: THREE.WebGLRenderer, source: THREE.Texture): THREE.Texture {
  return floatCopy(renderer, source, false);
}

/**
 * The texture to bind for `source` when any of its levels is read (textureLod at a roughness):
 * a float32 copy of a PMREM-style cube with the source's whole mip chain (see the module
 * header), else `source` itself. Call it outside three.js's uniform upload (onBeforeRender):
 * a first call allocates and blits.
 */
export function floatEnvironment(renderer: THREE.WebGLRenderer, source: THREE.Texture): THREE.Texture {
  return floatCopy(renderer, source, true);
}

/** floatEnvironment's copy of `source` if one was made for this renderer, else `source`: no GPU work, safe inside three.js's uniform upload. */
export function madeFloatEnvironment(renderer: THREE.WebGLRenderer, source: THREE.Texture): THREE.Texture {
  return copies.get(renderer)?.chain.get(source)?.texture ?? source;
}

function floatCopy(renderer: THREE.WebGLRenderer, source: THREE.Texture, chain: boolean): THREE.Texture {
  let perRenderer = copies.get(renderer);
  // a source disposed through its render target (a cube target's texture does not hear of it)
  // has left the GPU: free its copies
  if (perRenderer) {
    for (const map of [perRenderer.level0, perRenderer.chain]) {
      for (const [src, copy] of map) if (!gpuHandle(renderer, src)) { copy.dispose(); map.delete(src); }
    }
  }
  if (!isMipmappedHalfFloatCube(source)) return source;
  // a float32 copy needs float render targets and, to be read, float filtering: without
  // either, the half-float source is what the renderer filters
  if (!filtersFloatTextures(renderer) || renderer.extensions?.has?.('EXT_color_buffer_float') !== true) return source;
  if (!perRenderer) {
    const both = { level0: new Map(), chain: new Map() } as { level0: Copies; chain: Copies };
    perRenderer = both;
    copies.set(renderer, both);
    // a lost context takes the copies' GPU objects with it: forget them without dispose()
    // (deleting another context's objects is a GL error); later calls copy again
    renderer.domElement?.addEventListener?.('webglcontextlost', () => { both.level0.clear(); both.chain.clear(); });
  }
  const map = chain ? perRenderer.chain : perRenderer.level0;
  const known = map.get(source);
  if (known) return known.texture;
  const gl = renderer.getContext();
  if (!(gl instanceof WebGL2RenderingContext) || gl.isContextLost()) return source;
  const srcGl = gpuHandle(renderer, source);
  if (!srcGl) return source; // not on the GPU yet: bind the source this frame, copy on a later one
  const size = (source.image as Array<{ width: number }>)[0].width;
  const levels = chain ? source.mipmaps.length : 1;
  // Every binding and switch touched below is put back, in GL and in three.js's state cache:
  // this runs inside a render (onBeforeRender), whose target stays bound.
  const readBinding = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const drawBinding = gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const scissor = gl.isEnabled(gl.SCISSOR_TEST);
  const target = new THREE.WebGLCubeRenderTarget(size, {
    type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: chain ? source.minFilter : THREE.LinearFilter, magFilter: THREE.LinearFilter,
    generateMipmaps: false, depthBuffer: false, colorSpace: source.colorSpace as THREE.ColorSpace,
  });
  // the chain's levels are allocated as three.js allocates a PMREM's: one mipmaps entry a level
  if (chain) for (let l = 0; l < levels; l++) target.texture.mipmaps.push({ width: size >> l, height: size >> l } as never);
  target.texture.name = `${source.name || 'environment'} ${chain ? 'mip chain' : 'level 0'} (float32)`;
  renderer.initRenderTarget(target); // binds and unbinds framebuffers through three.js's state
  const dstGl = gpuHandle(renderer, target.texture);
  const read = gl.createFramebuffer(), draw = gl.createFramebuffer();
  if (dstGl) {
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, draw);
    if (scissor) gl.disable(gl.SCISSOR_TEST);
    for (let l = 0; l < levels; l++) {
      const w = Math.max(1, size >> l);
      for (let face = 0; face < 6; face++) {
        gl.framebufferTexture2D(gl.READ_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, srcGl, l);
        gl.framebufferTexture2D(gl.DRAW_FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, dstGl, l);
        gl.blitFramebuffer(0, 0, w, w, 0, 0, w, w, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      }
    }
    if (scissor) gl.enable(gl.SCISSOR_TEST);
  }
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readBinding);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, drawBinding);
  renderer.state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, drawBinding);
  renderer.state.bindFramebuffer(gl.FRAMEBUFFER, drawBinding);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, readBinding);
  gl.deleteFramebuffer(read);
  gl.deleteFramebuffer(draw);
  if (!dstGl) { target.dispose(); return source; }
  map.set(source, target);
  const forget = () => { target.dispose(); map.delete(source); source.removeEventListener('dispose', forget); };
  source.addEventListener('dispose', forget);
  return target.texture;
}
