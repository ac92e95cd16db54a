# The button task's reach with obstacle avoidance on (the paper's Fig. 5): repulsion within
# rho of a detected sphere and guidance along +y and +z (eq 11).
demonstration: ../button_press/demonstration.csv
closed: false
capacity: 2048
placement:
  start: [0.40, -0.20, 0.32]
  goal: [0.60, 0.20, 0.10]
motion:
  lambda_linear: 2.0
  lambda_angular: 2.0
  v_th: 0.25
  omega_th: 0.5
  w_th: 0.02
  k_obs: 0.002
  rho: 0.08
  v_dir: [0.0, 0.05, 0.05]
arbitrator: {a: 2.0, b: 2.0, c1: 1.0, c2: 0.5, g_plus: 0.02, g_minus: 0.002}
impedance:
  k_max: [800, 800, 800, 40, 40, 40]
  k_bar: [50, 50, 50, 2, 2, 2]
  d_bar: [14, 14, 14, 2.8, 2.8, 2.8]
  k_w: 0.5
  k_i: 2.0
  integral_limit: 10.0
# The tank is this task's energy budget on the physical port (model/README.md): the reach
# past the sphere spends 2.0 J (1.9 J on joint friction); 10 J above psi_low is five reaches.
tank: {psi_low: 10.0, psi_high: 30.0, psi_initial: 20.0, psi_resume: 15.0}
obstacles:
  - {center: [0.44, 0.085, 0.28], radius: 0.04, active: true}
