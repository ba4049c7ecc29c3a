// The <expect> checks (study/expectations.h): near, less, greater, outcome
// and settling_time against a run's metrics, or against the sweep's points.
#include "study/expectations.h"

#include <cmath>
#include <sstream>

#include "analysis/metrics.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {

std::string num(double v) { return formatNumber(v); }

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
    d << e.metric << " = " << num(v) << ", expected " << num(e.value) << " +- " << num(e.tolerance);
    return std::fabs(v - e.value) <= e.tolerance;
  }
  if (e.kind == "less") {
    d << e.metric << " = " << num(v) << ", expected < " << num(e.value);
    return v < e.value;
  }
  d << e.metric << " = " << num(v) << ", expected > " << num(e.value);
  return v > e.value;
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
      const double t = settlingTime(run.run.apexes, settlingSignalFromName(e.signal), e.fraction);
      out.passed = std::isfinite(t) && t <= e.below && t >= e.above;
      d << "settling_time(" << e.signal << ", " << e.fraction
        << ") = " << (std::isfinite(t) ? num(t) + " s" : std::string("not settled by the end of the run"))
        << ", expected in [" << e.above << ", " << e.below << "] s";
    } else {
      // The reader admits only names from allMetricNames(); a metric of an
      // analysis the scenario did not ask for is NaN and fails.
      out.passed = compare(e, run.metrics.at(e.metric), d);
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
