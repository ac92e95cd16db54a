// Emits a robot's dynamics as fixed-size, straight-line C++ (one block per joint and link,
// constants folded in, no loop over a joint list, no heap, no virtual calls): a class that
// is a robot model of the core (robot_model.hpp): flange pose, geometric Jacobian and its
// derivative, M(q), C(q, qdot) consistent with Mdot - 2C skew-symmetric, g(q), limits.
//
// Per link i with centre of mass c_i, mass m_i and world inertia I_i = R_i I R_i^T:
//   M = sum m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i
//   C = sum m_i Jv_i^T dJv_i + Jw_i^T I_i dJw_i + Jw_i^T [w_i]x I_i Jw_i
//   g = sum m_i g0 Jv_i^T e_z
// with Jv_i[:, j] = z_j x (c_i - p_j), Jw_i[:, j] = z_j for the joints j before link i.
#pragma once

#include <string>

#include "tandem_codegen/robot_description.hpp"

namespace tandem::codegen {

constexpr double kStandardGravity = 9.81;  // m/s^2, along -z of the base

// The header text; `class_name` must be a C++ identifier; `source_name` and `sha256` go
// into the banner.
std::string emitRobot(const RobotDescription& robot, const std::string& class_name,
                      const std::string& source_name, const std::string& sha256);

}  // namespace tandem::codegen
