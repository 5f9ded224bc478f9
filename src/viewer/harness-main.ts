/**
 * Entry of the headless harness page: exposes the page API (src/render/harness.ts) and the
 * benchmark as `window.structuralColor` for `render`, the browser tests and `bench`.
 */
import * as harness from '../render/harness.js';
import { runAliasing, runBench, runStructureBench } from '../render/bench.js';
import * as pageExtras from '../render/three-iridescence-readback.js';
import * as gltfPage from '../render/gltf-harness.js';
import * as opalPage from '../render/opal-harness.js';
import * as texturePage from '../render/texture-harness.js';
import * as livingPage from '../render/living-harness.js';

const api = { ...harness, ...pageExtras, ...gltfPage, ...opalPage, ...texturePage, ...livingPage, runBench, runStructureBench, runAliasing, ready: true };
(window as unknown as { structuralColor: typeof api }).structuralColor = api;
