#include "tandem/codegen/emit_robot.hpp"

#include "tandem/codegen/output.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace tandem::codegen {
namespace {

std::string num(double v) { return cppDouble(v); }

std::string vec(const Vec3& v) { return "Vec3(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

std::string mat(const Mat3& m) {
  std::string s = "(Mat3() << ";
  for (int i = 0; i < 9; ++i) s += (i ? ", " : "") + num(m(i / 3, i % 3));
  return s + ").finished()";
}

bool isIdentity(const Mat3& m) { return (m - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-15; }

// `r` times a constant matrix, column by column, with the constant's zeros and ones folded
// (joint origins are mostly quarter turns: then this is a signed permutation of columns).
std::string timesConstant(const std::string& r, const Mat3& c, int column) {
  std::string e;
  for (int k = 0; k < 3; ++k) {
    const double v = c(k, column);
    if (v == 0.0) continue;
    const std::string col = r + ".col(" + std::to_string(k) + ")";
    if (v == 1.0) {
      e += (e.empty() ? "" : " + ") + col;
    } else if (v == -1.0) {
      e += (e.empty() ? "-" : " - ") + col;
    } else {
      e += (e.empty() ? "" : " + ") + num(v) + " * " + col;
    }
  }
  return e.empty() ? "Vec3::Zero()" : "Vec3(" + e + ")";
}

// Joint i's frame: a_i = R_{i-1} R_origin, its origin p_i, its link's rotation r_i (about
// the joint axis) and the axis in the world, written to `axis_out`. `r_prev` empty: the base.
void emitJointFrame(std::ostringstream& o, const RobotJoint& j, int i, const std::string& r_prev,
                    const std::string& p_prev, const std::string& axis_out) {
  const std::string s = std::to_string(i);
  if (r_prev.empty()) {
    o << "    const Mat3 a" << s << " = " << mat(j.origin_rotation) << ";\n"
      << "    const Vec3 p" << s << " = " << vec(j.origin_position) << ";\n";
  } else {
    o << "    Mat3 a" << s << ";\n";
    for (int c = 0; c < 3; ++c)
      o << "    a" << s << ".col(" << c << ") = " << timesConstant(r_prev, j.origin_rotation, c) << ";\n";
    o << "    const Vec3 p" << s << " = " << p_prev << " + " << r_prev << " * " << vec(j.origin_position)
      << ";\n";
  }
  if ((j.axis - Vec3::UnitZ()).norm() < 1e-15) {
    o << "    double c" << s << ", s" << s << ";\n"
      << "    sinCos(q[" << i << "], s" << s << ", c" << s << ");\n"
      << "    Mat3 r" << s << ";\n"
      << "    r" << s << ".col(0) = c" << s << " * a" << s << ".col(0) + s" << s << " * a" << s
      << ".col(1);\n"
      << "    r" << s << ".col(1) = c" << s << " * a" << s << ".col(1) - s" << s << " * a" << s
      << ".col(0);\n"
      << "    r" << s << ".col(2) = a" << s << ".col(2);\n"
      << "    " << axis_out << " = a" << s << ".col(2);\n";
  } else {
    o << "    const Mat3 r" << s << " = a" << s << " * axisRotation(" << vec(j.axis) << ", q[" << i << "]);\n"
      << "    " << axis_out << " = a" << s << " * " << vec(j.axis) << ";\n";
  }
}

// Everything RobotTerms holds, in spatial algebra in the world frame about its origin, so
// that body inertias add without transforms: body k is (m, h = m c, Ibar = I_c - m [c]x^2),
// joint j's motion subspace S_j = [z_j; p_j x z_j]. M by composite rigid bodies
// (M_ij = S_i . Ic_j S_j), g from the composite weights, the flange pose and Jacobian, and
// the chain (axes, link inertias and velocities) from which the core's chainProducts gives
// C(q, qdot) v and Jdot v.
void emitTerms(std::ostringstream& o, const RobotDescription& robot) {
  const int n = static_cast<int>(robot.joints.size());
  o << "  void computeTerms(const JointVector<kJoints>& q, const JointVector<kJoints>& qd,\n"
    << "                    RobotTerms<kJoints>& t) const {\n"
    << "    SpatialChain<kJoints>& ch = t.chain;\n"
    << "    Vec3 p[kJoints];  // joint origins\n";
  std::string r_prev = "", p_prev = "Vec3::Zero()";
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[static_cast<size_t>(i)];
    const std::string s = std::to_string(i);
    o << "    // joint " << i + 1 << ": " << j.name << "\n";
    emitJointFrame(o, j, i, r_prev, p_prev, "ch.axis[" + s + "]");
    o << "    p[" << i << "] = p" << s << ";\n"
      << "    ch.moment[" << i << "] = p" << s << ".cross(ch.axis[" << i << "]);\n"
      << "    {  // link " << i + 1 << ": m = " << num(j.body.mass) << " kg\n"
      << "      const Vec3 c = p" << s << " + r" << s << " * " << vec(j.body.com) << ";\n"
      << "      ch.mass[" << i << "] = " << num(j.body.mass) << ";\n"
      << "      ch.first_moment[" << i << "] = ch.mass[" << i << "] * c;\n"
      << "      // Ibar = R I R^T - m [c]x^2 = R I R^T + m ((c . c) 1 - c c^T), symmetric.\n"
      << "      const Mat3 ri = r" << s << " * " << mat(j.body.inertia) << ";\n"
      << "      const double mcc = ch.mass[" << i << "] * c.squaredNorm();\n"
      << "      Mat3& ib = ch.rotational[" << i << "];\n";
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        o << "      ib(" << a << ", " << b << ") = ri.row(" << a << ").dot(r" << s << ".row(" << b
          << ")) - ch.mass[" << i << "] * (c[" << a << "] * c[" << b << "])" << (a == b ? " + mcc" : "")
          << ";\n";
        if (a != b) o << "      ib(" << b << ", " << a << ") = ib(" << a << ", " << b << ");\n";
      }
    }
    o << "    }\n";
    r_prev = "r" + s;
    p_prev = "p" + s;
  }
  o << "    chainVelocities(ch, qd);\n"
    << "    // Composite bodies inwards: M and g.\n"
    << "    const Vec3 g0(0.0, 0.0, -kGravity);\n"
    << "    double mc = 0.0;\n    Vec3 hc = Vec3::Zero();\n    Mat3 ic = Mat3::Zero();\n";
  for (int i = n - 1; i >= 0; --i) {
    const std::string s = std::to_string(i);
    o << "    mc += ch.mass[" << s << "];\n    hc += ch.first_moment[" << s << "];\n    ic += ch.rotational["
      << s << "];\n"
      << "    t.gravity[" << s << "] = -(ch.axis[" << s << "].dot(hc.cross(g0)) + ch.moment[" << s
      << "].dot(mc * g0));\n"
      << "    {\n"
      << "      const Vec3 top = ic * ch.axis[" << s << "] + hc.cross(ch.moment[" << s << "]);  // Ic S\n"
      << "      const Vec3 bottom = mc * ch.moment[" << s << "] - hc.cross(ch.axis[" << s << "]);\n";
    for (int k = 0; k <= i; ++k) {
      o << "      t.inertia(" << k << ", " << s << ") = ch.axis[" << k << "].dot(top) + ch.moment[" << k
        << "].dot(bottom)" << (k == i && robot.armature > 0.0 ? " + kArmature" : "") << ";\n";
      if (k != i) o << "      t.inertia(" << s << ", " << k << ") = t.inertia(" << k << ", " << s << ");\n";
    }
    o << "    }\n";
  }
  o << "    t.gravity_potential = -g0.dot(hc);  // P(q) of all links, g = dP/dq (0 at z = 0)\n";
  o << "    // The flange.\n"
    << "    const Vec3 pf = " << p_prev << " + " << r_prev << " * " << vec(robot.flange_position) << ";\n"
    << "    ch.flange = pf;\n"
    << "    t.flange.position = pf;\n"
    << "    t.flange.orientation = Quat("
    << (isIdentity(robot.flange_rotation) ? r_prev : r_prev + " * " + mat(robot.flange_rotation)) << ");\n";
  for (int c = 0; c < n; ++c) {
    o << "    t.jacobian.col(" << c << ") << ch.axis[" << c << "].cross(pf - p[" << c << "]), ch.axis[" << c
      << "];\n";
  }
  o << "  }\n\n";
}

}  // namespace

