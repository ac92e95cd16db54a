// The FR3 from the URDF (urdf-loader): its joint frames as the simulator's, and, since the
// URDF has no meshes, simple shapes along the links: a housing on every joint axis and a
// bar from each link's origin to the next joint (an L where the offset is not along an axis).
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';

export const ARM_COLOUR = 0xdde1e6;  // the links (light grey, as the FR3's shells)
export const JOINT_COLOUR = 0x55606e;  // the joint housings' caps
export const TOOL_COLOUR = 0x2b2f36;  // the tool up to the flange point

function bar(from, to, radius, material) {
  const d = new THREE.Vector3().subVectors(to, from);
  const length = d.length();
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 24), material);
  mesh.position.copy(from).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
  return mesh;
}

export function makeRobot(run) {
  const robot = new URDFLoader().parse(run.urdf);
  const shell = new THREE.MeshLambertMaterial({ color: ARM_COLOUR });
  const cap = new THREE.MeshLambertMaterial({ color: JOINT_COLOUR });
  const tool = new THREE.MeshLambertMaterial({ color: TOOL_COLOUR });
  for (const joint of Object.values(robot.joints)) {
    joint.ignoreLimits = true;  // the page shows what the simulator did, limits or not
    const parent = joint.parent;  // the parent link's frame
    const offset = joint.position.clone();
    const isFlange = joint.child && joint.child.name === run.flange_link;
    if (offset.lengthSq() > 1e-12) {
      if (isFlange) {
        parent.add(bar(new THREE.Vector3(), offset, 0.022, tool));
      } else {
        // Along x, then y, then z of the parent's frame: the FR3's offsets are L-shaped.
        let from = new THREE.Vector3();
        for (const axis of ['x', 'y', 'z']) {
          if (Math.abs(offset[axis]) < 1e-9) continue;
          const to = from.clone();
          to[axis] = offset[axis];
          parent.add(bar(from, to, 0.055, shell));
          from = to;
        }
      }
    }
    if (joint.jointType === 'revolute' || joint.jointType === 'continuous') {
      const wrist = ['fr3_joint5', 'fr3_joint6', 'fr3_joint7'].includes(joint.name);
      const r = wrist ? 0.048 : 0.062;
      const housing = new THREE.Mesh(new THREE.CylinderGeometry(r, r, 2.1 * r, 32), shell);
      housing.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), joint.axis.clone().normalize());
      joint.add(housing);  // the joint's frame: at its origin, turning with its child
      const end = new THREE.Mesh(new THREE.CylinderGeometry(0.8 * r, 0.8 * r, 2.1 * r + 0.002, 32), cap);
      end.quaternion.copy(housing.quaternion);
      joint.add(end);
    }
  }
  // The base: a plate under link 0.
  const base = new THREE.Mesh(new THREE.CylinderGeometry(0.11, 0.12, 0.04, 40), shell);
  base.rotation.x = Math.PI / 2;
  base.position.z = 0.02;
  robot.add(base);

  const flange = robot.links[run.flange_link];
  if (!flange) throw new Error(`replay data: the URDF has no link ${run.flange_link}`);
  for (const name of run.joints) {
    if (!robot.joints[name]) throw new Error(`replay data: the URDF has no joint ${name}`);
  }
  const position = new THREE.Vector3();
  return {
    object: robot,
    setJoints(q) {
      run.joints.forEach((name, k) => robot.joints[name].setJointValue(q[k]));
      robot.updateMatrixWorld(true);
    },
    // The flange's position (world) for the joints last set.
    flange() { return flange.getWorldPosition(position).toArray(); },
    // A point given in a link's frame, in the world.
    pointOn(link, station) {
      const l = robot.links[link];
      if (!l) throw new Error(`replay data: the URDF has no link ${link}`);
      return l.localToWorld(new THREE.Vector3(...station));
    },
  };
}
