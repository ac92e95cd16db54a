// The task-space plant integrated by SUNDIALS CVODE:
//   M(q) qddot + C(q, qdot) qdot + g(q) = tau + J^T w_env          (eq 20 through J)
// with the controller's torque held between samples (zero-order hold). The integrator is
// re-initialized at every sample (the held input is discontinuous there) and stops
// exactly on it. Its method (CvodeMethod): Adams-Moulton with fixed-point iteration, or BDF
// with a dense Newton solver. Alongside the state it integrates the energy supplied on the
// port of the paper's claim, the integral of e_dot^T w_env with e_dot = xi_dot -
// xi_dot_ref(t) (the reference's twist moving with its held acceleration, as the controller
// advances it), the energy supplied on the robot's physical port, the integral of
// qdot^T J^T w_env, and the energy throughputs that scale the check's relative tolerance.
#pragma once

#include <memory>

#include "tandem/plants/gantry.hpp"
#include "tandem/verification/environment.hpp"

namespace tandem::verification {

// The plant is not stiff at the sample rate: the controller's stiffness and damping reach it
// only through the held torque, and the surface's spring (1e4 N/m) on the arm's kilograms
// rings at tens of radians per second. Adams with fixed-point iteration needs no Jacobian;
// BDF's Newton solver forms a difference-quotient Jacobian (18 right-hand sides) and its LU
// at every re-initialization, i.e. every sample: about 2.5 times the work per run for the
// same tolerances.
enum class CvodeMethod { kAdams, kBdf };

struct CvodeTolerances {
  double relative = 1e-10;
  double position = 1e-12;  // m, rad
  double velocity = 1e-10;  // m/s, rad/s
  double energy = 1e-12;    // J
};

// Held over one sample interval.
struct HeldInput {
  JointVector<6> tau = JointVector<6>::Zero();
  Vec6 reference_twist = Vec6::Zero();         // xi_dot_ref at the sample [linear; angular]
  Vec6 reference_acceleration = Vec6::Zero();  // xi_ddot_ref, held: xi_dot_ref(t) = twist + (t - t_k) a
  Vec6 task_wrench = Vec6::Zero();             // the controller's task wrench (throughput only)
};

struct PlantEnergy {
  double supplied = 0.0;                       // int e_dot^T w_env dt             (the error port)
  double environment_absolute = 0.0;           // int |e_dot^T w_env| dt
  double controller_absolute = 0.0;            // int |e_dot^T w_task| dt
  double physical_supplied = 0.0;              // int qdot^T J^T w_env dt          (the physical port)
  double physical_environment_absolute = 0.0;  // int |qdot^T J^T w_env| dt
  double physical_controller_absolute = 0.0;   // int |qdot^T (tau - g(q))| dt
  double gravity_potential = 0.0;              // P(q) at the state (g = dP/dq), evaluated
  // The integrator's energy error, summed over the intervals: each interval's residual of
  // the arm's energy balance d/dt 1/2 qdot^T M qdot = qdot^T (tau + J^T w_env - g), i.e.
  // |dT - tau^T dq + dP - dS_physical| with tau held and P evaluated at the states (0 for an
  // exact integrator, whatever the controller does; a posteriori, so the check's allowance
  // need not guess it).
  double integration_residual = 0.0;
};

class CvodePlant {
 public:
  CvodePlant(const plants::Gantry<6>& robot, const Environment& environment,
             const CvodeTolerances& tolerances, CvodeMethod method = CvodeMethod::kAdams);
  ~CvodePlant();
  CvodePlant(const CvodePlant&) = delete;
  CvodePlant& operator=(const CvodePlant&) = delete;

  void reset(double t0, const JointVector<6>& q, const JointVector<6>& qdot);
  // Integrates to t + dt with `input` held. Throws std::runtime_error on a CVODE failure.
  void advance(double dt, const HeldInput& input);

  double time() const { return t_; }
  JointVector<6> q() const;
  JointVector<6> qdot() const;
  PlantEnergy energy() const;
  long rhsEvaluations() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
};

}  // namespace tandem::verification
