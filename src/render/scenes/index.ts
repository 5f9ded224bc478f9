/** The viewer's scenes by name (shared by the viewer, `render`, the tests and `bench`). */
import { createSoapBubbleScene, createStarBubbleScene } from './bubble.js';
import { createCdScene } from './cd.js';
import type { SceneFactory, SceneName } from './common.js';
export * from './common.js';
export { createSoapBubbleScene, createStarBubbleScene, createStarGeometry } from './bubble.js';
export { createCdScene, createDiscGeometry } from './cd.js';

export const SCENES: Record<SceneName, SceneFactory> = {
  'soap-bubble': createSoapBubbleScene,
  'star-bubble': createStarBubbleScene,
  cd: createCdScene,
};
