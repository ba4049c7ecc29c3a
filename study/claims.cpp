// Evaluating a scenario's claims; see claims.h for the reductions.
#include "study/claims.h"

#include <cmath>
#include <limits>

#include "study/outcomes.h"
#include "study/sweep_run.h"

namespace vppsim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ClaimProbeResult runProbe(const ClaimProbe& probe) {
  ClaimProbeResult out;
  out.name = probe.name;
  out.metrics = probe.metrics;
  if (probe.axis) out.axis = probe.axis->values;
  std::vector<SweepPoint> points;
  for (const Scenario& sc : probe.points) {
    points.push_back(studyMetrics(sc, probe.metrics));
    const SweepPoint& p = points.back();
    out.failures.push_back(isOkOutcome(p.outcome) ? "" : p.outcome + ": " + p.reason);
  }
  for (const std::string& m : probe.metrics)
    for (const SweepPoint& p : points) out.values.push_back(isOkOutcome(p.outcome) ? p.metrics.at(m) : kNaN);
  return out;
}

// The axis value of values[i] (metric slowest).
double axisValueAt(const ClaimProbeResult& probe, std::size_t i) {
  return probe.axis.empty() ? kNaN : probe.axis[i % probe.axis.size()];
}
}  // namespace

double claimMeasure(const ClaimCondition& c, const ClaimProbeResult& probe, const ClaimProbeResult* other) {
  const std::vector<double>& v = probe.values;
  const auto counted = [&](double x) { return !std::isnan(x) && (std::isnan(c.below) || x < c.below); };
  switch (c.measure) {
    case ClaimMeasure::Min:
    case ClaimMeasure::Max:
    case ClaimMeasure::ArgMin:
    case ClaimMeasure::ArgMax: {
      const bool lowest = c.measure == ClaimMeasure::Min || c.measure == ClaimMeasure::ArgMin;
      std::size_t best = v.size();
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isnan(v[i]) && (best == v.size() || (lowest ? v[i] < v[best] : v[i] > v[best]))) best = i;
      if (best == v.size()) return kNaN;
      const bool arg = c.measure == ClaimMeasure::ArgMin || c.measure == ClaimMeasure::ArgMax;
      return arg ? axisValueAt(probe, best) : v[best];
    }
    case ClaimMeasure::Count: {
      double n = 0;
      for (double x : v) n += counted(x) ? 1 : 0;
      return n;
    }
    case ClaimMeasure::Span: {
      double lo = kNaN, hi = kNaN;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!counted(v[i])) continue;
        const double x = axisValueAt(probe, i);
        lo = std::isnan(lo) ? x : std::fmin(lo, x);
        hi = std::isnan(hi) ? x : std::fmax(hi, x);
      }
      return hi - lo;
    }
    case ClaimMeasure::Change:
      return v.empty() ? kNaN : v.back() - v.front();
    case ClaimMeasure::Undefined: {
      double n = 0;
      for (double x : v) n += std::isnan(x) ? 1 : 0;
      return n;
    }
    case ClaimMeasure::MaxRelativeDifference: {
      double worst = v.empty() ? kNaN : 0;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double d = std::fabs(v[i] - other->values.at(i)) / std::fabs(v[i]);
        if (std::isnan(d)) return kNaN;
        worst = std::fmax(worst, d);
      }
      return worst;
    }
  }
  return kNaN;
}

std::vector<ClaimResult> evaluateClaims(const std::vector<Claim>& claims) {
  std::vector<ClaimResult> results;
  for (const Claim& claim : claims) {
    ClaimResult r;
    r.name = claim.name;
    r.text = claim.text;
    for (const ClaimProbe& probe : claim.probes) r.probes.push_back(runProbe(probe));
    const auto probeNamed = [&](const std::string& name) -> const ClaimProbeResult* {
      for (const ClaimProbeResult& p : r.probes)
        if (p.name == name) return &p;
      return nullptr;  // the reader checked every name
    };
    r.holds = true;
    for (const ClaimCondition& c : claim.conditions) {
      ClaimConditionResult cr;
      cr.name = c.name;
      cr.value = claimMeasure(c, *probeNamed(c.probe), c.other.empty() ? nullptr : probeNamed(c.other));
      // NaN fails both comparisons: a tested condition without a value does not hold.
      cr.holds = !c.tested() || (cr.value >= c.at_least && cr.value <= c.at_most);
      r.holds = r.holds && cr.holds;
      r.conditions.push_back(cr);
    }
    results.push_back(r);
  }
  return results;
}

void putClaimMetrics(const std::vector<ClaimResult>& results, Metrics& metrics) {
  double held = 0;
  for (const ClaimResult& r : results) {
    held += r.holds ? 1 : 0;
    metrics["claim." + r.name] = r.holds ? 1 : 0;
    for (const ClaimConditionResult& c : r.conditions) metrics["claim." + r.name + "." + c.name] = c.value;
  }
  metrics[kClaimsHeldMetric] = held;
}

}  // namespace vppsim
