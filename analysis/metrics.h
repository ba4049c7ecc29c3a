// Scalar measurements of a run, by name: what summary.json reports under
// "metrics" and what <expect> elements compare against.
//
// Settling time ([P1] 3.1: "the required time to decrease the trunk
// deviation ... to less than 5% of their initial values"): over the apex
// sequence, the time of the first apex after which |s_k - s*| stays at or
// below fraction * |s_0 - s*| until the end of the run, with s* the value at
// the reference point: the gait's own fixed point S* for a running gait, the
// upright hop in place (trunk_angle 90deg, vx 0, trunk_rate 0) otherwise
// (study/study.cpp decides which). Sampling at apexes reads the Poincare
// section the stability analysis uses.
//
// A settling time exists only where it means something; otherwise there is
// none, with the reason (docs/conventions.md, "Settling times"):
// - the signal starts at the reference: |s_0 - s*| < kSettlingFloor. The
//   band is a fraction of the initial deviation, so a signal without one has
//   no band to enter; the floor keeps the round-off of a fixed point (Newton
//   residual about 1e-10, a scenario's apex written to 9 digits, amplified
//   by 1 / (1 - lambda) near a neutral eigenvalue) from counting as a
//   deviation whose band a later drift leaves;
// - the run did not end normally (fell, no_touchdown, ...): what it did
//   before failing is no settling;
// - the gait's fixed point was not found, so there is nothing to settle to;
// - the signal is still outside its band at the last apex (not settled).
#pragma once

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "analysis/metric_names.h"
#include "sim/hopper.h"

namespace vppsim {

using Metrics = std::map<std::string, double>;

// A deviation from the reference below this (rad, m/s or rad/s) counts as
// none: 1e-6 is far above a fixed point's round-off (1e-8 at worst, see
// above) and far below the perturbations studies apply (the robustness
// search resolves 0.01 m/s, 0.5 deg and 1 deg/s by default).
constexpr double kSettlingFloor = 1e-6;

// What settling is measured against.
struct SettlingReference {
  bool own_fixed_point = false;  // the gait's fixed point S*; false: the hop in place
  ApexState point;               // its phi, vx and phidot are read
  std::string failure;           // the gait's S* was not found: no settling time
  SettlingReference() { point.phi = 1.5707963267948966; }  // upright, at rest
  // "the hop in place" or "the gait's fixed point S*", for messages.
  std::string description() const;
};

// One signal's settling time, or why there is none.
struct SettlingTime {
  double t = std::numeric_limits<double>::quiet_NaN();  // s, at an apex; NaN when there is none
  std::string reason;  // "" when there is one: "starts at the reference", "not settled by t = 30 s", ...
  bool defined() const { return reason.empty(); }
};

// The rule on an apex sequence (apexes[0] the initial apex) alone.
SettlingTime settlingTime(const std::vector<ApexRecord>& apexes, SettlingSignal signal, double fraction,
                          const ApexState& reference);
// The same for a run: none for a run that did not end normally ("the run
// fell at t = 3.2 s") or when the reference has a failure.
SettlingTime settlingTime(const RunResult& run, SettlingSignal signal, double fraction,
                          const SettlingReference& reference);

// Every signal's settling time at 5 %, in kSettlingSignalNames order.
struct Settling {
  SettlingReference reference;
  std::vector<std::pair<SettlingSignal, SettlingTime>> times;
};
constexpr double kSettlingFraction = 0.05;
Settling computeSettling(const RunResult& run, const SettlingReference& reference);
// settling_time.<signal>: the time, NaN where there is none.
void putSettlingMetrics(const Settling& settling, Metrics& metrics);

// hops, t_end, final_apex.{y,phi,vx,phidot}, max_trunk_deviation,
// settling_time.{trunk_angle,vx,trunk_rate} (5 %, against the reference),
// mean_hop_period, steps_per_hop: every name of metricNames()
// (analysis/metric_names.h).
Metrics computeMetrics(const RunResult& result, const SettlingReference& reference = SettlingReference());

}  // namespace vppsim
