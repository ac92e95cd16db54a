# Kinesthetic teaching of the button press, as the paper recorded its demonstrations: the
# arm in guiding mode (gravity compensated, light joint damping, no controller) with its
# rotations locked, as a Franka's guiding mode can lock them (the demonstrator guides the
# position; the tool stays as it was). A hand on the flange guides it from the ready posture
# over the button in one smooth motion, without stopping on the way (a pause in a
# demonstration is a pause in its reproduction), straight down onto the button from 4.5 cm
# above it, through the snap to the hard stop, and keeps pressing in to about 14 N (a hand
# of 2500 N/m whose aim reaches 7 mm below the stop as the recording stops, when the hand
# begins to let go: the hold ends deeper than the stop's rebound after the snap, so that no
# later sample of the hold lies above an earlier one).
# It is recorded as a demonstration in the model/ format (recorded_demonstration.csv in
# --out), with the wrist sensor's force; button_press.yaml is reproduced from it.
name: kinesthetic_button
task: ../../model/tasks/button_press/task.yaml
duration: 9
metrics: teaching
guiding: {damping: 1.0, rotation_stiffness: 40, rotation_damping: 4}
record: {file: recorded_demonstration.csv, period: 0.005}
plant: {armature: 0.1, friction: true, substeps: 1}
sensors:
  wrist: {stddev: [0.05, 0.05, 0.05, 0.002, 0.002, 0.002], cutoff_hz: 24}
button: {top: [0.6, 0.2, 0.115], radius: 0.03, f_peak: 15, d_peak: 0.012, f_snap: 11, d_snap: 0.0125, d_stop: 0.015,
         k_stop: 5000, c_stop: 50}
human:
  - kind: drag
    link: 7
    station: [0, 0, 0.107]
    start: 0.5
    end: 8.5
    travel: 1.0
    smooth: true
    stiffness: 2500
    damping: 60
    waypoints: [[0.40, -0.20, 0.32], [0.52, 0.05, 0.22], [0.60, 0.20, 0.16], [0.60, 0.20, 0.093]]
