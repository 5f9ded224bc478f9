/**
 * Entry of the headless harness page: exposes the page API (src/render/harness.ts) and the
 * benchmark as `window.structuralColor` for `render`, the browser tests and `bench`.
 */
import * as harness from '../render/harness.js';
import { runAliasing, runBench, runStructureBench } from '../render/bench.js';
import * as pageExtras from '../render/three-iridescence-readback.js';
import * as gltfPage from '../render/gltf-harness.js';
import * as leaks from '../render/leak-harness.js';

const api = { ...harness, ...pageExtras, ...gltfPage, ...leaks, runBench, runStructureBench, runAliasing, ready: true };
(window as unknown as { structuralColor: typeof api }).structuralColor = api;
