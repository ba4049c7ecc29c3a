// The names of the scalar metrics and of the settling signals, without the
// engine: the scenario reader validates <expect> and <sweep metrics> against
// them, and analysis/metrics.h computes them (it includes this header).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace vppsim {

// The apex signals whose settling time is measured (analysis/metrics.h).
enum class SettlingSignal { TrunkAngle, Vx, TrunkRate };

// The one name table of SettlingSignal, in declaration order.
inline constexpr std::pair<SettlingSignal, const char*> kSettlingSignalNames[] = {
    {SettlingSignal::TrunkAngle, "trunk_angle"},
    {SettlingSignal::Vx, "vx"},
    {SettlingSignal::TrunkRate, "trunk_rate"},
};

const char* settlingSignalName(SettlingSignal s);
// Throws std::invalid_argument for an unknown name.
SettlingSignal settlingSignalFromName(const std::string& name);
// Every signal name, in table order: the choices of <settling_time signal>.
const std::vector<std::string>& settlingSignalNames();

// hops, t_end, final_apex.{y,phi,vx,phidot}, max_trunk_deviation,
// settling_time.{trunk_angle,vx,trunk_rate} (5 %), mean_hop_period,
// steps_per_hop: the names computeMetrics() provides, for validating <expect>.
const std::vector<std::string>& metricNames();
// The first of metricNames, which every run that ended normally has as a
// finite number (a settling time, a hop period may be undefined).
const std::vector<std::string>& alwaysFiniteRunMetricNames();

// Metrics of the analyses (<analysis>): lambda_max from <stability/>,
// dvx_max, dphi_max, dphidot_max from <robustness/>.
const std::vector<std::string>& stabilityMetricNames();
const std::vector<std::string>& robustnessMetricNames();
// vpp.r_vpp and vpp.rms_miss from <vpp_estimate/> ([P2] App. B).
const std::vector<std::string>& vppEstimateMetricNames();
// Run metrics followed by the analysis metrics: every name <expect> and
// <sweep metrics> accept.
const std::vector<std::string>& allMetricNames();

// The magnitudes of the return map's eigenvalues at S*, sorted descending,
// the neutral one left out when excluded (eig_abs_1 = lambda_max): asked for
// in <sweep metrics> by the group name, one column each (eig_abs_1..n).
inline constexpr const char* kEigenvalueMetricGroup = "eig_abs";
// "eig_abs_1" ... "eig_abs_<n>".
std::vector<std::string> eigenvalueMetricNames(std::size_t n);
// k >= 1 for "eig_abs_<k>", 0 for any other name.
std::size_t eigenvalueMetricIndex(const std::string& name);

}  // namespace vppsim
