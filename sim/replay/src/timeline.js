// The timeline: play/pause, speed and scrubbing over the run's samples.
export function makeTimeline(run, element, onTime) {
  const play = element.querySelector('#play');
  const slider = element.querySelector('#scrub');
  const speed = element.querySelector('#speed');
  const label = element.querySelector('#time');
  slider.min = 0;
  slider.max = run.duration;
  slider.step = run.period_s;
  let t = 0, playing = false, last = null;
  const set = (value) => {
    t = Math.min(Math.max(value, 0), run.duration);
    slider.value = t;
    label.textContent = `${t.toFixed(2)} / ${run.duration.toFixed(2)} s`;
    onTime(t);
  };
  const frame = (now) => {
    if (!playing) return;
    if (last !== null) set(t + ((now - last) / 1000) * Number(speed.value));
    last = now;
    if (t >= run.duration) pause(); else requestAnimationFrame(frame);
  };
  const pause = () => { playing = false; play.textContent = '▶ Play'; };
  play.addEventListener('click', () => {
    if (playing) { pause(); return; }
    if (t >= run.duration) set(0);
    playing = true;
    last = null;
    play.textContent = '❚❚ Pause';
    requestAnimationFrame(frame);
  });
  slider.addEventListener('input', () => set(Number(slider.value)));
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); play.click(); }
    if (e.key === 'ArrowRight') set(t + run.period_s);
    if (e.key === 'ArrowLeft') set(t - run.period_s);
  });
  return { set, time: () => t, pause };
}
