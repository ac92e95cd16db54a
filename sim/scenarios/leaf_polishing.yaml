# The paper's closed-loop polishing (Figs. 8-9): the leaf-shaped contour, counter-clockwise,
# in light contact (5 N) with a table; at 12 s an obstacle on the contour is detected and
# the arm passes over it (guidance +z) and comes back to the surface. The paper's tank drains
# to its lower threshold (psi_low = 10 J) at 55 s; here it gains from the dampers instead
# (sim/README.md, "Fig. 9").
name: leaf_polishing
task: ../../model/tasks/leaf_polish/task.yaml
duration: 80
metrics: polish
plant: {armature: 0.1, friction: true, substeps: 1}
sensors:
  wrist: {stddev: [0.05, 0.05, 0.05, 0.002, 0.002, 0.002], cutoff_hz: 24}
  joint_torque: {stddev: 0.02, observer_gain: 150}
table: {height: 0.1497, stiffness: 20000, damping: 200, mu: 0.5, v_eps: 0.005}
obstacles:
  - {center: [0.5, 0.085, 0.15], radius: 0.03, detected_at: 12.0}
