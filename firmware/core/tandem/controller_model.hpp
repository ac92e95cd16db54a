// The controller's constants after initialize() validated them: the robot model, the
// parameters (a copy, so changing the caller's afterwards changes nothing) and the
// demonstration's tables. Only initialize() makes a valid one, so no tick runs on
// parameters that were not validated; a default-constructed model is not valid, and the
// tick answers it with the safe state and kStatusNotInitialized. The robot and the tables
// are referred to, not copied (the tables are in flash on the board): they must outlive it.
#pragma once

#include "tandem/controller_params.hpp"
#include "tandem/demonstration.hpp"
#include "tandem/placement.hpp"
#include "tandem/validation.hpp"

namespace tandem {

template <int N>
struct ControllerState;

template <class Robot>
class ControllerModel {
 public:
  static constexpr int N = Robot::kJoints;

  bool valid() const { return valid_; }
  const Robot& robot() const { return *robot_; }
  const ControllerParams<N>& params() const { return params_; }
  const Demonstration& demonstration() const { return *demonstration_; }

 private:
  template <class R>
  friend Validation initialize(const R& robot, const ControllerParams<R::kJoints>& params,
                               const Demonstration& demo, const Placement& placement,
                               ControllerModel<R>& model, ControllerState<R::kJoints>& state);
  friend struct NegativeControls;  // the passivity suite's tank rules (negative_controls.hpp)

  const Robot* robot_ = nullptr;
  ControllerParams<N> params_;
  const Demonstration* demonstration_ = nullptr;
  bool valid_ = false;
};

}  // namespace tandem
