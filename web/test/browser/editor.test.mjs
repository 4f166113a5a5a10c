// The editor in a real browser (headless Chromium) against the real `sinew serve`: drawing,
// strokes, the width slider, errors at their line, keyframes, stroke definition and export,
// each checked against sinew's own render of the program the editor shows.
//   node editor.test.mjs --sinew build/cli/sinew --web build/web [--screenshots DIR] [--bench FILE]

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { options, startServer, launch, sinewRender, waitRendered, now, comparePreview, previewInk } from './harness.mjs';

const opts = options();
const args = process.argv.slice(2);
const screenshots = args.includes('--screenshots') ? args[args.indexOf('--screenshots') + 1] : null;
const DPI = 96;  // the preview's resolution at a device pixel ratio of 1
let server, browser, page;

before(async () => {
  server = await startServer(opts.sinew, opts.web);
  browser = await launch(opts.playwright);
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1, acceptDownloads: true });
  page = await context.newPage();
  page.on('pageerror', (e) => { throw e; });
  await page.goto(server.url);
  await page.waitForFunction(() => window.sinewEditor && window.sinewEditor.renders > 0 && document.querySelectorAll('#strokes li').length > 1);
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.process.kill();
});

// Page point -> client pixel on the overlay.
async function toClient({ x, y }) {
  return page.evaluate(([px, py]) => {
    const app = window.sinewEditor, r = document.getElementById('overlay').getBoundingClientRect();
    return { x: r.left + px * app.scale, y: r.top + (app.doc.page.height - py) * app.scale };
  }, [x, y]);
}

async function drag(points) {
  const first = await toClient(points[0]);
  await page.mouse.move(first.x, first.y);
  await page.mouse.down();
  for (const p of points.slice(1)) { const c = await toClient(p); await page.mouse.move(c.x, c.y); }
  await page.mouse.up();
}

async function click(p) { const c = await toClient(p); await page.mouse.click(c.x, c.y); }

// Runs `action` and waits until its render is painted.
async function andRender(action) {
  const since = await now(page);
  await action();
  await waitRendered(page, since);
}

const program = () => page.evaluate(() => window.sinewEditor.code.text());

async function assertMatchesSinew(name) {
  const text = await program();
  const result = await comparePreview(page, sinewRender(opts.sinew, opts.tmp, text, DPI, name));
  assert.equal(result.differing, 0, `${name}: the preview differs from sinew's render in ${result.differing} pixels (${JSON.stringify(result)})`);
}

async function setSlider(id, value) {
  await page.$eval(`#${id}`, (el, v) => { el.value = v; el.dispatchEvent(new Event('input')); el.dispatchEvent(new Event('change')); }, String(value));
}

async function newDocument() {
  await andRender(() => page.click('#new'));
  await page.click('[data-tool="freehand"]');
}

const wave = (x0, y0, n = 40) => Array.from({ length: n }, (_, i) => ({ x: x0 + i * 8, y: y0 + 40 * Math.sin(i / 6) }));

test('a freehand path is fitted to a few cubics and drawn with a stroke from the panel', async () => {
  await newDocument();
  await andRender(() => drag(wave(100, 200)));
  const item = await page.evaluate(() => window.sinewEditor.doc.items[0]);
  assert.ok(item.nodes.length >= 2 && item.nodes.length <= 8, `${item.nodes.length} nodes for 40 input points`);
  assert.ok(item.nodes.slice(1).every((n) => n.in), 'fitted nodes carry control points');
  assert.match(await program(), / curveto\n/);
  await andRender(() => page.click('#strokes li[data-stroke="tapered"]'));
  const text = await program();
  assert.match(text, /\(strokes\/basic\.ps\) run/);
  assert.match(text, /\/tapered setstroke/);
  await assertMatchesSinew('tapered');
});

test('moving the width slider re-renders: more ink, and the same pixels as sinew', async () => {
  const thin = await previewInk(page);
  await andRender(() => setSlider('width', 40));
  const thick = await previewInk(page);
  assert.ok(thick.ink > thin.ink * 1.5, `ink ${thin.ink} -> ${thick.ink}`);
  assert.match(await program(), /\/tapered setstroke 40 setstrokewidth/);
  await assertMatchesSinew('width40');
  if (screenshots) {
    await page.click('[data-tool="select"]');
    await page.screenshot({ path: join(screenshots, 'editor.png'), clip: { x: 0, y: 0, width: 1400, height: 620 } });
  }
});

