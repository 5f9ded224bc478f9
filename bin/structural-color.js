#!/usr/bin/env node
// Entry point of `npx structural-color`: runs the compiled CLI (npm install builds dist/ via `prepare`).
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
const main = fileURLToPath(new URL('../dist/apps/cli/main.js', import.meta.url));
if (!existsSync(main)) {
  process.stderr.write('structural-color: dist/ is missing; run `npm install` (or `npm run build`) in the package folder first.\n');
  process.exit(2);
}
await import(main);
