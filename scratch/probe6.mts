import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
const feats: string[] = await s.page.evaluate(() => (window as any).structuralColor.PBR_FEATURES);
for (const f of feats) { const t0 = Date.now(); try { const r: any = await call('pbrFeature', f); console.log(f, JSON.stringify({ ...r, errors: r.errors.map((e: string) => e.slice(0, 300)) }), Date.now() - t0, 'ms'); } catch (e) { console.log(f, 'ERR', String(e).slice(0, 400)); } }
console.log(s.pageErrors);
await s.close();
