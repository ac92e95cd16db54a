// The matrices behind chainProducts, column by column (C e_j and Jdot e_j): for tests
// that compare with references which give matrices.
#pragma once

#include "tandem/robot_model.hpp"

namespace tandem::test {

template <int N>
void chainMatrices(const SpatialChain<N>& chain, JointMatrix<N>& coriolis, TaskJacobian<N>& jacobian_dot) {
  for (int j = 0; j < N; ++j) {
    JointVector<N> c;
    Vec6 jd;
    chainProducts(chain, JointVector<N>(JointVector<N>::Unit(j)), c, jd);
    coriolis.col(j) = c;
    jacobian_dot.col(j) = jd;
  }
}

template <int N>
JointVector<N> coriolisTimesQdot(const RobotTerms<N>& t, const JointVector<N>& qdot) {
  JointVector<N> c;
  Vec6 jd;
  chainProducts(t.chain, qdot, c, jd);
  return c;
}

}  // namespace tandem::test
