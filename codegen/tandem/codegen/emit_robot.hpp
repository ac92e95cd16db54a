// Emits a robot's dynamics as fixed-size, straight-line C++ (one block per joint and link,
// constants folded in, no loop over a joint list, no heap, no virtual calls): a class that
// is a robot model of the core (robot_model.hpp): computeTerms gives the flange pose, the
// geometric Jacobian, M(q), g(q), its potential P(q) and the spatial chain from which the core's
// chainProducts (spatial_chain.hpp) computes C(q, qdot) v (Mdot - 2C skew-symmetric) and Jdot v; limits.
//
// World-frame spatial algebra about the origin: joint j's axis S_j = [z_j; p_j x z_j], link
// k's inertia (m_k, h_k = m_k c_k, Ibar_k = R_k I_k R_k^T - m_k [c_k]x^2); composite bodies
// inwards give M_ij = S_i . Ic_j S_j (i <= j) and g_j = -S_j . (weight of the composite j).
#pragma once

#include <string>

#include "tandem/codegen/robot_description.hpp"

namespace tandem::codegen {

constexpr double kStandardGravity = 9.81;  // m/s^2, along -z of the base

// The header text; `class_name` must be a C++ identifier; `source_name` and `sha256` go
// into the banner.
std::string emitRobot(const RobotDescription& robot, const std::string& class_name,
                      const std::string& source_name, const std::string& sha256);

}  // namespace tandem::codegen
