// Node, no three.js: the reflectance spectrum and colour of a 500 nm soap film at 30°, and the
// paper's reflectance texture R(Δ, m) under D65. Run: node spectrum.mjs
import {
  equalWavesSpectrum, thinFilmOpd, spectrumToXYZ, xyzToLinearSRGB, parseIlluminant, buildReflectanceTexture, WAVELENGTHS_NM,
} from 'structural-color';

const thetaRad = (30 * Math.PI) / 180;
const opdNm = thinFilmOpd(500, thetaRad, thetaRad, 1.33, 1);
const reflectance = equalWavesSpectrum(opdNm, 2);
const xyz = spectrumToXYZ(reflectance, parseIlluminant('D65'));
const texture = buildReflectanceTexture({ illuminant: 'D65' });
console.log(JSON.stringify({
  opdNm, samples: WAVELENGTHS_NM.length, xyz, linearSrgb: xyzToLinearSRGB(xyz),
  texture: { width: texture.width, height: texture.height, opdMaxNm: texture.uAxis.max },
}));
