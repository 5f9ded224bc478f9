// rollup -c rollup.config.mjs → dist-rollup/main.js
import { nodeResolve } from '@rollup/plugin-node-resolve';
export default { input: 'main.js', output: { file: 'dist-rollup/main.js', format: 'es' }, plugins: [nodeResolve({ browser: true })] };
