#include "tandem/lasa/vpf_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tandem/lasa/evaluation.hpp"

namespace tandem::lasa {

namespace {

constexpr double kMetresPerUnit = 1e-3;  // the dataset's units read as mm

codegen::DemonstrationRecording recordingOf(const Trajectory& tr) {
  codegen::DemonstrationRecording rec;
  rec.has_velocities = true;
  for (std::size_t i = 0; i < tr.x.size(); ++i) {
    rec.time.push_back(tr.t[i]);
    rec.position.push_back({kMetresPerUnit * tr.x[i].x(), kMetresPerUnit * tr.x[i].y(), 0.0});
    rec.velocity.push_back({kMetresPerUnit * tr.v[i].x(), kMetresPerUnit * tr.v[i].y(), 0.0});
    rec.orientation.push_back({1.0, 0.0, 0.0, 0.0});
    rec.angular_velocity.push_back({0.0, 0.0, 0.0});
    rec.wrench.push_back({0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  }
  return rec;
}

}  // namespace

VpfField::VpfField(const Trajectory& demonstration, const VpfOptions& options)
    : demonstration_(demonstration) {
  if (demonstration.x.size() < 2 || demonstration.v.size() != demonstration.x.size() ||
      demonstration.t.size() != demonstration.x.size()) {
    throw std::invalid_argument("VPF field: the demonstration needs at least two samples of x, v and t");
  }
  for (std::size_t i = 0; i < demonstration.x.size(); ++i) {
    if (!demonstration.x[i].allFinite() || !demonstration.v[i].allFinite() ||
        !std::isfinite(demonstration.t[i])) {
      throw std::invalid_argument("VPF field: sample " + std::to_string(i) +
                                  " of the demonstration is not finite");
    }
  }
  if (!(options.lambda > 0.0) || !(options.speed_factor > 0.0)) {
    throw std::invalid_argument("VPF field: lambda and speed_factor must be positive");
  }
  tables_ = std::make_unique<codegen::TaskTables>(recordingOf(demonstration), false);
  double top_speed = 0.0;
  for (const Vec2& v : demonstration.v) top_speed = std::max(top_speed, v.norm());
  params_.lambda_linear = Vec3::Constant(options.lambda);
  params_.v_th = options.speed_factor * kMetresPerUnit * top_speed;
  const Vec3 first(kMetresPerUnit * demonstration.x[0].x(), kMetresPerUnit * demonstration.x[0].y(), 0.0);
  if (explicitPlacement(first, 1.0, Mat3::Identity(), first, placement_) != PlacementError::kNone) {
    throw std::invalid_argument("VPF field: the demonstration is not finite");
  }
}

Vec2 VpfField::velocity(const Vec2& x) const {
  Pose pose;
  pose.position = Vec3(kMetresPerUnit * x.x(), kMetresPerUnit * x.y(), 0.0);
  MotionOutput out;
  evaluateMotion(params_, tables_->demonstration(), placement_, pose, 0.0, nullptr, 0, out);
  return out.xdot_ref.head<2>() / kMetresPerUnit;
}

Trajectory meanTrajectory(const std::vector<Trajectory>& trajectories) {
  if (trajectories.empty()) throw std::invalid_argument("mean trajectory: no trajectories");
  const std::size_t n = trajectories.front().x.size();
  Trajectory mean;
  mean.x.assign(n, Vec2::Zero());
  mean.v.assign(n, Vec2::Zero());
  mean.t.assign(n, 0.0);
  const double k = 1.0 / static_cast<double>(trajectories.size());
  for (const Trajectory& tr : trajectories) {
    if (tr.x.size() != n) throw std::invalid_argument("mean trajectory: trajectories differ in length");
    for (std::size_t i = 0; i < n; ++i) {
      mean.x[i] += k * tr.x[i];
      mean.v[i] += k * tr.v[i];
      mean.t[i] += k * tr.t[i];
    }
  }
  return mean;
}

int bestSingleDemonstration(const ShapeSplit& split, const VpfOptions& options) {
  int best = 0;
  double best_error = INFINITY;
  for (std::size_t d = 0; d < split.train.size(); ++d) {
    const VpfField field(split.train[d], options);
    double sum = 0.0;
    for (std::size_t i = 0; i < split.train_x.size(); ++i) {
      sum += (field.velocity(split.train_x[i]) - split.train_v[i]).squaredNorm();
    }
    if (sum < best_error) {
      best_error = sum;
      best = static_cast<int>(d);
    }
  }
  return best;
}

VpfOptions crossValidatedOptions(const ShapeSplit& split, const std::vector<double>& lambdas,
                                 const std::vector<double>& speed_factors, double* held_out_edot) {
  if (split.train.size() < 2 || lambdas.empty() || speed_factors.empty()) {
    throw std::invalid_argument("cross-validation: needs two training demonstrations and candidates");
  }
  VpfOptions best;
  double best_edot = INFINITY, best_rmse = INFINITY;
  for (double lambda : lambdas) {
    for (double factor : speed_factors) {
      const VpfOptions candidate{lambda, factor};
      double edot = 0.0, rmse = 0.0;
      for (std::size_t k = 0; k < split.train.size(); ++k) {
        std::vector<Trajectory> others;
        for (std::size_t j = 0; j < split.train.size(); ++j) {
          if (j != k) others.push_back(split.train[j]);
        }
        const VpfField field(meanTrajectory(others), candidate);
        const Field f = [&field](const Vec2& x) { return field.velocity(x); };
        edot += meanEdot(f, split.train[k].x, split.train[k].v) / static_cast<double>(split.train.size());
        rmse +=
            publishedRmse(f, split.train[k].x, split.train[k].v) / static_cast<double>(split.train.size());
      }
      if (edot < best_edot || (edot == best_edot && rmse < best_rmse)) {
        best = candidate;
        best_edot = edot;
        best_rmse = rmse;
      }
    }
  }
  if (held_out_edot) *held_out_edot = best_edot;
  return best;
}

}  // namespace tandem::lasa
