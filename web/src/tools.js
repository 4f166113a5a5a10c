// The canvas tools over the preview: select and edit anchors and control points, freehand
// drawing fitted to cubic curves, polylines by clicks, and the definition box of a new stroke
// (items picked, backbone by two clicks, thickness by a drag, anchor regions circled).

import { fitCurves, distanceToCurve, distanceToSegment, dist } from './geometry.js';
import { newItem, nodesFromCurves, nodesFromPolyline, nodesFromFlatPath, segments, itemAtTime, itemKeys, roundNode } from './model.js';

const HIT = 7;                 // CSS pixels
const FIT_TOLERANCE = 1.5;     // points: how close the fitted curves stay to the hand's path

let gesture = null;            // the pointer gesture under way
let polyline = null;           // the points of the polyline being clicked, or null

export function installTools(app) {
  const overlay = document.getElementById('overlay');
  overlay.addEventListener('pointerdown', (e) => { overlay.setPointerCapture(e.pointerId); pointerDown(app, e); });
  overlay.addEventListener('pointermove', (e) => pointerMove(app, e));
  overlay.addEventListener('pointerup', (e) => pointerUp(app, e));
  overlay.addEventListener('dblclick', () => finishPolyline(app));
  document.querySelectorAll('#tools button').forEach((b) => b.addEventListener('click', () => setTool(app, b.dataset.tool)));
  window.addEventListener('keydown', (e) => {
    if (e.target.closest && e.target.closest('.cm-editor, input, select')) return;
    if (e.key === 'Enter') finishPolyline(app);
    else if (e.key === 'Escape') { polyline = null; drawOverlay(app); }
    else if ((e.key === 'Delete' || e.key === 'Backspace') && app.selection) app.deleteSelected();
    else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') { e.preventDefault(); if (e.shiftKey) app.redo(); else app.undo(); }
    else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y') { e.preventDefault(); app.redo(); }
    else if (!e.ctrlKey && !e.metaKey) {
      const tool = { v: 'select', p: 'freehand', l: 'polyline' }[e.key.toLowerCase()];
      if (tool) setTool(app, tool);
    }
  });
  app.deleteSelected = () => {
    app.doc.items = app.doc.items.filter((i) => i.id !== app.selection);
    app.selection = null;
    app.update({ commit: true });
  };
  setTool(app, 'select');
}

export function setTool(app, tool) {
  app.tool = tool;
  polyline = null;
  document.querySelectorAll('#tools button').forEach((b) => b.classList.toggle('active', b.dataset.tool === tool));
  document.getElementById('define-panel').hidden = tool !== 'define';
  if (app.onToolChange) app.onToolChange();
  drawOverlay(app);
}

// The handle or anchor of the selected item under `p`, then any path under it.
function hitTest(app, p) {
  const tolerance = HIT / app.scale;
  const selected = app.selected();
  if (selected) {
    for (const [index, node] of selected.nodes.entries()) {
      for (const which of ['in', 'out']) {
        if (node[which] && dist(node[which], p) <= tolerance) return { item: selected, index, which };
      }
    }
  }
  for (const item of [...app.doc.items].reverse()) {
    const index = item.nodes.findIndex((n) => dist(n, p) <= tolerance);
    if (index >= 0 && item === selected) return { item, index, which: 'anchor' };
  }
  for (const item of [...app.doc.items].reverse()) {
    if (distanceToItem(item, p) <= Math.max(tolerance, (item.width || 0) / 2)) return { item, which: 'path' };
  }
  return null;
}

function distanceToItem(item, p) {
  let best = Infinity;
  for (const s of segments(item)) {
    best = Math.min(best, s.c1 ? distanceToCurve([s.from, s.c1, s.c2, s.to], p) : distanceToSegment(p, s.from, s.to));
  }
  return best;
}

function editable(app) {
  return app.doc.keys.length < 2 || app.keyIndex() >= 0;
}

function pointerDown(app, e) {
  const p = app.toPage(e);
  if (app.tool === 'freehand') {
    if (!editable(app)) return app.setStatus('scrub to a keyframe to draw', true);
    gesture = { kind: 'freehand', points: [p] };
  } else if (app.tool === 'polyline') {
    if (!editable(app)) return app.setStatus('scrub to a keyframe to draw', true);
    if (!polyline) polyline = [p];
    else if (polyline.length > 2 && dist(polyline[0], p) <= HIT / app.scale) finishPolyline(app, true);
    else polyline.push(p);
  } else if (app.tool === 'define') {
    defineDown(app, p);
  } else {
    const hit = editable(app) ? hitTest(app, p) : null;
    app.selection = hit ? hit.item.id : null;
    gesture = hit && hit.which !== 'path' ? { kind: 'drag', ...hit, moved: false }
      : hit ? { kind: 'move', item: hit.item, last: p, moved: false } : null;
    app.refresh();  // a selection changes the controls, not the program
  }
  drawOverlay(app);
}

