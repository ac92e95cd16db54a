#include "tandem/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/host/command_difference.hpp"
#include "tandem/robots/Fr3_dynamics.hpp"

namespace tandem::sim {
namespace {

double pathLength(const RunResult& run) {
  double l = 0.0;
  for (std::size_t i = 1; i < run.ticks.size(); ++i) l += (run.ticks[i].x - run.ticks[i - 1].x).norm();
  return l;
}

double distanceToPath(const std::vector<Vec3>& path, const Vec3& x) {
  double best = INFINITY;
  for (std::size_t i = 1; i < path.size(); ++i) {  // to the polyline's segments
    const Vec3 a = path[i - 1], ab = path[i] - a;
    const double u = ab.squaredNorm() > 0 ? std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * ab - x).norm());
  }
  return best;
}

// For each human action: when the human's force first exceeds 1 N, when alpha_h first
// rises 0.05 above its value then, and at the action's end the distance of the reference
// from the flange and the flange's largest speed in the next second.
nlohmann::json takeOvers(const Scenario& sc, const RunResult& run) {
  nlohmann::json out = nlohmann::json::array();
  const double dt = run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3;
  for (const HumanAction& a : sc.human) {
    nlohmann::json j;
    j["start_s"] = a.start;
    j["end_s"] = a.end;
    j["kind"] = a.kind == HumanAction::Kind::kPush ? "push" : "drag";
    j["link"] = a.link + 1;
    const auto begin = static_cast<std::size_t>(a.start / dt);
    std::size_t onset = run.ticks.size();
    for (std::size_t i = begin; i < run.ticks.size() && run.ticks[i].t <= a.end; ++i) {
      if (run.ticks[i].f_human.norm() > 1.0) {
        onset = i;
        break;
      }
    }
    if (onset == run.ticks.size()) {
      j["touch_s"] = nullptr;
      out.push_back(j);
      continue;
    }
    j["touch_s"] = run.ticks[onset].t;
    const double base = run.ticks[onset].alpha_h;
    j["alpha_h_rise_delay_s"] = nullptr;
    for (std::size_t i = onset; i < run.ticks.size(); ++i) {
      if (run.ticks[i].alpha_h > base + 0.05) {
        j["alpha_h_rise_delay_s"] = run.ticks[i].t - run.ticks[onset].t;
        break;
      }
    }
    double peak_alpha = 0.0;
    for (std::size_t i = onset; i < run.ticks.size() && run.ticks[i].t <= a.end; ++i) {
      peak_alpha = std::max(peak_alpha, run.ticks[i].alpha_h);
    }
    j["alpha_h_peak"] = peak_alpha;
    const auto end = std::min(run.ticks.size() - 1, static_cast<std::size_t>(a.end / dt));
    const TickRecord& at_end = run.ticks[end];
    j["reference_to_flange_at_release_m"] = (at_end.x_ref - at_end.x).norm();
    double speed = 0.0, moved = 0.0;
    for (std::size_t i = end; i < run.ticks.size() && run.ticks[i].t <= a.end + 1.0; ++i) {
      speed = std::max(speed, run.ticks[i].xdot.norm());
      if (run.ticks[i].t <= a.end + 0.2) moved = std::max(moved, (run.ticks[i].x - at_end.x).norm());
    }
    j["peak_speed_after_release_m_s"] = speed;
    j["moved_in_200ms_after_release_m"] = moved;
    out.push_back(j);
  }
  return out;
}

// A largest value and when it happened.
struct Largest {
  double value = 0.0;
  double at_s = -1.0;  // none yet
  void add(double v, double t) {
    if (at_s < 0.0 || v > value) {
      value = v;
      at_s = t;
    }
  }
  nlohmann::json at() const { return at_s < 0.0 ? nlohmann::json() : nlohmann::json(at_s); }
};

// Producing force: on the button, reference force on (at least 0.5 N), no human acting.
bool producingForce(const TickRecord& r) {
  return r.button_travel > 0.0 && std::abs(r.f_ref.z()) >= 0.5 && !r.human_active;
}

// The arm's apparent mass along z at the flange point, 1 / (J M^-1 J^T)_zz, with the plant's
// armature on every joint (kg).
double apparentMass(const JointVector<7>& q, double armature) {
  const robots::Fr3 model;
  RobotTerms<7> t;
  model.computeTerms(q, JointVector<7>::Zero(), t);
  const Eigen::Matrix<double, 7, 7> m = t.inertia + armature * Eigen::Matrix<double, 7, 7>::Identity();
  const Eigen::Matrix<double, 6, 6> a = t.jacobian * m.ldlt().solve(t.jacobian.transpose());
  return 1.0 / a(2, 2);
}

