// The <expect> checks (study/expectations.h): near, less, greater, outcome
// and settling_time against a run's metrics, or against the sweep's points.
#include "study/expectations.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/metrics.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {

// What the scenario wrote (a bound, a tolerance) reads back as written
// (0.1 as 0.1); a measured value reads to 6 significant digits, more when
// that would hide its difference from the bound (text_rules.h).
std::string num(double v) { return formatNumber(v); }
std::string measured(double v, double bound) { return formatAgainst(v, bound); }

// The run an expectation checks: its variant's, or the only one.
const StudyRun& runFor(const Expectation& e, const std::vector<StudyRun>& runs) {
  if (!e.variant.empty())
    for (const StudyRun& r : runs)
      if (r.name == e.variant) return r;
  return runs.front();
}

// near / less / greater against a value; false for an undefined value.
bool compare(const Expectation& e, double v, std::ostringstream& d) {
  if (e.kind == "near") {
    d << e.metric << " = " << measured(v, e.value) << ", expected " << num(e.value) << " +- "
      << num(e.tolerance);
    return std::fabs(v - e.value) <= e.tolerance;
  }
  if (e.kind == "less") {
    d << e.metric << " = " << measured(v, e.value) << ", expected < " << num(e.value);
    return v < e.value;
  }
  d << e.metric << " = " << measured(v, e.value) << ", expected > " << num(e.value);
  return v > e.value;
}

// Why the run has no value of metric when it is a settling time without
// one ("starts at the reference"), else "".
std::string settlingReason(const StudyRun& run, const std::string& metric) {
  for (const auto& [signal, time] : run.settling.times)
    if (!time.defined() && metric == std::string("settling_time.") + settlingSignalName(signal))
      return time.reason;
  return "";
}

// <settling_time>: a run without a settling time fails, with the reason.
bool settlingExpectation(const Expectation& e, const StudyRun& run, std::ostringstream& d) {
  const SettlingTime t =
      run.simulated
          ? settlingTime(run.run, settlingSignalFromName(e.signal), e.fraction, run.settling.reference)
          : SettlingTime{std::numeric_limits<double>::quiet_NaN(), "the study did not simulate"};
  d << "settling_time(" << e.signal << ", " << num(e.fraction) << ") ";
  if (t.defined())
    d << "= " << measured(t.t, t.t > e.below ? e.below : e.above) << " s";
  else
    d << "none (" << t.reason << ")";
  d << " against " << run.settling.reference.description() << ", expected in [" << num(e.above) << ", "
    << num(e.below) << "] s";
  return t.defined() && t.t <= e.below && t.t >= e.above;
}

}  // namespace

std::vector<ExpectationResult> evaluateExpectations(const Scenario& sc, const std::vector<StudyRun>& runs) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : sc.expects) {
    const StudyRun& run = runFor(e, runs);
    ExpectationResult out;
    std::ostringstream d;
    if (!e.variant.empty()) d << "[" << e.variant << "] ";
    if (e.kind == "outcome") {
      // <expect outcome="..."> of a comparison holds for every variant.
      out.passed = true;
      for (const StudyRun& r : runs) {
        const bool ok = e.outcome == r.outcome();
        out.passed = out.passed && ok;
        d << (&r == &runs.front() ? "" : "; ") << (runs.size() > 1 ? "[" + r.name + "] " : "")
          << "outcome = " << r.outcome() << ", expected " << e.outcome;
        if (!ok && !r.reason().empty()) d << " (" << r.reason() << ")";
      }
    } else if (e.kind == "settling_time") {
      out.passed = settlingExpectation(e, run, d);
    } else {
      // The reader admits only names from allMetricNames(); a metric of an
      // analysis the scenario did not ask for is NaN and fails.
      out.passed = compare(e, run.metrics.at(e.metric), d);
      const std::string why = settlingReason(run, e.metric);
      if (!why.empty()) d << " (no settling time: " << why << ")";
    }
    out.description = d.str();
    results.push_back(out);
  }
  return results;
}

std::vector<ExpectationResult> evaluateSweepExpectations(const Scenario& sc, const SweepResult& sweep) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : sc.expects) {
    ExpectationResult out;
    std::ostringstream d;
    if (!e.variant.empty()) d << "[" << e.variant << "] ";
    if (e.at_all) {
      out.passed = true;
      std::size_t bad = 0, checked = 0;
      std::ostringstream first;
      for (const SweepPoint& p : sweep.points) {
        if (p.variant != e.variant) continue;  // a sweep with variants: only the expectation's
        ++checked;
        std::ostringstream one;
        const bool ok = compare(e, p.metrics.count(e.metric) ? p.metrics.at(e.metric) : std::nan(""), one);
        if (!ok && bad++ == 0) {
          first << one.str() << " at";
          for (std::size_t a = 0; a < sweep.axes.size(); ++a)
            first << ' ' << sweep.axes[a].path << '=' << num(p.values[a]);
        }
        out.passed = out.passed && ok;
      }
      d << e.metric << " at all " << checked << " grid points: "
        << (bad ? std::to_string(bad) + " fail, first: " + first.str() : std::string("all pass"));
    } else if (e.at_point < 0) {
      out.passed = false;
      d << e.metric << " at " << e.at << ": the grid has no such point";
    } else {
      const SweepPoint& p = sweep.points.at(static_cast<std::size_t>(e.at_point));
      out.passed = compare(e, p.metrics.count(e.metric) ? p.metrics.at(e.metric) : std::nan(""), d);
      d << " at " << e.at;
      if (!isOkOutcome(p.outcome)) d << " (point " << p.outcome << ": " << p.reason << ")";
    }
    out.description = d.str();
    results.push_back(out);
  }
  return results;
}

}  // namespace vppsim
