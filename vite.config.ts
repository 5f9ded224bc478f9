/**
 * Vite builds the two pages, both apps on the library: the viewer (src/apps/viewer, `npm start`)
 * and the headless harness page (src/apps/harness, used by `render`, `bench` and the browser
 * tests), into dist/web/viewer and dist/web/harness. Relative base so the static server can serve
 * them from any path. three.js and lil-gui are bundled into the pages.
 */
import { defineConfig } from 'vite';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, 'src/apps');

export default defineConfig({
  root,
  base: './',
  publicDir: false,
  server: { host: '127.0.0.1', port: 5173, strictPort: false, open: false, fs: { allow: [resolve(import.meta.dirname)] } },
  build: {
    outDir: resolve(import.meta.dirname, 'dist/web'),
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 4000,
    rollupOptions: {
      input: { viewer: resolve(root, 'viewer/index.html'), harness: resolve(root, 'harness/index.html') },
      // named so that the package ships the harness and what it shares, not the viewer
      output: { entryFileNames: 'assets/[name]-[hash].js', chunkFileNames: 'assets/shared-[hash].js' },
    },
  },
});
