// `render` options of the opal and the living bubble, validated before any browser starts.
import test from 'node:test';
import assert from 'node:assert/strict';
import { renderRequest } from '../../src/apps/cli/render.js';
import { ParameterError } from '../../src/core/index.js';

const base = { out: 'x.png' };
const fails = (o: Record<string, string>, flag: string, what: RegExp) => assert.throws(() => renderRequest({ ...base, ...o }), (e: unknown) => e instanceof ParameterError && e.parameter === flag && what.test(e.message));

test('render --scene opal: its options reach the page parameters, others are refused', () => {
  const r = renderRequest({ ...base, scene: 'opal', sphereDiameterNm: '300', nSphere: '1.45', nMatrix: '1.33', planes: '12', domainTiltDeg: '30', opalBackground: 'white' });
  assert.deepEqual(r.params, { sphereDiameterNm: 300, nSphere: 1.45, nMatrix: 1.33, planes: 12, domainTiltDeg: 30, opalBackground: 'white' });
  fails({ scene: 'opal', planes: '40' }, '--planes', /integer in \[1, 32\]/);
  fails({ scene: 'opal', sphereDiameterNm: '10' }, '--sphere-diameter-nm', /\[50, 2000\] nm/);
  fails({ scene: 'opal', opalBackground: 'grey' }, '--opal-background', /black, white/);
  fails({ scene: 'opal', waves: '4' }, '--waves', /--planes/);
  fails({ scene: 'soap-bubble', planes: '4' }, '--planes', /applies to the opal scene/);
});

test('render --time-s: the living film of the bubbles only, 0 … 3600 s, not with a thickness map', () => {
  assert.equal(renderRequest({ ...base, scene: "soap-bubble", timeS: "120" }).params!.livingTimeS, 120);
  assert.equal(renderRequest({ ...base, scene: "star-bubble", timeS: "0" }).params!.livingTimeS, 0);
  fails({ scene: 'cd', timeS: '10' }, '--time-s', /soap-bubble and star-bubble, not to cd/);
  fails({ scene: 'soap-bubble', timeS: '-1' }, '--time-s', /\[0, 3600\] s/);
  fails({ scene: 'soap-bubble', timeS: '10', thicknessMap: 'rings' }, '--time-s', /drop --thickness-map/);
});
