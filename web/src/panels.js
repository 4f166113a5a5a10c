// The side panels: the stroke library (from /api/strokes, plus the strokes defined in the
// editor), the path settings (width, shear, join, colour, width profile), the stroke
// definition panel, the keyframe timeline with playback, and the exports.

import { snapshotPose, applyPose, defineStroke, anchorFromLasso } from './model.js';
import { generateProgram, parseProgram } from './program.js';
import { renderOnServer } from './render.js';
import { drawOverlay, setTool } from './tools.js';
import { GIFEncoder, quantize, applyPalette } from 'gifenc';

const $ = (id) => document.getElementById(id);
const PROFILE_POINTS = 5;

export function installPanels(app) {
  installStrokes(app);
  installSettings(app);
  installProfile(app);
  installDefine(app);
  installTimeline(app);
  installExports(app);
  $('undo').addEventListener('click', () => app.undo());
  $('redo').addEventListener('click', () => app.redo());
  $('delete').addEventListener('click', () => app.selection && app.deleteSelected());
  $('new').addEventListener('click', () => { app.load(generateProgram({ ...JSON.parse(JSON.stringify(app.doc)), items: [], defs: [], keys: [], time: 0, code: '' })); });
}

// The settings that a change applies to: the selected item's, else those for new items.
function target(app) {
  return app.selected() || app.settings;
}

// ---- strokes ----

async function installStrokes(app) {
  try {
    const response = await fetch('/api/strokes');
    app.library = response.ok ? await response.json() : [];
  } catch { app.library = []; }
  listStrokes(app);
}

function listStrokes(app) {
  const list = $('strokes');
  list.replaceChildren();
  const entries = [{ name: null, label: 'plain line' }, ...app.library.map((s) => ({ ...s, label: s.name })),
    ...app.doc.defs.map((d) => ({ name: d.name, label: `${d.name} (yours)`, own: true }))];
  for (const entry of entries) {
    const li = document.createElement('li');
    li.dataset.stroke = entry.name ?? '';
    if (entry.preview) { const img = document.createElement('img'); img.src = entry.preview; img.alt = ''; li.append(img); }
    li.append(entry.label);
    li.addEventListener('click', () => {
      const t = target(app);
      t.stroke = entry.name;
      t.strokeFile = entry.own || !entry.name ? null : libraryPath(entry);
      app.settings.stroke = t.stroke;
      app.settings.strokeFile = t.strokeFile;
      app.update({ commit: true });
    });
    list.append(li);
  }
  markStroke(app);
}

// The file a library stroke is run from: the server's `run` line, `(strokes/basic.ps) run`,
// says where; else the file is one of sinew's own strokes/.
function libraryPath(entry) {
  const m = /^\((.*)\) run$/.exec(entry.run || '');
  return m ? m[1].replace(/\\(.)/g, '$1') : `strokes/${entry.file}`;
}

function markStroke(app) {
  const current = target(app).stroke ?? '';
  document.querySelectorAll('#strokes li').forEach((li) => li.classList.toggle('active', li.dataset.stroke === current));
}

// ---- path settings ----

function installSettings(app) {
  const bind = (id, apply) => {
    const input = $(id);
    input.addEventListener('input', () => { apply(target(app), input); app.update(); });
    input.addEventListener('change', () => app.commit());
  };
  bind('width', (t, i) => { t.width = Number(i.value); });
  bind('shear', (t, i) => { t.shear = Number(i.value); });
  bind('join', (t, i) => { t.join = Number(i.value); });
  bind('color', (t, i) => { t.color = hexToRgb(i.value); });
  bind('profile-on', (t, i) => { t.profile = i.checked ? [0.3, 1, 1, 1, 0.3] : null; });
}

const hexToRgb = (hex) => [1, 3, 5].map((i) => Math.round((parseInt(hex.slice(i, i + 2), 16) / 255) * 1000) / 1000);
const rgbToHex = (rgb) => `#${rgb.map((c) => Math.round(c * 255).toString(16).padStart(2, '0')).join('')}`;

export function syncControls(app) {
  const t = target(app);
  $('width').value = t.width; $('width-out').value = t.width;
  $('shear').value = t.shear; $('shear-out').value = t.shear;
  $('join').value = t.join;
  $('color').value = rgbToHex(t.color);
  $('profile-on').checked = Boolean(t.profile);
  drawProfile(app);
  markStroke(app);
  if (listStrokes.defs !== app.doc.defs.length) { listStrokes.defs = app.doc.defs.length; listStrokes(app); }
  syncTimeline(app);
}

// ---- the width-profile editor: PROFILE_POINTS factors of the width, dragged up and down ----

