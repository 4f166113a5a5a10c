// The editor's document model: the page, the drawn items (paths with their stroke settings),
// the strokes defined in the editor, the keyframes and the user's own code. Everything here is
// plain JSON, so that it goes into the program's %%SinewEditor comment and local storage as is.

import { catmullrom, sameShape } from './catmullrom.js';

export const DEFAULT_PAGE = { width: 600, height: 400 };

export function newDocument() {
  return { version: 1, page: { ...DEFAULT_PAGE }, items: [], defs: [], keys: [], time: 0, code: '', nextId: 1 };
}

export function newItem(doc, nodes, settings = {}) {
  const item = {
    id: `p${doc.nextId++}`, nodes, closed: false, stroke: null, strokeFile: null,
    width: 12, profile: null, shear: 0, join: 1, color: [0, 0, 0], ...settings,
  };
  doc.items.push(item);
  return item;
}

// Coordinates are kept to hundredths, the program's precision, so that the model read back
// from a program is the model it was written from.
export const round = (v) => Math.round(v * 100) / 100;
const roundPoint = (p) => (p ? { x: round(p.x), y: round(p.y) } : null);
export function roundNode(n) {
  return Object.assign(n, { x: round(n.x), y: round(n.y), in: roundPoint(n.in), out: roundPoint(n.out) });
}

// Nodes from fitted curves [p0, c1, c2, p3]...: an anchor per join, the control points as the
// outgoing and incoming handles of the anchors either side.
export function nodesFromCurves(curves) {
  if (curves.length === 0) return [];
  const nodes = [{ x: curves[0][0].x, y: curves[0][0].y, in: null, out: null }];
  for (const [, c1, c2, p3] of curves) {
    nodes[nodes.length - 1].out = { x: c1.x, y: c1.y };
    nodes.push({ x: p3.x, y: p3.y, in: { x: c2.x, y: c2.y }, out: null });
  }
  return nodes.map(roundNode);
}

export function nodesFromPolyline(points) {
  return points.map((p) => roundNode({ x: p.x, y: p.y, in: null, out: null }));
}

// The segments of an item's path: each {from, to, c1, c2} with c1/c2 null for a straight line.
export function segments(item) {
  const { nodes } = item;
  const result = [];
  const count = item.closed ? nodes.length : nodes.length - 1;
  for (let i = 0; i < count; i++) {
    const a = nodes[i], b = nodes[(i + 1) % nodes.length];
    const curved = a.out || b.in;
    result.push({ from: a, to: b, c1: curved ? a.out || a : null, c2: curved ? b.in || b : null });
  }
  return result;
}

// The path as the numbers of one moveto and a curveto per segment (lines as curves with their
// control points at the ends): the shape that keyframes interpolate.
export function flatPath(item) {
  const out = [item.nodes[0].x, item.nodes[0].y];
  for (const s of segments(item)) {
    const c1 = s.c1 || s.from, c2 = s.c2 || s.to;
    out.push(c1.x, c1.y, c2.x, c2.y, s.to.x, s.to.y);
  }
  return out;
}

export function nodesFromFlatPath(flat) {
  const nodes = [{ x: flat[0], y: flat[1], in: null, out: null }];
  for (let i = 2; i + 5 < flat.length; i += 6) {
    nodes[nodes.length - 1].out = { x: flat[i], y: flat[i + 1] };
    nodes.push({ x: flat[i + 4], y: flat[i + 5], in: { x: flat[i + 2], y: flat[i + 3] }, out: null });
  }
  return nodes;
}

// The width operand of setstrokewidth: a number, or the profile (factors of the width).
export function widthValue(item) {
  return item.profile ? item.profile.map((f) => f * item.width) : item.width;
}

// Keyframes: each key is a pose, {itemId: {nodes, width, profile}}, at times 0, 1, ... n-1.
export function snapshotPose(doc) {
  const pose = {};
  for (const item of doc.items) {
    pose[item.id] = structuredClone({ nodes: item.nodes, closed: item.closed, width: item.width, profile: item.profile });
  }
  return pose;
}

export function applyPose(doc, pose) {
  for (const item of doc.items) {
    const p = pose[item.id];
    if (p) Object.assign(item, structuredClone(p));
  }
}

// The keys of one item ({paths, widths}) when every key holds it in the same shape, else null.
export function itemKeys(doc, item) {
  if (doc.keys.length < 2) return null;
  const poses = doc.keys.map((k) => k[item.id]);
  if (poses.some((p) => !p || p.closed !== item.closed)) return null;
  const paths = poses.map((p) => flatPath({ ...item, nodes: p.nodes, closed: p.closed }));
  const widths = poses.map((p) => widthValue({ width: p.width, profile: p.profile }));
  if (!paths.every((p) => sameShape(p, paths[0]))) return null;
  return { paths, widths: widths.every((w) => sameShape(w, widths[0])) ? widths : null };
}

// The item as it stands at time t (the in-between, computed as sinew's catmullrom does).
export function itemAtTime(doc, item, t) {
  const keys = itemKeys(doc, item);
  if (!keys) return item;
  const nodes = nodesFromFlatPath(catmullrom(keys.paths, t));
  const width = keys.widths ? catmullrom(keys.widths, t) : widthValue(item);
  return { ...item, nodes, width: Array.isArray(width) ? 1 : width, profile: Array.isArray(width) ? width : null };
}

// Defines a stroke from the chosen items: they leave the page and become its picture.
export function defineStroke(doc, { name, itemIds, backbone, thickness, anchors = [], substrokes = 'Deferred' }) {
  const picture = doc.items.filter((i) => itemIds.includes(i.id));
  doc.items = doc.items.filter((i) => !itemIds.includes(i.id));
  const def = { name, picture: structuredClone(picture), backbone, thickness, anchors, substrokes };
  doc.defs = doc.defs.filter((d) => d.name !== name);
  doc.defs.push(def);
  return def;
}

// The anchor whose region is the polygon `points`: its origin is the backbone end nearer to
// the region's centre (the end that the anchored part belongs to, as an arrow's head to its tip).
export function anchorFromLasso(points, backbone) {
  const cx = points.reduce((s, p) => s + p.x, 0) / points.length;
  const cy = points.reduce((s, p) => s + p.y, 0) / points.length;
  const [x0, y0, x1, y1] = backbone;
  const nearStart = Math.hypot(cx - x0, cy - y0) <= Math.hypot(cx - x1, cy - y1);
  return { region: points.map((p) => [p.x, p.y]), origin: nearStart ? [x0, y0] : [x1, y1] };
}
