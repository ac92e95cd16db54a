// The replay page in a real browser (Debian's Chromium, headless, through playwright-core):
// tandem-sim writes the pages of two short runs (the button task with a hand on the flange,
// the polishing with the table, the obstacle and the tank); the test opens each from the
// file system, scrubs the timeline to given times and takes screenshots, and checks
//   - that nothing is fetched and nothing is logged as an error;
//   - that the page's flange, computed by urdf-loader/three.js from the joint angles, is the
//     simulator's (trajectory.csv) to 1e-6 m, on every sample and at the scrubbed times;
//   - that the arm, the world and the plots are drawn: pixels of their colours in their regions
//     (the arm around the projections of its links, the hand's marker at its contact point),
//     the plots' cursors at the timeline's time;
//   - that play advances the time and pause holds it;
// and that the page of the whole polishing run (sim.LeafPolishing's) stays under 10 MB; its
// opening time is printed (a figure, not a bound: the machine is shared).
// Usage: node replay_test.mjs --sim TANDEM_SIM --source REPO --out DIR [--full PAGE.html]
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const { values: args } = parseArgs({
  options: { sim: { type: 'string' }, source: { type: 'string' }, out: { type: 'string' }, full: { type: 'string' },
    chromium: { type: 'string', default: '/usr/bin/chromium' } },
});
for (const k of ['sim', 'source', 'out']) if (!args[k]) throw new Error(`--${k} is required`);

let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
};

// trajectory.csv: the simulator's flange (x, y, z) per sample.
function readTrajectory(file) {
  const [head, ...lines] = readFileSync(file, 'utf8').trim().split('\n');
  const names = head.split(',');
  const col = (n) => { const k = names.indexOf(n); if (k < 0) throw new Error(`${file}: no column ${n}`); return k; };
  const [t, x, y, z] = ['t', 'x', 'y', 'z'].map(col);
  return lines.map((l) => { const v = l.split(',').map(Number); return { t: v[t], p: [v[x], v[y], v[z]] }; });
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

// Pixels of a screenshot that pass `is` within a rectangle.
function count(png, rect, is) {
  let n = 0;
  const x0 = Math.max(0, Math.floor(rect.x)), y0 = Math.max(0, Math.floor(rect.y));
  const x1 = Math.min(png.width, Math.ceil(rect.x + rect.width)), y1 = Math.min(png.height, Math.ceil(rect.y + rect.height));
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const k = 4 * (y * png.width + x);
      if (is(png.data[k], png.data[k + 1], png.data[k + 2])) n += 1;
    }
  }
  return n;
}
const around = (p, half) => ({ x: p.x - half, y: p.y - half, width: 2 * half + 1, height: 2 * half + 1 });
const near = (rgb, tolerance) => (r, g, b) =>
  Math.abs(r - rgb[0]) <= tolerance && Math.abs(g - rgb[1]) <= tolerance && Math.abs(b - rgb[2]) <= tolerance;
const hex = (h) => [parseInt(h.slice(1, 3), 16), parseInt(h.slice(3, 5), 16), parseInt(h.slice(5, 7), 16)];
// The arm's shells are light grey (lit: grey from mid to white); nothing else in the view is.
const armPixel = (r, g, b) => Math.min(r, g, b) >= 110 && Math.max(r, g, b) - Math.min(r, g, b) <= 22;
const hue = (r, g, b) => {
  const mx = Math.max(r, g, b), mn = Math.min(r, g, b);
  if (mx - mn < 1) return { h: 0, s: 0, v: mx };
  let h;
  if (mx === r) h = ((g - b) / (mx - mn)) % 6; else if (mx === g) h = (b - r) / (mx - mn) + 2; else h = (r - g) / (mx - mn) + 4;
  return { h: (h * 60 + 360) % 360, s: (mx - mn) / mx, v: mx };
};
const hued = (lo, hi, sMin, vMin) => (r, g, b) => { const c = hue(r, g, b); return c.h >= lo && c.h <= hi && c.s >= sMin && c.v >= vMin; };
const brown = hued(18, 40, 0.3, 60);       // the table (0x9c7148)
const red = hued(340, 360, 0.6, 120);      // the button's cap (0xd7263d)
const violet = hued(270, 300, 0.35, 60);   // an obstacle (0x8e44ad)
const amber = hued(36, 50, 0.8, 200);      // the hand's marker (0xffb000)
const PLOT = { 'Force (N)': '#1565c0', 'Human authority alpha_h': '#2e7d32', 'Tank energy psi (J)': '#6a1b9a',
  'Controller mode': '#37474f' };