function profileGeometry(canvas) {
  const pad = 10, w = canvas.width - 2 * pad, h = canvas.height - 2 * pad;
  return {
    x: (i, n) => pad + (w * i) / (n - 1),
    y: (f) => pad + h * (1 - f / 2),            // factors 0..2, 1 in the middle
    factor: (py) => Math.min(2, Math.max(-2, 2 * (1 - (py - pad) / h))),
  };
}

function installProfile(app) {
  const canvas = $('profile');
  let dragging = -1;
  canvas.addEventListener('pointerdown', (e) => {
    const t = target(app);
    if (!t.profile) { t.profile = new Array(PROFILE_POINTS).fill(1); }
    const g = profileGeometry(canvas), n = t.profile.length;
    let best = 0;
    for (let i = 1; i < n; i++) if (Math.abs(g.x(i, n) - e.offsetX) < Math.abs(g.x(best, n) - e.offsetX)) best = i;
    dragging = best;
    canvas.setPointerCapture(e.pointerId);
    t.profile[best] = Math.round(g.factor(e.offsetY) * 100) / 100;
    app.update();
  });
  canvas.addEventListener('pointermove', (e) => {
    const t = target(app);
    if (dragging < 0 || !t.profile) return;
    t.profile[dragging] = Math.round(profileGeometry(canvas).factor(e.offsetY) * 100) / 100;
    app.update();
  });
  canvas.addEventListener('pointerup', () => { if (dragging >= 0) { dragging = -1; app.commit(); } });
}

function drawProfile(app) {
  const canvas = $('profile'), ctx = canvas.getContext('2d');
  const g = profileGeometry(canvas);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = '#ccd'; ctx.beginPath(); ctx.moveTo(0, g.y(0)); ctx.lineTo(canvas.width, g.y(0)); ctx.stroke();
  const profile = target(app).profile;
  if (!profile) return;
  const n = profile.length;
  ctx.fillStyle = 'rgba(10,108,255,0.15)'; ctx.strokeStyle = '#0a6cff';
  ctx.beginPath(); ctx.moveTo(g.x(0, n), g.y(0));
  profile.forEach((f, i) => ctx.lineTo(g.x(i, n), g.y(f)));
  ctx.lineTo(g.x(n - 1, n), g.y(0)); ctx.fill();
  ctx.beginPath(); profile.forEach((f, i) => (i ? ctx.lineTo(g.x(i, n), g.y(f)) : ctx.moveTo(g.x(i, n), g.y(f)))); ctx.stroke();
  profile.forEach((f, i) => { ctx.fillStyle = '#0a6cff'; ctx.fillRect(g.x(i, n) - 3, g.y(f) - 3, 6, 6); });
}

// ---- defining a stroke ----

const DEFINE_HINTS = {
  pick: 'Click the paths that make the picture (click again to drop one).',
  backbone: 'Click the backbone\'s start, then its end.',
  thickness: 'Drag away from the backbone: the reference thickness.',
  anchor: 'Circle a region that keeps its shape (as an arrow\'s head); its origin is the nearer backbone end.',
};

function installDefine(app) {
  app.setDefineStep = (step) => {
    app.define.step = step;
    document.querySelectorAll('#define-steps button').forEach((b) => b.classList.toggle('active', b.dataset.step === step));
    $('define-hint').textContent = DEFINE_HINTS[step];
    drawOverlay(app);
  };
  document.querySelectorAll('#define-steps button').forEach((b) => b.addEventListener('click', () => app.setDefineStep(b.dataset.step)));
  app.addAnchor = (points) => { app.define.anchors.push(anchorFromLasso(points, app.define.backbone)); drawOverlay(app); };
  app.onDefineChange = () => drawOverlay(app);
  app.onToolChange = () => { if (app.tool === 'define') app.setDefineStep(app.define.step); };
  $('define-clear-anchors').addEventListener('click', () => { app.define.anchors = []; drawOverlay(app); });
  $('define-go').addEventListener('click', () => {
    const d = app.define, name = $('define-name').value.trim();
    if (!/^[A-Za-z][A-Za-z0-9_-]*$/.test(name)) return app.setStatus('a stroke name: a letter, then letters, digits, - or _', true);
    if (!d.picked.length || !d.backbone || !(d.thickness > 0)) return app.setStatus('pick items, then set the backbone and the thickness', true);
    defineStroke(app.doc, {
      name, itemIds: d.picked, backbone: d.backbone.map((v) => Math.round(v * 100) / 100),
      thickness: Math.round(d.thickness * 100) / 100, anchors: d.anchors, substrokes: $('define-substrokes').value,
    });
    app.define = { step: 'pick', picked: [], backbone: null, thickness: null, anchors: [] };
    app.settings.stroke = name; app.settings.strokeFile = null;
    setTool(app, 'select');
    app.update({ commit: true });
    app.setStatus(`defined /${name}: select a path and pick it in the stroke panel`);
  });
}

