// webpack 5 → dist-webpack/main.js (an ES module)
import { fileURLToPath } from 'node:url';
export default {
  mode: 'production',
  entry: './main.js',
  experiments: { outputModule: true, topLevelAwait: true },
  output: { path: fileURLToPath(new URL('./dist-webpack/', import.meta.url)), filename: 'main.js', module: true, library: { type: 'module' } },
  performance: { hints: false },
};
