// The run as tandem-sim embeds it in the page (sim/replay_page.cpp writes it): the scenario's
// world, the URDF, and one row per trajectory sample (every period_s) in flat columns.
export function readRun(element) {
  const run = JSON.parse(element.textContent);
  if (run.format !== 'tandem-replay 1') throw new Error(`replay data: unknown format "${run.format}"`);
  const c = run.columns;
  const rows = c.t.length;
  for (const [name, width] of Object.entries({ q: run.joints.length, x: 3, x_ref: 3, f_human: 3 })) {
    if (c[name].length !== rows * width) throw new Error(`replay data: column ${name} has ${c[name].length} values, not ${rows} x ${width}`);
  }
  return {
    ...run,
    rows,
    duration: rows > 0 ? c.t[rows - 1] : 0,
    // The last sample at or before t.
    indexAt(t) {
      let lo = 0, hi = rows - 1;
      if (rows === 0 || t <= c.t[0]) return 0;
      if (t >= c.t[hi]) return hi;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (c.t[mid] <= t) lo = mid; else hi = mid;
      }
      return lo;
    },
    vec(name, i) { const v = c[name]; return [v[3 * i], v[3 * i + 1], v[3 * i + 2]]; },
    joints_at(i) { const n = run.joints.length; return c.q.slice(n * i, n * i + n); },
  };
}

// The controller's mode from its status word: what a person watching the arm needs to know.
export const MODES = ['tracking', 'low impedance (tank depleted)', 'safe state'];
export function modeOf(run, status) {
  if (status & run.status_bits['safe state']) return 2;
  if (status & run.status_bits['tank depleted']) return 1;
  return 0;
}
