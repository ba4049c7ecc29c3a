// Scalar measurements of a run, by name: what summary.json reports under
// "metrics" and what <expect> elements compare against.
//
// Settling time ([P1] 3.1: "the required time to decrease the trunk
// deviation ... to less than 5% of their initial values"): over the apex
// sequence, the time of the first apex after which |s_k - s*| stays at or
// below fraction * |s_0 - s*| until the end of the run, with s* the value at
// the in-place hopping fixed point (trunk_angle 90deg, vx 0, trunk_rate 0).
// Sampling at apexes reads the Poincare section the stability analysis uses;
// a run that ends before the signal settles has no settling time (NaN),
// never a made-up one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/metric_names.h"
#include "sim/hopper.h"

namespace vppsim {

using Metrics = std::map<std::string, double>;

// NaN when the signal has not settled by the last apex; 0 when the initial
// deviation is zero.
double settlingTime(const std::vector<ApexRecord>& apexes, SettlingSignal signal, double fraction);

// hops, t_end, final_apex.{y,phi,vx,phidot}, max_trunk_deviation,
// settling_time.{trunk_angle,vx,trunk_rate} (5 %), mean_hop_period,
// steps_per_hop: every name of metricNames() (analysis/metric_names.h).
Metrics computeMetrics(const RunResult& result);

}  // namespace vppsim
