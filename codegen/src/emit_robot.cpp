#include "tandem_codegen/emit_robot.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace tandem::codegen {
namespace {

std::string num(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s(buf);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string vec(const Vec3& v) { return "Vec3(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

std::string mat(const Mat3& m) {
  std::string s = "(Mat3() << ";
  for (int i = 0; i < 9; ++i) s += (i ? ", " : "") + num(m(i / 3, i % 3));
  return s + ").finished()";
}

bool isIdentity(const Mat3& m) { return (m - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-15; }

// M(q), the Coriolis and centrifugal vector C(q, qdot) qdot, g(q) and the flange Jacobian:
// the set KDL's solvers compute, for comparison. The bias accelerations (Jdot qdot) of every
// link come recursively, so the vector costs O(n^2), not the matrix's O(n^3).
void emitDynamics(std::ostringstream& o, const RobotDescription& robot) {
  const int n = static_cast<int>(robot.joints.size());
  o << "  // M(q), C(q, qdot) qdot, g(q) and J(q) (the set orocos-KDL's solvers compute).\n"
    << "  void computeDynamics(const JointVector<kJoints>& q, const JointVector<kJoints>& qd, "
       "JointMatrix<kJoints>& inertia,\n"
    << "                       JointVector<kJoints>& coriolis, JointVector<kJoints>& gravity,\n"
    << "                       TaskJacobian<kJoints>& jacobian) const {\n"
    << "    Eigen::Matrix<double, 3, kJoints> z, p;\n"
    << "    inertia.setZero();\n    coriolis.setZero();\n    gravity.setZero();\n";
  std::string r_prev = "Mat3::Identity()", p_prev = "Vec3::Zero()", w_prev = "Vec3::Zero()",
              al_prev = "Vec3::Zero()", a_prev = "Vec3::Zero()";
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[static_cast<size_t>(i)];
    const std::string s = std::to_string(i);
    const int k = i + 1;
    o << "    // joint " << k << "\n"
      << "    const Vec3 p" << s << " = " << p_prev << " + " << r_prev << " * " << vec(j.origin_position)
      << ";\n";
    const std::string a =
        isIdentity(j.origin_rotation) ? r_prev : "(" + r_prev + " * " + mat(j.origin_rotation) + ")";
    o << "    const Mat3 a" << s << " = " << a << ";\n"
      << "    const Mat3 r" << s << " = a" << s << " * Eigen::AngleAxisd(q[" << i << "], " << vec(j.axis)
      << ").toRotationMatrix();\n"
      << "    z.col(" << i << ") = a" << s << " * " << vec(j.axis) << ";\n"
      << "    p.col(" << i << ") = p" << s << ";\n"
      << "    const Vec3 w" << s << " = " << w_prev << " + z.col(" << i << ") * qd[" << i << "];\n"
      << "    const Vec3 al" << s << " = " << al_prev << " + " << w_prev << ".cross(z.col(" << i << ") * qd["
      << i << "]);  // angular bias acceleration\n"
      << "    const Vec3 ac" << s << " = " << a_prev
      << (i ? " + " + al_prev + ".cross(p" + s + " - " + p_prev + ") + " + w_prev + ".cross(" + w_prev +
                  ".cross(p" + s + " - " + p_prev + "))"
            : "")
      << ";  // bias acceleration of the joint origin\n"
      << "    {\n"
      << "      const Vec3 d = r" << s << " * " << vec(j.body.com) << ";\n"
      << "      const Vec3 com = p" << s << " + d;\n"
      << "      const Vec3 acom = ac" << s << " + al" << s << ".cross(d) + w" << s << ".cross(w" << s
      << ".cross(d));\n"
      << "      const Mat3 inertia_w = r" << s << " * " << mat(j.body.inertia) << " * r" << s
      << ".transpose();\n"
      << "      Eigen::Matrix<double, 3, " << k << "> jv;\n";
    for (int c = 0; c < k; ++c)
      o << "      jv.col(" << c << ") = z.col(" << c << ").cross(com - p.col(" << c << "));\n";
    o << "      const auto jw = z.leftCols<" << k << ">();\n"
      << "      const double m = " << num(j.body.mass) << ";\n"
      << "      inertia.topLeftCorner<" << k << ", " << k
      << ">() += m * jv.transpose() * jv + jw.transpose() * inertia_w * jw;\n"
      << "      coriolis.head<" << k << ">() += m * jv.transpose() * acom + jw.transpose() * (inertia_w * al"
      << s << " + w" << s << ".cross(inertia_w * w" << s << "));\n"
      << "      gravity.head<" << k << ">() += (m * kGravity) * jv.row(2).transpose();\n"
      << "    }\n";
    r_prev = "r" + s;
    p_prev = "p" + s;
    w_prev = "w" + s;
    al_prev = "al" + s;
    a_prev = "ac" + s;
  }
  o << "    const Vec3 pf = " << p_prev << " + " << r_prev << " * " << vec(robot.flange_position) << ";\n";
  for (int c = 0; c < n; ++c) {
    o << "    jacobian.col(" << c << ") << z.col(" << c << ").cross(pf - p.col(" << c << ")), z.col(" << c
      << ");\n";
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
    o << "    const Vec3 p" << s << " = " << p_prev << " + " << r_prev << " * " << vec(j.origin_position)
      << ";\n";
    const std::string a =
        isIdentity(j.origin_rotation) ? r_prev : "(" + r_prev + " * " + mat(j.origin_rotation) + ")";
    if ((j.axis - Vec3::UnitZ()).norm() < 1e-15) {
      o << "    const Mat3 a" << s << " = " << a << ";\n"
        << "    const double c" << s << " = std::cos(q[" << i << "]), s" << s << " = std::sin(q[" << i
        << "]);\n"
        << "    Mat3 r" << s << ";\n"
        << "    r" << s << ".col(0) = c" << s << " * a" << s << ".col(0) + s" << s << " * a" << s
        << ".col(1);\n"
        << "    r" << s << ".col(1) = c" << s << " * a" << s << ".col(1) - s" << s << " * a" << s
        << ".col(0);\n"
        << "    r" << s << ".col(2) = a" << s << ".col(2);\n"
        << "    z.col(" << i << ") = a" << s << ".col(2);\n";
    } else {
      o << "    const Mat3 a" << s << " = " << a << ";\n"
        << "    const Mat3 r" << s << " = a" << s << " * Eigen::AngleAxisd(q[" << i << "], " << vec(j.axis)
        << ").toRotationMatrix();\n"
        << "    z.col(" << i << ") = a" << s << " * " << vec(j.axis) << ";\n";
    }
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
