// vite build → dist-vite/ (index.html and its bundle)
export default { base: './', logLevel: 'warn', build: { outDir: 'dist-vite', emptyOutDir: true, chunkSizeWarningLimit: 4000 } };
