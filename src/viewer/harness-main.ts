/**
 * Entry of the headless harness page: exposes the page API (src/render/harness.ts) and the
 * benchmark as `window.structuralColor` for `render`, the browser tests and `bench`.
 */
import * as harness from '../render/harness.js';
import { runBench } from '../render/bench.js';

const api = { ...harness, runBench, ready: true };
(window as unknown as { structuralColor: typeof api }).structuralColor = api;
