/**
 * `structural-color` command line. Each command lives in a file of its own and registers itself
 * on the program here.
 */
import { Command } from 'commander';
import { registerSpectrum } from './spectrum.js';
import { registerTextures } from './textures.js';
import { registerRender } from './render.js';
import { registerBench } from './bench.js';
import { registerAccuracy } from './accuracy.js';

const program = new Command();
program
  .name('structural-color')
  .description('Structural colour (thin films, gratings) by the texture representation of optical path differences')
  .showHelpAfterError()
  .configureOutput({ outputError: (str, write) => write(`structural-color: ${str.replace(/^error: /, 'error: ')}`) });

registerSpectrum(program);
registerTextures(program);
registerRender(program);
registerBench(program);
registerAccuracy(program);

await program.parseAsync(process.argv);
