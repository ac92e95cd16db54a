// The passivity suite's seam, not flight code: it runs a validated model with a tank rule
// that validation refuses (the sampled continuous rule, or no tank at all), to show that
// the suite catches what those rules let through. Only verification/ includes this header.
#pragma once

#include "tandem/controller_model.hpp"

namespace tandem {

struct NegativeControls {
  template <class Robot>
  static void setTankRule(ControllerModel<Robot>& model, TankRule rule) {
    model.params_.tank.rule = rule;
  }
};

}  // namespace tandem