std::string emitRobot(const RobotDescription& robot, const std::string& class_name,
                      const std::string& source_name, const std::string& sha256) {
  const int n = static_cast<int>(robot.joints.size());
  std::ostringstream o;
  o << "// Generated by tandem-codegen from " << source_name << "\n// (input SHA-256 " << sha256
    << "). Do not edit.\n"
    << "// Robot '" << robot.name << "': " << n
    << " revolute joints; dynamics as in codegen/tandem/codegen/emit_robot.hpp.\n"
    << "#pragma once\n\n#include <cmath>\n\n#include \"tandem/elementary.hpp\"\n#include "
       "\"tandem/robot_model.hpp\"\n#include "
       "\"tandem/so3.hpp\"\n\n"
    << "namespace tandem::robots {\n\n"
    << "class " << class_name << " {\n public:\n  static constexpr int kJoints = " << n << ";\n"
    << "  static constexpr double kGravity = " << num(kStandardGravity) << ";\n"
    << "  static constexpr double kArmature = " << num(robot.armature)
    << ";  // rotor inertia on M's diagonal (kg m^2)\n\n"
    << "  " << class_name << "() {\n";
  auto list = [&](auto get) {
    std::string s;
    for (int j = 0; j < n; ++j) s += (j ? ", " : "") + num(get(robot.joints[static_cast<size_t>(j)]));
    return s;
  };
  o << "    limits_.q_lower << " << list([](const RobotJoint& j) { return j.lower; }) << ";\n"
    << "    limits_.q_upper << " << list([](const RobotJoint& j) { return j.upper; }) << ";\n"
    << "    limits_.qdot_max << " << list([](const RobotJoint& j) { return j.velocity; }) << ";\n"
    << "    limits_.tau_max << " << list([](const RobotJoint& j) { return j.effort; }) << ";\n"
    << "    limits_.dtau_max.setConstant(" << num(robot.torque_rate) << ");\n  }\n\n"
    << "  const RobotLimits<kJoints>& limits() const { return limits_; }\n\n";
  emitTerms(o, robot);
  o << " private:\n  RobotLimits<kJoints> limits_;\n};\n\n}  // namespace tandem::robots\n";
  return o.str();
}

}  // namespace tandem::codegen