// An ideal force source on the same button: a point of the arm's apparent mass pushed down
// by exactly the reference force (|f_ref,z| of each period, held), gravity compensated, from
// the run's travel and speed at the press; the button's force read each period as the
// wrist sensor would. The largest |f_ref - f_button| on the periods the run counts
// (producing force) in [t_press, t_press + period), up to the first a human acts in.
Largest idealSource(const Button& button, double mass, const RunResult& run, std::size_t press,
                    double period) {
  constexpr int kSubsteps = 200;  // per control period (the hard stop's period is ~10 ms)
  const double dt = run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3, h = dt / kSubsteps;
  const TickRecord& at_press = run.ticks[press];
  // d below the top (m), d_dot downward (m/s); the button's force reads the point's position.
  Vec3 p = button.top - Vec3(0.0, 0.0, at_press.button_travel);
  Vec3 v(0.0, 0.0, at_press.xdot.z());
  Largest out;
  for (std::size_t i = press; i < run.ticks.size() && run.ticks[i].t < at_press.t + period; ++i) {
    const TickRecord& r = run.ticks[i];
    if (r.human_active) break;
    const double push = std::abs(r.f_ref.z());
    if (producingForce(r)) out.add(std::abs(push - button.force(p, v).z()), r.t);
    for (int k = 0; k < kSubsteps; ++k) {  // semi-implicit Euler
      v.z() += h * (button.force(p, v).z() - push) / mass;
      p.z() += h * v.z();
    }
  }
  return out;
}

constexpr double kProductionPeriod = 2.5;  // s after a press (the paper's)
constexpr double kSteadyStateEnd = 3.0;    // s after a press: the steady state's window ends

}  // namespace

std::vector<Vec3> placedDemonstration(const TaskSetup& task) {
  std::vector<Vec3> out;
  const Demonstration& d = task.tables->demonstration();
  for (int i = 0; i < d.count; ++i) {
    out.push_back(task.placement.toWorld(samplePosition(d, i)));
  }
  return out;
}

namespace {

// Ticks where the nearest sample jumps back by more than the default window (16 samples)
// while no human acts and alpha_h <= 0.05: the press replayed, the symptom of a cycle.
int backwardIndexJumps(const RunResult& run) {
  int jumps = 0;
  for (std::size_t i = 1; i < run.ticks.size(); ++i) {
    const TickRecord& r = run.ticks[i];
    const std::int32_t before = run.ticks[i - 1].i_min;
    if (!r.human_active && r.alpha_h <= 0.05 && before >= 0 && r.i_min >= 0 && before - r.i_min > 16) ++jumps;
  }
  return jumps;
}

}  // namespace

