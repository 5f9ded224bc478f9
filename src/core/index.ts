/**
 * `structural-color`: the physics core. Plain TypeScript, no three.js, no Node built-ins: runs in
 * Node and in browsers. Spectra are sampled on the 360–830 nm grid every 1 nm (SAMPLE_COUNT
 * values, WAVELENGTHS_NM); lengths are nanometres and angles radians unless a name says `Deg`;
 * colours are CIE 1931 XYZ (Y = 1 for the white of the light) or linear sRGB.
 *
 * The public list, by topic. Everything not listed here is internal and may change.
 */

// ── Errors and validation ───────────────────────────────────────────────────────────────────
export { ParameterError, checkNumber, checkInteger, checkChoice, checkBoolean, checkAngleDeg } from './errors.js';

// ── Vocabulary shared by the API, the CLI and the viewer ────────────────────────────────────
export {
  AMPLITUDE_MODELS, LIGHT_PATHS, SHADING_MODES, COLOR_MODES, STRUCTURE_AXES, STRUCTURE_DIRECTIONS,
  type AmplitudeModel, type LightPath, type ShadingMode, type ColorMode, type StructureAxis, type StructureDirection,
} from './vocabulary.js';

// ── Wavelength grid and light spectra (colour/) ─────────────────────────────────────────────
export { LAMBDA_MIN_NM, LAMBDA_MAX_NM, LAMBDA_STEP_NM, SAMPLE_COUNT, WAVELENGTHS_NM, sampleSpectrum, type Spectrum } from './color/spectral-grid.js';
export { GRID_PATH_DIFFERENCE_MAX_NM, checkGridPathDifference } from './color/grid-convergence.js';
export { fineSpectrumToXYZ } from './color/fine-integral.js';
export {
  ILLUMINANT_NAMES, BLACKBODY_MIN_K, BLACKBODY_MAX_K, parseIlluminant, blackbodySpectrum, blackbodyRelativeRadiance, illuminantASpectrum,
  type Illuminant,
} from './color/illuminants.js';

// ── Colorimetry (colour/): CIE 1931 2°, sRGB, CIELAB, ΔE2000 ────────────────────────────────
export {
  CMF_XBAR, CMF_YBAR, CMF_ZBAR, XYZ_TO_LINEAR_SRGB, LINEAR_SRGB_TO_XYZ,
  spectrumToXYZ, xyzToLinearSRGB, linearSRGBToXYZ, illuminantToLinearSRGB, type Vec3,
} from './color/colorimetry.js';
export { xyzToLab, deltaE2000 } from './color/color-difference.js';
export { linearSRGBToGamut, linearToSRGBEncoded, linearSRGBTo8Bit } from './color/gamut.js';

// ── Interference (optics/): the paper's m equal waves, thin films, gratings ─────────────────
export { MAX_WAVES, equalWavesReflectance, equalWavesSpectrum } from './optics/interference.js';
export {
  N_MIN, N_MAX, checkIndex, thinFilmOpd, thinFilmOpdInPerNm, thinFilmOpdOutPerNm, thinFilmOpdSpecular, thinFilmIsTotallyReflected,
} from './optics/thin-film.js';
export { gratingOpd, gratingOpdPerNm, diffractionOrderAngle, singleSlitIntensity } from './optics/grating.js';
export {
  GROOVE_PROFILES, GROOVE_DEPTH_MAX_NM, GRATING_EFFICIENCY_PITCH_MAX_NM, DISC_GROOVE_NAMES, DEFAULT_GRATING_EFFICIENCY_LAMBDA_SAMPLES, DEFAULT_GRATING_EFFICIENCY_SIN_SAMPLES,
  checkGratingSurface, discGratingSurface, gratingOrderEfficiencies, gratingEfficiencySpectra, buildGratingEfficiencyTexture,
  type GrooveProfile, type DiscGrooveName, type GratingSurface, type ResolvedGratingSurface, type GratingOrder, type GratingEfficiencies,
  type GratingOrderSpectrum, type GratingEfficiencySpectra, type GratingEfficiencyTextureOptions,
} from './optics/grating-efficiency.js';

