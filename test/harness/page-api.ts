/**
 * The page functions only the tests (and scripts/bench-pbr.ts) call, one module a line: the
 * test page (index.html) offers them beside the shipped harness page's
 * (src/apps/harness/page-api.ts). Not shipped.
 */
export * from './render-float.js';
export * from './patch.js';
export * from './physical-sphere.js';
export * from './probes.js';
export * from './leak-harness.js';
export * from './material-fuzz.js';
export * from './gltf-fixtures.js';
export * from './pbr-harness.js';
export * from './pbr-lights.js';
export * from './opal-harness.js';
export * from './living-stats.js';
export * from './three-api-harness.js';
export * from './bench-pbr.js';
export * from './bubble-banding.js';
export * from './float-filter-fallback.js';
