// Builds with webpack's Node API (no webpack-cli needed): node build-webpack.mjs
import webpack from 'webpack';
import config from './webpack.config.mjs';
const stats = await new Promise((ok, fail) => webpack(config, (err, s) => (err ? fail(err) : ok(s))));
if (stats.hasErrors()) { console.error(stats.toString('errors-only')); process.exit(1); }
