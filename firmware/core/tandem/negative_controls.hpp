// The passivity suite's seam, not flight code: it runs a validated model with a tank rule
// that validation refuses (the sampled continuous rule, no tank at all, or the physical
// port's books by the sampled power), to show that
// the suite catches what those rules let through. Only verification/ includes this header.
#pragma once

#include "tandem/controller_model.hpp"

namespace tandem {

struct NegativeControls {
  template <class Robot>
  static void setTankRule(ControllerModel<Robot>& model, TankRule rule) {
    model.params_.tank.rule = rule;
  }
  template <class Robot>
  static void setTankBooking(ControllerModel<Robot>& model, TankBooking booking) {
    model.params_.tank.booking = booking;
  }
};

}  // namespace tandem
