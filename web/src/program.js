// The page program: generated from the document model, and read back. The program is the
// document: its second line, `%%SinewEditor: {json}`, holds the model, so an exported .ps
// reopens in the editor; the code between the "your code" markers is kept as written.

import { segments, itemKeys, widthValue } from './model.js';

export const MODEL_COMMENT = '%%SinewEditor: ';
export const CODE_BEGIN = '% ---- your code (kept as written) ----';
export const CODE_END = '% ---- end of your code ----';

export function fmt(v) {
  const r = Math.round(v * 100) / 100;
  return Object.is(r, -0) ? '0' : String(r);
}
const fmtList = (values) => values.map(fmt).join(' ');

// The helpers a keyframed program uses.
const KEYFRAME_PRELUDE = [
  '/sinew-path {  % [x0 y0 c1x c1y c2x c2y x1 y1 ...] sinew-path -   (a moveto, then curvetos)',
  '  dup 0 get 1 index 1 get moveto',
  '  2 6 2 index length 1 sub { 1 index exch 6 getinterval aload pop curveto } for pop',
  '} def',
];

function pathLines(item) {
  const first = item.nodes[0];
  const ops = [`${fmt(first.x)} ${fmt(first.y)} moveto`];
  for (const s of segments(item)) {
    ops.push(s.c1 ? `${fmtList([s.c1.x, s.c1.y, s.c2.x, s.c2.y, s.to.x, s.to.y])} curveto` : `${fmt(s.to.x)} ${fmt(s.to.y)} lineto`);
  }
  if (item.closed) ops.push('closepath');
  return ops;
}

function widthOperand(value) {
  return Array.isArray(value) ? `[${fmtList(value)}]` : fmt(value);
}

// One item: its settings, then its path, then `stroke`, inside gsave/grestore.
function itemLines(doc, item, indent) {
  const keys = doc.keys.length >= 2 ? itemKeys(doc, item) : null;
  const settings = [];
  if (item.stroke) {
    settings.push(`/${item.stroke} setstroke`);
    const width = keys && keys.widths
      ? `[${keys.widths.map(widthOperand).join(' ')}] sinew-time catmullrom`
      : widthOperand(widthValue(item));
    settings.push(`${width} setstrokewidth ${fmt(item.shear)} setstrokeshear`);
  } else {
    settings.push(`null setstroke ${fmt(item.width)} setlinewidth`);
  }
  settings.push(`${item.join} setlinejoin ${fmtList(item.color)} setrgbcolor`);
  const path = keys
    ? [`[${keys.paths.map((p) => `[${fmtList(p)}]`).join(' ')}] sinew-time catmullrom sinew-path${item.closed ? ' closepath' : ''}`]
    : pathLines(item);
  return [
    `${indent}% item ${item.id}${keys ? ' (keyframed)' : ''}`,
    `${indent}gsave`,
    `${indent}  ${settings.join(' ')}`,
    ...path.map((l) => `${indent}  ${l}`),
    `${indent}  stroke`,
    `${indent}grestore`,
  ];
}

function defLines(doc, def) {
  const anchors = def.anchors.map((a) => {
    const region = a.region.map(([x, y], i) => `${fmt(x)} ${fmt(y)} ${i ? 'lineto' : 'moveto'}`).join(' ');
    return `    << /Region { ${region} closepath } /Origin [${fmtList(a.origin)}] >>`;
  });
  const picture = def.picture.flatMap((item) => itemLines({ ...doc, keys: [] }, item, '    '));
  return [
    `% stroke /${def.name}, defined in the editor`,
    `/${def.name} <<`,
    '  /Picture {',
    ...picture,
    '  }',
    `  /Backbone [${fmtList(def.backbone)}] /Thickness ${fmt(def.thickness)} /SubStrokes /${def.substrokes}`,
    ...(anchors.length ? ['  /Anchors [', ...anchors, '  ]'] : []),
    '>> defstroke',
  ];
}

// The stroke libraries the program runs: one `(FILE) run` per file that a used stroke (on the
// page or in a defined stroke's picture) comes from, as /api/strokes names it; a bare file
// name is one of sinew's own, under strokes/.
function libraryLines(doc) {
  const own = new Set(doc.defs.map((d) => d.name));
  const files = new Set();
  const visit = (item) => { if (item.stroke && !own.has(item.stroke) && item.strokeFile) files.add(item.strokeFile); };
  doc.items.forEach(visit);
  doc.defs.forEach((d) => d.picture.forEach(visit));
  const string = (path) => path.replace(/[\\()]/g, (c) => `\\${c}`);
  return [...files].sort().map((f) => `(${string(f.includes('/') ? f : `strokes/${f}`)}) run`);
}

export function modelJson(doc) {
  return JSON.stringify(doc);
}

