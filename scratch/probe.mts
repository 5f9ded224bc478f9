import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
const t0 = Date.now();
try {
  const r: any = await call('pbrCompare', process.argv[2] ?? 'rough-dielectric', { thicknessG: Number(process.argv[3] ?? 128), size: 64 });
  for (const k of ['three', 'ours']) {
    const im = r[k]; let cov = 0, sum = [0, 0, 0];
    for (let i = 0; i < im.width * im.height; i++) { if (im.rgba[4 * i + 3] > 0.5) { cov++; for (let c = 0; c < 3; c++) sum[c] += im.rgba[4 * i + c]; } }
    console.log(k, im.materialTypes.join(','), 'coverage', cov, 'mean', sum.map((v) => (v / cov).toFixed(3)), 'errors', im.errors.slice(0, 2).map((e: string) => e.slice(0, 1500)));
  }
} catch (e) { console.log('ERR', String(e).slice(0, 3000)); }
console.log('ms', Date.now() - t0, s.pageErrors);
await s.close();
