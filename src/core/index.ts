/**
 * structural-color physics core: plain TypeScript, no three.js. The renderer, the CLI and the
 * tests all build their textures from these functions.
 */
export * from './errors.js';
export * from './spectral-grid.js';
export * from './illuminants.js';
export * from './colorimetry.js';
export * from './colour-difference.js';
export * from './gamut.js';
export * from './interference.js';
export * from './thin-film.js';
export * from './grating.js';
export * from './texture-data.js';
export * from './reflectance-texture.js';
export * from './micro-opd-texture.js';
export * from './intensity-texture.js';
export * from './thickness-maps.js';
export * from './textures.js';
export * from './reflectance-prefilter.js';
export * from './complex.js';
export * from './dispersion.js';
export * from './fresnel.js';
export * from './thin-film-airy.js';
export * from './multilayer.js';
export * from './fresnel-texture.js';
export * from './light-spectrum-error.js';
export * from './accuracy.js';
export * from './combined.js';
export * from './multilayer-paper.js';
export * from './opal.js';
export * from './texture-folder.js';
export * from './film-drainage.js';
