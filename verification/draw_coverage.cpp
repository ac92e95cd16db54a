#include "tandem/verification/draw_coverage.hpp"

#include <algorithm>
#include <type_traits>

#include "tandem/verification/run_config.hpp"

namespace tandem::verification {

const std::vector<FixedKey>& fixedKeys() {
  // Drawing one more value changes every later draw of every run (the campaigns' figures);
  // these stay at the core's defaults.
  static const std::vector<FixedKey> keys = {
      {"motion.clearance_min", "a numerical guard of eq (9) (1 mm), not a behaviour"},
      {"motion.v_ff_min", "a numerical guard of eq (11) (1e-6 m/s), not a behaviour"},
      {"motion.rotate_wrench", "off: the drawn placements rotate little; the unit tests cover it"},
      {"tank.port", "a campaign's choice (--port), the same in all its runs"},
  };
  return keys;
}

namespace {

std::vector<double> components(double v) { return {v}; }
std::vector<double> components(bool v) { return {v ? 1.0 : 0.0}; }
std::vector<double> components(int v) { return {static_cast<double>(v)}; }
std::vector<double> components(TankPort v) { return {v == TankPort::kPhysical ? 0.0 : 1.0}; }
template <int K>
std::vector<double> components(const Eigen::Matrix<double, K, 1>& v) {
  return std::vector<double>(v.data(), v.data() + K);
}

// Each table key's components, in the tables' order.
std::vector<std::pair<std::string, std::vector<double>>> tableValues(const ControllerParams<6>& p) {
  std::vector<std::pair<std::string, std::vector<double>>> values;
  visitTaskKeys(p, [&values](const char* section, const char* key, const auto& value) {
    values.emplace_back(std::string(section) + "." + key, components(value));
  });
  return values;
}

}  // namespace

std::vector<KeyCoverage> drawCoverage(long runs, const std::vector<std::string>& lasa_shapes) {
  std::vector<KeyCoverage> out;
  std::vector<std::vector<double>> first;
  for (const Sweep sweep : {Sweep::kStandard, Sweep::kDepleting, Sweep::kPolishing}) {
    for (long i = 0; i < runs; ++i) {
      const auto values =
          tableValues(drawRun(runSeed(1, static_cast<std::uint64_t>(i)), lasa_shapes, sweep).params);
      if (out.empty()) {
        for (const auto& [key, v] : values) {
          KeyCoverage c;
          c.key = key;
          c.min = *std::min_element(v.begin(), v.end());
          c.max = *std::max_element(v.begin(), v.end());
          for (const FixedKey& f : fixedKeys()) {
            if (key == f.key) c.fixed_reason = f.reason;
          }
          out.push_back(c);
          first.push_back(v);
        }
      }
      for (size_t k = 0; k < values.size(); ++k) {
        const std::vector<double>& v = values[k].second;
        out[k].min = std::min(out[k].min, *std::min_element(v.begin(), v.end()));
        out[k].max = std::max(out[k].max, *std::max_element(v.begin(), v.end()));
        out[k].varies = out[k].varies || v != first[k];
      }
    }
  }
  return out;
}

}  // namespace tandem::verification
