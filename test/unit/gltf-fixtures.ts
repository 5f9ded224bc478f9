// Small glTF assets for the pre-check's tests: a valid triangle with an iridescent material and
// an embedded PNG texture, and hostile variants of it, built in memory.
import { makePng } from './png-fixtures.js';
import { ihdr, SIGNATURE, chunk } from './png-fixtures.js';

/** A valid .gltf document: one triangle, positions in an embedded buffer, an embedded 2×2 PNG. */
export function triangleGltf(): Record<string, any> {
  const pos = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  const png = makePng(2, 2, 8, 0, [0, 64, 128, 255]);
  return {
    asset: { version: '2.0' },
    scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, material: 0 }] }],
    buffers: [{ byteLength: 36, uri: `data:application/octet-stream;base64,${Buffer.from(pos.buffer).toString('base64')}` }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 36 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    images: [{ uri: `data:image/png;base64,${png.toString('base64')}` }],
    textures: [{ source: 0 }],
    materials: [{ name: 'film', extensions: { KHR_materials_iridescence: { iridescenceFactor: 1, iridescenceIor: 1.33, iridescenceThicknessMinimum: 100, iridescenceThicknessMaximum: 400, iridescenceThicknessTexture: { index: 0 } } } }],
    extensionsUsed: ['KHR_materials_iridescence'],
  };
}

/** A .glb of a document and an optional BIN chunk. */
export function glb(json: Record<string, any>, bin?: Uint8Array): Buffer {
  const pad = (b: Buffer, fill: number) => Buffer.concat([b, Buffer.alloc((4 - (b.length % 4)) % 4, fill)]);
  const j = pad(Buffer.from(JSON.stringify(json)), 0x20);
  const parts = [j];
  const head = (len: number, type: number) => { const h = Buffer.alloc(8); h.writeUInt32LE(len, 0); h.writeUInt32LE(type, 4); return h; };
  const chunks = [head(j.length, 0x4e4f534a), j];
  if (bin) { const b = pad(Buffer.from(bin), 0); chunks.push(head(b.length, 0x004e4942), b); parts.push(b); }
  const body = Buffer.concat(chunks);
  const h = Buffer.alloc(12); h.write('glTF', 0, 'latin1'); h.writeUInt32LE(2, 4); h.writeUInt32LE(12 + body.length, 8);
  return Buffer.concat([h, body]);
}

const edit = (f: (g: Record<string, any>) => void): Buffer => { const g = triangleGltf(); f(g); return Buffer.from(JSON.stringify(g)); };
const hugePng = Buffer.concat([SIGNATURE, ihdr(100000, 100000, 8, 6), chunk('IEND', new Uint8Array(0))]);

/** [what, bytes, file extension, expected field pattern]. */
export function hostileGltf(): [string, Buffer, 'gltf' | 'glb', RegExp][] {
  const binDoc = triangleGltf(); delete binDoc.buffers[0].uri;
  const okGlb = glb(binDoc, new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer));
  return [
    ['not glTF', Buffer.from('solid cube\nfacet normal 0 0 1\n'), 'gltf', /file is not a glTF asset/],
    ['JSON but not glTF', Buffer.from('{"hello": 1}'), 'gltf', /asset\.version must be "2\.x"/],
    ['truncated .glb', okGlb.subarray(0, okGlb.length - 20), 'glb', /header length says \d+ bytes, the file has/],
    ['.glb header only', okGlb.subarray(0, 14), 'glb', /header is truncated/],
    ['absurd accessor count', edit((g) => { g.accessors[0].count = 4e9; }), 'gltf', /accessors\[0\]\.count is 4000000000, at most 16777216/],
    ['accessor past its view', edit((g) => { g.accessors[0].count = 1000; }), 'gltf', /accessors\[0\] needs 12000 bytes of bufferViews\[0\]/],
    ['missing buffer', (() => { const g = triangleGltf(); delete g.buffers[0].uri; return glb(g); })(), 'glb', /buffers\[0\] has no uri and no \.glb BIN chunk/],
    ['dangling buffer index', edit((g) => { g.bufferViews[0].buffer = 3; }), 'gltf', /bufferViews\[0\]\.buffer must be an index into buffers/],
    ['iridescence IOR out of range', edit((g) => { g.materials[0].extensions.KHR_materials_iridescence.iridescenceIor = 50; }), 'gltf', /KHR_materials_iridescence\.iridescenceIor must be a number in \[1, 5\]/],
    ['negative thickness', edit((g) => { g.materials[0].extensions.KHR_materials_iridescence.iridescenceThicknessMaximum = -5; }), 'gltf', /iridescenceThicknessMaximum must be a number in \[0, 100000\] nm/],
    ['infinite number', Buffer.from(JSON.stringify(triangleGltf()).replace('"iridescenceFactor":1', '"iridescenceFactor":1e999')), 'gltf', /iridescenceFactor must be a finite number/],
    ['huge texture', edit((g) => { g.images[0].uri = `data:image/png;base64,${hugePng.toString('base64')}`; }), 'gltf', /images\[0\] is a 100000 × 100000 PNG/],
    ['texture not an image', edit((g) => { g.images[0].uri = 'data:image/png;base64,AAAA'; }), 'gltf', /images\[0\] is neither a PNG nor a JPEG/],
    ['buffer outside the folder', edit((g) => { g.buffers[0].uri = '../../etc/passwd'; }), 'gltf', /buffers\[0\]\.uri "\.\.\/\.\.\/etc\/passwd" refers to another file/],
    ['buffer in the same folder', edit((g) => { g.buffers[0].uri = 'triangle.bin'; }), 'gltf', /buffers\[0\]\.uri "triangle\.bin" refers to another file/],
    ['absolute file URI', edit((g) => { g.images[0].uri = 'file:///etc/hostname'; }), 'gltf', /images\[0\]\.uri "file:\/\/\/etc\/hostname" refers to another file or the network/],
    ['network image', edit((g) => { g.images[0].uri = 'https://example.com/t.png'; }), 'gltf', /images\[0\]\.uri "https:\/\/example\.com\/t\.png" refers to another file or the network/],
    ['required extension unsupported', edit((g) => { g.extensionsRequired = ['KHR_draco_mesh_compression']; }), 'gltf', /extensionsRequired lists "KHR_draco_mesh_compression"/],
  ];
}
export { okGlbOf };
function okGlbOf(): Buffer {
  const binDoc = triangleGltf(); delete binDoc.buffers[0].uri;
  return glb(binDoc, new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer));
}
