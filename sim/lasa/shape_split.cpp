#include "tandem/lasa/shape_split.hpp"

#include <stdexcept>

namespace tandem::lasa {

Trajectory subsample(const codegen::LasaDemo& demo, Ending ending) {
  Trajectory tr;
  const std::size_t n = demo.pos.size();
  for (std::size_t i = 0; i < n; i += kSubsample) {
    // The last kept sample is the demonstration's last: the target, at rest. (Every 2nd
    // sample of 1000 would end one sample early, still moving: its feed-forward velocity
    // would then hold the VPF at a spurious equilibrium v_ff / Lambda past the end.)
    const std::size_t k = (ending == Ending::Last && i + kSubsample >= n) ? n - 1 : i;
    tr.x.emplace_back(demo.pos[k][0], demo.pos[k][1]);
    tr.v.emplace_back(demo.vel[k][0], demo.vel[k][1]);
    tr.t.push_back(demo.t[k] - demo.t[0]);
  }
  return tr;
}

ShapeSplit splitShape(const std::string& shape, const std::vector<codegen::LasaDemo>& demos) {
  if (demos.size() != 7) {
    throw std::invalid_argument("LASA shape " + shape + ": " + std::to_string(demos.size()) +
                                " demonstrations, the protocol needs 7");
  }
  ShapeSplit s;
  s.shape = shape;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    Trajectory tr = subsample(demos[d]);
    if (static_cast<int>(tr.x.size()) <= kReproductionStart) {
      throw std::invalid_argument("LASA shape " + shape + ", demonstration " + std::to_string(d + 1) +
                                  ": too short for the protocol");
    }
    const bool training = static_cast<int>(d) < kTrainDemos;
    auto& xs = training ? s.train_x : s.test_x;
    auto& vs = training ? s.train_v : s.test_v;
    xs.insert(xs.end(), tr.x.begin(), tr.x.end());
    vs.insert(vs.end(), tr.v.begin(), tr.v.end());
    if (!training) {
      Trajectory published = subsample(demos[d], Ending::AsPublished);
      s.published_test_x.insert(s.published_test_x.end(), published.x.begin(), published.x.end());
      s.published_test_v.insert(s.published_test_v.end(), published.v.begin(), published.v.end());
      s.published_test.push_back(std::move(published));
    }
    (training ? s.train : s.test).push_back(std::move(tr));
  }
  s.target = s.train.front().x.back();
  return s;
}

}  // namespace tandem::lasa
