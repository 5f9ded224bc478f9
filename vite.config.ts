/**
 * Vite builds the browser side: the viewer (src/viewer/index.html, `npm start`) and the headless
 * harness page (src/viewer/harness.html, used by `render`, `bench` and the browser tests), into
 * dist/web. Relative base so the static server can serve it from any path.
 */
import { defineConfig } from 'vite';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, 'src/viewer');

export default defineConfig({
  root,
  base: './',
  publicDir: false,
  server: { host: '127.0.0.1', port: 5173, strictPort: false, fs: { allow: [resolve(import.meta.dirname)] } },
  build: {
    outDir: resolve(import.meta.dirname, 'dist/web'),
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 4000,
    rollupOptions: { input: { index: resolve(root, 'index.html'), harness: resolve(root, 'harness.html') } },
  },
});