function pointerMove(app, e) {
  const p = app.toPage(e);
  app.pointer = p;
  if (!gesture) { if (polyline) drawOverlay(app); return; }
  if (gesture.kind === 'freehand' || gesture.kind === 'lasso') {
    gesture.points.push(p);
    drawOverlay(app);
  } else if (gesture.kind === 'thickness') {
    app.define.thickness = 2 * distanceToLine(p, app.define.backbone);
    drawOverlay(app);
  } else if (gesture.kind === 'drag') {
    dragNode(gesture, p);
    gesture.moved = true;
    app.update();
  } else if (gesture.kind === 'move') {
    const dx = p.x - gesture.last.x, dy = p.y - gesture.last.y;
    for (const n of gesture.item.nodes) {
      for (const q of [n, n.in, n.out]) if (q) { q.x += dx; q.y += dy; }
      roundNode(n);
    }
    gesture.last = p;
    gesture.moved = true;
    app.update();
  }
}

// Dragging an anchor carries its handles with it; a handle moves alone.
function dragNode({ item, index, which }, p) {
  const node = item.nodes[index];
  if (which !== 'anchor') { node[which].x = p.x; node[which].y = p.y; return; }
  const dx = p.x - node.x, dy = p.y - node.y;
  for (const q of [node, node.in, node.out]) if (q) { q.x += dx; q.y += dy; }
  roundNode(node);
}

function pointerUp(app) {
  const g = gesture;
  gesture = null;
  if (!g) return;
  if (g.kind === 'freehand') {
    const curves = fitCurves(g.points, FIT_TOLERANCE);
    if (curves.length) {
      const item = newItem(app.doc, nodesFromCurves(curves), structuredClone(app.settings));
      app.selection = item.id;
      app.update({ commit: true });
    }
  } else if (g.kind === 'lasso') {
    if (g.points.length > 2 && app.define.backbone) app.addAnchor(g.points);
  } else if ((g.kind === 'drag' || g.kind === 'move') && g.moved) {
    app.update({ commit: true });
  }
  drawOverlay(app);
}

function finishPolyline(app, closed = false) {
  if (!polyline) return;
  const points = polyline;
  polyline = null;
  if (points.length >= 2) {
    const item = newItem(app.doc, nodesFromPolyline(points), { ...structuredClone(app.settings), closed });
    app.selection = item.id;
    app.update({ commit: true });
  }
  drawOverlay(app);
}

function distanceToLine(p, [x0, y0, x1, y1]) {
  const len = Math.hypot(x1 - x0, y1 - y0) || 1;
  return Math.abs((x1 - x0) * (y0 - p.y) - (x0 - p.x) * (y1 - y0)) / len;
}

// The definition box: pick items, two clicks for the backbone, a drag for the thickness,
// a circle (lasso) round each anchored region.
function defineDown(app, p) {
  const d = app.define;
  if (d.step === 'pick') {
    const hit = hitTest(app, p);
    if (hit) d.picked = d.picked.includes(hit.item.id) ? d.picked.filter((id) => id !== hit.item.id) : [...d.picked, hit.item.id];
  } else if (d.step === 'backbone') {
    if (!d.backboneStart || d.backbone) { d.backboneStart = p; d.backbone = null; } else {
      d.backbone = [d.backboneStart.x, d.backboneStart.y, p.x, p.y];
      d.backboneStart = null;
      app.setDefineStep('thickness');
    }
  } else if (d.step === 'thickness' && d.backbone) {
    gesture = { kind: 'thickness' };
    d.thickness = 2 * distanceToLine(p, d.backbone);
  } else if (d.step === 'anchor') {
    gesture = { kind: 'lasso', points: [p] };
  }
  if (app.onDefineChange) app.onDefineChange();
}

