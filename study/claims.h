// A scenario's <claims> (docs/claims.md) evaluated at one configuration:
// each probe's points are studied with exactly what their metrics need (as a
// sweep's grid points are, study/sweep_run.h), each condition reduces the
// probe's values to one number, and a claim holds when every tested
// condition holds.
//
// The reductions, over a probe's values v_i at its axis values x_i (metric
// slowest when a probe has several), with undefined values (a point that
// failed, a settling time that does not exist: NaN) left out:
//   min, max        the smallest and largest defined value;
//   argmin, argmax  the x_i where they are (the first, on a tie);
//   count           how many defined values are below `below` (all without it);
//   span            x_max - x_min over those values (0 for one, NaN for none);
//   change          v_last - v_first (NaN when either is undefined);
//   undefined       how many values are NaN;
//   max_relative_difference  max_i |v_i - w_i| / |v_i| against probe `other`
//                   (NaN when any pair has an undefined value).
// A reduction with no defined value to reduce is NaN, and a tested condition
// on NaN does not hold: a claim is never true for want of data.
#pragma once

#include <string>
#include <vector>

#include "analysis/metrics.h"
#include "scenario/scenario.h"

namespace vppsim {

struct ClaimConditionResult {
  std::string name;
  double value = 0;   // the measure; NaN when undefined
  bool holds = true;  // at_least <= value <= at_most; true for a condition only reported
};

struct ClaimProbeResult {
  std::string name;
  std::vector<std::string> metrics;
  std::vector<double> axis;           // the axis values (SI); empty without an axis
  std::vector<double> values;         // metric slowest, then the axis; NaN where undefined
  std::vector<std::string> failures;  // per point: "" or "outcome: reason"
};

struct ClaimResult {
  std::string name;
  std::string text;
  bool holds = false;
  std::vector<ClaimConditionResult> conditions;
  std::vector<ClaimProbeResult> probes;
};

// Every claim, in file order. Serial: a sweep spreads its grid points over
// the threads, and each point's claims run on its thread.
std::vector<ClaimResult> evaluateClaims(const std::vector<Claim>& claims);

// The reduction of one condition; exposed for its tests.
double claimMeasure(const ClaimCondition& condition, const ClaimProbeResult& probe,
                    const ClaimProbeResult* other);

// The columns of claimMetricNames (scenario/scenario.h): claims_held, then
// per claim 1 or 0 and each condition's value.
void putClaimMetrics(const std::vector<ClaimResult>& results, Metrics& metrics);

}  // namespace vppsim
