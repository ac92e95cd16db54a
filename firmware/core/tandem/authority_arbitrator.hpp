// Human-authority arbitration from wrench differences, eqs (17)-(19).
#pragma once

#include "tandem/types.hpp"
#include "tandem/validation.hpp"

namespace tandem {

struct ArbitratorParams {
  double a = 2.0;          // slope of the transition (N), > 0
  double b = 2.0;          // dead band (N), >= 0
  double c1 = 1.0;         // weight of |w_s - w_est| (touches beyond the sensor), >= 0
  double c2 = 0.5;         // weight of |w_ref - w_s| (tool-side force error), >= 0
  double g_plus = 0.02;    // rise gain of eq (19), in (0, 1]
  double g_minus = 0.002;  // fall gain of eq (19), in (0, 0.5] so that g_alpha <= 1
  // Time constant (s) of a first-order low-pass on eq (17)'s tool-side term c2 |w_ref - w_s|,
  // >= 0 (0: eq 17 as written). An impact's force error lasts a few ms; a hand's, hundreds.
  double tool_time_constant = 0.03;

  // The task keys `arbitrator.<name>`, in order (visitTaskSections, controller_params.hpp).
  template <class Self, class Visitor>
  static void visit(Self& p, Visitor&& key) {
    key("a", p.a);
    key("b", p.b);
    key("c1", p.c1);
    key("c2", p.c2);
    key("g_plus", p.g_plus);
    key("g_minus", p.g_minus);
    key("tool_time_constant", p.tool_time_constant);
  }
};

Validation validate(const ArbitratorParams& p);

// Eq (17)'s two terms, w_diff their sum: the human side c1 |w_s - w_est| (touches beyond the sensor) and the
// tool side c2 |w_ref - w_s|.
double humanSideDifference(const ArbitratorParams& p, const Vec6& w_s, const Vec6& w_est);
double toolSideDifference(const ArbitratorParams& p, const Vec6& w_s, const Vec6& w_ref);

// One step of the tool side's low-pass (tool_time_constant, backward Euler): the filtered
// term after a tick of dt with the unfiltered term `tool` now. A non-finite input stays
// non-finite (the tick faults on it).
double filterToolSide(const ArbitratorParams& p, double dt, double filtered_previous, double tool);

// alpha_hat of eq (17).
double authorityTarget(const ArbitratorParams& p, double w_diff);

// One step of the recursive filter, eqs (18)-(19); returns alpha_h,i in [0, 1]. A NaN
// (in alpha_previous or alpha_target) gives 1: the human's full authority, never the
// robot's; the tick flags it as a numerical fault.
// A non-finite alpha_target (NaN or +-Inf) gives 1 too.
double updateAuthority(const ArbitratorParams& p, double alpha_previous, double alpha_target);

// One tick of the arbitrator, eqs (17)-(19), from the last tick's filtered tool side and
// alpha_h: the tool side low-passed (an impact is not a hand), the target and alpha_h.
struct AuthorityUpdate {
  double tool_difference = 0.0;  // eq (17)'s tool-side term, low-passed
  double alpha_target = 0.0;     // alpha_hat; non-finite: the tick faults (alpha_h is then 1)
  double alpha_h = 0.0;
};
AuthorityUpdate arbitrate(const ArbitratorParams& p, double dt, const Vec6& w_s, const Vec6& w_est,
                          const Vec6& w_ref, double tool_difference_previous, double alpha_previous);

}  // namespace tandem