test('shear, join and the width-profile editor re-render as they move', async () => {
  let last = (await previewInk(page)).hash;
  const changed = async (what) => {
    const { hash } = await previewInk(page);
    assert.notEqual(hash, last, `${what} changed nothing`);
    last = hash;
  };
  await andRender(() => setSlider('shear', 35));
  assert.match(await program(), / 35 setstrokeshear/);
  await changed('shear');
  await andRender(() => page.click('#profile-on'));
  assert.match(await program(), /\[12 40 40 40 12\] setstrokewidth/);
  await changed('profile');
  const box = await page.$eval('#profile', (el) => { const r = el.getBoundingClientRect(); return { x: r.left, y: r.top, w: r.width, h: r.height }; });
  await andRender(async () => {
    await page.mouse.move(box.x + box.w / 2, box.y + box.h / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.w / 2, box.y + 12, { steps: 4 });
    await page.mouse.up();
  });
  const profile = await page.evaluate(() => window.sinewEditor.doc.items[0].profile);
  assert.ok(profile[2] > 1.8, `middle factor ${profile[2]}`);
  await changed('profile point');
  await assertMatchesSinew('profile');
  await andRender(() => page.click('#profile-on'));
  await andRender(() => setSlider('shear', 0));
  await andRender(() => page.selectOption('#join', '2'));
  assert.match(await program(), / 2 setlinejoin /);
  await andRender(() => page.selectOption('#join', '1'));
});

test('dragging an anchor edits the path; undo brings it back', async () => {
  await page.click('[data-tool="select"]');
  const before = await page.evaluate(() => window.sinewEditor.doc.items[0].nodes[0]);
  await andRender(() => drag([before, { x: before.x + 10, y: before.y + 30 }, { x: before.x + 20, y: before.y + 60 }]));
  const moved = await page.evaluate(() => window.sinewEditor.doc.items[0].nodes[0]);
  assert.ok(Math.abs(moved.y - before.y - 60) < 1, `anchor at ${moved.y}, was ${before.y}`);
  await andRender(() => page.click('#undo'));
  const back = await page.evaluate(() => window.sinewEditor.doc.items[0].nodes[0]);
  assert.ok(Math.abs(back.y - before.y) < 1e-9);
});

test('a program with an error shows the error at its line; fixing it clears it', async () => {
  const line = await page.evaluate(() => {
    const view = window.sinewEditor.code.view;
    const text = view.state.doc.toString();
    const at = text.indexOf('% ---- end of your code ----');
    view.dispatch({ changes: { from: at, insert: 'nosuchoperator\n' }, userEvent: 'input.type' });
    return view.state.doc.lineAt(at).number;
  });
  await page.waitForFunction(() => document.querySelector('.cm-sinew-error-line'));
  const error = await page.evaluate(() => window.sinewEditor.lastError);
  assert.equal(error.error, 'undefined');
  assert.equal(error.line, line);
  const marked = await page.$eval('.cm-sinew-error-line', (el) => el.textContent);
  assert.equal(marked, 'nosuchoperator');
  if (screenshots) {
    await page.$eval('#code .cm-scroller', (el) => { el.scrollTop = el.scrollHeight; });
    await page.locator('#code').screenshot({ path: join(screenshots, 'editor-error.png') });
  }
  await page.evaluate(() => {
    const view = window.sinewEditor.code.view;
    const text = view.state.doc.toString(), at = text.indexOf('nosuchoperator\n');
    view.dispatch({ changes: { from: at, to: at + 15 }, userEvent: 'delete' });
  });
  await page.waitForFunction(() => !document.querySelector('.cm-sinew-error-line') && !window.sinewEditor.lastError);
});

test('editing the numbers in the text moves the path in the model', async () => {
  const since = await now(page);
  await page.evaluate(() => {
    const view = window.sinewEditor.code.view;
    const text = view.state.doc.toString(), m = /\n {2}(\S+) (\S+) moveto/.exec(text);
    const from = m.index + 3;
    view.dispatch({ changes: { from, to: from + m[1].length, insert: '77' }, userEvent: 'input.type' });
  });
  await waitRendered(page, since);
  await page.waitForFunction(() => window.sinewEditor.doc.items[0].nodes[0].x === 77);
});

