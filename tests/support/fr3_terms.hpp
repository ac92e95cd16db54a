// The generated FR3's terms behind a plain function, so that test files built with
// exceptions (Simbody's) do not instantiate the core's templates (whose exception edges
// would count as uncovered branches). Built without exceptions in fr3_terms.cpp.
#pragma once

#include "tandem/robot_model.hpp"

namespace tandem::test {

struct Fr3Terms {
  JointMatrix<7> link_inertia;  // M without the generated model's rotor inertia
  JointVector<7> coriolis_qdot;
  JointVector<7> gravity;
  TaskJacobian<7> jacobian;
};

Fr3Terms fr3Terms(const JointVector<7>& q, const JointVector<7>& qdot);
RobotLimits<7> fr3Limits();
double fr3Gravity();

}  // namespace tandem::test
