// The run metrics and the settling rule (analysis/metrics.h), and the
// metric name tables (analysis/metric_names.h).
#include "analysis/metrics.h"
#include "bodies/name_table.h"
#include "bodies/units.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace vppsim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double deviation(const ApexState& s, SettlingSignal signal, const ApexState& reference) {
  switch (signal) {
    case SettlingSignal::TrunkAngle:
      return std::fabs(s.phi - reference.phi);
    case SettlingSignal::Vx:
      return std::fabs(s.vx - reference.vx);
    case SettlingSignal::TrunkRate:
      return std::fabs(s.phidot - reference.phidot);
  }
  return kNaN;
}

// A time in a reason, to the millisecond as the summary prints settling
// times ("3.2", "150"); analysis/ has no access to scenario/'s formatters.
std::string secondsText(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  std::string text = buf;
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

SettlingTime none(std::string reason) {
  SettlingTime s;
  s.reason = std::move(reason);
  return s;
}
}  // namespace

std::string SettlingReference::description() const {
  return own_fixed_point ? "the gait's fixed point S*" : "the hop in place";
}

const char* settlingSignalName(SettlingSignal s) { return nameIn(kSettlingSignalNames, s); }

SettlingSignal settlingSignalFromName(const std::string& name) {
  if (const std::optional<SettlingSignal> signal = valueIn(kSettlingSignalNames, name)) return *signal;
  std::string allowed;
  for (const std::string& n : settlingSignalNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown signal '" + name + "'; allowed: " + allowed);
}

const std::vector<std::string>& settlingSignalNames() {
  static const std::vector<std::string> names = namesIn(kSettlingSignalNames);
  return names;
}

SettlingTime settlingTime(const std::vector<ApexRecord>& apexes, SettlingSignal signal, double fraction,
                          const ApexState& reference) {
  if (apexes.empty()) return none("no apex");
  const double initial = deviation(apexes.front().state, signal, reference);
  if (!(initial >= kSettlingFloor)) return none("starts at the reference");
  const double band = fraction * initial;
  // Walk back from the end to the last apex outside the band; apex 0 is
  // (fraction < 1).
  std::size_t k = apexes.size() - 1;
  while (k > 0 && deviation(apexes[k].state, signal, reference) <= band) --k;
  if (k + 1 == apexes.size()) return none("not settled by t = " + secondsText(apexes.back().t) + " s");
  SettlingTime s;
  s.t = apexes[k + 1].t;
  return s;
}

SettlingTime settlingTime(const RunResult& run, SettlingSignal signal, double fraction,
                          const SettlingReference& reference) {
  if (run.outcome != Outcome::Completed && run.outcome != Outcome::TimeLimit)
    return none(run.outcome == Outcome::Fell ? "the run fell at t = " + secondsText(run.t_end) + " s"
                                             : std::string("the run ended ") + outcomeName(run.outcome) +
                                                   " at t = " + secondsText(run.t_end) + " s");
  if (!reference.failure.empty()) return none(reference.failure);
  return settlingTime(run.apexes, signal, fraction, reference.point);
}

Settling computeSettling(const RunResult& run, const SettlingReference& reference) {
  Settling s;
  s.reference = reference;
  for (const auto& [signal, name] : kSettlingSignalNames)
    s.times.emplace_back(signal, settlingTime(run, signal, kSettlingFraction, reference));
  return s;
}

void putSettlingMetrics(const Settling& settling, Metrics& metrics) {
  for (const auto& [signal, time] : settling.times)
    metrics[std::string("settling_time.") + settlingSignalName(signal)] = time.t;
}

const std::vector<std::string>& alwaysFiniteRunMetricNames() {
  static const std::vector<std::string> names = {"hops",
                                                 "t_end",
                                                 "final_apex.y",
                                                 "final_apex.phi",
                                                 "final_apex.vx",
                                                 "final_apex.phidot",
                                                 "max_trunk_deviation"};
  return names;
}

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = alwaysFiniteRunMetricNames();
    for (const char* name : {"settling_time.trunk_angle", "settling_time.vx", "settling_time.trunk_rate",
                             "mean_hop_period", "steps_per_hop"})
      all.emplace_back(name);
    return all;
  }();
  return names;
}

const std::vector<std::string>& stabilityMetricNames() {
  static const std::vector<std::string> names = {"lambda_max"};
  return names;
}

const std::vector<std::string>& robustnessMetricNames() {
  static const std::vector<std::string> names = {"dvx_max", "dphi_max", "dphidot_max"};
  return names;
}

const std::vector<std::string>& vppEstimateMetricNames() {
  static const std::vector<std::string> names = {"vpp.r_vpp", "vpp.rms_miss"};
  return names;
}

const std::vector<std::string>& allMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = metricNames();
    for (const auto* group : {&stabilityMetricNames(), &robustnessMetricNames(), &vppEstimateMetricNames()})
      all.insert(all.end(), group->begin(), group->end());
    return all;
  }();
  return names;
}

std::vector<std::string> eigenvalueMetricNames(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t k = 1; k <= n; ++k)
    names.push_back(std::string(kEigenvalueMetricGroup) + "_" + std::to_string(k));
  return names;
}

std::size_t eigenvalueMetricIndex(const std::string& name) {
  const std::string prefix = std::string(kEigenvalueMetricGroup) + "_";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() || name.size() > prefix.size() + 3) return 0;
  const std::string digits = name.substr(prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits[0] == '0') return 0;
  return static_cast<std::size_t>(std::stoul(digits));
}

Metrics computeMetrics(const RunResult& r, const SettlingReference& reference) {
  Metrics m;
  for (const auto& name : metricNames()) m[name] = kNaN;
  const int hops = r.apexes.empty() ? 0 : static_cast<int>(r.apexes.size()) - 1;
  m["hops"] = hops;
  m["t_end"] = r.t_end;
  if (!r.apexes.empty()) {
    const ApexState& f = r.apexes.back().state;
    m["final_apex.y"] = f.y;
    m["final_apex.phi"] = f.phi;
    m["final_apex.vx"] = f.vx;
    m["final_apex.phidot"] = f.phidot;
    double worst = 0;
    for (const auto& a : r.apexes) worst = std::max(worst, std::fabs(a.state.phi - kPi / 2));
    m["max_trunk_deviation"] = worst;
    putSettlingMetrics(computeSettling(r, reference), m);
  }
  if (hops > 0) {
    m["mean_hop_period"] = (r.apexes.back().t - r.apexes.front().t) / hops;
    m["steps_per_hop"] = static_cast<double>(r.stats.steps) / hops;
  }
  return m;
}

}  // namespace vppsim
