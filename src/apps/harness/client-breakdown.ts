/**
 * Where a structural material's time goes in the client scene (client-bench.ts): the shipped
 * material against variants of its own fragment shader with one kind of work taken out, all
 * timed in the same interleaved rounds as plain MeshPhysicalMaterial (`bench --only breakdown`).
 *
 * The variants are measurements, not pictures: a removed texture fetch returns a value the
 * shader still uses (so the compiler keeps the arithmetic around it), not the right colour.
 * Each variant replaces exact lines of the shipped GLSL (glsl/*.glsl); a line that is no longer
 * there is reported as zero replacements, and the bench test in test/browser/cli.test.ts fails on it.
 */
import * as THREE from 'three';
import { ParameterError } from '../../core/index.js';
import { createCompactDiscMaterial, createPhysicalFilmMaterial, StructuralPhysicalMaterial, type StructuralColorMaterial } from '../../three/index.js';
import { CLIENT_BENCH_PHYSICAL_ROWS } from './client-bench-physical.js';
import { CLIENT_BASELINE_ROW, CLIENT_BENCH_ROWS, paperFilm, physicalFilm, sceneMaterial, timeClientRows, type ClientBenchInputs, type ClientBenchRow } from './client-bench.js';

/** A line of the shipped shader and what a variant puts there. */
type Patch = readonly [line: string, replacement: string];

const ENV_FETCH: Patch = ['return textureLod( uEnvMap, w, 0.0 ).rgb;', 'return abs( w );'];
const R_FETCH: Patch = ['return SC_TABLE_SAMPLE( uReflectance, vec2( x, y ) ).rgb;', 'return vec3( x, y, 0.5 );'];
const PREFILTERED_3D_FETCH = 'return SC_TABLE_SAMPLE_3D( uReflectancePrefiltered3D, vec3( x, ( r + 0.5 ) / uReflectanceMeta.z, ( level + 0.5 ) / levels ) ).rgb;';
/** The footprint level atlas's first fetch (reflectance-lookup.glsl, FOOTPRINT_LEVEL_ATLAS). */
const ATLAS_FETCH_0 = 'vec3 c0 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( ( a0.x + u * ( a0.y - 1.0 ) + 0.5 ) / n, ( a0.z * uReflectanceMeta.z + r + 0.5 ) / atlasY ) ).rgb;';
const PREFILTERED_FETCHES: Patch[] = [
  [PREFILTERED_3D_FETCH, 'return vec3( x, level, r );'],
  ['return SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( ( v - 1.0 ) * levels + level + 0.5 ) / texelsY ) ).rgb;', 'return vec3( x, level, 0.5 );'],
  ['vec3 c0 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( l0 * uReflectanceMeta.z + r + 0.5 ) / texelsY ) ).rgb;', 'vec3 c0 = vec3( x, level, l0 );'],
  ['vec3 c1 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( x, ( ( l0 + 1.0 ) * uReflectanceMeta.z + r + 0.5 ) / texelsY ) ).rgb;', 'vec3 c1 = vec3( level, x, l0 );'],
  [ATLAS_FETCH_0, 'vec3 c0 = vec3( x, level, l0 ) + a0;'],
  ['vec3 c1 = SC_TABLE_SAMPLE( uReflectancePrefiltered, vec2( ( a1.x + u * ( a1.y - 1.0 ) + 0.5 ) / n, ( a1.z * uReflectanceMeta.z + r + 0.5 ) / atlasY ) ).rgb;', 'vec3 c1 = vec3( level, x, l0 ) + a1;'],
];
const SINC_FETCH: Patch = ['return SC_TABLE_SAMPLE( uIntensity, vec2( ( a / uIntensityMeta.x * ( n - 1.0 ) + 0.5 ) / n, 0.5 ) ).r;', 'return a;'];
const GLOBAL_FETCH: Patch = ['return SC_TABLE_SAMPLE_WRAP_S( uGlobalMap, uv ).r;', 'return 0.5 + 0.25 * uv.x;'];
const PER_LIGHT_LOOKUP: Patch = ['direct += lightColor( opd, L, E, fp ) * ', 'direct += mirrorColor * '];
/** The same inside three.js's physical shading: a grating's own lobe takes the mirror direction's value. */
const PER_LIGHT_LOBE: Patch = ['return max( structureColor( opd, cosI, scFootprint ), 0.0 ) * ( uWhiteInv * scTintDirect );', 'return scMirrorF * scTintDirect;'];

