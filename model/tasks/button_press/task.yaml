# Press an emergency-stop button (about 15 N) and keep pressing it. The demonstration named
# here is the synthetic sample (model/make_sample_demonstrations.py); the paper's task is
# these parameters on the demonstration taught in simulation (sim/scenarios/
# kinesthetic_button.yaml), placed where it was taught: tandem-codegen --demonstration, as
# the firmware build's taught image and sim/scenarios/button_press.yaml use it.
demonstration: demonstration.csv
closed: false
capacity: 2048
placement:
  start: [0.40, -0.20, 0.32]   # m: the demonstration's own start
  goal: [0.60, 0.20, 0.10]     # m: the demonstration ends on the button's hard stop
# The button as its data sheet gives it (sim/tandem/sim/world/button.hpp models the same one): it gives
# way at 15 N and then pushes back with 11 N; a teaching must reach the first and hold with
# more than the second (tandem-codegen warns).
contact: {snap_force: 15.0, holding_force: 11.0}
motion:
  lambda_linear: 2.0
  lambda_angular: 2.0
  v_th: 0.25
  omega_th: 0.5
  w_th: 0.02
arbitrator: {a: 2.0, b: 2.0, c1: 1.0, c2: 0.5, g_plus: 0.02, g_minus: 0.002}
impedance:
  k_max: [800, 800, 800, 40, 40, 40]
  k_bar: [50, 50, 50, 2, 2, 2]
  d_bar: [14, 14, 14, 2.8, 2.8, 2.8]
  k_w: 0.5
  k_i: 2.0
  integral_limit: 10.0
# The tank is this task's energy budget on the physical port (model/README.md): the 60 s
# scenario (reach, three take-overs, the press, a push on the body) spends 1.8 J on the taught
# demonstration (3.5 J on this sample one), less than the joint friction takes; the dampers
# refill a little. 10 J above psi_low is several runs.
tank: {psi_low: 10.0, psi_high: 30.0, psi_initial: 20.0, psi_resume: 15.0}
reference: {anchor_gain: 2.0}   # 1/s: the reference does not stay behind the robot at the goal
