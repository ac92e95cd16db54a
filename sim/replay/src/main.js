// The replay page of a tandem-sim run: the FR3 and the scenario's world in 3-D (three.js),
// a timeline, and the time series with a cursor that follows it. Everything it shows is in
// the page (the run's data in #tandem-run); it fetches nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import 'uplot/dist/uPlot.min.css';
import { readRun } from './run.js';
import { makeRobot } from './robot.js';
import { makeWorld, showWorldAt } from './world.js';
import { makePlots } from './plots.js';
import { makeTimeline } from './timeline.js';

// The camera on the run: the robot's base and everything the flange and the demonstration
// visit, seen from the front right and above, filling the view.
function frame(run, camera, controls) {
  const box = new THREE.Box3(new THREE.Vector3(-0.1, -0.1, 0), new THREE.Vector3(0.1, 0.1, 0.6));
  for (const points of [run.columns.x, run.demonstration]) {
    for (let k = 0; k + 2 < points.length; k += 3) box.expandByPoint(new THREE.Vector3(points[k], points[k + 1], points[k + 2]));
  }
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const direction = new THREE.Vector3(0.9, -1.1, 0.62).normalize();
  const distance = (1.05 * sphere.radius) / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  controls.target.copy(sphere.center);
  camera.position.copy(sphere.center).addScaledVector(direction, distance);
  controls.update();
}

function start() {
  const run = readRun(document.getElementById('tandem-run'));
  document.title = `${run.scenario}: Tandem replay`;
  document.getElementById('title').textContent = `${run.scenario} (${run.controller})`;
  document.getElementById('subtitle').textContent =
    `${run.rows} samples every ${run.period_s * 1000} ms, ${run.duration.toFixed(2)} s simulated on the Simbody FR3`;

  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  view.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b2230);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  frame(run, camera, controls);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x3a3f48, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(1.5, -1.0, 2.5);
  scene.add(sun);
  const grid = new THREE.GridHelper(2.0, 20, 0x3d4657, 0x2c3443);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);

  const robot = makeRobot(run);
  scene.add(robot.object);
  const world = makeWorld(run, scene);
  const plots = makePlots(run, document.getElementById('plots'));

  let index = 0;
  const render = () => renderer.render(scene, camera);
  const pose = (i) => {
    robot.setJoints(run.joints_at(i));
    showWorldAt(run, world, robot, i);
  };
  const timeline = makeTimeline(run, document.getElementById('timeline'), (t) => {
    index = run.indexAt(t + 1e-9);
    pose(index);
    plots.show(index);
    render();
  });
  controls.addEventListener('change', render);

  const resize = () => {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    const p = document.getElementById('plots');
    plots.resize(p.clientWidth - 16, Math.max(80, Math.floor(p.clientHeight / 4) - 26));
    plots.show(index);
    render();
  };
  window.addEventListener('resize', resize);
  resize();
  timeline.set(0);

  // For the browser tests (sim/replay/test) and for a person at the console.
  const box = (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; };
  window.tandemReplay = {
    rows: run.rows,
    // From the navigation's start to the first frame drawn (ms).
    openedMs: performance.now(),
    duration: run.duration,
    seek(t) { timeline.set(t); return index; },
    index: () => index,
    time: () => timeline.time(),
    flange: () => robot.flange(),
    // The page's flange position for sample i (the robot is put back where it was).
    flangeAt(i) {
      pose(i);
      const p = robot.flange();
      pose(index);
      return p;
    },
    pointOn: (link, station) => robot.pointOn(link, station).toArray(),
    // A world point in the page's pixels.
    project(p) {
      const v = new THREE.Vector3(...p).project(camera);
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.x + ((v.x + 1) / 2) * r.width, y: r.y + ((1 - v.y) / 2) * r.height };
    },
    layout: () => ({
      view: box(renderer.domElement),
      plots: plots.charts.map((ch) => ({ title: ch.heading.firstChild.textContent, ...box(ch.u.over),
        cursor: box(ch.cursor) })),
    }),
  };
  document.body.dataset.ready = 'true';
}

try {
  start();
} catch (e) {
  document.getElementById('error').textContent = `The replay could not start: ${e.message}`;
  throw e;
}