nlohmann::json buttonMetrics(const Scenario& sc, const RunResult& run) {
  nlohmann::json j;
  const Button button = sc.button.value_or(Button{});
  const auto human_between = [&sc](double t0, double t1) {
    for (const HumanAction& a : sc.human) {
      if (a.start < t1 && a.end > t0) return true;
    }
    return false;
  };
  // Presses: the travel passes the snap point (d_peak) going down.
  std::vector<double> presses;
  std::vector<std::size_t> press_ticks;
  double peak_button = 0.0, peak_measured = 0.0;
  Largest whole_contact;
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    const TickRecord& r = run.ticks[i];
    peak_button = std::max(peak_button, r.button_force);
    peak_measured = std::max(peak_measured, -r.f_s.z());
    if (i > 0 && r.button_travel >= button.d_peak && run.ticks[i - 1].button_travel < button.d_peak) {
      presses.push_back(r.t);
      press_ticks.push_back(i);
    }
    if (producingForce(r)) whole_contact.add(std::abs(r.f_ref.z() - r.f_s.z()), r.t);
  }
  j["peak_button_force_N"] = peak_button;
  j["peak_measured_force_N"] = peak_measured;
  j["pressed"] = !presses.empty();
  j["presses_s"] = presses;
  j["target_force_N"] = 15.0;
  // The whole contact (every tick producing force).
  j["largest_force_error_N"] = whole_contact.value;
  j["largest_force_error_at_s"] = whole_contact.at();
  // The paper's window: the force production period after each press, [t_press, t_press +
  // 2.5 s) ("after approximately 2.5 s the force error reduces to a steady state"); the
  // steady state: the mean over 2.5-3.0 s after a press no human interrupts within 3 s.
  Largest production;
  // The apparent mass at the first press (the presses are at the same pose).
  const double mass =
      press_ticks.empty() ? 0.0 : apparentMass(run.ticks[press_ticks[0]].q, sc.plant.armature);
  nlohmann::json per_press = nlohmann::json::array();
  j["steady_state_force_error_N"] = nullptr;
  bool steady_taken = false;
  Largest ideal, holding_all, hold_range;
  for (std::size_t press_index = 0; press_index < presses.size(); ++press_index) {
    const double t_press = presses[press_index];
    // Holding: after the force production period, while the contact lasts (producing force;
    // a limit cycle on the hard stop shows here, not in the paper's windows).
    const double hold_end = press_index + 1 < presses.size() ? presses[press_index + 1] : INFINITY;
    bool holding_on = true;
    Largest window, holding;
    // The contact force's range over the hold from the end of the steady state on (3 s after
    // the press): a limit cycle on the stop swings it by newtons; noise, a few tenths at most.
    double hold_low = INFINITY, hold_high = -INFINITY;
    double sum = 0.0;
    int n = 0;
    for (const TickRecord& r : run.ticks) {
      if (r.t >= t_press && r.t < t_press + kProductionPeriod && producingForce(r)) {
        window.add(std::abs(r.f_ref.z() - r.f_s.z()), r.t);
      }
      if (r.t >= t_press + kProductionPeriod && r.t < t_press + kSteadyStateEnd) {
        sum += std::abs(r.f_ref.z() - r.f_s.z());
        ++n;
      }
      if (holding_on && r.t >= t_press + kProductionPeriod && r.t < hold_end) {
        holding_on = producingForce(r);
        if (holding_on) {
          holding.add(std::abs(r.f_ref.z() - r.f_s.z()), r.t);
          if (r.t >= t_press + kSteadyStateEnd) {  // the range: once the steady state is measured
            hold_low = std::min(hold_low, -r.f_s.z());
            hold_high = std::max(hold_high, -r.f_s.z());
          }
        }
      }
    }
    const bool interrupted = human_between(t_press, t_press + kSteadyStateEnd);
    nlohmann::json press;
    press["press_s"] = t_press;
    press["interrupted"] = interrupted;
    press["force_production_error_N"] = window.value;
    press["force_production_error_at_s"] = window.at();
    press["steady_state_force_error_N"] = !interrupted && n > 0 ? nlohmann::json(sum / n) : nlohmann::json();
    press["holding_force_error_N"] = holding.at_s >= 0.0 ? nlohmann::json(holding.value) : nlohmann::json();
    press["holding_force_error_at_s"] = holding.at();
    const bool ranged = hold_high >= hold_low;
    press["holding_force_range_N"] = ranged ? nlohmann::json(hold_high - hold_low) : nlohmann::json();
    if (holding.at_s >= 0.0) holding_all.add(holding.value, holding.at_s);
    if (ranged) hold_range.add(hold_high - hold_low, holding.at_s);
    // Beside ours: an ideal force source on the same button from the same state, and the
    // snap's floor, |f_ref| - f_snap at the press (the button's force on the latch travel
    // without its damper: what no push of the reference force can avoid).
    const Largest source = idealSource(button, mass, run, press_ticks[press_index], kProductionPeriod);
    press["ideal_force_source_error_N"] = source.value;
    press["ideal_force_source_error_at_s"] = source.at();
    press["snap_floor_N"] = std::abs(run.ticks[press_ticks[press_index]].f_ref.z()) - button.f_snap;
    if (source.at_s >= 0.0) ideal.add(source.value, source.at_s);
    per_press.push_back(press);
    if (window.at_s >= 0.0) production.add(window.value, window.at_s);
    if (!interrupted && !steady_taken) {  // the first press no human interrupts
      steady_taken = true;
      if (n > 0) {
        j["steady_state_press_s"] = t_press;
        j["steady_state_force_error_N"] = sum / n;
      }
    }
  }
  j["force_production_error_N"] = production.value;
  j["force_production_error_at_s"] = production.at();
  j["force_production_error_paper_N"] = 1.313;
  j["holding_force_error_N"] = holding_all.at_s >= 0.0 ? nlohmann::json(holding_all.value) : nlohmann::json();
  j["holding_force_error_at_s"] = holding_all.at();
  j["holding_force_range_N"] = hold_range.at_s >= 0.0 ? nlohmann::json(hold_range.value) : nlohmann::json();
  j["backward_index_jumps"] = backwardIndexJumps(run);
  j["ideal_force_source_error_N"] = ideal.value;
  j["ideal_force_source_error_at_s"] = ideal.at();
  j["ideal_force_source_mass_kg"] = mass;
  j["largest_force_error_paper_N"] = 1.313;
  j["presses"] = per_press;
  j["steady_state_force_error_paper_N"] = 0.142;
  j["take_overs"] = takeOvers(sc, run);
  j["alpha_h_rise_delay_paper_s"] = 0.150;
  return j;
}

