/**
 * The GPU compilers' counts of `bench --only cost` (src/apps/cli/bench-cost-gpu.ts): the ir3
 * disassembly is counted as documented (preamble apart, repeats and no-op flags, prefetched and
 * in-line samples, the register statistics), the Bifrost statistics line is read, and a small
 * WebGL2 program goes through Mesa's ir3 and Bifrost compilers with the expected counts (needs
 * the compilers: scripts/ensure-gpu-compilers.sh, which `npm test` runs).
 */
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { bifrostFragmentCounts, countIr3Disassembly, ir3FragmentCounts, parseBifrostStats } from '../../src/apps/cli/bench-cost-gpu.js';
import { prepareGlslForDriver } from '../../src/apps/cli/bench-cost.js';

// the shape of ir3_compiler's output (a6xx), cut down
const LISTING = `; FRAG: NIR compiler
; offsets:
@in(r0.x)	in0 (wrmask=0x3)
@tex(r1.x)	src=0, samp=0, tex=0, wrmask=0xf, cmd=4
@const(c0.x)	0x3f800000, 0x00000000, 0x00000000, 0x00000000
shps #l10
getone #l10
(nop3) mad.f32 r0.z, c1.x, r0.z, c0.x
(rpt2)nop
stc.u32 c[0], r0.z, 1
(sy)(ss)shpe
l10:
(jp)bary.f r0.w, 0, r0.x
(nop1) mad.f32 r1.x, c0.z, r0.x, c0.w
(rpt2)mul.f r2.x, r1.x, c0.x
(rpt5)nop
sam (f32)(xyz)r3.y, r1.y, s#0, t#0
l35:
(jp)(sy)(nop2) saml (f32)(x)r4.x, r1.w, r2.y, s#1, t#1
isam (f32)(x)r5.x, r1.w, s#2, t#2
end
nop
; FRAG prog 0/0: 40 instr, 20 nops, 20 non-nops, 1 mov, 0 cov, 64 dwords
; FRAG prog 0/0: 2 last-baryf, 3 half, 7 full, 4 constlen
`;

test('countIr3Disassembly: per-pixel code apart from the preamble, repeats and no-op flags counted', () => {
  const c = countIr3Disassembly(LISTING);
  // bary, mad, mul ×3 (rpt2), sam, saml, isam, end
  assert.equal(c.instructions, 9);
  // (nop1) + 6 (rpt5 nop) + (nop2) + 1 trailing nop; the preamble's are not counted
  assert.equal(c.nops, 10);
  // the prefetched @tex, sam, saml, isam
  assert.equal(c.samples, 4);
  // shps, getone, mad, stc, shpe (its nop not counted)
  assert.equal(c.preamble, 5);
  assert.equal(c.fullRegisters, 7);
  assert.equal(c.halfRegisters, 3);
  assert.throws(() => countIr3Disassembly('; nothing\n'), /no instructions/);
  assert.throws(() => countIr3Disassembly('mov.f32f32 r0.x, c0.x\nend\n'), /statistics line/);
});

test('parseBifrostStats: the fragment shader\'s line, not the vertex shader\'s', () => {
  const text = `SHADER-DB: MESA_SHADER_VARYING shader: 3 inst, 3 tuples, 3 clauses, 3.000000 cycles, 0.000000 arith, 0.000000 texture, 0.000000 vary, 3.000000 ldst, 10 quadwords, 2 threads, 0 preloads, 0 loops, 0:0 spills:fills
SHADER-DB: MESA_SHADER_FRAGMENT shader: 1310 inst, 979 tuples, 132 clauses, 40.375000 cycles, 40.375000 arith, 1.500000 texture, 0.375000 vary, 21.000000 ldst, 829 quadwords, 1 threads, 18 preloads, 0 loops, 4:17 spills:fills
`;
  assert.deepEqual(parseBifrostStats(text), { instructions: 1310, cycles: 40.375, arithmeticCycles: 40.375, textureCycles: 1.5, varyingCycles: 0.375, loadStoreCycles: 21, threads: 1, spills: 4, fills: 17 });
  assert.throws(() => parseBifrostStats(text.split('\n')[0]), /no Bifrost fragment-shader statistics line/);
});

const VERTEX = `#version 300 es
in vec3 position;
out vec3 n;
void main() { n = position; gl_Position = vec4( position, 1.0 ); }
`;
const FRAGMENT = `#version 300 es
precision highp float;
precision highp sampler2D;
uniform sampler2D tex;
uniform vec3 dirs[ 3 ];
uniform float k;
in vec3 n;
layout( location = 0 ) out vec4 o;
void main() {
	vec3 s = vec3( 0.0 );
	for ( int i = 0; i < 3; i ++ ) {
		float d = dot( n, dirs[ i ] );
		if ( d <= 0.0 ) continue;
		s += texture( tex, vec2( d ) ).rgb * sqrt( d ) * ( k * 2.0 + 1.0 );
	}
	o = vec4( s, 1.0 );
}
`;

test('ir3FragmentCounts: a 3-light loop, written out, samples three times; uniform-only work goes to the preamble', () => {
  const c = ir3FragmentCounts(prepareGlslForDriver(VERTEX), prepareGlslForDriver(FRAGMENT), 'test program');
  assert.equal(c.samples, 3);
  // per light: dot (3 multiply-adds), compare and branch, sqrt, coordinates, 3 multiplies and 3 multiply-adds;
  // measured 57 instructions, 79 no-op cycles, 8 preamble instructions (k · 2 + 1 and the stores of it), 7 full registers
  assert.ok(c.instructions >= 35 && c.instructions <= 100, `instructions ${c.instructions}`);
  assert.ok(c.preamble >= 3 && c.preamble <= 20, `preamble ${c.preamble}`);
  assert.ok(c.fullRegisters >= 3 && c.fullRegisters <= 14, `registers ${c.fullRegisters}`);
  assert.throws(() => ir3FragmentCounts(VERTEX, '#version 300 es\nvoid main() { undefinedName; }', 'broken program'), /ir3_compiler failed on broken program/);
});

test('bifrostFragmentCounts: the same program on a Mali-G52, three texture messages, two threads', () => {
  const c = bifrostFragmentCounts(prepareGlslForDriver(VERTEX), prepareGlslForDriver(FRAGMENT), 'test program');
  // 3 fetches at 2 texture messages a cycle; measured 64 instructions, 2.0 arithmetic cycles, 2 threads, no spills
  assert.equal(c.textureCycles, 1.5);
  assert.ok(c.instructions >= 35 && c.instructions <= 120, `instructions ${c.instructions}`);
  assert.ok(c.arithmeticCycles >= 1 && c.arithmeticCycles <= 4, `arithmetic cycles ${c.arithmeticCycles}`);
  assert.equal(c.cycles, Math.max(c.arithmeticCycles, c.textureCycles, c.varyingCycles, c.loadStoreCycles));
  assert.equal(c.threads, 2);
  assert.equal(c.spills + c.fills, 0);
  assert.throws(() => bifrostFragmentCounts(VERTEX, '#version 300 es\nvoid main() { undefinedName; }', 'broken program'), /bifrost_compiler failed on broken program/);
});