/** Inside three.js's physical shading: the per-pixel structure setup replaced by constants (the lights' share stays). */
const PBR_SETUP: Patch = ['structuralSetup( normal, geometryViewDir, - vViewPosition, material.specularColorBlended );', 'scN = normal; scT = vec3( 1.0, 0.0, 0.0 ); scB = vec3( 0.0, 1.0, 0.0 ); scE0 = vec4( 0.5 ); scE1 = vec4( 0.5 ); scG = 0.5; scFootprint = vec2( 1.0 ); scMirrorF = vec3( 0.5 ); scBareF = vec3( 0.4 ); scStrength = 1.0; scTintDirect = vec3( 1.0 );'];

const STRUCTURE_FETCHES = [R_FETCH, ...PREFILTERED_FETCHES, SINC_FETCH];
/**
 * A physical-amplitude lookup from the footprint levels as a 2D stack (row level l · rows + j,
 * the layout of a renderer whose 3D textures are too small): two bilinear fetches, one per
 * level, each blending two cosθi rows, mixed in the shader, instead of one trilinear fetch of
 * the 3D texture.
 */
const LEVELS_AS_2D_STACK: Patch[] = [
  [PREFILTERED_3D_FETCH, `float l0 = min( floor( level ), levels - 2.0 );
	float stackRows = uReflectanceMeta.z * levels;
	vec3 c0 = texture( uReflectancePrefiltered, vec2( x, ( l0 * uReflectanceMeta.z + r + 0.5 ) / stackRows ) ).rgb;
	vec3 c1 = texture( uReflectancePrefiltered, vec2( x, ( ( l0 + 1.0 ) * uReflectanceMeta.z + r + 0.5 ) / stackRows ) ).rgb;
	return mix( c0, c1, level - l0 );`],
];
/** The reverse, where the shipped shader reads the 2D levels (stack or atlas): one trilinear fetch of the full stack as a 3D texture (the material binds both; the lines after the return are dead code). */
const LEVELS_AS_3D: Patch[] = [
  [PREFILTERED_FETCHES[2][0], `vec3 c0 = texture( uReflectancePrefiltered3D, vec3( x, ( r + 0.5 ) / uReflectanceMeta.z, ( level + 0.5 ) / levels ) ).rgb;
	return c0;`],
  [ATLAS_FETCH_0, `vec3 c0 = texture( uReflectancePrefiltered3D, vec3( x, ( r + 0.5 ) / uReflectanceMeta.z, ( level + 0.5 ) / levels ) ).rgb;
	return c0;`],
  ['uniform sampler2D uReflectancePrefiltered;', 'uniform highp sampler3D uReflectancePrefiltered3D;\nuniform sampler2D uReflectancePrefiltered;'],
];

interface Variant { name: string; patches: readonly Patch[]; setup?(m: THREE.Material): void }
const VARIANTS: Variant[] = [
  { name: 'as shipped', patches: [] },
  {
    // the PMREM itself (mip-mapped half floats) instead of its single-level float copy (three/mirror-environment.ts)
    name: 'environment from the PMREM as given', patches: [],
    setup: (m) => {
      const sm = m as THREE.ShaderMaterial;
      const env = sm.uniforms.uEnvMap.value;
      sm.onBeforeRender = () => { sm.uniforms.uEnvMap.value = env; };
    },
  },
  {
    // the Δ-footprint box filter (FILTER_OPD) off: the plain lookup, no footprint
    name: 'footprint filter off', patches: [],
    setup: (m) => {
      const structure = m instanceof StructuralPhysicalMaterial ? m.structure : m;
      (structure as StructuralColorMaterial).filterOpd = false;
    },
  },
  {
    // the demo scene's own side for an open disc: on the closed knot the hidden back faces are shaded too
    name: 'drawn double-sided', patches: [],
    setup: (m) => { m.side = THREE.DoubleSide; },
  },
  { name: 'no environment fetch', patches: [ENV_FETCH] },
  { name: 'no reflectance / sinc² fetch', patches: STRUCTURE_FETCHES },
  { name: 'no texture fetch at all', patches: [...STRUCTURE_FETCHES, ENV_FETCH, GLOBAL_FETCH] },
  { name: 'footprint levels as a 2D stack (two fetches)', patches: LEVELS_AS_2D_STACK },
  { name: 'footprint levels as a 3D texture (one fetch)', patches: LEVELS_AS_3D },
  { name: 'lights reuse the mirror colour', patches: [PER_LIGHT_LOOKUP, PER_LIGHT_LOBE] },
  { name: 'structure setup replaced by constants', patches: [PBR_SETUP] },
  { name: 'setup constants and lights the mirror value', patches: [PBR_SETUP, PER_LIGHT_LOBE] },
];

