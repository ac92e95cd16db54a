// tandem-codegen: validates a task file and its demonstration and emits the task as C++.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>

#include "tandem_codegen/emit_task.hpp"
#include "tandem_codegen/task_file.hpp"

int main(int argc, char** argv) {
  std::string task_file, name, out_dir;
  bool quiet = false;
  CLI::App app{"Tandem code generator: task file -> C++ tables"};
  app.add_option("--task", task_file, "task file (YAML)")->required();
  app.add_option("--name", name, "task name (a C++ identifier)")->required();
  app.add_option("--out", out_dir, "output folder")->required()->check(CLI::ExistingDirectory);
  app.add_flag("--quiet", quiet, "no summary");
  CLI11_PARSE(app, argc, argv);
  try {
    const tandem::codegen::TaskModel task = tandem::codegen::readTaskFile(task_file);
    const tandem::codegen::EmittedTask emitted = tandem::codegen::emitTask(task, name);
    tandem::codegen::writeTask(emitted, name, out_dir);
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
