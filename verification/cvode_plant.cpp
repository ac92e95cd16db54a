#include "tandem/verification/cvode_plant.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::verification {

namespace {
constexpr int kStates = 18;  // q (6), qdot (6); error port: supplied, |environment|, |controller|;
                             // physical port: the same three
}

struct CvodePlant::Impl {
  const plants::Gantry<6>& robot;
  const Environment& environment;
  HeldInput input;
  double t_start = 0.0;  // the interval's sample time
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abs_tol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  SUNNonlinearSolver fixed_point = nullptr;
  void* cvode = nullptr;
  double relative = 0.0;
  long rhs = 0;
  double residual = 0.0;  // PlantEnergy::integration_residual

  double kinetic() const {
    const Eigen::Map<const JointVector<6>> q(N_VGetArrayPointer(y)), qdot(N_VGetArrayPointer(y) + 6);
    RobotTerms<6> terms;
    robot.computeTerms(q, qdot, terms);
    return 0.5 * qdot.dot(terms.inertia * qdot);
  }
  // The gravity potential P(q) (g = dP/dq), evaluated, not integrated.
  double potential() const {
    const Eigen::Map<const JointVector<6>> q(N_VGetArrayPointer(y));
    RobotTerms<6> terms;
    robot.computeTerms(q, JointVector<6>::Zero(), terms);
    return terms.gravity_potential;
  }

  Impl(const plants::Gantry<6>& r, const Environment& e) : robot(r), environment(e) {}

  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (fixed_point != nullptr) SUNNonlinSolFree(fixed_point);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (abs_tol != nullptr) N_VDestroy(abs_tol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  // ydot = f(t, y): the arm's dynamics and the energy integrands.
  void derivative(double t, const double* s, double* ds) {
    ++rhs;
    const Eigen::Map<const JointVector<6>> q(s), qdot(s + 6);
    RobotTerms<6> terms;
    robot.computeTerms(q, qdot, terms);
    JointVector<6> coriolis;
    Vec6 jdot_qdot;
    chainProducts(terms.chain, JointVector<6>(qdot), coriolis, jdot_qdot);
    const Vec6 twist = terms.jacobian * qdot;
    const EnvironmentWrench w = environment.evaluate(t, terms.flange.position, twist);
    const Vec6 w_env = w.human + w.contact;
    const JointVector<6> qddot =
        terms.inertia.llt().solve(input.tau + terms.jacobian.transpose() * w_env - coriolis - terms.gravity);
    const Vec6 e_dot = twist - (input.reference_twist + (t - t_start) * input.reference_acceleration);
    for (int i = 0; i < 6; ++i) {
      ds[i] = qdot[i];
      ds[6 + i] = qddot[i];
    }
    const double p_env = e_dot.dot(w_env);
    ds[12] = p_env;
    ds[13] = std::fabs(p_env);
    ds[14] = std::fabs(e_dot.dot(input.task_wrench));
    const double p_physical = twist.dot(w_env);  // qdot^T J^T w_env
    ds[15] = p_physical;
    ds[16] = std::fabs(p_physical);
    ds[17] = std::fabs(qdot.dot(input.tau - terms.gravity));
  }
};

namespace {

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* impl = static_cast<CvodePlant::Impl*>(user);
  impl->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  for (int i = 0; i < kStates; ++i) {
    if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) return 1;  // recoverable: CVODE retries smaller
  }
  return 0;
}

void require(int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE: ") + call + " failed with flag " + std::to_string(flag));
}

}  // namespace

CvodePlant::CvodePlant(const plants::Gantry<6>& robot, const Environment& environment,
                       const CvodeTolerances& tol, CvodeMethod method)
    : impl_(std::make_unique<Impl>(robot, environment)) {
  Impl& m = *impl_;
  require(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = N_VNew_Serial(kStates, m.context);
  m.abs_tol = N_VNew_Serial(kStates, m.context);
  double* a = N_VGetArrayPointer(m.abs_tol);
  for (int i = 0; i < kStates; ++i) a[i] = i < 6 ? tol.position : i < 12 ? tol.velocity : tol.energy;
  N_VConst(0.0, m.y);
  m.relative = tol.relative;
  m.cvode = CVodeCreate(method == CvodeMethod::kAdams ? CV_ADAMS : CV_BDF, m.context);
  if (m.cvode == nullptr) throw std::runtime_error("CVODE: CVodeCreate failed");
  require(CVodeInit(m.cvode, rightHandSide, 0.0, m.y), "CVodeInit");
  require(CVodeSVtolerances(m.cvode, m.relative, m.abs_tol), "CVodeSVtolerances");
  require(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  if (method == CvodeMethod::kAdams) {
    m.fixed_point = SUNNonlinSol_FixedPoint(m.y, 0, m.context);  // no Anderson acceleration
    if (m.fixed_point == nullptr) throw std::runtime_error("CVODE: SUNNonlinSol_FixedPoint failed");
    require(CVodeSetNonlinearSolver(m.cvode, m.fixed_point), "CVodeSetNonlinearSolver");
  } else {
    m.matrix = SUNDenseMatrix(kStates, kStates, m.context);
    m.solver = SUNLinSol_Dense(m.y, m.matrix, m.context);
    require(CVodeSetLinearSolver(m.cvode, m.solver, m.matrix), "CVodeSetLinearSolver");
  }
  require(CVodeSetMaxNumSteps(m.cvode, 100000), "CVodeSetMaxNumSteps");
}

CvodePlant::~CvodePlant() = default;

void CvodePlant::reset(double t0, const JointVector<6>& q, const JointVector<6>& qdot) {
  double* s = N_VGetArrayPointer(impl_->y);
  for (int i = 0; i < kStates; ++i) s[i] = 0.0;
  impl_->residual = 0.0;
  for (int i = 0; i < 6; ++i) {
    s[i] = q[i];
    s[6 + i] = qdot[i];
  }
  t_ = t0;
}

void CvodePlant::advance(double dt, const HeldInput& input) {
  Impl& m = *impl_;
  m.input = input;
  m.t_start = t_;
  const double t_end = t_ + dt;
  require(CVodeReInit(m.cvode, t_, m.y), "CVodeReInit");
  require(CVodeSetStopTime(m.cvode, t_end), "CVodeSetStopTime");
  const double* s = N_VGetArrayPointer(m.y);
  const JointVector<6> q0 = q();
  const double kinetic0 = m.kinetic(), gravity0 = m.potential(), supplied0 = s[15];
  double t = t_;
  require(CVode(m.cvode, t_end, m.y, &t, CV_NORMAL), "CVode");
  t_ = t_end;
  m.residual += std::fabs(m.kinetic() - kinetic0 - input.tau.dot(q() - q0) + (m.potential() - gravity0) -
                          (s[15] - supplied0));
}

JointVector<6> CvodePlant::q() const {
  return Eigen::Map<const JointVector<6>>(N_VGetArrayPointer(impl_->y));
}
JointVector<6> CvodePlant::qdot() const {
  return Eigen::Map<const JointVector<6>>(N_VGetArrayPointer(impl_->y) + 6);
}
PlantEnergy CvodePlant::energy() const {
  const double* s = N_VGetArrayPointer(impl_->y);
  return {s[12], s[13], s[14], s[15], s[16], s[17], impl_->potential(), impl_->residual};
}
long CvodePlant::rhsEvaluations() const { return impl_->rhs; }

}  // namespace tandem::verification