/** Variants whose lines exist only in the physical-shading path. */
const PHYSICAL_SHADING_ONLY = ['structure setup replaced by constants', 'setup constants and lights the mirror value'];
/** Variants whose lines exist only with physical amplitudes, or only through physical shading: not in the cases that take every other variant. */
const CASE_SPECIFIC = [...PHYSICAL_SHADING_ONLY, 'footprint levels as a 2D stack (two fetches)', 'footprint levels as a 3D texture (one fetch)'];

interface Case { name: string; variants: string[]; create(i: ClientBenchInputs): { material: THREE.Material; owned: boolean }; physical?: boolean }
const CASES: Case[] = [
  { name: 'film paper, per-light OPD', variants: VARIANTS.filter((v) => v.name !== 'drawn double-sided' && !CASE_SPECIFIC.includes(v.name)).map((v) => v.name), create: (i) => paperFilm(i, { mirrorLights: false }) },
  { name: 'film physical, per-light OPD', variants: ['as shipped', 'footprint filter off', 'no reflectance / sinc² fetch', 'footprint levels as a 2D stack (two fetches)', 'lights reuse the mirror colour'], create: (i) => physicalFilm(i, false) },
  { name: 'film physical, mirrorLights', variants: ['as shipped', 'footprint levels as a 2D stack (two fetches)'], create: (i) => physicalFilm(i, true) },
  { name: 'film paper, mirrorLights', variants: ['as shipped', 'environment from the PMREM as given', 'footprint filter off', 'no environment fetch', 'no reflectance / sinc² fetch', 'no texture fetch at all'], create: (i) => paperFilm(i, { mirrorLights: true }) },
  { name: 'cd', variants: VARIANTS.filter((v) => !CASE_SPECIFIC.includes(v.name)).map((v) => v.name), create: sceneMaterial('cd') },
  {
    name: 'physical shading: film physical, mirror value', physical: true, variants: ['as shipped', 'footprint filter off', 'no reflectance / sinc² fetch', 'footprint levels as a 3D texture (one fetch)', 'structure setup replaced by constants'],
    create: (i) => {
      const structure = createPhysicalFilmMaterial({ nFilm: 1.33, nSubstrate: 1.5, thicknessMap: i.thicknessMap, thicknessMaxNm: 1400, opdMaxNm: 5000, illuminant: 'D65', envMap: i.ctx.envMap });
      const material = new StructuralPhysicalMaterial({ color: 0xffffff, metalness: 0, roughness: 0.25, structure });
      material.addEventListener('dispose', () => structure.dispose());
      return { material, owned: true };
    },
  },
  {
    name: 'physical shading: film physical', physical: true, variants: ['as shipped', 'footprint levels as a 2D stack (two fetches)', 'footprint filter off', 'no reflectance / sinc² fetch', 'structure setup replaced by constants'],
    create: CLIENT_BENCH_PHYSICAL_ROWS.find((r) => r.name === 'physical shading: film physical')!.create,
  },
  {
    name: 'physical shading: cd', physical: true, variants: ['as shipped', 'footprint filter off', 'no reflectance / sinc² fetch', 'no texture fetch at all', 'lights reuse the mirror colour', 'structure setup replaced by constants', 'setup constants and lights the mirror value'],
    create: () => {
      const structure = createCompactDiscMaterial({ amplitudes: 'paper' });
      const material = new StructuralPhysicalMaterial({ color: 0xffffff, metalness: 1, roughness: 0.25, structure });
      material.addEventListener('dispose', () => structure.dispose());
      return { material, owned: true };
    },
  },
];

