#include "support/fr3_terms.hpp"

#include "support/chain_matrices.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

namespace tandem::test {

Fr3Terms fr3Terms(const JointVector<7>& q, const JointVector<7>& qdot) {
  const robots::Fr3 fr3;
  RobotTerms<7> t;
  fr3.computeTerms(q, qdot, t);
  Fr3Terms out;
  out.link_inertia = t.inertia - robots::Fr3::kArmature * JointMatrix<7>::Identity();
  out.coriolis_qdot = coriolisTimesQdot(t, qdot);
  out.gravity = t.gravity;
  out.jacobian = t.jacobian;
  return out;
}

RobotLimits<7> fr3Limits() { return robots::Fr3().limits(); }

double fr3Gravity() { return robots::Fr3::kGravity; }

}  // namespace tandem::test