nlohmann::json obstacleMetrics(const TaskSetup& task, const RunResult& run, const RunResult* unobstructed) {
  nlohmann::json j;
  const std::vector<Vec3> path = placedDemonstration(task);
  const Vec3 goal = path.back();
  double clearance = INFINITY;
  double t_goal = -1.0;
  for (const TickRecord& r : run.ticks) {
    clearance = std::min(clearance, r.obstacle_clearance);
    if (t_goal < 0.0 && (r.x - goal).norm() < 0.01) t_goal = r.t;
  }
  j["goal_distance_at_end_m"] = (run.ticks.back().x - goal).norm();
  j["goal_reached"] = (run.ticks.back().x - goal).norm() < 0.01;
  j["goal_reached_at_s"] = t_goal >= 0.0 ? nlohmann::json(t_goal) : nlohmann::json(nullptr);
  j["smallest_distance_to_sphere_surface_m"] = clearance;
  j["path_length_m"] = pathLength(run);
  // After the goal (the button pressed there): releases (alpha_h rising through 0.05), the
  // largest alpha_h, and the force error |f_ref,z - f_s,z| over the last 4 s.
  double alpha_after = 0.0, error_last = 0.0;
  int releases = 0;
  const double t_end = run.ticks.back().t;
  for (std::size_t i = 1; i < run.ticks.size(); ++i) {
    const TickRecord& r = run.ticks[i];
    if (t_goal >= 0.0 && r.t >= t_goal) {
      alpha_after = std::max(alpha_after, r.alpha_h);
      if (r.alpha_h > 0.05 && run.ticks[i - 1].alpha_h <= 0.05) ++releases;
    }
    if (r.t >= t_end - 4.0) error_last = std::max(error_last, std::abs(r.f_ref.z() - r.f_s.z()));
  }
  j["largest_alpha_h_after_goal"] = alpha_after;
  j["releases_after_goal"] = releases;
  j["force_error_last_4s_N"] = error_last;
  j["backward_index_jumps"] = backwardIndexJumps(run);
  if (unobstructed) {
    j["unobstructed_path_length_m"] = pathLength(*unobstructed);
    j["path_length_ratio"] = pathLength(run) / pathLength(*unobstructed);
  }
  return j;
}

