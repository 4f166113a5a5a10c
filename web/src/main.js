// The editor: the document model, the program generated from it (and read back from the code
// editor), the preview rendered by `sinew serve`, undo/redo and local storage. The canvas tools
// are in tools.js, the side panels (strokes, path settings, timeline, export) in panels.js.

import { newDocument, snapshotPose } from './model.js';
import { generateProgram, parseProgram } from './program.js';
import { RenderQueue, renderOnServer } from './render.js';
import { CodeEditor } from './code.js';
import { installTools, drawOverlay } from './tools.js';
import { installPanels, syncControls } from './panels.js';

const STORAGE_KEY = 'sinew-editor-program';
const PAGE_SCALE = 4 / 3;  // CSS pixels per point: the page at 96 dpi

const $ = (id) => document.getElementById(id);

const app = {
  doc: newDocument(),
  selection: null,          // the id of the selected item
  tool: 'select',
  settings: { stroke: null, strokeFile: null, width: 12, shear: 0, join: 1, color: [0, 0, 0], profile: null },
  define: { step: 'pick', picked: [], backbone: null, thickness: null, anchors: [] },
  library: [],              // the server's strokes: {name, file, source, preview}
  scale: PAGE_SCALE,
  undoStack: [], redoStack: [],
  lastError: null,
  renders: 0,               // answers painted so far (the browser tests wait on it)
  lastPainted: -1,          // the request time of the last answer painted
};
window.sinewEditor = app;

app.selected = () => app.doc.items.find((i) => i.id === app.selection) || null;
app.dpi = () => Math.round(72 * PAGE_SCALE * (window.devicePixelRatio || 1));
app.toPage = (e) => {
  const r = $('overlay').getBoundingClientRect();
  const round = (v) => Math.round(v * 100) / 100;  // the program's precision
  return { x: round((e.clientX - r.left) / app.scale), y: round(app.doc.page.height - (e.clientY - r.top) / app.scale) };
};
app.keyIndex = () => {
  const t = app.doc.time;
  return app.doc.keys.length && Number.isInteger(t) && t < app.doc.keys.length ? t : -1;
};

// After every change of the model: at a keyframe the pose is that key's (auto-key), the text
// is regenerated, the overlay redrawn, the preview re-rendered and the program stored.
app.update = ({ commit = false, draft = false } = {}) => {
  const k = app.keyIndex();
  if (k >= 0) app.doc.keys[k] = snapshotPose(app.doc);
  const text = generateProgram(app.doc);
  app.render(text, draft);  // first: the server works while the page updates the rest
  app.code.setText(text);
  afterTextChange(text);
  if (commit) app.commit();
};

app.refresh = () => {
  drawOverlay(app);
  syncControls(app);
};

function afterTextChange(text) {
  app.refresh();
  storeSoon(text);
}

// Local storage is written a moment after the last change (and before the page goes away),
// off the path from a change to its render.
let unstored = null;
function storeNow() {
  clearTimeout(storeNow.timer);
  if (unstored === null) return;
  try { localStorage.setItem(STORAGE_KEY, unstored); } catch { /* storage full or disabled */ }
  unstored = null;
}
function storeSoon(text) {
  unstored = text;
  clearTimeout(storeNow.timer);
  storeNow.timer = setTimeout(storeNow, 200);
}
window.addEventListener('pagehide', storeNow);

// Undo keeps whole models (small JSON); the entry on top is the current state.
app.commit = () => {
  const state = JSON.stringify(app.doc);
  if (app.undoStack[app.undoStack.length - 1] === state) return;
  app.undoStack.push(state);
  if (app.undoStack.length > 200) app.undoStack.shift();
  app.redoStack = [];
};
function restore(state) {
  app.doc = JSON.parse(state);
  if (!app.selected()) app.selection = null;
  app.update();
}
app.undo = () => {
  if (app.undoStack.length < 2) return;
  app.redoStack.push(app.undoStack.pop());
  restore(app.undoStack[app.undoStack.length - 1]);
};
app.redo = () => {
  if (!app.redoStack.length) return;
  const state = app.redoStack.pop();
  app.undoStack.push(state);
  restore(state);
};

app.load = (text) => {
  const { doc } = parseProgram(text);
  if (doc) {
    app.doc = doc;
    app.selection = null;
    app.update({ commit: true });
  } else {
    // A program not written by the editor: it becomes the user's code, drawn under new paths.
    app.doc = newDocument();
    app.doc.code = text.replace(/^%!.*\n/, '').replace(/\bshowpage\s*$/, '');
    app.update({ commit: true });
  }
};

// The code editor: edits re-render at once and update the model where they can be read back.
function onUserEdit(text) {
  clearTimeout(onUserEdit.timer);
  onUserEdit.timer = setTimeout(() => {
    const { doc } = parseProgram(text);
    if (doc) {
      app.doc = doc;
      if (!app.selected()) app.selection = null;
      app.commit();
    }
    app.render(text);
    afterTextChange(text);
  }, 150);
}

// The preview: one render in flight, the latest program wins (render.js).
const queue = new RenderQueue((program, options) => renderOnServer(program, options), showResult);
app.render = (text, draft = false) => queue.request(text, { format: 'png', dpi: app.dpi(), draft });
app.renderIdle = () => queue.idle();

async function showResult(result, job) {
  const preview = $('preview');
  if (result.ok) {
    const bitmap = await createImageBitmap(result.blob);
    preview.width = bitmap.width;
    preview.height = bitmap.height;
    preview.getContext('2d').drawImage(bitmap, 0, 0);
    preview.classList.remove('stale');
    app.lastError = null;
    if (!result.stale) app.code.showError(null);
    setStatus(`rendered at ${job.options.dpi} dpi`);
  } else {
    preview.classList.add('stale');
    app.lastError = result.error;
    const e = result.error || {};
    const where = e.line ? ` at line ${e.line}` : '';
    const message = `${e.error || 'error'}${e.command ? ` in ${e.command}` : ''}${where}`;
    app.code.showError(e.line ?? null, message + (e.stdout ? `\n${e.stdout}` : ''));
    setStatus(message, true);
  }
  requestAnimationFrame(() => {
    app.renders++;
    app.lastPainted = job.requestedAt;
    app.paintedAt = performance.now();
    app.lastTimings = { waited: job.sentAt - job.requestedAt, request: job.answeredAt - job.sentAt, shown: app.paintedAt - job.answeredAt };
    app.lastLatency = performance.now() - job.requestedAt;
    window.dispatchEvent(new CustomEvent('sinew-rendered', { detail: { ok: result.ok, sequence: job.sequence, requestedAt: job.requestedAt } }));
  });
}

function setStatus(text, isError = false) {
  const status = $('status');
  status.textContent = text;
  status.classList.toggle('error', isError);
}
app.setStatus = setStatus;

function layoutStage() {
  const { width, height } = app.doc.page;
  const stage = $('stage');
  stage.style.width = `${width * app.scale}px`;
  stage.style.height = `${height * app.scale}px`;
  for (const c of [$('preview'), $('overlay')]) {
    c.style.width = `${width * app.scale}px`;
    c.style.height = `${height * app.scale}px`;
  }
  const overlay = $('overlay');
  overlay.width = Math.round(width * app.scale);
  overlay.height = Math.round(height * app.scale);
}

function start() {
  app.code = new CodeEditor($('code'), onUserEdit);
  layoutStage();
  installTools(app);
  installPanels(app);
  const saved = (() => { try { return localStorage.getItem(STORAGE_KEY); } catch { return null; } })();
  if (saved) app.load(saved); else app.update({ commit: true });
}

start();
