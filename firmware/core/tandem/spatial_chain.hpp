// A serial chain in spatial algebra (world frame, about the world origin, [angular; linear])
// and the two velocity products the controller needs, in O(n):
//
//   C(q, qdot) v = sum_k J_k^T (I_k Jdot_k v + V_k x* I_k J_k v)
//   Jdot(q, qdot) v  at the flange point
//
// J_k is link k's spatial Jacobian, V_k = J_k qdot its velocity, I_k its spatial inertia.
// This C is the one with Mdot - 2C skew-symmetric (Mdot = sum Jdot^T I J + J^T Idot J
// + J^T I Jdot with Idot = V x* I - I V x, so Mdot - 2C = (Jdot^T I J - J^T I Jdot)
// - J^T (V x* I + I V x) J, both skew) and C qdot the Coriolis and centrifugal torques.
// Computed like Newton-Euler with two velocities: W_k = J_k v outwards together with
// A_k = Jdot_k v = sum_j (V_j x S_j) v_j, link forces f_k = I_k A_k + V_k x* I_k W_k, and
// (C v)_j = S_j . (sum_{k >= j} f_k) inwards.
#pragma once

#include "tandem/types.hpp"

namespace tandem {

template <int N>
struct SpatialChain {
  // Zero on construction: a robot model that fills only some fields (no link inertias,
  // say) still gives C v = 0 for what it leaves out.
  // Joint j's motion subspace S_j = [axis; moment]: revolute about z through p:
  // [z; p x z]; prismatic along d: [0; d].
  Vec3 axis[N];
  Vec3 moment[N];
  // Link j (moved by joint j) about the world origin: mass, first moment h = m c,
  // rotational inertia Ibar = I_c - m [c]x^2.
  double mass[N];  // (set by setZero and the robot model)
  Vec3 first_moment[N];
  Mat3 rotational[N];
  // Link velocities V_j = sum_{i <= j} S_i qdot_i: angular, and linear at the world origin.
  Vec3 angular[N];
  Vec3 linear[N];
  Vec3 flange;  // the flange point (world)

  SpatialChain() { setZero(); }
  void setZero() {
    for (int j = 0; j < N; ++j) {
      axis[j] = moment[j] = first_moment[j] = angular[j] = linear[j] = Vec3::Zero();
      rotational[j] = Mat3::Zero();
      mass[j] = 0.0;
    }
    flange.setZero();
  }
};

// Fills the link velocities from qdot (call after axis and moment are set).
template <int N, class Vector>
void chainVelocities(SpatialChain<N>& c, const Vector& qdot) {
  Vec3 w = Vec3::Zero(), vo = Vec3::Zero();
  for (int j = 0; j < N; ++j) {
    w += c.axis[j] * qdot[j];
    vo += c.moment[j] * qdot[j];
    c.angular[j] = w;
    c.linear[j] = vo;
  }
}

// C(q, qdot) v and Jdot v (at the flange, [linear; angular]) for one joint-space v.
template <int N, class Vector>
void chainProducts(const SpatialChain<N>& c, const Vector& v, Vector& coriolis_v, Vec6& jacobian_dot_v) {
  Vec3 fn[N], ff[N];  // link forces: moment about the origin, force
  Vec3 ww = Vec3::Zero(), wv = Vec3::Zero(), aw = Vec3::Zero(), av = Vec3::Zero();  // W, A
  for (int j = 0; j < N; ++j) {
    const Vec3& w = c.angular[j];
    const Vec3& vo = c.linear[j];
    ww += c.axis[j] * v[j];
    wv += c.moment[j] * v[j];
    aw += w.cross(c.axis[j]) * v[j];  // (V_j x S_j) v_j
    av += (w.cross(c.moment[j]) + vo.cross(c.axis[j])) * v[j];
    const double m = c.mass[j];
    const Vec3& h = c.first_moment[j];
    const Vec3 lw = c.rotational[j] * ww + h.cross(wv);  // I_j W_j
    const Vec3 lv = m * wv - h.cross(ww);
    fn[j] = c.rotational[j] * aw + h.cross(av) + w.cross(lw) + vo.cross(lv);  // I A + V x* (I W)
    ff[j] = m * av - h.cross(aw) + w.cross(lv);
  }
  Vec3 n = Vec3::Zero(), f = Vec3::Zero();
  for (int j = N - 1; j >= 0; --j) {
    n += fn[j];
    f += ff[j];
    coriolis_v[j] = c.axis[j].dot(n) + c.moment[j].dot(f);
  }
  // d/dt of (W_lin + W_ang x p) with v held: A_lin + A_ang x p + W_ang x pdot.
  const Vec3& p = c.flange;
  const Vec3 pdot = c.linear[N - 1] + c.angular[N - 1].cross(p);
  jacobian_dot_v << av + aw.cross(p) + ww.cross(pdot), aw;
}

}  // namespace tandem
