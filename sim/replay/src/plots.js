// The time series that matter for a shared-autonomy run (uPlot), each with a cursor at the
// timeline's time and the values there: the force and its reference, the human's authority
// alpha_h, the tank's energy psi with psi_low, and the controller's mode.
import uPlot from 'uplot';
import { MODES, modeOf } from './run.js';

export const PLOT_COLOURS = {
  force: '#1565c0',
  forceReference: '#ef6c00',
  human: '#f9a825',
  alpha: '#2e7d32',
  psi: '#6a1b9a',
  psiLow: '#c62828',
  mode: '#37474f',
};

// One plot: its series over t, and `readout(i)`, its values at sample i beside its title.
function chart(container, title, series, data, readout, options = {}) {
  const box = document.createElement('section');
  box.className = 'plot';
  const heading = document.createElement('h2');
  heading.textContent = title;
  const values = document.createElement('span');
  values.className = 'readout';
  heading.append(values);
  box.append(heading);
  container.append(box);
  const u = new uPlot({
    width: 400,
    height: 120,
    legend: { show: false },
    cursor: { drag: { x: false, y: false }, points: { show: false } },
    scales: { x: { time: false }, ...(options.scales || {}) },
    axes: [{ size: 28 }, { size: 52, ...(options.yAxis || {}) }],
    series: [{}, ...series],
  }, data, box);
  const cursor = document.createElement('div');
  cursor.className = 'timeline-cursor';
  u.over.append(cursor);
  return { u, heading, cursor, show: (i) => { values.textContent = `  ${readout(i)}`; } };
}

export function makePlots(run, container) {
  const c = run.columns;
  const t = Float64Array.from(c.t);
  const mode = Float64Array.from(c.status, (s) => modeOf(run, s));
  const psiLow = new Float64Array(t.length).fill(run.psi_low);
  const charts = [
    chart(container, 'Force (N)', [
      { label: '|f_s| measured', stroke: PLOT_COLOURS.force, width: 1.5 },
      { label: '|f_ref| reference', stroke: PLOT_COLOURS.forceReference, width: 1.5, dash: [6, 3] },
      { label: '|f_h| human', stroke: PLOT_COLOURS.human, width: 1 },
    ], [t, Float64Array.from(c.f_s), Float64Array.from(c.f_ref), Float64Array.from(c.f_human_norm)],
    (i) => `${c.f_s[i].toFixed(2)} / ref ${c.f_ref[i].toFixed(2)} / human ${c.f_human_norm[i].toFixed(1)}`),
    chart(container, 'Human authority alpha_h', [
      { label: 'alpha_h', stroke: PLOT_COLOURS.alpha, width: 1.5 },
    ], [t, Float64Array.from(c.alpha_h)], (i) => c.alpha_h[i].toFixed(3), { scales: { y: { range: [-0.05, 1.05] } } }),
    chart(container, 'Tank energy psi (J)', [
      { label: 'psi', stroke: PLOT_COLOURS.psi, width: 1.5 },
      { label: 'psi_low', stroke: PLOT_COLOURS.psiLow, width: 1, dash: [4, 4] },
    ], [t, Float64Array.from(c.psi), psiLow], (i) => `${c.psi[i].toFixed(2)} J (psi_low ${run.psi_low} J)`, { scales: { y: { range: (u, lo, hi) => [0, Math.max(hi, run.psi_low) * 1.08] } } }),
    chart(container, 'Controller mode', [
      { label: 'mode', stroke: PLOT_COLOURS.mode, width: 1.5, paths: uPlot.paths.stepped({ align: 1 }) },
    ], [t, mode],
    // A guiding scenario has no controller: the interface compensates gravity, the hand guides.
    run.controller === 'guiding' ? () => 'guiding mode (no controller)' : (i) => MODES[mode[i]], {
      scales: { y: { range: [-0.3, 2.3] } },
      yAxis: { splits: [0, 1, 2], values: (u, v) => v.map((x) => ['track', 'low Z', 'safe'][x] ?? '') },
    }),
  ];
  return {
    charts,
    resize(width, height) {
      for (const ch of charts) ch.u.setSize({ width, height });
    },
    // The cursors and readouts at sample i.
    show(i) {
      for (const ch of charts) {
        ch.cursor.style.left = `${ch.u.valToPos(t[i], 'x')}px`;
        ch.show(i);
      }
    },
  };
}
