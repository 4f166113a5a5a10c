// Bundles the editor into OUTDIR (default ../build/web): editor.js (CodeMirror and all, one
// file, nothing fetched at run time), editor.css and index.html.
//   node build.mjs [OUTDIR]
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outdir = resolve(process.argv[2] || join(here, '..', 'build', 'web'));
mkdirSync(outdir, { recursive: true });
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true, format: 'iife', target: 'es2020', minify: true, sourcemap: false,
  outfile: join(outdir, 'editor.js'), logLevel: 'warning',
});
copyFileSync(join(here, 'src', 'editor.css'), join(outdir, 'editor.css'));
copyFileSync(join(here, 'index.html'), join(outdir, 'index.html'));
