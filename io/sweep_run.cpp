// The parameter map over the grid points of a <sweep>; see sweep_run.h.
#include "io/sweep_run.h"

#include <algorithm>
#include <chrono>

#include "analysis/parallel.h"
#include "io/study.h"

namespace vppsim {
namespace {
bool anyOf(const std::vector<std::string>& chosen, const std::vector<std::string>& group) {
  for (const auto& m : chosen)
    if (std::find(group.begin(), group.end(), m) != group.end()) return true;
  return false;
}

SweepPoint studyPoint(const SweepGridPoint& grid, const std::vector<std::string>& metrics) {
  StudyOptions options;
  options.vpp_estimate = anyOf(metrics, vppEstimateMetricNames());
  options.trajectory = options.vpp_estimate;
  options.simulate = options.vpp_estimate || anyOf(metrics, metricNames());
  options.stability = anyOf(metrics, stabilityMetricNames());
  options.robustness = anyOf(metrics, robustnessMetricNames());
  SweepPoint point;
  point.values = grid.values;
  point.outcome = "ok";
  StudyRun run;
  try {
    run = runStudy(grid.scenario, options);
  } catch (const std::exception& e) {
    // Bad parameter combinations are rejected when the scenario is read;
    // whatever still goes wrong at one point is that point's outcome.
    point.outcome = "error";
    point.reason = e.what();
    return point;
  }
  if (!run.endedNormally()) {
    point.outcome = run.outcome();
    point.reason = run.reason();
  } else if (run.stability && !run.stability->ok) {
    point.outcome = "no_stability";
    point.reason = run.stability->failure;
  }
  if (point.outcome == "ok")
    for (const auto& m : metrics) point.metrics[m] = run.metrics.at(m);
  return point;
}
}  // namespace

SweepResult runSweep(const Scenario& sc, const SweepRunOptions& options) {
  const SweepOptions& sweep = sc.sweep;
  SweepResult result;
  for (const SweepParameter& p : sweep.parameters) result.axes.push_back({p.path, p.values, p.angle});
  result.metrics = sweep.metrics;
  result.threads = resolveThreadCount(options.threads ? options.threads : sweep.threads);
  result.points.resize(sweep.points.size());

  const auto start = std::chrono::steady_clock::now();
  Progress progress("sweep", sweep.points.size(), options.progress);
  parallelFor(
      sweep.points.size(), result.threads,
      [&](std::size_t index, unsigned) {
        result.points[index] = studyPoint(sweep.points[index], sweep.metrics);
      },
      [&](std::size_t done) { progress.update(done); });
  progress.finish();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vppsim
