// tandem-codegen: validates a task file and its demonstration, or a robot description, and
// emits it as C++ (`--task`: <name>_task.{hpp,cpp}; `--robot`: <name>_dynamics.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "tandem/codegen/emit_robot.hpp"
#include "tandem/codegen/emit_task.hpp"
#include "tandem/codegen/output.hpp"
#include "tandem/codegen/robot_description.hpp"
#include "tandem/codegen/task_file.hpp"

namespace {

using namespace tandem::codegen;

}  // namespace

int main(int argc, char** argv) {
  std::string task_file, robot_file, flange = "fr3_flange", name, out_dir, demonstration;
  std::vector<double> tool_com;
  double tool_mass = -1.0, torque_rate = 1000.0, armature = 0.0;
  bool quiet = false;
  CLI::App app{"Tandem code generator: a task or a robot description -> C++"};
  auto* task_opt = app.add_option("--task", task_file, "task file (YAML)");
  auto* robot_opt = app.add_option("--robot", robot_file, "robot description (URDF)")->excludes(task_opt);
  task_opt->excludes(robot_opt);
  app.add_option("--demonstration", demonstration,
                 "task: a taught demonstration (CSV) instead of the task file's, at its own start and goal")
      ->needs(task_opt)
      ->check(CLI::ExistingFile);
  app.add_option("--flange", flange, "robot: the flange link")->needs(robot_opt);
  app.add_option("--tool-mass", tool_mass, "robot: mass of the link 'tool' (kg)")
      ->needs(robot_opt)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tool-com", tool_com, "robot: its centre of mass x y z (m)")
      ->needs(robot_opt)
      ->expected(3);
  app.add_option("--torque-rate", torque_rate, "robot: torque-rate limit (Nm/s)")
      ->needs(robot_opt)
      ->check(CLI::PositiveNumber);
  app.add_option("--armature", armature, "robot: rotor inertia added to every joint (kg m^2)")
      ->needs(robot_opt)
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--name", name, "name (a C++ identifier)")->required();
  app.add_option("--out", out_dir, "output folder (created)")->required();
  app.add_flag("--quiet", quiet, "no summary");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!isIdentifier(name)) throw std::invalid_argument("name '" + name + "' is not a C++ identifier");
    std::filesystem::create_directories(out_dir);
    if (!robot_file.empty()) {
      ToolParameters tool;
      if (tool_mass >= 0.0) tool.mass = tool_mass;
      if (tool_com.size() == 3) tool.com = tandem::Vec3(tool_com[0], tool_com[1], tool_com[2]);
      RobotDescription robot = readRobotDescription(robot_file, flange, tool);
      robot.torque_rate = torque_rate;
      robot.armature = armature;
      const std::string header =
          emitRobot(robot, name, fileName(robot_file), sha256OfFiles(robot_file, robot_file));
      writeAtomically(out_dir + "/" + name + "_dynamics.hpp", header);
      if (!quiet)
        std::printf("%s: %zu joints, flange '%s'\n", name.c_str(), robot.joints.size(), flange.c_str());
      return 0;
    }
    if (task_file.empty()) throw std::invalid_argument("give --task or --robot");
    const TaskDescription task = readTaskFile(task_file, {demonstration});
    for (const std::string& w : taskWarnings(task))
      std::fprintf(stderr, "tandem-codegen: warning: %s\n", w.c_str());
    const EmittedTask emitted = emitTask(task, name);
    writeTask(emitted, name, out_dir);
    if (!quiet) {
      Eigen::AlignedBox3d box;
      for (const auto& p : task.recording.position) box.extend(tandem::Vec3(p.data()));
      std::printf(
          "%s: %zu samples%s, bounding box [%.4f %.4f %.4f] .. [%.4f %.4f %.4f] m, tables %zu bytes\n",
          name.c_str(), task.recording.time.size(), task.closed ? " (closed)" : "", box.min().x(),
          box.min().y(), box.min().z(), box.max().x(), box.max().y(), box.max().z(), emitted.table_bytes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tandem-codegen: %s\n", e.what());
    return 1;
  }
  return 0;
}
