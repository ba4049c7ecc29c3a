// Hop benchmark; see hop_benchmark.h.
#include "sim/hop_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bodies/legged_model.h"

namespace vppsim {
namespace {
RunResult runAt(Hopper& hopper, const HopBenchmarkCase& c, double accuracy, int hops) {
  RunSettings rs;
  rs.hops = hops;
  rs.accuracy = accuracy;
  rs.max_time = 1e4;
  rs.engine = c.engine;
  RunResult r = hopper.run(c.initial, rs);
  if (r.outcome != Outcome::Completed)
    throw std::runtime_error("benchmark " + c.name + ": the run ended as " + outcomeName(r.outcome) +
                             " after " + std::to_string(r.apexes.size() - 1) + " hops (" + r.reason + ")");
  return r;
}

Eigen::VectorXd apexAfter(Hopper& hopper, const HopBenchmarkCase& c, double accuracy, int hops) {
  const RunResult r = runAt(hopper, c, accuracy, hops);
  return apexVector(r.apexes.back().state, apexLayoutOf(c.model.type));
}
}  // namespace

std::vector<HopBenchmarkRow> benchmarkHops(const HopBenchmarkCase& c, const HopBenchmarkSettings& s) {
  Hopper hopper(c.model, c.control);
  const Eigen::VectorXd reference = apexAfter(hopper, c, s.reference_accuracy, s.error_hops);
  std::vector<HopBenchmarkRow> rows;
  for (double accuracy : s.accuracies) {
    HopBenchmarkRow row;
    row.accuracy = accuracy;
    row.apex_error = (apexAfter(hopper, c, accuracy, s.error_hops) - reference).cwiseAbs().maxCoeff();
    row.ms_per_hop = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < std::max(1, s.repetitions); ++rep) {
      const auto start = std::chrono::steady_clock::now();
      const RunResult r = runAt(hopper, c, accuracy, s.hops);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const double n = static_cast<double>(r.apexes.size() - 1);
      row.hops = static_cast<int>(n);
      row.ms_per_hop = std::min(row.ms_per_hop, ms / n);
      row.steps_per_hop = static_cast<double>(r.stats.steps) / n;
      row.rejected_per_hop = static_cast<double>(r.stats.rejected) / n;
      row.realizations_per_hop = static_cast<double>(r.stats.realizations) / n;
      row.witness_evaluations_per_hop = static_cast<double>(r.stats.witness_evaluations) / n;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace vppsim