/**
 * Code size against work inside three.js's own shader: plain MeshPhysicalMaterial with blocks of
 * arithmetic added, each a normalize, a sin of a vec3 and a division whose result is kept
 * (× 10⁻⁴ into the light's F, so nothing folds away). Per light, the blocks sit in BRDF_GGX,
 * which three.js's unrolled light loops copy once per light; '4 blocks in a loop' does the same
 * work in a loop whose trip count is a uniform (the compiler cannot unroll it), so its code is
 * one block; '12 blocks once per pixel' is the same code size as 4 per light with 3 lights,
 * outside the loops.
 */
const F_LINE = 'vec3 F = F_Schlick( f0, f90, dotVH );';
const VIEW_LINE = 'vec3 geometryClearcoatNormal = vec3( 0.0 );';
function arithmeticBlocks(count: number, dir: string, view: string, normal: string, acc: string, index = ''): string {
  let s = '';
  for (let q = 0; q < count; q++) {
    const k = index ? `float( ${index} )` : `${q}.0`;
    s += `\n\t{ vec3 h = normalize( ${dir} * ( 1.0 + ${k} ) + ${view} ); ${acc} += 1e-4 * sin( h * ( 3.0 + ${k} ) ) / ( 1.0 + dot( h, ${normal} ) ); }`;
  }
  return s;
}
interface CodeSizeVariant { name: string; physicalPars?: string; lightsBegin?: string; header?: string }
const CODE_SIZE_VARIANTS: CodeSizeVariant[] = [
  { name: 'per light: 2 blocks', physicalPars: F_LINE + arithmeticBlocks(2, 'lightDir', 'viewDir', 'normal', 'F') },
  { name: 'per light: 3 blocks', physicalPars: F_LINE + arithmeticBlocks(3, 'lightDir', 'viewDir', 'normal', 'F') },
  { name: 'per light: 4 blocks', physicalPars: F_LINE + arithmeticBlocks(4, 'lightDir', 'viewDir', 'normal', 'F') },
  { name: 'per light: 4 blocks in a loop', physicalPars: `${F_LINE}\n\tfor ( int q = 0; q < uBreakdownBlocks; q ++ ) ${arithmeticBlocks(1, 'lightDir', 'viewDir', 'normal', 'F', 'q')}` },
  { name: 'once per pixel: 12 blocks', header: 'vec3 breakdownAcc;', lightsBegin: `${VIEW_LINE}\nbreakdownAcc = vec3( 0.0 );${arithmeticBlocks(12, 'pointLights[ 0 ].position', 'geometryViewDir', 'geometryNormal', 'breakdownAcc')}`, physicalPars: `${F_LINE}\n\tF += breakdownAcc;` },
];
const CODE_SIZE_CASE = 'three.js physical + arithmetic';

/** The code-size rows (see CODE_SIZE_VARIANTS); sets each row's replaced-line count. */
function codeSizeRows(replaced: Map<string, number>, labels: Map<string, { case: string; variant: string }>): ClientBenchRow[] {
  return CODE_SIZE_VARIANTS.map((v) => {
    const name = `${CODE_SIZE_CASE}: ${v.name}`;
    labels.set(name, { case: CODE_SIZE_CASE, variant: v.name });
    return {
      name, family: 'breakdown', create: () => {
        const m = new THREE.MeshPhysicalMaterial({ color: 0xffffff, metalness: 0, roughness: 0.25 });
        m.onBeforeCompile = (shader) => {
          shader.uniforms.uBreakdownBlocks = { value: 4 };
          let fs = shader.fragmentShader, n = 0;
          const expand = (chunk: 'lights_physical_pars_fragment' | 'lights_fragment_begin', line: string, by: string | undefined) => {
            if (by === undefined) return;
            const p = applyPatches(THREE.ShaderChunk[chunk], [[line, by]]);
            n += p.replaced;
            fs = fs.replace(`#include <${chunk}>`, p.src);
          };
          expand('lights_physical_pars_fragment', F_LINE, v.physicalPars);
          expand('lights_fragment_begin', VIEW_LINE, v.lightsBegin);
          shader.fragmentShader = `uniform int uBreakdownBlocks;\n${v.header ?? ''}\n${fs}`;
          replaced.set(name, n);
        };
        m.customProgramCacheKey = () => `breakdown-code-size:${v.name}`;
        return { material: m, owned: true };
      },
    };
  });
}

