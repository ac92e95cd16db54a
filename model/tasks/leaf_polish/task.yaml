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
# The paper's tank (Fig. 9): 40 J at the start, psi_low = 10 J. On the physical port it pays
# the arm's losses to joint friction and to the table (0.31 W here, the paper's 0.55 W), so
# the budget of 30 J lasts about 97 s of polishing; then the arm stops in low impedance,
# and stays in it until psi is back at psi_resume.
tank: {psi_low: 10.0, psi_high: 60.0, psi_initial: 40.0, psi_resume: 20.0}
obstacles:
  - {center: [0.5, 0.1, 0.15], radius: 0.03, active: false}
# The tool stays on a stiff surface, so a tool-side force error (c2 |w_ref - w_s| of eq 17)
# is a contact transient, not a hand: at the default 0.5 the re-contacts after the obstacle
# pass (up to 50 N of error) peak at 20 N, at 0.05 at 7.6 N (sim/README.md). A hand takes
# over by grasping the arm (c1 |w_s - w_est|, unchanged).
arbitrator: {c2: 0.05}
# The guidance (+z) lifts the reference over the obstacle; back on the surface the
# generator's z velocity is zero, so without a pull the reference stays up and its spring
# cancels the 5 N (contact lost). 0.3 1/s brings it down in seconds and keeps the lead
# that overcomes the table's friction (2 1/s holds the arm back: 2 loops in 120 s).
reference: {anchor_gain: 0.3}
