// A task file (YAML): the demonstration it names, its placement, the controller's
// parameters and the obstacles. Every key is documented in model/README.md.
//
// readTaskFile validates everything; each error is a TaskFileError whose message names the
// file, the line and the key, what was found and what is allowed.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/codegen/contact_expectation.hpp"
#include "tandem/codegen/demonstration_csv.hpp"
#include "tandem/controller_params.hpp"
#include "tandem/obstacle.hpp"
#include "tandem/placement.hpp"

namespace tandem::codegen {

class TaskFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TaskPlacement {
  bool has_start_goal = false;  // open tasks: start and goal (default: the demonstration's)
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double scale = 1.0;            // closed tasks: explicit placement
  Vec3 rpy = Vec3::Zero();       // roll, pitch, yaw (rad), R = Rz(yaw) Ry(pitch) Rx(roll)
  bool has_translation = false;  // default: the demonstration's first point
  Vec3 translation = Vec3::Zero();
};

// The controller parameters a task sets (the robot-specific ones come with the robot).
struct TaskParams {
  double dt = 0.001;
  MotionParams motion;
  ArbitratorParams arbitrator;
  ImpedanceParams impedance;
  TankParams tank;
  ReferenceParams reference;
};

struct TaskDescription {
  std::string path;                // the task file
  std::string demonstration_path;  // resolved against the task file's folder
  bool closed = false;
  int capacity = 4096;              // most samples the tables may hold
  bool resample = false;            // resample to `capacity` samples when there are more
  double closure_tolerance = 1e-3;  // closed tasks: the largest |last - first| accepted (m)
  DemonstrationLimits limits;       // what every sample must keep (`limits:`)
  ContactExpectation contact;       // what the contact needs of it (`contact:`; warnings only)
  TaskPlacement placement;
  TaskParams params;
  std::vector<Obstacle> obstacles;
  DemonstrationRecording recording;  // validated, resampled, closed exactly if closed
};

// A task taught elsewhere: its demonstration (a model/-format CSV) replaces the one the
// task file names, at its own start and goal (the file's placement is not applied: the
// demonstration was taught where the task is). Empty: the task file as it is.
struct TaskOverrides {
  std::string demonstration;
};

TaskDescription readTaskFile(const std::string& path, const TaskOverrides& overrides = {});

// The task's warnings: contactWarnings of its recording, each prefixed with the task file.
std::vector<std::string> taskWarnings(const TaskDescription& task);

// The same from the file's text; `path` names it in messages and anchors relative paths.
TaskDescription parseTaskFile(const std::string& text, const std::string& path,
                              const TaskOverrides& overrides = {});

// R = Rz(yaw) Ry(pitch) Rx(roll) from (roll, pitch, yaw).
Mat3 rotationFromRpy(const Vec3& rpy);

// The task's initial placement (eqs 2-3 from start/goal, or the explicit one).
Placement taskPlacement(const TaskDescription& task);

// Copies the task's parameters into controller parameters for any robot.
template <int N>
void applyTaskParams(const TaskParams& t, ControllerParams<N>& p) {
  p.dt = t.dt;
  p.motion = t.motion;
  p.arbitrator = t.arbitrator;
  p.impedance = t.impedance;
  p.tank = t.tank;
  p.reference = t.reference;
}

}  // namespace tandem::codegen
