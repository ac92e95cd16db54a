// The controller the link's fuzz targets tick: a 7-joint gantry on a straight 50-sample
// demonstration that ends in a 5 N press, default parameters, initialized afresh for each
// input (the robot and the tables are made once).
#pragma once

#include <cstdlib>
#include <memory>

#include "tandem/codegen/task_tables.hpp"
#include "tandem/controller.hpp"
#include "tandem/plants/gantry.hpp"

namespace tandem::fuzz {

struct GantryController {
  static constexpr int N = 7;
  ControllerParams<N> params;
  ControllerState<N> state;
  ControllerModel<plants::Gantry<N>> model;

  GantryController() {
    static const std::unique_ptr<codegen::TaskTables> tables = line();
    static const plants::Gantry<N> robot;
    if (!initialize(robot, params, tables->demonstration(), Placement{}, model, state).ok()) std::abort();
  }

 private:
  static std::unique_ptr<codegen::TaskTables> line() {
    codegen::DemonstrationRecording r;
    for (int i = 0; i < 50; ++i) {
      r.time.push_back(0.1 * i);
      r.position.push_back({0.01 * i, 0.0, 0.3});
      r.orientation.push_back({1, 0, 0, 0});
      r.wrench.push_back({0, 0, i == 49 ? -5.0 : 0.0, 0, 0, 0});
    }
    return std::make_unique<codegen::TaskTables>(std::move(r), false);
  }
};

}  // namespace tandem::fuzz
