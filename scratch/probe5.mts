import { openHarness } from '../src/node/browser.js';
import { hsv } from '../test/browser/helpers.js';
const s = await openHarness();
const call = (fn: string, ...a: unknown[]) => s.page.evaluate(([f, x]) => (window as any).structuralColor[f as string](...(x as unknown[])), [fn, a] as const);
for (const direction of ['circular', 'tangent', 'uv']) {
  const r: any = await call('pbrDiscRing', { direction, size: 128 });
  const W = 128; const bins = new Set<number>(); let sat = 0, cov = 0, maxv = 0;
  let art = '';
  for (let y = 127; y >= 0; y -= 4) { let line = ''; for (let x = 0; x < 128; x += 2) { const i = y * W + x; if (r.rgba[4*i+3] < 0.5) { line += ' '; continue; } const c = [0,1,2].map(k => Math.min(1, Math.max(0, r.rgba[4*i+k]))); const [h, sv, v] = hsv(c[0]*255, c[1]*255, c[2]*255); line += v < 0.05 ? '.' : sv < 0.3 ? 'w' : 'ROYGCBMP'[Math.floor(h / 45)]; } art += line + '\n'; }
  for (let i = 0; i < W * W; i++) { if (r.rgba[4*i+3] < 0.5) continue; cov++; const c = [0,1,2].map(k => Math.min(1, Math.max(0, r.rgba[4*i+k]))); const [h, sv, v] = hsv(c[0]*255, c[1]*255, c[2]*255); maxv = Math.max(maxv, v); if (v > 0.1 && sv > 0.5) { sat++; bins.add(Math.floor(h / 30)); } }
  console.log(direction, 'cov', cov, 'sat', sat, 'bins', bins.size, 'maxv', maxv.toFixed(2), r.errors);
  console.log(art);
}
await s.close();
