// The tank's books, eq (25): what each command's work costs the tank, and when it is paid.
//
// Two ways to keep them (interpretation.md, "The tank's books"):
// - the held command's work (the physical port's default, held_work.hpp): the work the held
//   torque did over the period that ends at a measurement, paid there (bookPeriod), its
//   period opened when the command goes out (openPeriod);
// - sampled powers (the error port, and the physical port's negative control): each term's
//   power at the sample times dt, the tick's own terms paid by stepTank before zeta is
//   decided, the work that goes out after that (the torque limits' difference, the safe
//   command's ramp) paid by payWork.
// The limits' share of a command is booked in either way by payLimits.
#pragma once

#include <cmath>
#include <cstdint>

#include "tandem/controller_params.hpp"
#include "tandem/controller_state.hpp"
#include "tandem/held_work.hpp"
#include "tandem/robot_model.hpp"
#include "tandem/spatial_spring.hpp"
#include "tandem/tank_step.hpp"
#include "tandem/task_space.hpp"

namespace tandem {
namespace detail {

// The sampled-power books (the error port, and the physical port's negative control): work
// that goes out after the tank decided (the torque limits' difference, the safe command's
// ramp), paid at the sample by payWorkStep (tank_step.hpp). Returns the J it could not pay
// (+inf if not known), to be flagged; psi_low <= psi <= psi_high holds (tank-tick-bounds).
// `flow` and `cap` are the tank_flows.hpp terms it books into.
inline double payWork(const TankParams& tank, double dt, double power, double& psi, double& flow,
                      double& cap) {
  const PaymentOf<double> pay =
      payWorkStep(DoubleArithmetic{}, tank.rule, tank.psi_low, tank.psi_high, psi, dt, power);
  psi = pay.psi_next;
  flow += pay.flow;
  cap += pay.cap;
  return pay.unpaid;
}

// Whether the tick books the held command's work (held_work.hpp) rather than sampled powers.
template <int N>
bool booksHeldWork(const ControllerParams<N>& p) {
  return p.tank.port == TankPort::kPhysical && p.tank.booking == TankBooking::kHeldWork;
}

// The held command's books, at a measurement: the period that ends here, its work paid and
// its account in s.tank_flows (the caller cleared both). `known`: a finite, fresh
// measurement q within the joint limits' margin, at which `terms` are the model's; without
// one, or if the period began without one, the work is not known (kStatusWorkUnknown).
// Once per period: a second call is a no-op.
template <int N>
void bookPeriod(const ControllerParams<N>& p, ControllerState<N>& s, bool known, const JointVector<N>& q,
                const RobotTerms<N>& terms, std::uint32_t& status) {
  if (!s.held.open) return;
  s.held.open = false;
  if (known && s.held.from_known) {
    const double potential = p.gravity_in_command ? terms.gravity_potential : 0.0;
    const double spring =
        s.held.spring_on ? springEnergy(p.impedance.k_bar, terms.flange, s.reference.pose) : 0.0;
    const double work = heldWork(s.held, q, potential, spring);
    const BookingOf<double> b =
        bookWork(DoubleArithmetic{}, p.tank.psi_low, p.tank.psi_high, s.psi, work, p.tank.rule);
    if (std::isfinite(b.unpaid)) {
      s.psi = b.psi_next;
      s.tank_flows = s.planned_flows;
      s.tank_flows.sampling = -work / p.dt - s.planned_flows.sum();
      s.tank_flows.cap = -b.discarded / p.dt;
      s.tank_flows.unpaid = b.unpaid / p.dt;
      s.unpaid_work = b.unpaid;
      if (b.unpaid > 0.0) status |= kStatusWorkUnpaid;
      return;
    }
  }
  status |= kStatusWorkUnknown;
}

// The period that starts with the command `tau` going out at the measurement q (above).
template <int N>
void openPeriod(const ControllerParams<N>& p, ControllerState<N>& s, const JointVector<N>& tau,
                const JointVector<N>& q, const RobotTerms<N>& terms, bool spring_on, double spring_energy) {
  s.held.open = true;
  s.held.from_known = true;
  s.held.tau = tau;
  s.held.q = q;
  s.held.gravity_potential = p.gravity_in_command ? terms.gravity_potential : 0.0;
  s.held.spring_on = spring_on;
  s.held.spring_energy = spring_on ? spring_energy : 0.0;
}

// At a valid measurement (its terms at q): the period that ended here, booked into the
// tick's cleared account. Its work is known where the terms it needs are finite.
template <int N>
void bookEndedPeriod(const ControllerParams<N>& p, ControllerState<N>& s, const JointVector<N>& q,
                     const RobotTerms<N>& terms, std::uint32_t& status) {
  s.tank_flows = TankFlows{};
  s.unpaid_work = 0.0;
  const bool known = std::isfinite(terms.gravity_potential) && allFinite(terms.flange.position) &&
                     allFinite(terms.flange.orientation.coeffs());
  bookPeriod(p, s, known, q, terms, status);
}

// The torque limits' share of the command, `difference` = what went out - what was computed
// (nonzero): its power on qdot (physical port), or on e_dot through Jbar^T, kept as
// s.limiter_wrench (error port). Held work: as sampled, its work booked with the command's
// at the next sample; sampled power: paid now. Returns kStatusLimiterUnpaid if the tank
// could not pay it.
template <int N>
std::uint32_t payLimits(const ControllerParams<N>& p, const TaskSpace<N>& ts, const JointVector<N>& qdot,
                        const Vec6& e_dot, const JointVector<N>& difference, ControllerState<N>& s,
                        TankFlows& flows) {
  double power = 0.0;
  if (p.tank.port == TankPort::kPhysical) {
    power = qdot.dot(difference);  // the full difference on qdot
  } else {
    s.limiter_wrench = applyJbarTransposed(ts, difference);
    power = e_dot.dot(s.limiter_wrench);
  }
  if (booksHeldWork(p)) {
    flows.limiter = -power;
    return 0;
  }
  s.unpaid_work = payWork(p.tank, p.dt, power, s.psi, flows.limiter, flows.cap);
  return s.unpaid_work > 0.0 ? std::uint32_t{kStatusLimiterUnpaid} : std::uint32_t{0};
}

}  // namespace detail
}  // namespace tandem