test('two keyframes, and the in-betweens stepped through as sinew renders them', async () => {
  await page.click('#key-add');
  await andRender(() => page.click('#key-add'));
  await page.click('[data-tool="select"]');
  const start = await page.evaluate(() => window.sinewEditor.doc.items[0].nodes.at(-1));
  await andRender(() => drag([start, { x: start.x, y: start.y - 60 }, { x: start.x, y: start.y - 120 }]));
  const keys = await page.evaluate(() => window.sinewEditor.doc.keys.map((k) => Object.values(k)[0].nodes.at(-1).y));
  assert.ok(Math.abs(keys[0] - keys[1] - 120) < 1, `key ends ${keys}`);
  const hashes = [];
  for (const t of [0, 0.25, 0.5, 0.75, 1]) {
    await andRender(() => setSlider('time', t));
    assert.match(await program(), new RegExp(`/sinew-time ${t} def`));
    hashes.push((await previewInk(page)).hash);
    if (t === 0.5) {
      await assertMatchesSinew('inbetween');
      if (screenshots) await page.screenshot({ path: join(screenshots, 'editor-keyframes.png'), clip: { x: 250, y: 40, width: 900, height: 590 } });
      const end = await page.evaluate(() => {
        const app = window.sinewEditor;
        return app.doc.keys.length;
      });
      assert.equal(end, 2);
    }
  }
  assert.equal(new Set(hashes).size, hashes.length, 'every in-between is a different picture');
  const rendersBefore = await page.evaluate(() => window.sinewEditor.renders);
  await page.click('#play');
  await page.waitForFunction(() => !window.sinewEditor.playing && window.sinewEditor.renderIdle(), null, { timeout: 30000 });
  const played = await page.evaluate((n) => ({ frames: window.sinewEditor.renders - n, time: window.sinewEditor.doc.time }), rendersBefore);
  assert.ok(played.frames >= 11, `${played.frames} frames played`);
  assert.equal(played.time, 1);
  await andRender(() => page.click('#key-clear'));
});

test('a stroke defined from a drawing, applied to a new path', async () => {
  await newDocument();
  await page.click('#strokes li[data-stroke=""]');
  // a leaf-like picture: an outline and a midrib, in a box from (100,300) to (300,300)
  await andRender(() => drag([{ x: 100, y: 300 }, { x: 150, y: 340 }, { x: 250, y: 340 }, { x: 300, y: 300 }, { x: 250, y: 260 }, { x: 150, y: 260 }, { x: 100, y: 300 }]));
  await page.click('[data-tool="polyline"]');
  await click({ x: 110, y: 300 }); await click({ x: 290, y: 300 });
  await andRender(() => page.keyboard.press('Enter'));
  await page.click('[data-tool="define"]');
  await page.click('[data-step="pick"]');
  await click({ x: 150, y: 340 }); await click({ x: 200, y: 300 });
  await page.click('[data-step="backbone"]');
  await click({ x: 100, y: 300 }); await click({ x: 300, y: 300 });
  await drag([{ x: 200, y: 300 }, { x: 200, y: 320 }, { x: 200, y: 345 }]);
  await page.click('[data-step="anchor"]');
  await drag([{ x: 270, y: 280 }, { x: 310, y: 280 }, { x: 310, y: 320 }, { x: 270, y: 320 }]);
  await page.fill('#define-name', 'myleaf');
  await page.selectOption('#define-substrokes', 'Flattened');
  if (screenshots) await page.screenshot({ path: join(screenshots, 'editor-define.png'), clip: { x: 240, y: 40, width: 1160, height: 560 } });
  await andRender(() => page.click('#define-go'));
  const doc = await page.evaluate(() => window.sinewEditor.doc);
  assert.equal(doc.items.length, 0);
  assert.equal(doc.defs[0].picture.length, 2);
  assert.ok(Math.abs(doc.defs[0].thickness - 90) < 2, `thickness ${doc.defs[0].thickness}`);
  assert.deepEqual(doc.defs[0].anchors[0].origin, [300, 300]);
  await page.click('[data-tool="freehand"]');
  await page.click('#strokes li[data-stroke="myleaf"]');
  await andRender(() => drag(wave(80, 150, 50)));
  await andRender(() => setSlider('width', 50));
  const text = await program();
  assert.match(text, /\/myleaf <<\n {2}\/Picture \{/);
  assert.match(text, /\/SubStrokes \/Flattened\n {2}\/Anchors \[/);
  assert.match(text, /\/myleaf setstroke 50 setstrokewidth/);
  assert.equal(await page.evaluate(() => window.sinewEditor.lastError), null);
  assert.ok((await previewInk(page)).ink > 2000);
  await assertMatchesSinew('defined');
});

test('export .ps: sinew renders it the same, and it reopens in the editor', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-ps')]);
  const file = join(opts.tmp, 'exported.ps');
  await download.saveAs(file);
  const exported = readFileSync(file, 'utf8');
  assert.equal(exported, await program());
  const result = await comparePreview(page, sinewRender(opts.sinew, opts.tmp, exported, DPI, 'exported'));
  assert.equal(result.differing, 0);
  const model = await page.evaluate(() => JSON.stringify(window.sinewEditor.doc));
  await andRender(() => page.click('#new'));
  assert.equal(await page.evaluate(() => window.sinewEditor.doc.items.length), 0);
  await andRender(() => page.setInputFiles('#open', file));
  assert.equal(await page.evaluate(() => JSON.stringify(window.sinewEditor.doc)), model);
});

async function exported(button) {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60000 }), page.click(button)]);
  const file = join(opts.tmp, download.suggestedFilename());
  await download.saveAs(file);
  return readFileSync(file);
}

