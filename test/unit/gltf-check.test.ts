// The Node-side glTF pre-check: valid assets pass (the test fixture, a .gltf and a .glb made
// here); every hostile one is refused with a ParameterError naming the file and the field.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { checkGltfAsset } from '../../src/three/gltf-check.js';
import { ParameterError } from '../../src/core/errors.js';
import { hostileGltf, okGlbOf, triangleGltf } from './gltf-fixtures.js';

const u8 = (b: Buffer) => new Uint8Array(b.buffer, b.byteOffset, b.byteLength);

test('valid assets pass: the fixture .glb, an embedded .gltf, a .glb with a BIN chunk', () => {
  const fixture = readFileSync(new URL('../fixtures/iridescent-pair.glb', import.meta.url));
  assert.equal(checkGltfAsset(u8(fixture), 'iridescent-pair.glb').asset.version, '2.0');
  assert.equal(checkGltfAsset(u8(Buffer.from(JSON.stringify(triangleGltf()))), 't.gltf').accessors.length, 1);
  assert.equal(checkGltfAsset(u8(okGlbOf()), 't.glb').buffers[0].byteLength, 36);
});

test('hostile glTF assets: each refused quickly, naming the option, the file and the field', () => {
  for (const [what, bytes, ext, field] of hostileGltf()) {
    const t0 = performance.now();
    assert.throws(() => checkGltfAsset(u8(bytes), `${what}.${ext}`), (e: unknown) => {
      assert.ok(e instanceof ParameterError, `${what}: ${String(e)}`);
      assert.equal(e.parameter, '--gltf');
      assert.ok(e.message.includes(JSON.stringify(`${what}.${ext}`)), e.message);
      assert.match(e.message, field, what);
      assert.ok(!e.message.includes('\n'));
      return true;
    }, what);
    assert.ok(performance.now() - t0 < 500, what);
  }
});
