# The paper's closed-loop polishing (Figs. 8-9): the leaf-shaped contour, counter-clockwise,
# in light contact (5 N) with a table; at 12 s an obstacle on the contour is detected and
# the arm passes over it (guidance +z) and comes back to the surface. On the physical port
# the tank pays the arm's losses to friction and to the table; it drains from 40 J to its
# lower threshold (psi_low = 10 J; paper: at 55 s) and the arm stops in low impedance
# (sim/README.md, "Fig. 9"). 120 s: the simulated arm loses less than the real one.
name: leaf_polishing
task: ../../model/tasks/leaf_polish/task.yaml
duration: 120
metrics: polish
plant: {armature: 0.1, friction: true, substeps: 1}
sensors:
  wrist: {stddev: [0.05, 0.05, 0.05, 0.002, 0.002, 0.002], cutoff_hz: 24}
  joint_torque: {stddev: 0.02, observer_gain: 150}
table: {height: 0.1497, stiffness: 20000, damping: 200, mu: 0.5, v_eps: 0.005}
obstacles:
  - {center: [0.5, 0.085, 0.15], radius: 0.03, detected_at: 12.0}