nlohmann::json polishMetrics(const TaskSetup& task, const RunResult& run) {
  nlohmann::json j;
  const std::vector<Vec3> path = placedDemonstration(task);
  const int count = task.tables->demonstration().count;
  int loops = 0;
  double t_low = -1.0, clearance = INFINITY, error_sum = 0.0, error_max = 0.0;
  int error_n = 0;
  // The contact: the wrist force's largest value after the first touch-down (impacts), and
  // its median while the force reference is on, away from the obstacle (the polishing).
  double first_contact = -1.0, peak_after_contact = 0.0;
  std::vector<double> contact;
  const double psi_low = task.params.tank.psi_low;
  for (std::size_t i = 1; i < run.ticks.size(); ++i) {
    const TickRecord& r = run.ticks[i];
    if (r.i_min >= 0 && run.ticks[i - 1].i_min >= 0 && run.ticks[i - 1].i_min - r.i_min > count / 2) ++loops;
    if (t_low < 0.0 && (r.status & kStatusTankDepleted) != 0) t_low = r.t;  // the tank could not pay
    clearance = std::min(clearance, r.obstacle_clearance);
    const bool near_obstacle = r.obstacle_clearance < 0.05;
    if (t_low < 0.0 && r.t > 2.0 && !near_obstacle) {  // after the approach, while tracking
      const double e = distanceToPath(path, r.x);
      error_sum += e;
      error_max = std::max(error_max, e);
      ++error_n;
    }
    const double force = r.f_s.norm();
    if (first_contact < 0.0 && force > 1.0) first_contact = r.t;
    if (first_contact >= 0.0 && r.t > first_contact + 1.0) {  // the first touch-down settled
      peak_after_contact = std::max(peak_after_contact, force);
      if (t_low < 0.0 && !near_obstacle && r.f_ref.norm() > 0.5) contact.push_back(force);
    }
  }
  std::sort(contact.begin(), contact.end());
  j["contact_force_median_N"] = contact.empty() ? 0.0 : contact[contact.size() / 2];
  j["contact_force_p10_N"] = contact.empty() ? 0.0 : contact[contact.size() / 10];
  j["contact_force_peak_N"] = peak_after_contact;  // re-contacts after the obstacle included
  j["loops_completed"] = loops;
  j["path_error_mean_m"] = error_n ? error_sum / error_n : 0.0;
  j["path_error_max_m"] = error_max;
  j["smallest_distance_to_sphere_surface_m"] = clearance;
  j["psi_low_J"] = psi_low;
  // Fig. 9: the time the tank can no longer pay (low impedance from then on, latched), the
  // mean power it paid until then, and what the arm does after it.
  j["psi_low_reached_at_s"] = t_low >= 0.0 ? nlohmann::json(t_low) : nlohmann::json(nullptr);
  j["psi_low_reached_at_paper_s"] = 55.0;
  j["mean_drain_power_paper_W"] = 30.0 / 55.0;
  if (t_low >= 0.0) {
    double psi_at_low = 0.0, tau_norm = 0.0, tau_max = 0.0;
    double rest_from = -1.0;   // from when on the flange stays below 1 cm/s
    double first_slow = -1.0;  // when it is first below 1 cm/s
    for (const TickRecord& r : run.ticks) {
      if (r.t < t_low) continue;
      if (r.t == t_low) psi_at_low = r.psi;
      tau_norm = std::max(tau_norm, r.command.tau.norm());
      tau_max = std::max(tau_max, r.command.tau.cwiseAbs().maxCoeff());
      if (first_slow < 0.0 && r.xdot.norm() < 0.01) first_slow = r.t;
      if (r.xdot.norm() >= 0.01) {
        rest_from = -1.0;
      } else if (rest_from < 0.0) {
        rest_from = r.t;
      }
    }
    j["psi_at_low_impedance_J"] = psi_at_low;
    j["mean_drain_power_W"] = t_low > 0.0 ? (task.params.tank.psi_initial - psi_at_low) / t_low : 0.0;
    j["after_psi_low_time_below_1cm_s_s"] =
        first_slow >= 0.0 ? nlohmann::json(first_slow - t_low) : nlohmann::json(nullptr);
    j["after_psi_low_time_to_rest_s"] =
        rest_from >= 0.0 ? nlohmann::json(rest_from - t_low) : nlohmann::json(nullptr);
    j["after_psi_low_largest_torque_norm_Nm"] = tau_norm;
    j["after_psi_low_largest_joint_torque_Nm"] = tau_max;
    j["after_psi_low_final_speed_m_s"] = run.ticks.back().xdot.norm();
  }
  return j;
}

nlohmann::json teachingMetrics(const Scenario& sc, const RunResult& run) {
  nlohmann::json j;
  double peak = 0.0;
  for (const TickRecord& r : run.ticks) peak = std::max(peak, r.f_s.norm());
  j["peak_wrist_force_N"] = peak;
  const HumanAction* last = nullptr;
  for (const HumanAction& a : sc.human) {
    if (!a.path.empty() && (!last || a.end > last->end)) last = &a;
  }
  if (last && last->absolute) {
    const double dt = run.ticks.size() > 1 ? run.ticks[1].t - run.ticks[0].t : 1e-3;
    const auto end = std::min(run.ticks.size() - 1, static_cast<std::size_t>(last->end / dt));
    j["flange_to_last_waypoint_at_release_m"] = (run.ticks[end].x - last->path.back()).norm();
  }
  return j;
}

nlohmann::json agreement(const RunResult& a, const RunResult& b) {
  double command = 0.0, position = 0.0;
  const std::size_t n = std::min(a.ticks.size(), b.ticks.size());
  for (std::size_t i = 0; i < n; ++i) {
    command = std::max(command, host::commandDifference(a.ticks[i].command, b.ticks[i].command));
    position = std::max(position, (a.ticks[i].x - b.ticks[i].x).norm());
  }
  return {{"ticks", n}, {"largest_command_difference", command}, {"largest_flange_difference_m", position}};
}

}  // namespace tandem::sim
