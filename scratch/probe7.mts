import { openHarness } from '../src/node/browser.js';
const s = await openHarness();
const r = await s.page.evaluate(() => (window as any).structuralColor.pbrPluginInspect({ metal: false }));
console.log(r);
await s.close();
