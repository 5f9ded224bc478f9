/**
 * The README's strip of living-bubble frames: `render --scene soap-bubble --time-s T` at
 * T = 0, 120, 240, 360, 480, 600 s (each 256², camera elevation 25°, one harness session), side by side with the time
 * printed under each frame, written to docs/images/living-bubble-strip.png (or argv[2]).
 *   npx tsx scripts/living-bubble-strip.ts [out.png] [size]
 */
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { openHarness } from '../src/apps/node/browser.js';
import { renderInSession, renderRequest } from '../src/apps/cli/render.js';
import { Raster } from '../src/apps/node/raster.js';

const out = process.argv[2] ?? 'docs/images/living-bubble-strip.png';
const size = Number(process.argv[3] ?? 256);
const times = [0, 120, 240, 360, 480, 600];
const session = await openHarness();
const label = 18;
const strip = new Raster(size * times.length, size + label, [16, 18, 22]);
try {
  for (const [k, t] of times.entries()) {
    const png = PNG.sync.read(await renderInSession(session, renderRequest({ scene: 'soap-bubble', out: 'x.png', width: String(size), height: String(size), timeS: String(t), cameraElevationDeg: '25' })));
    for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
      const o = 4 * (y * size + x);
      strip.setPixel(k * size + x, y, [png.data[o], png.data[o + 1], png.data[o + 2]]);
    }
    const text = `t = ${t} s`;
    strip.text(k * size + (size - Raster.textWidth(text)) / 2, size + 3, text, [220, 220, 220]);
  }
} finally {
  await session.close();
}
const png = new PNG({ width: strip.width, height: strip.height });
png.data = Buffer.from(strip.data);
writeFileSync(out, PNG.sync.write(png));
console.log(`wrote ${out} (${strip.width}×${strip.height})`);
