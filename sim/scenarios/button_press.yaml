# The paper's button-press experiment (Figs. 6-7): the robot reaches for an emergency-stop
# button and presses it (15 N, snap-through), while a human repeatedly takes over: three
# times a hand grasps the flange, guides it elsewhere and lets go, and the robot resumes
# from there; later, while the robot presses, the human pushes on its body (link 4, the
# flange side of the wrist sensor), and the robot gives way and comes back to press again.
# The demonstration is taught first, as the paper's was (kinesthetic_button.yaml: the arm
# in guiding mode, a hand pressing the button through its snap), and the task is
# reproduced on the recording at its own start and goal with the task file's parameters
# (tandem-sim --task model/tasks/button_press/task.yaml: on the synthetic sample instead).
name: button_press
task: ../../model/tasks/button_press/task.yaml
teaching: kinesthetic_button.yaml
duration: 60
metrics: button
plant: {armature: 0.1, friction: true, substeps: 1}
sensors:
  # the wrist filter matches the observer's bandwidth (150 / 2 pi Hz): both see a contact alike
  wrist: {stddev: [0.05, 0.05, 0.05, 0.002, 0.002, 0.002], cutoff_hz: 24}
  joint_torque: {stddev: 0.02, observer_gain: 150}
# the hard stop is rubber (5000 N/m): a stiff one (5e4 N/m) made each impact a force error
# large enough for eq (17) to hand authority to the human, and the robot let go
button: {top: [0.6, 0.2, 0.115], radius: 0.03, f_peak: 15, d_peak: 0.012, f_snap: 11, d_snap: 0.0125, d_stop: 0.015,
         k_stop: 5000, c_stop: 50}
human:
  - {kind: drag, link: 7, station: [0, 0, 0.107], start: 1.0, end: 3.5, offset: [0.0, -0.12, 0.08]}
  - {kind: drag, link: 7, station: [0, 0, 0.107], start: 7.0, end: 9.5, offset: [-0.12, -0.05, 0.10]}
  - {kind: drag, link: 7, station: [0, 0, 0.107], start: 14.0, end: 16.5, offset: [0.05, -0.15, 0.08]}
  - {kind: drag, link: 4, station: [0, 0, 0], start: 44, end: 46, offset: [0, 0.05, 0], stiffness: 300, damping: 30, travel: 0.3}
