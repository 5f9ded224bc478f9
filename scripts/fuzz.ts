/**
 * The larger fuzz run (the CI-sized one is test/unit/fuzz.test.ts): SEED (default 1) and
 * CORE / CLI case counts from the environment. Prints the seed, the counts and any failure.
 * Run: node --import tsx scripts/fuzz.ts      (CORE=100000 CLI=30000 SEED=1 by default)
 */
import { fuzzCore, fuzzSpectrumCli } from './fuzz-lib.js';

const seed = Number(process.env.SEED ?? 1);
const core = Number(process.env.CORE ?? 100000), cli = Number(process.env.CLI ?? 30000);
let t0 = performance.now();
const c = fuzzCore(seed, core);
console.log(`core: seed ${seed}, ${c.cases} cases, ${c.accepted} accepted, ${c.rejected} rejected, ${c.numbersChecked} output numbers checked, ${c.failures.length} failures, ${((performance.now() - t0) / 1000).toFixed(1)} s`);
for (const [name, p] of Object.entries(c.perTarget)) console.log(`  ${name}: ${p.cases} cases, ${p.accepted} accepted, ${p.rejected} rejected`);
t0 = performance.now();
const s = fuzzSpectrumCli(seed, cli);
console.log(`spectrum options: seed ${seed}, ${s.cases} cases, ${s.accepted} accepted, ${s.rejected} rejected, ${s.numbersChecked} numbers checked, ${s.failures.length} failures, ${((performance.now() - t0) / 1000).toFixed(1)} s`);
for (const f of [...c.failures, ...s.failures]) console.log(`FAIL ${f}`);
process.exitCode = c.failures.length + s.failures.length ? 1 : 0;
