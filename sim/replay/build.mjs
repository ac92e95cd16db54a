// Bundles the replay page (src/) and its libraries (three.js, urdf-loader, uPlot: npm,
// pinned in package-lock.json) into one HTML template; tandem-sim fills in a run's data
// where the template says <!--TANDEM_RUN-->.
// Usage: node sim/replay/build.mjs OUT.html
import { build } from 'esbuild';
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT.html');
  process.exit(2);
}
const result = await build({
  entryPoints: [join(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  write: false,
  outdir: 'bundle',
  logLevel: 'warning',
});
const output = (ext) => {
  const file = result.outputFiles.find((f) => f.path.endsWith(ext));
  if (!file) throw new Error(`esbuild wrote no ${ext} output`);
  return file.text;
};
const script = output('.js');
const style = output('.css') + readFileSync(join(here, 'src/style.css'), 'utf8');
for (const [name, text] of [['script', script], ['style', style]]) {
  if (/<\/(script|style)/i.test(text)) throw new Error(`the bundled ${name} contains a closing tag`);
  if (text.includes('<!--TANDEM_RUN-->')) throw new Error(`the bundled ${name} contains the data placeholder`);
}
const page = readFileSync(join(here, 'src/page.html'), 'utf8')
  .replace('/*TANDEM_STYLE*/', () => style)
  .replace('/*TANDEM_SCRIPT*/', () => script);
if (page.split('<!--TANDEM_RUN-->').length !== 2) throw new Error('src/page.html: one <!--TANDEM_RUN--> expected');
writeFileSync(`${out}.tmp`, page);
renameSync(`${out}.tmp`, out);
console.log(`replay page template: ${out} (${(page.length / 1024).toFixed(0)} KiB)`);
