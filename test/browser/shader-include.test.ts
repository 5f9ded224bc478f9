/**
 * The GLSL library and its include mechanism (plain Node, no browser): every file has a header
 * comment and at most one function, includes resolve once each, unknown names and cycles throw,
 * and both stages assemble with every include resolved.
 */
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { assembleShaderFrom } from '../../src/three/shader-include.js';

const DIR = fileURLToPath(new URL('../../src/three/glsl/', import.meta.url));
const LIB: Record<string, string> = Object.fromEntries(readdirSync(DIR).filter((f) => f.endsWith('.glsl')).map((f) => [f, readFileSync(DIR + f, 'utf8')]));

test('every GLSL file starts with a header comment naming it and holds at most one function', () => {
  for (const [file, text] of Object.entries(LIB)) {
    assert.match(text, /^\/\/ \S+/, `${file} starts with a comment`);
    const base = file.replace(/\.glsl$/, '');
    const firstLine = text.split('\n')[0];
    const fns = [...text.matchAll(/^(?:float|vec[234]|void|mat3)\s+(\w+)\s*\(/gm)].map((m) => m[1]).filter((n) => n !== 'main');
    if (file.startsWith('structural.')) { assert.ok(firstLine.includes(file), `${file}'s header names it`); continue; }
    assert.ok(fns.length <= 1, `${file}: one function, found ${fns.join(', ')}`);
    if (fns.length) assert.ok(firstLine.includes(fns[fns.length - 1]) || firstLine.includes(base), `${file}'s header names its function`);
  }
});

test('both stages assemble: every include resolved, each file once', () => {
  for (const stage of ['structural.vert.glsl', 'structural.frag.glsl']) {
    const src = assembleShaderFrom(stage, LIB);
    assert.doesNotMatch(src, /#include\s+"/, `${stage}: no unresolved include`);
    assert.equal(src.match(/^void componentTexels\(/gm)?.length ?? 0, 1, `${stage}: componentTexels defined once`);
    // three.js chunk includes (#include <name>) pass through untouched: exactly those of the
    // files the stage reaches, each as often as written there
    const reach = (f: string, seen = new Set<string>()): Set<string> => {
      if (seen.has(f)) return seen;
      seen.add(f);
      for (const m of LIB[f].matchAll(/#include\s+"([^"]+)"/g)) reach(m[1], seen);
      return seen;
    };
    const chunks = (t: string) => [...t.matchAll(/#include\s+<(\w+)>/g)].map((m) => m[1]).sort();
    const expected = [...reach(stage)].flatMap((f) => chunks(LIB[f])).sort();
    assert.deepEqual(chunks(src), expected, `${stage}: three.js includes left alone`);
    if (stage === 'structural.frag.glsl') assert.ok(expected.includes('tonemapping_fragment') && expected.includes('colorspace_fragment'), 'the fragment stage has its three.js chunks');
  }
  const frag = assembleShaderFrom('structural.frag.glsl', LIB);
  assert.match(frag, /#include <colorspace_fragment>/);
});

test('include errors: unknown file and cycles throw, repeats are dropped', () => {
  assert.throws(() => assembleShaderFrom('a', { a: '#include "missing.glsl"' }), /missing\.glsl.*not found/);
  assert.throws(() => assembleShaderFrom('a', { a: '#include "b"', b: '#include "a"' }), /cycle: a → b → a/);
  const out = assembleShaderFrom('a', { a: '#include "b"\n#include "b"\nmain', b: 'B' });
  assert.equal(out.match(/^B$/gm)?.length, 1);
});