test('export PNG, SVG and PDF from the server, and an animated GIF of the keyframes', async () => {
  assert.equal((await exported('#export-png')).subarray(1, 4).toString(), 'PNG');
  assert.match((await exported('#export-svg')).toString('utf8', 0, 200), /<svg/);
  assert.equal((await exported('#export-pdf')).subarray(0, 5).toString(), '%PDF-');
  await page.click('#key-add');
  await page.click('#key-add');
  await page.evaluate(() => { const app = window.sinewEditor; app.doc.items[0].width = 10; app.update({ commit: true }); });
  const gif = await exported('#export-gif');
  assert.equal(gif.subarray(0, 6).toString(), 'GIF89a');
  let frames = 0;  // graphic control extensions, one per frame
  for (let i = 0; i + 1 < gif.length; i++) if (gif[i] === 0x21 && gif[i + 1] === 0xf9) frames++;
  assert.ok(frames >= 11, `${frames} frames`);
  await andRender(() => page.click('#key-clear'));
});

test('the document survives a reload (local storage)', async () => {
  const model = await page.evaluate(() => JSON.stringify(window.sinewEditor.doc));
  await page.reload();
  await page.waitForFunction(() => window.sinewEditor && window.sinewEditor.renders > 0);
  assert.equal(await page.evaluate(() => JSON.stringify(window.sinewEditor.doc)), model);
});

// A page of 20 strokes at screen resolution; the time from a width-slider input to the
// repainted preview (the next animation frame after the new picture is drawn).
test('width slider latency, 20 strokes at 96 dpi', async () => {
  await newDocument();
  await page.evaluate(() => {
    const app = window.sinewEditor;
    const tapered = app.library.find((s) => s.name === 'tapered');
    for (let i = 0; i < 20; i++) {
      const x = 30 + (i % 5) * 110, y = 60 + Math.floor(i / 5) * 85;
      app.doc.items.push({ id: `b${i}`, nodes: [{ x, y, in: null, out: { x: x + 30, y: y + 50 } }, { x: x + 90, y: y + 10, in: { x: x + 60, y: y - 40 }, out: null }],
        closed: false, stroke: 'tapered', strokeFile: tapered.file, width: 14, profile: null, shear: 0, join: 1, color: [0, 0, 0] });
    }
    app.selection = 'b7';
    app.update({ commit: true });
  });
  await page.waitForFunction(() => window.sinewEditor.renderIdle());
  const samples = [], timings = [];  // timings: waited (input to request), request, shown (answer to painted)
  for (let i = 0; i < 30; i++) {
    // the clock starts in the page, as the input event is dispatched
    const since = await page.evaluate((v) => {
      const el = document.getElementById('width'), t = performance.now();
      el.value = v;
      el.dispatchEvent(new Event('input'));
      return t;
    }, String(10 + i));
    await waitRendered(page, since);
    samples.push(await page.evaluate((t) => window.sinewEditor.paintedAt - t, since));
    timings.push(await page.evaluate(() => window.sinewEditor.lastTimings));
  }
  const stats = (values) => {
    const v = [...values].sort((a, b) => a - b);
    return { median: v[Math.floor(v.length / 2)], p90: v[Math.floor(v.length * 0.9)], max: v.at(-1) };
  };
  const total = stats(samples);
  const parts = Object.fromEntries(['waited', 'request', 'shown'].map((k) => [k, stats(timings.map((t) => t[k]))]));
  const ms = (x) => `${x.toFixed(1)} ms`;
  console.log(`# width slider -> repainted preview, 20 strokes, ${DPI} dpi: median ${ms(total.median)}, 90th percentile ${ms(total.p90)}, max ${ms(total.max)}; medians of its parts: input to request ${ms(parts.waited.median)}, request ${ms(parts.request.median)}, answer to painted ${ms(parts.shown.median)}`);
  if (args.includes('--bench')) writeFileSync(args[args.indexOf('--bench') + 1], JSON.stringify({ total, parts, samples, timings }));
  const { median } = total;
  assert.ok(median < 1000, `median ${median} ms`);
  await assertMatchesSinew('latency');
});
