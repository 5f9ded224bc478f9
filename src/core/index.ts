/**
 * structural-color physics core: plain TypeScript, no three.js. The renderer, the CLI and the
 * tests all build their textures from these functions.
 */
export * from './errors.js';
export * from './colour/spectral-grid.js';
export * from './colour/illuminants.js';
export * from './colour/colorimetry.js';
export * from './colour/colour-difference.js';
export * from './colour/gamut.js';
export * from './optics/interference.js';
export * from './optics/thin-film.js';
export * from './optics/grating.js';
export * from './textures/texture-data.js';
export * from './textures/reflectance-texture.js';
export * from './textures/micro-opd-texture.js';
export * from './textures/intensity-texture.js';
export * from './textures/thickness-maps.js';
export * from './textures/textures.js';
export * from './textures/reflectance-prefilter.js';
export * from './optics/complex.js';
export * from './optics/dispersion.js';
export * from './optics/fresnel.js';
export * from './optics/thin-film-airy.js';
export * from './optics/multilayer.js';
export * from './textures/fresnel-texture.js';
export * from './colour/light-spectrum-error.js';
export * from './measure/accuracy.js';
export * from './optics/combined.js';
export * from './optics/multilayer-paper.js';