// ---- keyframes ----

function installTimeline(app) {
  $('key-add').addEventListener('click', () => {
    app.doc.keys.push(snapshotPose(app.doc));
    app.doc.time = app.doc.keys.length - 1;
    app.update({ commit: true });
  });
  $('key-clear').addEventListener('click', () => { app.doc.keys = []; app.doc.time = 0; app.update({ commit: true }); });
  // Scrubbing renders drafts (sinew --draft); the picture where the slider is let go is full.
  $('time').addEventListener('input', () => app.setTime(Number($('time').value), { draft: true }));
  $('time').addEventListener('change', () => { app.setTime(Number($('time').value)); app.commit(); });
  app.setTime = (t, { draft = false } = {}) => {
    app.doc.time = t;
    if (app.keyIndex() >= 0) applyPose(app.doc, app.doc.keys[t]);
    app.update({ draft });
  };
  $('play').addEventListener('click', () => play(app));
}

// Playback: the time steps on once the previous frame is on screen.
function play(app) {
  if (app.doc.keys.length < 2) return app.setStatus('add two keys to play', true);
  if (app.playing) { app.playing = false; return undefined; }
  app.playing = true;
  $('play').textContent = 'Stop';
  const last = app.doc.keys.length - 1;
  let t = 0;
  const step = () => {
    if (!app.playing || t > last + 1e-9) {
      app.playing = false; $('play').textContent = 'Play';
      window.removeEventListener('sinew-rendered', step);
      return;
    }
    const time = Math.round(t * 100) / 100;
    t += 0.1;
    setTimeout(() => app.setTime(time, { draft: time < last }), 40);
  };
  window.addEventListener('sinew-rendered', step);
  step();
  return undefined;
}

function syncTimeline(app) {
  const n = app.doc.keys.length, slider = $('time');
  slider.max = Math.max(0, n - 1);
  slider.value = app.doc.time;
  slider.disabled = n < 2;
  $('time-label').textContent = n ? `t = ${app.doc.time.toFixed(2)} of ${n - 1}${app.keyIndex() >= 0 ? ' (key)' : ''}` : 'no keys';
  const marks = $('key-marks');
  if (marks.childElementCount !== n) marks.replaceChildren(...Array.from({ length: n }, () => document.createElement('span')));
}

// ---- export ----

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

// The program to export: the text as it stands (it may hold edits the model cannot say).
function programText(app) {
  const text = app.code.text();
  return parseProgram(text).doc ? text : generateProgram(app.doc);
}

function installExports(app) {
  $('export-ps').addEventListener('click', () => download('drawing.ps', new Blob([programText(app)], { type: 'application/postscript' })));
  for (const [format, type] of [['png', 'image/png'], ['svg', 'image/svg+xml'], ['pdf', 'application/pdf']]) {
    $(`export-${format}`).addEventListener('click', async () => {
      const r = await renderOnServer(programText(app), { format, dpi: 150 });
      if (r.ok) download(`drawing.${format}`, new Blob([r.blob], { type })); else app.setStatus(`export: ${r.error.error}`, true);
    });
  }
  $('export-gif').addEventListener('click', () => exportGif(app));
  $('open').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (file) app.load(await file.text());
    e.target.value = '';
  });
}

// An animated GIF of the keyframes: frames rendered by the server, encoded here (gifenc).
async function exportGif(app) {
  const last = Math.max(0, app.doc.keys.length - 1);
  const gif = GIFEncoder();
  const frames = last ? Math.round(last / 0.1) + 1 : 1;
  for (let i = 0; i < frames; i++) {
    app.setStatus(`GIF: frame ${i + 1} of ${frames}`);
    const r = await renderOnServer(generateProgram(app.doc, { time: Math.min(last, i * 0.1) }), { format: 'png', dpi: 72 });
    if (!r.ok) return app.setStatus(`GIF: ${r.error.error}`, true);
    const bitmap = await createImageBitmap(r.blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const { data } = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
    const palette = quantize(data, 256);
    gif.writeFrame(applyPalette(data, palette), bitmap.width, bitmap.height, { palette, delay: 100 });
  }
  gif.finish();
  download('drawing.gif', new Blob([gif.bytes()], { type: 'image/gif' }));
  app.setStatus(`GIF: ${frames} frames`);
  return undefined;
}
