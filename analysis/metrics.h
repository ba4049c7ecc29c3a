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

#include "sim/hopper.h"

namespace vppsim {

using Metrics = std::map<std::string, double>;

enum class SettlingSignal { TrunkAngle, Vx, TrunkRate };
// Throws std::invalid_argument for an unknown name.
SettlingSignal settlingSignalFromName(const std::string& name);
const char* settlingSignalName(SettlingSignal s);

// NaN when the signal has not settled by the last apex; 0 when the initial
// deviation is zero.
double settlingTime(const std::vector<ApexRecord>& apexes, SettlingSignal signal, double fraction);

// hops, t_end, final_apex.{y,phi,vx,phidot}, max_trunk_deviation,
// settling_time.{trunk_angle,vx,trunk_rate} (5 %), mean_hop_period,
// steps_per_hop.
Metrics computeMetrics(const RunResult& result);

// The metric names computeMetrics() provides, for validating <expect>.
const std::vector<std::string>& metricNames();

// Metrics of the analyses (<analysis>): lambda_max from <stability/>,
// dvx_max, dphi_max, dphidot_max from <robustness/>.
const std::vector<std::string>& stabilityMetricNames();
const std::vector<std::string>& robustnessMetricNames();
// vpp.r_vpp and vpp.rms_miss from <vpp_estimate/> ([P2] App. B).
const std::vector<std::string>& vppEstimateMetricNames();
// Run metrics followed by the analysis metrics: every name <expect> and
// <sweep metrics> accept.
const std::vector<std::string>& allMetricNames();

}  // namespace vppsim
