#include "tandem_codegen/emit_robot.hpp"

#include "tandem_codegen/output.hpp"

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
    o << "    const double c" << s << " = std::cos(q[" << i << "]), s" << s << " = std::sin(q[" << i
      << "]);\n"
      << "    Mat3 r" << s << ";\n"
      << "    r" << s << ".col(0) = c" << s << " * a" << s << ".col(0) + s" << s << " * a" << s
      << ".col(1);\n"
      << "    r" << s << ".col(1) = c" << s << " * a" << s << ".col(1) - s" << s << " * a" << s
      << ".col(0);\n"
      << "    r" << s << ".col(2) = a" << s << ".col(2);\n"
      << "    " << axis_out << " = a" << s << ".col(2);\n";
  } else {
    o << "    const Mat3 r" << s << " = a" << s << " * Eigen::AngleAxisd(q[" << i << "], " << vec(j.axis)
      << ").toRotationMatrix();\n"
      << "    " << axis_out << " = a" << s << " * " << vec(j.axis) << ";\n";
  }
}

// M(q), the Coriolis and centrifugal vector C(q, qdot) qdot, g(q) and the flange Jacobian:
// the set KDL's solvers compute. Spatial algebra in the world frame about its origin, so
// that body inertias add without transforms: body k is (m, h = m c, Ibar = I_c - m [c]x^2),
// joint j's motion subspace S_j = [z_j; p_j x z_j]. M by composite rigid bodies
// (M_ij = S_i . Ic_j S_j), g from the composite weights, C qdot by Newton-Euler with zero
// joint accelerations.
void emitDynamics(std::ostringstream& o, const RobotDescription& robot) {
  const int n = static_cast<int>(robot.joints.size());
  o << "  // M(q), C(q, qdot) qdot, g(q) and J(q) (the set orocos-KDL's solvers compute).\n"
    << "  void computeDynamics(const JointVector<kJoints>& q, const JointVector<kJoints>& qd, "
       "JointMatrix<kJoints>& inertia,\n"
    << "                       JointVector<kJoints>& coriolis, JointVector<kJoints>& gravity,\n"
    << "                       TaskJacobian<kJoints>& jacobian) const {\n"
    << "    Vec3 z[kJoints], p[kJoints], zt[kJoints];  // axes, origins, p x z\n"
    << "    double m[kJoints];\n"
    << "    Vec3 h[kJoints], fn[kJoints], ff[kJoints];  // first moments; Newton-Euler forces\n"
    << "    Mat3 ib[kJoints];                            // Ibar about the world origin\n";
  std::string r_prev = "", p_prev = "Vec3::Zero()";
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[static_cast<size_t>(i)];
    const std::string s = std::to_string(i);
    o << "    // joint " << i + 1 << "\n";
    emitJointFrame(o, j, i, r_prev, p_prev, "z[" + s + "]");
    o << "    p[" << i << "] = p" << s << ";\n"
      << "    zt[" << i << "] = p" << s << ".cross(z[" << i << "]);\n"
      << "    {\n"
      << "      const Vec3 c = p" << s << " + r" << s << " * " << vec(j.body.com) << ";\n"
      << "      m[" << i << "] = " << num(j.body.mass) << ";\n"
      << "      h[" << i << "] = m[" << i << "] * c;\n"
      << "      const Mat3 cx = skew(c);\n"
      << "      ib[" << i << "] = r" << s << " * " << mat(j.body.inertia) << " * r" << s
      << ".transpose() - m[" << i << "] * cx * cx;\n"
      << "    }\n";
    r_prev = "r" + s;
    p_prev = "p" + s;
  }
  o << "    // Newton-Euler with zero joint accelerations: velocities and bias accelerations out.\n"
    << "    Vec3 w = Vec3::Zero(), vo = Vec3::Zero(), aw = Vec3::Zero(), ao = Vec3::Zero();\n";
  for (int i = 0; i < n; ++i) {
    const std::string s = std::to_string(i);
    o << "    w += z[" << s << "] * qd[" << s << "];\n"
      << "    vo += zt[" << s << "] * qd[" << s << "];\n"
      << "    aw += w.cross(z[" << s << "]) * qd[" << s << "];\n"
      << "    ao += (w.cross(zt[" << s << "]) + vo.cross(z[" << s << "])) * qd[" << s << "];\n"
      << "    {\n"
      << "      const Vec3 lw = ib[" << s << "] * w + h[" << s << "].cross(vo);  // momentum I v\n"
      << "      const Vec3 lv = m[" << s << "] * vo - h[" << s << "].cross(w);\n"
      << "      fn[" << s << "] = ib[" << s << "] * aw + h[" << s
      << "].cross(ao) + w.cross(lw) + vo.cross(lv);\n"
      << "      ff[" << s << "] = m[" << s << "] * ao - h[" << s << "].cross(aw) + w.cross(lv);\n"
      << "    }\n";
  }
  o << "    // Composite bodies in: M, g and C qdot.\n"
    << "    const Vec3 g0(0.0, 0.0, -kGravity);\n"
    << "    double mc = 0.0;\n    Vec3 hc = Vec3::Zero(), nc = Vec3::Zero(), fc = Vec3::Zero();\n"
    << "    Mat3 ic = Mat3::Zero();\n";
  for (int i = n - 1; i >= 0; --i) {
    const std::string s = std::to_string(i);
    o << "    mc += m[" << s << "];\n    hc += h[" << s << "];\n    ic += ib[" << s << "];\n"
      << "    nc += fn[" << s << "];\n    ff[" << s << "] += (" << (i == n - 1 ? "Vec3::Zero()" : "fc")
      << ");\n"
      << "    fc = ff[" << s << "];\n"
      << "    coriolis[" << s << "] = z[" << s << "].dot(nc) + zt[" << s << "].dot(fc);\n"
      << "    gravity[" << s << "] = -(z[" << s << "].dot(hc.cross(g0)) + zt[" << s << "].dot(mc * g0));\n"
      << "    {\n"
      << "      const Vec3 top = ic * z[" << s << "] + hc.cross(zt[" << s << "]);  // Ic S\n"
      << "      const Vec3 bottom = mc * zt[" << s << "] - hc.cross(z[" << s << "]);\n";
    for (int k = 0; k <= i; ++k) {
      o << "      inertia(" << k << ", " << s << ") = z[" << k << "].dot(top) + zt[" << k
        << "].dot(bottom);\n";
      if (k != i) o << "      inertia(" << s << ", " << k << ") = inertia(" << k << ", " << s << ");\n";
    }
    o << "    }\n";
  }
  o << "    const Vec3 pf = " << p_prev << " + " << r_prev << " * " << vec(robot.flange_position) << ";\n";
  for (int c = 0; c < n; ++c) {
    o << "    jacobian.col(" << c << ") << z[" << c << "].cross(pf - p[" << c << "]), z[" << c << "];\n";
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
    << " revolute joints; dynamics as in codegen/tandem_codegen/emit_robot.hpp.\n"
    << "#pragma once\n\n#include <cmath>\n\n#include \"tandem/robot_model.hpp\"\n#include "
       "\"tandem/so3.hpp\"\n\n"
    << "namespace tandem::robots {\n\n"
    << "class " << class_name << " {\n public:\n  static constexpr int kJoints = " << n << ";\n"
    << "  static constexpr double kGravity = " << num(kStandardGravity) << ";\n\n"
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
    << "  const RobotLimits<kJoints>& limits() const { return limits_; }\n\n"
    << "  void computeTerms(const JointVector<kJoints>& q, const JointVector<kJoints>& qd,\n"
    << "                    RobotTerms<kJoints>& t) const {\n"
    << "    Eigen::Matrix<double, 3, kJoints> z, p, zd, pd;  // joint axes, origins and their rates\n"
    << "    t.inertia.setZero();\n    t.coriolis.setZero();\n    t.gravity.setZero();\n";
  std::string r_prev = "Mat3::Identity()", p_prev = "Vec3::Zero()", w_prev = "Vec3::Zero()",
              v_prev = "Vec3::Zero()";
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[static_cast<size_t>(i)];
    const std::string s = std::to_string(i);
    o << "\n    // joint " << i + 1 << ": " << j.name << "\n";
    emitJointFrame(o, j, i, i == 0 ? "" : r_prev, p_prev, "z.col(" + s + ")");
    o << "    p.col(" << i << ") = p" << s << ";\n"
      << "    const Vec3 v" << s << " = " << v_prev
      << (i ? " + " + w_prev + ".cross(p" + s + " - " + p_prev + ")" : "")
      << ";  // velocity of the joint origin\n"
      << "    const Vec3 w" << s << " = " << w_prev << " + z.col(" << i << ") * qd[" << i << "];\n"
      << "    zd.col(" << i << ") = w" << s << ".cross(z.col(" << i << "));\n"
      << "    pd.col(" << i << ") = v" << s << ";\n";
    // The link this joint moves.
    const int k = i + 1;
    o << "    {  // link " << k << ": m = " << num(j.body.mass) << " kg\n"
      << "      const Vec3 com = p" << s << " + r" << s << " * " << vec(j.body.com) << ";\n"
      << "      const Vec3 vcom = v" << s << " + w" << s << ".cross(com - p" << s << ");\n"
      << "      const Mat3 inertia = r" << s << " * " << mat(j.body.inertia) << " * r" << s
      << ".transpose();\n"
      << "      Eigen::Matrix<double, 3, " << k << "> jv, jvd;\n";
    for (int c = 0; c < k; ++c) {
      o << "      jv.col(" << c << ") = z.col(" << c << ").cross(com - p.col(" << c << "));\n"
        << "      jvd.col(" << c << ") = zd.col(" << c << ").cross(com - p.col(" << c << ")) + z.col(" << c
        << ").cross(vcom - pd.col(" << c << "));\n";
    }
    o << "      const auto jw = z.leftCols<" << k << ">();\n"
      << "      const auto jwd = zd.leftCols<" << k << ">();\n"
      << "      const double m = " << num(j.body.mass) << ";\n"
      << "      t.inertia.topLeftCorner<" << k << ", " << k
      << ">() += m * jv.transpose() * jv + jw.transpose() * inertia * jw;\n"
      << "      t.coriolis.topLeftCorner<" << k << ", " << k << ">() +=\n"
      << "          m * jv.transpose() * jvd + jw.transpose() * (inertia * jwd + skew(w" << s
      << ") * inertia * jw);\n"
      << "      t.gravity.head<" << k << ">() += (m * kGravity) * jv.row(2).transpose();\n"
      << "    }\n";
    r_prev = "r" + s;
    p_prev = "p" + s;
    w_prev = "w" + s;
    v_prev = "v" + s;
  }
  o << "\n    // The flange.\n"
    << "    const Vec3 pf = " << p_prev << " + " << r_prev << " * " << vec(robot.flange_position) << ";\n"
    << "    const Vec3 vf = " << v_prev << " + " << w_prev << ".cross(pf - " << p_prev << ");\n"
    << "    t.flange.position = pf;\n"
    << "    t.flange.orientation = Quat("
    << (isIdentity(robot.flange_rotation) ? r_prev : r_prev + " * " + mat(robot.flange_rotation)) << ");\n";
  for (int c = 0; c < n; ++c) {
    o << "    t.jacobian.col(" << c << ") << z.col(" << c << ").cross(pf - p.col(" << c << ")), z.col(" << c
      << ");\n"
      << "    t.jacobian_dot.col(" << c << ") << zd.col(" << c << ").cross(pf - p.col(" << c << ")) + z.col("
      << c << ").cross(vf - pd.col(" << c << ")), zd.col(" << c << ");\n";
  }
  o << "  }\n\n";
  emitDynamics(o, robot);
  o << " private:\n  RobotLimits<kJoints> limits_;\n};\n\n}  // namespace tandem::robots\n";
  return o.str();
}

}  // namespace tandem::codegen
