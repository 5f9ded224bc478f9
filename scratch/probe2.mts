import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
const a: any = await call('pbrCompare', 'shadow', { thicknessG: 128, size: 64, shadows: true });
const b: any = await call('pbrCompare', 'shadow', { thicknessG: 128, size: 64, shadows: false });
const lum = (im: any, i: number) => 0.2126 * im.rgba[4 * i] + 0.7152 * im.rgba[4 * i + 1] + 0.0722 * im.rgba[4 * i + 2];
let line = '';
for (let y = 63; y >= 0; y -= 2) { line = ''; for (let x = 0; x < 64; x++) { const i = y * 64 + x; const r = lum(a.three, i) / Math.max(1e-6, lum(b.three, i)); line += a.three.rgba[4*i+3] < 0.5 ? ' ' : r < 0.6 ? '#' : r < 0.9 ? '+' : '.'; } console.log(line); }
console.log(a.three.materialTypes, a.ours.materialTypes);
const sk: any = await call('pbrCompare', 'skinned', { thicknessG: 128, size: 32 });
console.log(sk.three.materialTypes, sk.ours.materialTypes);
await s.close();
