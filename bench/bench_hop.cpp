// Google Benchmark: time per TSLIP hop at three integration accuracies, from
// the [P1] Fig. 6 perturbed apex with VPPC-FP and dead-beat height control.
// Counters report integration steps and realize(Acceleration) calls per hop.
// `vppsim bench` prints the same figures with the apex-state error.
#include <benchmark/benchmark.h>

#include <cmath>

#include "analysis/hopper.h"

namespace {
using namespace vppsim;

void BM_TslipHop(benchmark::State& state) {
  const double accuracy = std::pow(10.0, -static_cast<double>(state.range(0)));
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  control[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  Hopper hopper(defaultTslipParams(), control);
  const double deg = M_PI / 180.0;
  const ApexState perturbed{1.125, 110 * deg, 2.0, 50 * deg};
  RunSettings settings;
  settings.hops = 20;
  settings.max_time = 1e3;
  settings.accuracy = accuracy;
  long hops = 0, steps = 0, realizations = 0;
  for (auto _ : state) {
    const RunResult r = hopper.run(perturbed, settings);
    hops += static_cast<long>(r.apexes.size()) - 1;
    steps += r.stats.steps;
    realizations += r.stats.realizations;
  }
  state.SetItemsProcessed(hops);
  // Seconds per hop, printed with an SI prefix ("2.3m" is 2.3 ms).
  state.counters["s_per_hop"] = benchmark::Counter(
      static_cast<double>(hops), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_hop"] = static_cast<double>(steps) / hops;
  state.counters["realize_per_hop"] = static_cast<double>(realizations) / hops;
}
BENCHMARK(BM_TslipHop)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