// ── Physically based gratings (optics/grating-brdf.ts, textures/grating-order-texture.ts) ──
export {
  GRATING_ROUGHNESS_MIN, GRATING_ROUGHNESS_MAX, checkGratingRoughness, type GratingBrdfGeometry, } from './optics/grating-brdf.js';
export { buildGratingOrderColorTextures, type GratingOrderColorTextures } from './textures/grating-order-texture.js';

// ── Refractive indices (optics/): complex indices and the dispersion catalogue ──────────────
export { complex, parseComplexIndex, formatComplexIndex, checkComplexIndex, type Complex, type ComplexIndex } from './optics/complex.js';
export {
  DISPERSION_REFERENCE_WAVELENGTH_NM, MATERIAL_NAMES, material, isMaterialName, isDispersive, dispersiveIndex, constantDispersiveIndex,
  sellmeierIndex, cauchyIndex, lorentzDrudeIndex, refractiveIndexAt, indexAtReference, indexLabel,
  parseIndexOrMaterial, checkIndexOrMaterial,
  type DispersiveIndex, type IndexOrMaterial, type MaterialName,
} from './optics/dispersion.js';

// ── Physical amplitudes (optics/): Fresnel, the Airy sum, transfer matrices, combined ───────
export { fresnelAmplitudes, fresnelPower, brewsterAngleRad, INDEX_550NM, type FresnelAmplitudes, type FresnelPower } from './optics/fresnel.js';
export {
  FILM_THICKNESS_MAX_NM, airyFilmAmplitudes, airyFilmPower, airyFilmSpectra, airyFilmReflectanceSpectrum, airyFilmOpdNm,
  rouardStackAmplitudes, rouardStackPower,
  type AiryFilm, type FilmAmplitudes, type FilmPower, type FilmSpectra, type RouardLayer,
} from './optics/thin-film-airy.js';
export {
  LAYER_THICKNESS_MAX_NM, MAX_LAYERS, MAX_REPEAT, checkStack, multilayerAmplitudes, multilayerPower, multilayerSpectra,
  multilayerPeriodOpdNm, multilayerPaperSpectrum, quarterWaveStackPeakReflectance,
  type Layer, type MultilayerStack, type MultilayerSpectra,
} from './optics/multilayer.js';
export { equalWavePeriod, type EqualWavePeriod } from './optics/multilayer-paper.js';
export { type NamedMedium } from './optics/total-internal-reflection.js';

// ── One structure at one geometry: the physics for each structure × amplitude model ────────
export {
  STRUCTURE_NAMES, structureSpectrum, type StructureName, type StructureSpectrumRequest, type StructureSpectrum,
} from './optics/structure-spectrum.js';
export {
  combinedStructureSpectrum, buildCombinedTexture,
  type ElementSpec, type CombinedStructure, type CombinedSpectrum, type CombinedTextureOptions,
} from './optics/combined.js';

// ── The presets' structures (optics/): data the three.js presets and the CLI share ─────────
export {
  PRESET_NAMES, MORPHO_CHITIN_N, MORPHO_CUTICLE_N, MORPHO_LAMELLA_FILL, MORPHO_STACK, MORPHO_RIDGE_PITCH_NM, MORPHO_RIDGE_WAVES, MORPHO_DEFAULT_RIDGE_WAVES,
  FOIL_PITCH_NM, FOIL_GRATING_WAVES, FOIL_LACQUER, FOIL_METAL,
  JEWEL_BEETLE_PAIRS, JEWEL_BEETLE_INDEX, JEWEL_BEETLE_DESIGN_NM, JEWEL_BEETLE_STACK, JEWEL_BEETLE, jewelBeetleStack, BRAGG_LAMBDA0_NM, BRAGG_STACK, DIELECTRIC_MIRROR,
  OIL_INDEX, OIL_SLICK_FILM, TITANIUM_MATERIAL, ANODIC_OXIDE_MATERIAL, ANODIZED_TITANIUM_FILM,
  CD_DISC, DVD_DISC, BLURAY_DISC, DISC_TRACK_WAVES, OPAL_PRESET,
  type PresetName, type MultilayerPreset, type SubstrateFilm, type DiscGeometry,
} from './optics/structure-presets.js';
export { presetSpectrum, presetSpectrumRequest, type PresetSpectrum, type PresetSpectrumOptions } from './optics/preset-spectrum.js';