const CURSOR = '#d81b60';

function simulate(name, extra) {
  const out = join(args.out, name);
  execFileSync(args.sim, [...extra, '--no-figures', '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
  return out;
}

async function openPage(browser, file) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 800 }, deviceScaleFactor: 1 });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  const fetched = [];
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url !== pathToFileURL(file).href) { fetched.push(url); return route.abort(); }
    return route.continue();
  });
  await page.goto(pathToFileURL(file).href);
  await page.waitForSelector('body[data-ready=true]', { timeout: 60000 });
  const openMs = Math.round(await page.evaluate(() => window.tandemReplay.openedMs));
  return { page, problems, fetched, openMs };
}

// Scrubs through the slider (as a person drags it) and returns the screenshot and what the page says.
async function scrubTo(page, t) {
  await page.evaluate((value) => {
    const s = document.getElementById('scrub');
    s.value = String(value);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
  const state = await page.evaluate(() => {
    const r = window.tandemReplay;
    return { index: r.index(), time: r.time(), flange: r.flange(), layout: r.layout(),
      link4: r.project(r.pointOn('fr3_link4', [0, 0, 0])), link2: r.project(r.pointOn('fr3_link2', [0, 0, 0])),
      flangePx: r.project(r.flange()) };
  });
  return { state, png: PNG.sync.read(await page.screenshot()) };
}

async function checkRun(browser, name, dir, times, expect) {
  console.log(`\n== ${name}: ${dir}/replay.html`);
  const trajectory = readTrajectory(join(dir, 'trajectory.csv'));
  const { page, problems, fetched, openMs } = await openPage(browser, join(dir, 'replay.html'));
  console.log(`opened in ${openMs} ms`);
  check((await page.evaluate(() => window.tandemReplay.rows)) === trajectory.length,
    `the page has the trajectory's ${trajectory.length} samples`);

  // Every sample: the page's flange from the joint angles against the simulator's.
  const flanges = await page.evaluate((n) => Array.from({ length: n }, (_, i) => window.tandemReplay.flangeAt(i)),
    trajectory.length);
  let worst = 0, at = 0;
  flanges.forEach((p, i) => { const d = distance(p, trajectory[i].p); if (d > worst) { worst = d; at = trajectory[i].t; } });
  check(worst <= 1e-6, `the page's flange equals the simulator's on every sample: largest difference ${worst.toExponential(2)} m (t = ${at} s)`);

  const shots = join(args.out, 'screenshots');
  mkdirSync(shots, { recursive: true });
  const counts = {};
  for (const t of times) {
    const { state, png } = await scrubTo(page, t);
    const file = join(shots, `${name}_t${t}.png`);
    writeFileSync(file, PNG.sync.write(png));
    const row = trajectory.findIndex((r) => r.t > t + 1e-9) - 1;
    const expected = row < 0 ? trajectory.length - 1 : row;
    check(state.index === expected && Math.abs(state.time - t) < 1e-9, `t = ${t} s: the sample shown is ${state.index} (expected ${expected})`);
    const d = distance(state.flange, trajectory[expected].p);
    check(d <= 1e-6, `t = ${t} s: the flange drawn is the simulator's (${d.toExponential(2)} m)`);

    const view = state.layout.view;
    const arm = count(png, view, armPixel);
    check(arm >= 4000, `t = ${t} s: the arm is drawn (${arm} arm pixels in the view)`);
    for (const [what, p] of [['link 2', state.link2], ['link 4', state.link4]]) {
      const n = count(png, around(p, 12), armPixel);
      check(n >= 40, `t = ${t} s: arm pixels around the projection of ${what} (${n})`);
    }
    counts[t] = { violet: count(png, view, violet) };
    if (expect.table) {
      const n = count(png, view, brown);
      check(n >= 20000, `t = ${t} s: the table is drawn (${n} pixels)`);
    }
    if (expect.button) {
      const n = count(png, view, red);
      check(n >= 100, `t = ${t} s: the button is drawn (${n} pixels)`);
    }
    if (expect.handAt && t >= expect.handAt[0] && t <= expect.handAt[1]) {
      const hand = await page.evaluate(() => window.tandemReplay.project(window.tandemReplay.flange()));
      const n = count(png, around(hand, 14), amber);
      check(n >= 60, `t = ${t} s: the hand's marker is drawn at its contact point (${n} pixels)`);
    }
    for (const plot of state.layout.plots) {
      const n = count(png, plot, near(hex(PLOT[plot.title]), 40));
      check(n >= 60, `t = ${t} s: plot "${plot.title}" has its curve (${n} pixels)`);
      const fraction = (plot.cursor.x + plot.cursor.width / 2 - plot.x) / plot.width;
      const wanted = t / trajectory[trajectory.length - 1].t;
      check(Math.abs(fraction - wanted) < 0.01, `t = ${t} s: plot "${plot.title}"'s cursor at ${fraction.toFixed(3)} of its width (expected ${wanted.toFixed(3)})`);
      const c = count(png, plot.cursor.width > 0 ? { ...plot.cursor, x: plot.cursor.x - 1, width: plot.cursor.width + 2 } : plot.cursor, near(hex(CURSOR), 40));
      check(c >= 0.5 * plot.height, `t = ${t} s: plot "${plot.title}"'s cursor is drawn (${c} pixels)`);
    }
  }
  if (expect.obstacle) {
    const [before, after] = expect.obstacle;
    check(counts[after].violet > 3 * counts[before].violet + 50,
      `the obstacle is drawn once detected (${counts[before].violet} violet pixels at ${before} s, ${counts[after].violet} at ${after} s)`);
  }
  // Play moves the time on, pause holds it; the arrow key steps one sample.
  await scrubTo(page, 0);
  await page.click('#play');
  await page.waitForFunction(() => window.tandemReplay.time() > 0.2, null, { timeout: 20000 });
  await page.click('#play');
  const paused = await page.evaluate(() => window.tandemReplay.time());
  await page.waitForTimeout(300);
  check(paused > 0.2 && (await page.evaluate(() => window.tandemReplay.time())) === paused, `play advanced to ${paused.toFixed(2)} s and pause held it`);
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.tandemReplay.time());
  check(Math.abs(stepped - paused - 0.01) < 1e-9, 'the right arrow steps one sample (10 ms)');

  check(fetched.length === 0, `nothing fetched (${fetched.join(', ') || 'none'})`);
  check(problems.length === 0, `no console errors or warnings${problems.length ? ': ' + problems.join('; ') : ''}`);
  await page.close();
}

const browser = await chromium.launch({ executablePath: args.chromium, args: ['--enable-unsafe-swiftshader', '--use-angle=swiftshader'] });
try {
  const scenarios = join(args.source, 'sim/scenarios');
  const button = simulate('button', ['--scenario', join(scenarios, 'button_press.yaml'),
    '--task', join(args.source, 'model/tasks/button_press/task.yaml'), '--seconds', '4']);
  await checkRun(browser, 'button_press', button, [0.5, 2.0, 3.9], { button: true, handAt: [1.2, 3.3] });
  const leaf = simulate('leaf', ['--scenario', join(scenarios, 'leaf_polishing.yaml'), '--seconds', '14']);
  await checkRun(browser, 'leaf_polishing', leaf, [5.0, 13.0], { table: true, obstacle: [5.0, 13.0] });

  if (args.full) {
    const bytes = statSync(args.full).size;
    check(bytes < 10 * 1024 * 1024, `the whole polishing run's page is ${(bytes / 1048576).toFixed(2)} MiB (< 10 MiB)`);
    const times = [];
    for (let k = 0; k < 3; ++k) {
      const { page, problems, openMs } = await openPage(browser, args.full);
      times.push(openMs);
      if (k === 0) check(problems.length === 0, `the whole run's page: no console errors (${problems.join('; ') || 'none'})`);
      await page.close();
    }
    // The whole run at the obstacle (detected at 12 s) and after the tank ran dry (the arm at
    // rest in low impedance): the pictures of the sim README.
    const { page } = await openPage(browser, args.full);
    for (const t of [12.6, 110]) {
      const { png } = await scrubTo(page, t);
      writeFileSync(join(args.out, 'screenshots', `leaf_polishing_full_t${t}.png`), PNG.sync.write(png));
    }
    await page.close();
    times.sort((a, b) => a - b);
    console.log(`the whole polishing run's page opens (navigation to drawn) in ${times.join(', ')} ms; median ${times[1]} ms`);
  }
} finally {
  await browser.close();
}
console.log(failures === 0 ? '\nreplay page: all checks passed' : `\nreplay page: ${failures} checks failed`);
process.exit(failures === 0 ? 0 : 1);
