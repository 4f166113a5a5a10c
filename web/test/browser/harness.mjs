// Shared by the browser tests: starts `sinew serve --port 0` and headless Chromium (Debian's,
// driven by playwright-core), and compares the editor's preview with sinew's own render.

import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRequire } from 'node:module';

export const SKIP = 77;
const CHROMIUM = process.env.SINEW_CHROMIUM || '/usr/bin/chromium';

// Arguments: --sinew PATH --web DIR. Exits with SKIP when Chromium or node_modules is missing.
export function options() {
  const args = process.argv.slice(2);
  const get = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
  const sinew = get('--sinew'), web = get('--web');
  if (!existsSync(CHROMIUM)) { console.log(`SKIP: no Chromium at ${CHROMIUM}`); process.exit(SKIP); }
  let playwright;
  try { playwright = createRequire(import.meta.url)('playwright-core'); } catch {
    console.log('SKIP: playwright-core is not installed (run npm ci in web/)'); process.exit(SKIP);
  }
  if (!sinew || !web) throw new Error('usage: --sinew PATH --web DIR');
  return { sinew, web, playwright, tmp: mkdtempSync(join(tmpdir(), 'sinew-editor-')) };
}

// `sinew serve` on a free port; resolves with {url, process} once it says where it listens.
export function startServer(sinew, web) {
  const child = spawn(sinew, ['serve', '--port', '0', '--web', web], { stdio: ['ignore', 'ignore', 'pipe'] });
  return new Promise((resolve, reject) => {
    let seen = '';
    const timer = setTimeout(() => reject(new Error(`sinew serve did not start: ${seen}`)), 15000);
    child.stderr.on('data', (chunk) => {
      seen += chunk;
      const m = /listening on (http:\/\/\S+?\/)/.exec(seen);
      if (m) { clearTimeout(timer); resolve({ url: m[1], process: child }); }
    });
    child.on('exit', (code) => reject(new Error(`sinew serve exited (${code}): ${seen}`)));
  });
}

export async function launch(playwright) {
  return playwright.chromium.launch({ executablePath: CHROMIUM, headless: true, args: ['--no-sandbox'] });
}

// sinew's own render of `program` at `dpi`, as base64 PNG.
export function sinewRender(sinew, tmp, program, dpi, name = 'program') {
  const ps = join(tmp, `${name}.ps`), png = join(tmp, `${name}.png`);
  writeFileSync(ps, program);
  execFileSync(sinew, [`-r${dpi}`, '-dLastPage=1', '-o', png, ps], { stdio: 'pipe' });
  return readFileSync(png).toString('base64');
}

// Waits until the editor has painted an answer to a request made after `since` (page time).
export async function waitRendered(page, since) {
  await page.waitForFunction((t) => window.sinewEditor.renderIdle() && window.sinewEditor.lastPainted >= t, since, { timeout: 20000 });
}

export const now = (page) => page.evaluate(() => performance.now());

// The preview's pixels compared with a PNG: {width, height, differing} (pixels whose RGB differ).
export function comparePreview(page, base64) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const preview = document.getElementById('preview');
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const a = ctx.getImageData(0, 0, c.width, c.height).data;
    if (preview.width !== img.width || preview.height !== img.height) {
      return { width: img.width, height: img.height, differing: -1, previewSize: [preview.width, preview.height] };
    }
    const b = preview.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let differing = 0;
    for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) differing++;
    return { width: img.width, height: img.height, differing };
  }, base64);
}

// How many preview pixels are not white, and a hash of them all.
export function previewInk(page) {
  return page.evaluate(() => {
    const c = document.getElementById('preview');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0, hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) ink++;
      hash = (hash * 31 + d[i] + d[i + 1] * 7 + d[i + 2] * 13) | 0;
    }
    return { ink, hash };
  });
}
