import { openHarness } from '../src/node/browser.js';
import { deltaE } from '../test/browser/helpers.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
for (const kind of process.argv.slice(2)) {
const a: any = await call('pbrCompare', kind, { thicknessG: 0, size: 128 });
const W = 128; const ds: number[] = [];
let worst = { d: 0, i: 0 };
for (let i = 0; i < W * W; i++) { if (a.three.rgba[4*i+3] < 0.5 || a.ours.rgba[4*i+3] < 0.5) continue; const p = [0,1,2].map(c => a.three.rgba[4*i+c]), q = [0,1,2].map(c => a.ours.rgba[4*i+c]); const d = deltaE(p, q, 'D65'); ds.push(d); if (d > worst.d) worst = { d, i }; }
ds.sort((x, y) => x - y);
const i = worst.i;
console.log(kind, 'n', ds.length, 'mean', (ds.reduce((x, y) => x + y, 0) / ds.length).toFixed(3), 'p99', ds[Math.floor(ds.length * 0.99)].toFixed(2), 'max', worst.d.toFixed(2), 'at', i % W, Math.floor(i / W), 'three', [0,1,2].map(c => a.three.rgba[4*i+c].toFixed(3)), 'ours', [0,1,2].map(c => a.ours.rgba[4*i+c].toFixed(3)));
}
await s.close();
