// Records a run of the button_press task on the Franka Research 3 as the board would see
// it: the in-process controller against the rigid-body plant of the generated dynamics,
// with a button (a 3000 N/m spring below the press point) and a human who pushes the arm
// sideways for one second (a hand modelled as a spring-damper). Writes every tick's measurement as a
// measurement frame (the link's wire format, firmware/protocol), so that it can be replayed to the firmware.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "tandem/app/fr3_setup.hpp"
#include "tandem/codegen/output.hpp"
#include "tandem/controller.hpp"
#include "tandem/plants/closed_loop.hpp"
#include "tandem/plants/rigid_body_plant.hpp"
#include "tandem/protocol/messages.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"
#include "tandem/tasks/button_press_task.hpp"

using namespace tandem;

int main(int argc, char** argv) {
  double seconds = 10.0;
  std::string out;
  CLI::App app{"Record a button_press run on the FR3 as measurement frames"};
  app.add_option("--seconds", seconds, "simulated time (s)")->check(CLI::Range(0.01, 600.0));
  app.add_option("--out", out, "output file (measurement frames)")->required();
  CLI11_PARSE(app, argc, argv);

  namespace task = tasks::button_press;
  const robots::Fr3 robot;
  ControllerParams<7> params;
  ControllerState<7> state;
  ControllerModel<robots::Fr3> model;
  const Validation c = firmware::initializeForFr3(&task::applyParams<7>, robot, task::demonstration,
                                                  task::placement(), params, model, state);
  if (!c.ok()) {
    std::cerr << "tandem-record: " << c.field << ": " << c.reason << "\n";
    return 1;
  }
  // The plant: the FR3's rigid-body dynamics with the button and the hand on the flange.
  struct ButtonAndHand {
    const robots::Fr3& robot;
    plants::RigidBodyPlant<robots::Fr3> arm;
    double dt;
    const Vec3 button{0.60, 0.20, 0.115};  // top of the button (m); the press ends 5 mm lower
    const double button_stiffness = 3000.0, button_radius = 0.03;
    bool touching = false;
    Vec3 hand_target = Vec3::Zero();
    RobotTerms<7> terms{};
    Vec6 w_button = Vec6::Zero(), w_human = Vec6::Zero();  // on the robot

    void sense(long k, Measurement<7>& m) {
      const double t = static_cast<double>(k + 1) * dt;
      robot.computeTerms(arm.q, arm.qdot, terms);
      const Vec3& x = terms.flange.position;
      w_button.setZero();
      if (x.z() < button.z() && (x - button).head<2>().norm() < button_radius) {
        w_button[2] = button_stiffness * (button.z() - x.z());
      }
      // The human's hand: an impedance that drags the flange 8 cm sideways, 2 s to 3 s.
      w_human.setZero();
      if (t >= 2.0 && t < 3.0) {
        if (!touching) hand_target = x + Vec3(0.0, 0.08, 0.0);
        touching = true;
        w_human.head<3>() = 300.0 * (hand_target - x) - 40.0 * (terms.jacobian.topRows<3>() * arm.qdot);
      }
      m.q = arm.q;
      m.qdot = arm.qdot;
      m.w_s = -w_button;  // exerted by the robot, measured by the wrist sensor
      m.w_est = -(w_button + w_human);
    }
    void hold(const Command<7>& cmd, double h) {
      arm.step(robot, h, cmd.tau, terms.jacobian.transpose() * (w_button + w_human));
    }
  };
  // Each tick's measurement as a frame, and the progress.
  struct FrameWriter : plants::AfterControlOnly {
    const ButtonAndHand& plant;
    int ticks;
    double seconds;
    std::string frames;
    void afterControl(long k, const Measurement<7>& m, const Command<7>& cmd) {
      std::uint8_t payload[protocol::measurementPayloadSize<7>(kMaxObstacles, true)];
      std::uint8_t frame[protocol::kMaxFrame];
      const std::size_t length = protocol::encodeMeasurement(m, payload);
      const std::size_t size = protocol::encodeFrame(protocol::FrameType::kMeasurement, m.counter, payload,
                                                     length, frame, sizeof frame);
      frames.append(reinterpret_cast<const char*>(frame), size);
      const long tick = k + 1;
      if (tick % 500 == 0 || tick == ticks) {
        const Vec3& x = plant.terms.flange.position;
        std::fprintf(stderr,
                     "\rtandem-record: %5.1f/%.1f s  flange %.3f %.3f %.3f m  button %5.2f N  alpha_h %.2f",
                     static_cast<double>(tick) * plant.dt, seconds, x.x(), x.y(), x.z(), plant.w_button[2],
                     cmd.alpha_h);
      }
    }
  };

  ButtonAndHand plant{robot, {}, params.dt};
  plant.arm.q = params.null_space.posture;
  const int ticks = static_cast<int>(seconds / params.dt + 0.5);
  plants::InProcessController<ControllerModel<robots::Fr3>, ControllerState<7>> controller{model, state};
  FrameWriter writer{{}, plant, ticks, seconds, {}};
  plants::runClosedLoop<7>(ticks, params.dt, plant, controller, writer);
  std::fprintf(stderr, "\n");
  codegen::writeAtomically(out, writer.frames);
  std::cout << "tandem-record: " << ticks << " measurement frames in " << out << "\n";
  return 0;
}