// The whole program for `doc` at its current time (`time` overrides it, e.g. for playback).
export function generateProgram(doc, { time = doc.time } = {}) {
  const keyed = doc.keys.length >= 2;
  const lines = [
    '%!PS',
    MODEL_COMMENT + modelJson(doc),
    '% Drawn in the sinew editor (sinew serve). Keep your own code between the markers below.',
    `<< /PageSize [${fmt(doc.page.width)} ${fmt(doc.page.height)}] >> setpagedevice`,
    ...libraryLines(doc),
    ...(keyed ? [...KEYFRAME_PRELUDE, `/sinew-time ${fmt(time)} def  % keyframe time: 0 .. ${doc.keys.length - 1}`] : []),
    ...doc.defs.flatMap((d) => defLines(doc, d)),
    ...doc.items.flatMap((item) => itemLines(doc, item, '')),
    CODE_BEGIN,
    ...(doc.code ? doc.code.replace(/\n$/, '').split('\n') : []),
    CODE_END,
    'showpage',
    '',
  ];
  return lines.join('\n');
}

// Reads a program back: the model from its %%SinewEditor comment (null when it has none),
// updated from the item blocks of the text where they parse, and the user's code.
export function parseProgram(text) {
  const lines = text.split('\n');
  const modelLine = lines.find((l) => l.startsWith(MODEL_COMMENT));
  let doc = null;
  if (modelLine) {
    try { doc = JSON.parse(modelLine.slice(MODEL_COMMENT.length)); } catch { doc = null; }
  }
  if (!doc || !Array.isArray(doc.items)) return { doc: null };
  const begin = lines.indexOf(CODE_BEGIN), end = lines.indexOf(CODE_END);
  if (begin >= 0 && end > begin) doc.code = lines.slice(begin + 1, end).join('\n');
  for (const [id, block] of itemBlocks(lines, begin >= 0 ? begin : lines.length)) {
    const item = doc.items.find((i) => i.id === id);
    if (item) applyBlock(item, block, doc.keys.length >= 2);
  }
  return { doc };
}

function* itemBlocks(lines, stop) {
  for (let i = 0; i < stop; i++) {
    const m = /^% item (\S+)/.exec(lines[i]);
    if (!m) continue;
    let j = i + 1;
    while (j < stop && lines[j].trim() !== 'grestore') j++;
    yield [m[1], lines.slice(i + 1, j).join(' ')];
    i = j;
  }
}

// Tokens of the generated forms: numbers, /names, names, and [ ] as tokens.
function tokenize(code) {
  return code.replace(/%[^\n]*/g, ' ').replace(/([[\]])/g, ' $1 ').trim().split(/\s+/).filter(Boolean);
}

// Updates `item` from the text of its block; anything it does not understand leaves the item
// as it was (the block is still what is rendered).
function applyBlock(item, block, keyed) {
  const stack = [];
  const nodes = [];
  let closed = false, path = !keyed;
  const num = () => Number(stack.pop());
  const point = () => { const y = num(); return { x: num(), y }; };
  for (const token of tokenize(block)) {
    switch (token) {
      case ']': { const start = stack.lastIndexOf('['); const arr = stack.splice(start).slice(1).map(Number); stack.push(arr); break; }
      case 'setstroke': { const v = stack.pop(); item.stroke = v === 'null' ? null : String(v).replace(/^\//, ''); break; }
      case 'setstrokewidth': {
        const v = stack.pop();
        if (Array.isArray(v)) {
          const w = Math.max(...v.map(Math.abs)) || 1;
          item.width = w; item.profile = v.map((x) => x / w);
        } else if (!Number.isNaN(Number(v))) { item.width = Number(v); item.profile = null; }
        break;
      }
      case 'setlinewidth': item.width = num(); break;
      case 'setstrokeshear': item.shear = num(); break;
      case 'setlinejoin': item.join = num(); break;
      case 'setrgbcolor': { const b = num(), g = num(); item.color = [num(), g, b]; break; }
      case 'moveto': nodes.length = 0; nodes.push({ ...point(), in: null, out: null }); break;
      case 'lineto': nodes.push({ ...point(), in: null, out: null }); break;
      case 'curveto': {
        const p = point(), c2 = point(), c1 = point();
        if (nodes.length) nodes[nodes.length - 1].out = c1;
        nodes.push({ ...p, in: c2, out: null });
        break;
      }
      case 'closepath': closed = true; break;
      default: stack.push(token);
    }
  }
  if (!path || nodes.length < 2 || nodes.some((n) => !Number.isFinite(n.x) || !Number.isFinite(n.y))) return;
  if (closed && nodes.length > 2) {
    // The closing segment, back at the first node, carries the first node's incoming handle.
    const last = nodes[nodes.length - 1], first = nodes[0];
    if (Math.abs(last.x - first.x) < 1e-9 && Math.abs(last.y - first.y) < 1e-9) {
      first.in = last.in; nodes.pop();
    }
  }
  item.nodes = nodes;
  item.closed = closed;
}
