import { test } from 'node:test';
import assert from 'node:assert/strict';
import { newDocument, newItem, nodesFromPolyline, nodesFromCurves, snapshotPose, defineStroke, itemAtTime, anchorFromLasso } from '../../src/model.js';
import { generateProgram, parseProgram, CODE_BEGIN, CODE_END } from '../../src/program.js';

function drawing() {
  const doc = newDocument();
  newItem(doc, nodesFromPolyline([{ x: 100, y: 100 }, { x: 200, y: 150 }, { x: 300, y: 100 }]),
    { stroke: 'tapered', strokeFile: 'basic.ps', width: 24 });
  newItem(doc, nodesFromCurves([[{ x: 50, y: 300 }, { x: 100, y: 380 }, { x: 200, y: 380 }, { x: 250.004, y: 300 }]]));
  return doc;
}

test('the program sets the page, runs the stroke libraries and strokes each item', () => {
  const text = generateProgram(drawing());
  assert.match(text, /^%!PS\n%%SinewEditor: \{/);
  assert.match(text, /<< \/PageSize \[600 400\] >> setpagedevice/);
  assert.match(text, /\(strokes\/basic\.ps\) run/);
  assert.match(text, /\/tapered setstroke 24 setstrokewidth 0 setstrokeshear 1 setlinejoin 0 0 0 setrgbcolor/);
  assert.match(text, /100 100 moveto\n  200 150 lineto\n  300 100 lineto\n  stroke/);
  assert.match(text, /null setstroke 12 setlinewidth/);
  assert.match(text, /50 300 moveto\n  100 380 200 380 250 300 curveto/);
  assert.match(text, /showpage\n$/);
});

test('strokes from a folder given by the server are run by the path it gives', () => {
  const doc = drawing();
  doc.items[1].stroke = 'arrow';
  doc.items[1].strokeFile = '/home/me/strokes/arrow.ps';
  const text = generateProgram(doc);
  assert.match(text, /\n\(strokes\/basic\.ps\) run\n/);
  assert.match(text, /\n\(\/home\/me\/strokes\/arrow\.ps\) run\n/);
});

test('%%SinewEditor reads back the model the program was generated from (kept to hundredths)', () => {
  const doc = drawing();
  doc.code = '0 0 moveto 10 10 lineto stroke\n% mine';
  const { doc: back } = parseProgram(generateProgram(doc));
  assert.equal(back.code, doc.code);
  assert.deepEqual(back, doc);
});

test('editing an item block in the text updates the model; the user code is kept', () => {
  const text = generateProgram(drawing())
    .replace('200 150 lineto', '210 160 lineto')
    .replace('24 setstrokewidth', '[0 30 0] setstrokewidth')
    .replace(`${CODE_BEGIN}\n${CODE_END}`, `${CODE_BEGIN}\n/x 1 def\n${CODE_END}`);
  const { doc } = parseProgram(text);
  assert.deepEqual([doc.items[0].nodes[1].x, doc.items[0].nodes[1].y], [210, 160]);
  assert.equal(doc.items[0].width, 30);
  assert.deepEqual(doc.items[0].profile, [0, 1, 0]);
  assert.equal(doc.code, '/x 1 def');
});

test('a program without the comment has no model', () => {
  assert.equal(parseProgram('%!PS\n0 0 moveto showpage').doc, null);
  assert.equal(parseProgram('%%SinewEditor: {broken').doc, null);
});

test('two keyframes give a catmullrom program; the in-between is the keys blended', () => {
  const doc = drawing();
  doc.keys.push(snapshotPose(doc));
  doc.items[0].nodes[1].y = 250;
  doc.items[0].width = 40;
  doc.keys.push(snapshotPose(doc));
  doc.time = 0.5;
  const text = generateProgram(doc);
  assert.match(text, /\/sinew-time 0\.5 def/);
  assert.match(text, /\[24 40\] sinew-time catmullrom setstrokewidth/);
  assert.match(text, /\[\[100 100 100 100 200 150 200 150 .*\]\] sinew-time catmullrom sinew-path/);
  const middle = itemAtTime(doc, doc.items[0], 0.5);
  assert.equal(middle.nodes[1].y, 200);
  assert.equal(middle.width, 32);
  assert.doesNotMatch(generateProgram(doc, { time: 1 }), /sinew-time 0\.5/);
});

test('a stroke defined from items has their picture, the backbone, thickness and anchors', () => {
  const doc = drawing();
  const backbone = [50, 300, 250, 300];
  const anchor = anchorFromLasso([{ x: 230, y: 280 }, { x: 260, y: 280 }, { x: 260, y: 320 }], backbone);
  assert.deepEqual(anchor.origin, [250, 300]);
  defineStroke(doc, { name: 'mine', itemIds: ['p2'], backbone, thickness: 80, anchors: [anchor], substrokes: 'Flattened' });
  assert.deepEqual(doc.items.map((i) => i.id), ['p1']);
  const text = generateProgram(doc);
  assert.match(text, /\/mine <<\n  \/Picture \{\n    % item p2\n    gsave/);
  assert.match(text, /\/Backbone \[50 300 250 300\] \/Thickness 80 \/SubStrokes \/Flattened/);
  assert.match(text, /<< \/Region \{ 230 280 moveto 260 280 lineto 260 320 lineto closepath \} \/Origin \[250 300\] >>/);
  assert.match(text, />> defstroke/);
});
