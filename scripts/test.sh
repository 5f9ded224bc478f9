#!/usr/bin/env bash
# The test command (`npm test`): installs what the tests need, builds, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d node_modules ] || npm ci
bash scripts/ensure-chromium.sh
bash scripts/ensure-shader-tools.sh
# Mesa's ir3 and Bifrost compilers for the shader-cost bench's Adreno 630 and Mali-G52 counts: built once (about 3 min) into ~/.cache
bash scripts/ensure-gpu-compilers.sh
npm run build --silent
# the tests and scripts type-check against the sources
npx tsc -p tsconfig.test.json
# the public API matches its committed report (api/*.api.md; `node scripts/api-report.mjs --update` rewrites it)
node scripts/api-report.mjs
# Node's test runner over the unit, CLI and browser tests; one file at a time keeps the
# software-rendered browser tests off each other's cores.
shopt -s nullglob
node --import tsx --test --test-concurrency=1 test/unit/*.test.ts test/cli/*.test.ts test/browser/*.test.ts test/consumer/*.test.ts
