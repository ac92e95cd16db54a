#include "tandem/verification/demonstration_library.hpp"

#include <array>
#include <utility>

namespace tandem::verification {

DemonstrationLibrary::DemonstrationLibrary(std::string task_folder, std::string lasa_folder)
    : task_folder_(std::move(task_folder)),
      lasa_folder_(std::move(lasa_folder)),
      lasa_shapes_(codegen::lasaShapes(lasa_folder_)) {}

codegen::DemonstrationRecording DemonstrationLibrary::recording(const DemonstrationSource& s) {
  if (s.kind == "task") {
    auto it = tasks_.find(s.name);
    if (it == tasks_.end()) {
      it = tasks_
               .emplace(s.name,
                        codegen::readDemonstrationCsv(task_folder_ + "/" + s.name + "/demonstration.csv"))
               .first;
    }
    return it->second;
  }
  auto it = lasa_.find(s.name);
  if (it == lasa_.end())
    it = lasa_.emplace(s.name, codegen::readLasa(lasa_folder_ + "/" + s.name + ".mat")).first;
  const std::array<double, 6> wrench = {s.wrench_force.x(), s.wrench_force.y(), s.wrench_force.z(), 0, 0, 0};
  return codegen::lasaDemonstration(it->second, {s.lasa_demo}, s.lasa_scale, Vec3(0.5, 0.0, 0.2),
                                    Mat3::Identity(), wrench);
}

}  // namespace tandem::verification