/** Replaces every occurrence of each patch's line; returns the source and how many lines were replaced. */
function applyPatches(src: string, patches: readonly Patch[]): { src: string; replaced: number } {
  let replaced = 0;
  for (const [line, by] of patches) {
    const parts = src.split(line);
    replaced += parts.length - 1;
    src = parts.join(by);
  }
  return { src, replaced };
}

export interface BreakdownResult { case: string; variant: string; size: number; median_ms: number; ratio_to_three_physical: number; replaced_lines: number }

/**
 * Times every case × variant (or those of the cases named; and three.js iridescence for
 * reference) at one size, interleaved
 * with plain MeshPhysicalMaterial; replaced_lines is 0 for 'as shipped' and must be > 0 otherwise
 * (a variant that binds another texture counts as one).
 */
export async function runClientBreakdown(options: { size?: number; frames?: number; cases?: string[] } = {}): Promise<BreakdownResult[]> {
  const replaced = new Map<string, number>();
  const labels = new Map<string, { case: string; variant: string }>();
  const rows: ClientBenchRow[] = [CLIENT_BASELINE_ROW, CLIENT_BENCH_ROWS.find((r) => r.name === 'three-iridescence')!];
  const names = [...CASES.map((c) => c.name), CODE_SIZE_CASE];
  for (const n of options.cases ?? []) if (!names.includes(n)) throw new ParameterError('cases', `must name cases of ${names.join(', ')}; got '${n}'`);
  const wanted = (name: string) => !options.cases || options.cases.includes(name);
  for (const c of CASES.filter((x) => wanted(x.name))) {
    for (const vName of c.variants) {
      const v = VARIANTS.find((x) => x.name === vName)!;
      const name = `${c.name}: ${v.name}`;
      labels.set(name, { case: c.name, variant: v.name });
      rows.push({
        name, family: 'breakdown', create: (inputs) => {
          const made = c.create(inputs);
          const m = made.material;
          if (c.physical) {
            // three.js builds this shader at compile time: patch it there, under a program key of its own
            const pm = m as StructuralPhysicalMaterial;
            const onCompile = pm.onBeforeCompile.bind(pm), key = pm.customProgramCacheKey.bind(pm);
            pm.onBeforeCompile = (shader: THREE.WebGLProgramParametersWithUniforms) => {
              onCompile(shader);
              const p = applyPatches(shader.fragmentShader, v.patches);
              shader.fragmentShader = p.src;
              replaced.set(name, p.replaced + (v.setup ? 1 : 0));
            };
            pm.customProgramCacheKey = () => `${key()}:breakdown:${v.name}`;
            v.setup?.(pm);
          } else {
            const sm = m as THREE.ShaderMaterial;
            const p = applyPatches(sm.fragmentShader, v.patches);
            sm.fragmentShader = p.src;
            sm.needsUpdate = true;
            v.setup?.(sm);
            replaced.set(name, p.replaced + (v.setup ? 1 : 0));
          }
          return made;
        },
      });
    }
  }
  if (wanted(CODE_SIZE_CASE)) rows.push(...codeSizeRows(replaced, labels));
  const size = options.size ?? 512;
  const timed = await timeClientRows(rows, { sizes: [size], frames: options.frames ?? 9 });
  return timed.map((t) => {
    const l = labels.get(t.row) ?? { case: t.row, variant: 'as shipped' };
    return { ...l, size: t.size, median_ms: t.median_ms, ratio_to_three_physical: t.ratio_to_three_physical, replaced_lines: replaced.get(t.row) ?? 0 };
  });
}
