# Polish a leaf-shaped contour, counter-clockwise, with a light contact force (5 N).
demonstration: demonstration.csv
closed: true
capacity: 2048
placement:
  scale: 1.0
  rpy: [0.0, 0.0, 0.0]          # rad
  translation: [0.65, 0.0, 0.15] # m: where the first sample goes
motion:
  v_th: 0.2
  w_th: 0.02
  k_obs: 0.002
  rho: 0.06
  v_dir: [0.0, 0.0, 0.05]
tank: {psi_low: 10.0, psi_high: 60.0, psi_initial: 40.0}
obstacles:
  - {center: [0.5, 0.1, 0.15], radius: 0.03, active: false}
