# The paper's obstacle avoidance (Fig. 5): the reach of the button task with a sphere on its
# path, detected from the start; the task's guidance direction (eq 11) points along +y and
# +z, so the arm passes the sphere on that side and goes on to the goal. The same run
# without the sphere gives the unobstructed path length (compare_unobstructed).
name: obstacle_avoidance
task: ../../model/tasks/obstacle_reach/task.yaml
duration: 12
metrics: obstacle
compare_unobstructed: true
plant: {armature: 0.1, friction: true, substeps: 1}
sensors:
  wrist: {stddev: [0.05, 0.05, 0.05, 0.002, 0.002, 0.002], cutoff_hz: 24}
  joint_torque: {stddev: 0.02, observer_gain: 150}
button: {top: [0.6, 0.2, 0.115], radius: 0.03, f_peak: 15, d_peak: 0.012, f_snap: 11, d_snap: 0.0125, d_stop: 0.015}
obstacles:
  - {center: [0.44, 0.085, 0.28], radius: 0.04, detected_at: 0.0}
