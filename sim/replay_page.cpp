#include "tandem/sim/replay_page.hpp"

#include <cmath>
#include <stdexcept>

#include "tandem/codegen/files.hpp"
#include "tandem/sim/metrics.hpp"

namespace tandem::sim {

namespace {

// A value to 1/scale (the JSON keeps the shortest form that reads back); NaN and Inf, which
// JSON has not, as 0.
double rounded(double v, double scale) { return std::isfinite(v) ? std::round(v * scale) / scale : 0.0; }

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// A file's text; `what` names it in the error.
std::string readText(const std::string& path, const std::string& what) {
  std::string text;
  if (!codegen::readFile(path, text))
    throw std::runtime_error(path + ": " + what + " is missing or unreadable");
  return text;
}

}  // namespace

nlohmann::json replayData(const Scenario& sc, const TaskSetup& task, const RunResult& run,
                          const std::string& controller, const std::string& urdf_file, std::size_t stride) {
  // Decimals kept: the joint angles to 1e-8 rad (the flange from them within 1e-7 m: the
  // page's kinematics are checked against the simulator's to 1e-6 m), positions to 1 um,
  // forces to 10 mN, alpha_h and psi to 1e-3.
  constexpr double kJoint = 1e8, kMicro = 1e6, kForce = 1e2, kMilli = 1e3;
  nlohmann::json d;
  d["format"] = "tandem-replay 1";
  d["scenario"] = sc.name;
  d["controller"] = controller;
  d["period_s"] = task.params.dt * static_cast<double>(stride);
  d["urdf"] = readText(urdf_file, "the robot description");
  d["flange_link"] = "fr3_flange";
  d["joints"] = nlohmann::json::array();
  for (int k = 1; k <= 7; ++k) d["joints"].push_back("fr3_joint" + std::to_string(k));
  d["psi_low"] = task.params.tank.psi_low;
  d["status_bits"] = {{"safe state", kStatusSafeState}, {"tank depleted", kStatusTankDepleted}};

  nlohmann::json world;
  world["table"] = sc.table ? nlohmann::json{{"height", sc.table->height}} : nlohmann::json();
  world["button"] = sc.button ? nlohmann::json{{"top", vec(sc.button->top)},
                                               {"radius", sc.button->radius},
                                               {"d_stop", sc.button->d_stop}}
                              : nlohmann::json();
  world["obstacles"] = nlohmann::json::array();
  for (const SphereObstacle& o : sc.obstacles) {
    world["obstacles"].push_back({{"center", vec(o.center)},
                                  {"velocity", vec(o.velocity)},
                                  {"radius", o.radius},
                                  {"detected_at", o.detected_at}});
  }
  world["hands"] = nlohmann::json::array();
  for (const HumanAction& a : sc.human) {
    world["hands"].push_back({{"kind", a.kind == HumanAction::Kind::kPush ? "push" : "drag"},
                              {"link", "fr3_link" + std::to_string(a.link + 1)},
                              {"station", vec(a.station)},
                              {"start", a.start},
                              {"end", a.end}});
  }
  d["world"] = world;

  nlohmann::json demonstration = nlohmann::json::array();
  for (const Vec3& p : placedDemonstration(task))
    for (int k = 0; k < 3; ++k) demonstration.push_back(rounded(p[k], kMicro));
  d["demonstration"] = demonstration;

  nlohmann::json t = nlohmann::json::array(), q = t, x = t, x_ref = t, f_s = t, f_ref = t, f_human = t,
                 f_human_norm = t, alpha_h = t, psi = t, status = t, button_travel = t;
  for (std::size_t i = 0; i < run.ticks.size(); i += stride) {
    const TickRecord& r = run.ticks[i];
    t.push_back(rounded(r.t, kMicro));
    for (int k = 0; k < 7; ++k) q.push_back(rounded(r.q[k], kJoint));
    for (int k = 0; k < 3; ++k) {
      x.push_back(rounded(r.x[k], kMicro));
      x_ref.push_back(rounded(r.x_ref[k], kMicro));
      f_human.push_back(rounded(r.f_human[k], kForce));
    }
    f_s.push_back(rounded(r.f_s.norm(), kForce));
    f_ref.push_back(rounded(r.f_ref.norm(), kForce));
    f_human_norm.push_back(rounded(r.f_human.norm(), kForce));
    alpha_h.push_back(rounded(r.alpha_h, kMilli));
    psi.push_back(rounded(r.psi, kMilli));
    status.push_back(r.status);
    button_travel.push_back(rounded(r.button_travel, kMicro));
  }
  d["columns"] = {{"t", t},
                  {"q", q},
                  {"x", x},
                  {"x_ref", x_ref},
                  {"f_s", f_s},
                  {"f_ref", f_ref},
                  {"f_human", f_human},
                  {"f_human_norm", f_human_norm},
                  {"alpha_h", alpha_h},
                  {"psi", psi},
                  {"status", status},
                  {"button_travel", button_travel}};
  return d;
}

std::string replayPage(const std::string& template_path, const nlohmann::json& data) {
  std::string page = readText(template_path,
                              "the replay page's template (built with tandem-sim: cmake --build ... --target "
                              "tandem_replay_page; npm packages by toolchain/setup.sh)");
  const std::string placeholder = "<!--TANDEM_RUN-->";
  const std::size_t at = page.find(placeholder);
  if (at == std::string::npos || page.find(placeholder, at + 1) != std::string::npos) {
    throw std::runtime_error(template_path + ": not a replay page template (one " + placeholder +
                             " expected)");
  }
  // The JSON inside <script>: no '<' of its own (the URDF's tags), so that nothing in it ends
  // the element; "\u003c" reads back as '<'.
  std::string json = data.dump();
  std::string escaped;
  escaped.reserve(json.size() + json.size() / 8);
  for (char c : json) {
    if (c == '<')
      escaped += "\\u003c";
    else
      escaped += c;
  }
  page.replace(at, placeholder.size(), escaped);
  return page;
}

}  // namespace tandem::sim
