// The campaign's demonstrations by source, loaded once: the project's task CSVs and the LASA
// shapes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/codegen/lasa.hpp"
#include "tandem/verification/run_config.hpp"

namespace tandem::verification {

class DemonstrationLibrary {
 public:
  DemonstrationLibrary(std::string task_folder, std::string lasa_folder);
  // The LASA shapes found in the folder (empty if it is absent).
  const std::vector<std::string>& lasaShapes() const { return lasa_shapes_; }
  codegen::DemonstrationRecording recording(const DemonstrationSource& s);

 private:
  std::string task_folder_, lasa_folder_;
  std::vector<std::string> lasa_shapes_;
  std::map<std::string, codegen::DemonstrationRecording> tasks_;
  std::map<std::string, std::vector<codegen::LasaDemo>> lasa_;
};

}  // namespace tandem::verification