// The overlay: every path's skeleton (the in-between when scrubbing between keyframes), the
// selected path's anchors and handles, and whatever gesture or definition box is under way.
export function drawOverlay(app) {
  const canvas = document.getElementById('overlay');
  const ctx = canvas.getContext('2d');
  const s = app.scale, h = app.doc.page.height;
  const X = (q) => q.x * s, Y = (q) => (h - q.y) * s;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const keyed = app.doc.keys.length >= 2;
  if (keyed) drawOnionSkin(app, ctx, X, Y);
  for (const stored of app.doc.items) {
    const item = keyed ? itemAtTime(app.doc, stored, app.doc.time) : stored;
    const picked = app.tool === 'define' && app.define.picked.includes(item.id);
    ctx.strokeStyle = item.id === app.selection ? '#0a6cff' : picked ? '#e07800' : 'rgba(0,110,255,0.45)';
    ctx.lineWidth = picked ? 3 : 1;
    tracePath(ctx, item, X, Y);
    ctx.stroke();
    if (item.id === app.selection && app.tool === 'select' && editable(app)) drawHandles(ctx, item, X, Y);
  }
  if (gesture && (gesture.kind === 'freehand' || gesture.kind === 'lasso')) {
    ctx.strokeStyle = gesture.kind === 'lasso' ? '#c0392b' : '#333';
    ctx.setLineDash(gesture.kind === 'lasso' ? [4, 3] : []);
    ctx.beginPath();
    gesture.points.forEach((q, i) => (i ? ctx.lineTo(X(q), Y(q)) : ctx.moveTo(X(q), Y(q))));
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (polyline) {
    ctx.strokeStyle = '#333';
    ctx.beginPath();
    polyline.forEach((q, i) => (i ? ctx.lineTo(X(q), Y(q)) : ctx.moveTo(X(q), Y(q))));
    if (app.pointer) ctx.lineTo(X(app.pointer), Y(app.pointer));
    ctx.stroke();
  }
  if (app.tool === 'define') drawDefinitionBox(ctx, app.define, X, Y);
}

function tracePath(ctx, item, X, Y) {
  ctx.beginPath();
  ctx.moveTo(X(item.nodes[0]), Y(item.nodes[0]));
  for (const seg of segments(item)) {
    if (seg.c1) ctx.bezierCurveTo(X(seg.c1), Y(seg.c1), X(seg.c2), Y(seg.c2), X(seg.to), Y(seg.to));
    else ctx.lineTo(X(seg.to), Y(seg.to));
  }
  if (item.closed) ctx.closePath();
}

// The keyed skeletons at every key, faint and dashed (onion skin), to scrub between.
function drawOnionSkin(app, ctx, X, Y) {
  ctx.strokeStyle = 'rgba(224,120,0,0.5)';
  ctx.lineWidth = 1;
  ctx.setLineDash([5, 4]);
  for (const item of app.doc.items) {
    const keys = itemKeys(app.doc, item);
    if (keys) keys.paths.forEach((flat) => { tracePath(ctx, { ...item, nodes: nodesFromFlatPath(flat) }, X, Y); ctx.stroke(); });
  }
  ctx.setLineDash([]);
}

function drawHandles(ctx, item, X, Y) {
  for (const n of item.nodes) {
    for (const hnd of [n.in, n.out]) {
      if (!hnd) continue;
      ctx.strokeStyle = '#0a6cff';
      ctx.beginPath(); ctx.moveTo(X(n), Y(n)); ctx.lineTo(X(hnd), Y(hnd)); ctx.stroke();
      ctx.beginPath(); ctx.arc(X(hnd), Y(hnd), 3.5, 0, 2 * Math.PI); ctx.fillStyle = '#fff'; ctx.fill(); ctx.stroke();
    }
    ctx.fillStyle = '#0a6cff';
    ctx.fillRect(X(n) - 3.5, Y(n) - 3.5, 7, 7);
  }
}

function drawDefinitionBox(ctx, d, X, Y) {
  if (d.backboneStart) { ctx.fillStyle = '#c0392b'; ctx.fillRect(X(d.backboneStart) - 4, Y(d.backboneStart) - 4, 8, 8); }
  if (!d.backbone) return;
  const [x0, y0, x1, y1] = d.backbone;
  const a = { x: x0, y: y0 }, b = { x: x1, y: y1 };
  ctx.strokeStyle = '#c0392b';
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(X(a), Y(a)); ctx.lineTo(X(b), Y(b)); ctx.stroke();
  if (d.thickness) {
    const len = Math.hypot(x1 - x0, y1 - y0) || 1;
    const nx = (-(y1 - y0) / len) * d.thickness / 2, ny = ((x1 - x0) / len) * d.thickness / 2;
    const box = [{ x: x0 + nx, y: y0 + ny }, { x: x1 + nx, y: y1 + ny }, { x: x1 - nx, y: y1 - ny }, { x: x0 - nx, y: y0 - ny }];
    ctx.setLineDash([5, 4]); ctx.lineWidth = 1;
    ctx.beginPath(); box.forEach((q, i) => (i ? ctx.lineTo(X(q), Y(q)) : ctx.moveTo(X(q), Y(q)))); ctx.closePath(); ctx.stroke();
    ctx.setLineDash([]);
  }
  ctx.fillStyle = 'rgba(192,57,43,0.15)';
  for (const anchor of d.anchors) {
    ctx.beginPath();
    anchor.region.forEach(([x, y], i) => (i ? ctx.lineTo(X({ x }), Y({ y })) : ctx.moveTo(X({ x }), Y({ y }))));
    ctx.closePath(); ctx.fill();
  }
}