// ── Opal (optics/): Bragg reflection of an fcc colloidal crystal, domains ───────────────────
export {
  FCC_FILL_FRACTION, OPAL_DIAMETER_MIN_NM, OPAL_DIAMETER_MAX_NM, OPAL_MAX_PLANES, OPAL_DEFAULTS, OPAL_FILL_FRACTION_MAX,
  checkFillFraction, opalEffectiveIndex, opalPlaneSpacingNm, opalLatticeConstantNm, opalPlaneOpdNm, opalBraggWavelengthNm, opalPeakFwhmNm, buildOpalDomainMap,
  type OpalDomainMapOptions,
} from './optics/opal.js';

// ── A living soap film (flow/): drainage, swirls, evaporation ───────────────────────────────
export {
  LIVING_FILM_DEFAULTS, LIVING_FILM_MAX_NM, LIVING_FILM_MAX_TIME_S, LIVING_FILM_DROP, checkLivingFilmParams, livingFilmSteps, livingFilmInitialNm, type LivingFilmParams,
} from './flow/film-drainage.js';

// ── The paper's textures (textures/) ────────────────────────────────────────────────────────
export { axisValue, sampleBilinear, type TextureAxis, type TextureData } from './textures/texture-data.js';
export {
  DEFAULT_OPD_MAX_NM, DEFAULT_MAX_WAVES, DEFAULT_OPD_SAMPLES, buildReflectanceTexture, type ReflectanceTextureOptions,
} from './textures/reflectance-texture.js';
export {
  buildThinFilmOpdTables, buildGratingOpdTables, buildConstantOpdTables, microOpdPerNm, microOpdFormula, type MicroOpdFormula, type MicroOpdTables, type MicroTableSize,
} from './textures/micro-opd-texture.js';
export { buildIntensityTexture, intensityFormula, type IntensityTextureOptions } from './textures/intensity-texture.js';
export {
  THICKNESS_MAX_NM, THICKNESS_MAP_NAMES, buildThicknessMap, thicknessMapFromGrey, type ThicknessMapName, type ThicknessMapOptions,
} from './textures/thickness-maps.js';
export { decodeGreyscalePng, thicknessMapFromPng, PNG_MAX_SIDE, PNG_MAX_PIXELS, type GreyscaleImage } from './textures/png-greyscale.js';
export {
  TextureFolderError, TEXTURE_SLOTS, TEXTURE_FOLDER_MAX_SIZE, loadTextureFolder, isTextureFolderError, textureFolderFiles,
  type DecodedImage, type TextureFolderDecoders, type TextureSlot, type LoadedTexture, type TextureFolder,
} from './textures/texture-folder.js';
export { buildDefaultTextures, buildLiveTextures, type DefaultTextureSet } from './textures/textures.js';
export {
  buildReflectanceIntegralTexture, buildPrefilteredReflectanceTexture, firstFilterFootprintNm, prefilterLevelCount, type PrefilterLayout,
} from './textures/reflectance-prefilter.js';
export {
  ATLAS_FULL_LEVELS, buildFootprintLevelAtlas, fitsFootprintLevelAtlas, footprintLevelAtlasPlacement, footprintLevelAtlasShelves, type AtlasPlacement,
} from './textures/footprint-level-atlas.js';
export { reflectanceChangeFromBare } from './textures/reflectance-change.js';
export {
  TEXTURE_QUANTITIES, FRESNEL_FILM_REFERENCE_WAVELENGTH_NM, DEFAULT_FRESNEL_OPD_MAX_NM, DEFAULT_FRESNEL_OPD_SAMPLES, DEFAULT_FRESNEL_COS_SAMPLES,
  DEFAULT_MULTILAYER_SCALE_MAX, DEFAULT_MULTILAYER_SCALE_SAMPLES, DEFAULT_MULTILAYER_COS_SAMPLES,
  buildFresnelFilmReflectanceTexture, buildMultilayerReflectanceTexture, fresnelFilmThicknessNm,
  type TextureQuantity, type FresnelFilmTextureOptions, type MultilayerTextureOptions,
} from './textures/fresnel-texture.js';
