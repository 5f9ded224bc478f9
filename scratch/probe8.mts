import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const r: any[] = await s.page.evaluate(() => (window as any).structuralColor.pbrEveryStructure());
for (const x of r) console.log(x.name, x.meanDiff.toFixed(4), x.errors.map((e: string) => e.slice(0, 600)));
console.log(s.pageErrors);
await s.close();
