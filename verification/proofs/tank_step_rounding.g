# The rounding error of one tank step (firmware/core/src/energy_tank.cpp, stepTank) in
# binary64 with round to nearest, over the validated ranges: psi in [0.1, 100] J, dt in
# [1e-4, 1e-2] s, P_in in [0, 1e4] W, P_u in [-1e4, 1e4] W. The code computes
#   inflow = dt * (gamma * P_in)               (gamma in {0, 1}: gamma * P_in is exact)
#   candidate = psi + (inflow - dt * P_u)      (the tank after a normal tick, zeta = 1)
#   kept = psi + inflow                        (after a refused one, zeta = 0)
# each operation rounded; the cap at psi_high is exact. BOUND (substituted by
# tank_step_rounding.sh from verification/tandem/verification/rounding_bounds.hpp, where the suite reads it) is
# what is claimed for both against the exact values; gamma = 0 makes inflow an exact 0,
# which the ranges cover (P_in = 0).
@rnd = float<ieee_64, ne>;
psi = rnd(psi_in);
dt = rnd(dt_in);
pin = rnd(pin_in);
pu = rnd(pu_in);
inflow rnd= dt * pin;
drawn rnd= dt * pu;
net rnd= inflow - drawn;
candidate rnd= psi + net;
kept rnd= psi + inflow;
Candidate = psi + (dt * pin - dt * pu);
Kept = psi + dt * pin;

{ psi in [0.1, 100] /\ dt in [1e-4, 1e-2] /\ pin in [0, 1e4] /\ pu in [-1e4, 1e4]
  -> |candidate - Candidate| <= BOUND /\ |kept - Kept| <= BOUND }

# The error splits into the three roundings of the candidate's operations.
candidate - Candidate -> (candidate - (psi + net)) + ((net - (inflow - drawn)) + ((inflow - dt * pin) - (drawn - dt * pu)));
