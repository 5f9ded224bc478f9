import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
const a: any = await call('pbrCompare', 'instanced', { thicknessG: 128, size: 32 }); console.log(await call('pbrAssetInfo', 'instanced'));
console.log(a.three.materialTypes, a.ours.materialTypes);
await s.close();
