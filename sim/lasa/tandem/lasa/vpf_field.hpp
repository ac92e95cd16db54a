// The project's motion generator (the virtual potential field of eqs (4)-(14), the core's
// evaluateMotion) as a 2-D field on a LASA shape, for the comparison with SEDS and LPV-DS.
//
// The demonstration lies on the plane z = 0 in metres (dataset units read as mm), with the
// identity placement (start and goal as demonstrated), identity orientation, no
// obstacles and alpha_h = 0: f(x) = xdot_ref, the norm-limited sum of the feedback
// velocity towards the nearest sample and that sample's feed-forward velocity.
#pragma once

#include <memory>
#include <vector>

#include "tandem/codegen/task_tables.hpp"
#include "tandem/lasa/mixture_ds.hpp"
#include "tandem/lasa/shape_split.hpp"
#include "tandem/motion_generator.hpp"
#include "tandem/placement.hpp"

namespace tandem::lasa {

struct VpfOptions {
  double lambda = 2.0;        // Lambda_L = lambda I (1/s), eq (5); the core's default
  double speed_factor = 1.5;  // v_th = speed_factor x the demonstration's top speed, eq (14)
};

class VpfField {
 public:
  // The field of one demonstration (dataset units).
  VpfField(const Trajectory& demonstration, const VpfOptions& options);

  Vec2 velocity(const Vec2& x) const;  // dataset units / s
  const Trajectory& demonstration() const { return demonstration_; }

 private:
  Trajectory demonstration_;
  std::unique_ptr<codegen::TaskTables> tables_;
  MotionParams params_;
  Placement placement_;
};

// The sample-by-sample mean of trajectories of one length (the paper's choice for Fig. 4).
Trajectory meanTrajectory(const std::vector<Trajectory>& trajectories);

// Of the training demonstrations, the one whose field has the smallest velocity RMSE over
// all training samples (training data only; the "single best" demonstration).
int bestSingleDemonstration(const ShapeSplit& split, const VpfOptions& options);

// Lambda_L and v_th for the mean demonstration chosen by leave-one-out cross-validation on
// the training demonstrations only: for each candidate of `lambdas` x `speed_factors` and
// each training demonstration k, the field of the mean of the other three is scored on k's
// samples; the candidate with the smallest edot averaged over the four folds is chosen (the
// metric the fixed gains lag on; ties to the smaller RMSE). `held_out_edot` gets its score.
VpfOptions crossValidatedOptions(const ShapeSplit& split, const std::vector<double>& lambdas,
                                 const std::vector<double>& speed_factors, double* held_out_edot = nullptr);

}  // namespace tandem::lasa
