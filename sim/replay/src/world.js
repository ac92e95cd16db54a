// The scenario's world as the simulator had it (sim/world): the table, the button with its
// travel, the obstacle spheres (drawn faint until their detection time), the human's points
// of contact with the force of the hands; and the paths: the demonstration as placed for
// the run, the flange's path so far, the reference and its trail.
import * as THREE from 'three';

export const COLOURS = {
  table: 0x9c7148,
  button: 0xd7263d,
  buttonHousing: 0xe8c547,
  obstacle: 0x8e44ad,
  demonstration: 0x27ae60,
  flangePath: 0x1e88e5,
  reference: 0xff2bd6,
  hand: 0xffb000,
};

function line(points, colour, dashed) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  const material = dashed
    ? new THREE.LineDashedMaterial({ color: colour, dashSize: 0.01, gapSize: 0.006 })
    : new THREE.LineBasicMaterial({ color: colour });
  const l = new THREE.Line(geometry, material);
  if (dashed) l.computeLineDistances();
  return l;
}

export function makeWorld(run, scene) {
  const w = run.world;
  const c = run.columns;
  const parts = {};
  if (w.table) {
    const top = new THREE.Mesh(new THREE.BoxGeometry(0.65, 0.8, 0.03),  // clear of the base
      new THREE.MeshLambertMaterial({ color: COLOURS.table }));
    top.position.set(0.575, 0.0, w.table.height - 0.015);
    scene.add(top);
    parts.table = top;
  }
  if (w.button) {
    const b = w.button;
    // The housing below the travel, and the cap that moves down by the travel.
    const housingHeight = 0.04;
    const housing = new THREE.Mesh(new THREE.CylinderGeometry(b.radius * 1.3, b.radius * 1.4, housingHeight, 40),
      new THREE.MeshLambertMaterial({ color: COLOURS.buttonHousing }));
    housing.rotation.x = Math.PI / 2;
    housing.position.set(b.top[0], b.top[1], b.top[2] - b.d_stop - housingHeight / 2);
    const cap = new THREE.Mesh(new THREE.CylinderGeometry(b.radius, b.radius, b.d_stop, 40),
      new THREE.MeshLambertMaterial({ color: COLOURS.button }));
    cap.rotation.x = Math.PI / 2;
    scene.add(housing, cap);
    parts.button = { cap, top: b.top, height: b.d_stop };
  }
  parts.obstacles = w.obstacles.map((o) => {
    const material = new THREE.MeshLambertMaterial({ color: COLOURS.obstacle, transparent: true });
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 40, 24), material);
    scene.add(mesh);
    return { mesh, material, o };
  });
  // The hands: a marker on the point of contact and an arrow of the hands' force.
  parts.hands = w.hands.map((h) => {
    const marker = new THREE.Mesh(new THREE.SphereGeometry(0.022, 20, 12),
      new THREE.MeshBasicMaterial({ color: COLOURS.hand, depthTest: false }));
    marker.renderOrder = 2;  // seen through the arm: the hand is on its other side as often as not
    scene.add(marker);
    return { marker, h };
  });
  parts.arrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, COLOURS.hand, 0.03, 0.02);
  for (const m of [parts.arrow.line.material, parts.arrow.cone.material]) m.depthTest = false;
  parts.arrow.line.renderOrder = parts.arrow.cone.renderOrder = 2;
  scene.add(parts.arrow);

  scene.add(line(run.demonstration, COLOURS.demonstration, true));
  // The flange's path (the simulator's positions), drawn up to the current sample.
  parts.flangePath = line(c.x, COLOURS.flangePath, false);
  scene.add(parts.flangePath);
  parts.referenceTrail = line(c.x_ref, COLOURS.reference, false);
  parts.referenceTrail.material.transparent = true;
  parts.referenceTrail.material.opacity = 0.45;
  scene.add(parts.referenceTrail);
  parts.reference = new THREE.Mesh(new THREE.SphereGeometry(0.012, 20, 12),
    new THREE.MeshBasicMaterial({ color: COLOURS.reference }));
  scene.add(parts.reference);
  return parts;
}

// The world at sample i (time t), the robot already posed there.
export function showWorldAt(run, parts, robot, i) {
  const c = run.columns;
  const t = c.t[i];
  if (parts.button) {
    const travel = c.button_travel[i];
    const { cap, top, height } = parts.button;
    cap.position.set(top[0], top[1], top[2] - travel - height / 2);
  }
  for (const { mesh, material, o } of parts.obstacles) {
    mesh.position.set(o.center[0] + t * o.velocity[0], o.center[1] + t * o.velocity[1], o.center[2] + t * o.velocity[2]);
    const detected = t >= o.detected_at;
    material.opacity = detected ? 0.9 : 0.18;  // faint until the controller knows of it
    material.depthWrite = detected;
  }
  const f = new THREE.Vector3(...run.vec('f_human', i));
  let shown = false;
  for (const { marker, h } of parts.hands) {
    const active = t >= h.start && t <= h.end;
    marker.visible = active;
    if (!active) continue;
    const p = robot.pointOn(h.link, h.station);
    marker.position.copy(p);
    if (!shown && f.length() > 0.2) {  // 2 cm per newton, at the first active hand
      parts.arrow.position.copy(p);
      parts.arrow.setDirection(f.clone().normalize());
      const length = Math.min(0.02 * f.length(), 0.4);
      parts.arrow.setLength(length, Math.min(0.04, 0.4 * length), Math.min(0.025, 0.25 * length));
      shown = true;
    }
  }
  parts.arrow.visible = shown;
  parts.flangePath.geometry.setDrawRange(0, i + 1);
  parts.referenceTrail.geometry.setDrawRange(0, i + 1);
  parts.reference.position.set(...run.vec('x_ref', i));
}
