// Google Benchmark: time per hop for TSLIP and XTSLIP at three integration
// accuracies, from the same scenarios as `vppsim bench` (the [P1] Fig. 6
// apex with VPPC-FP and dead-beat height control; the Fig. 11 apex on
// XTSLIP), on the Simbody engine and on the native one (the *Native
// benchmarks). Counters report integration steps and derivative evaluations
// (realize() calls on Simbody) per hop; `vppsim bench` prints the same
// figures with the apex-state error and the ratio of the engines.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/hopper.h"
#include "scenario/scenario.h"

namespace {
using namespace vppsim;

void hops(benchmark::State& state, const char* file, Engine engine) {
  const double accuracy = std::pow(10.0, -static_cast<double>(state.range(0)));
  const Scenario sc = readScenarioFile(file);
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  RunSettings settings;
  settings.hops = 20;
  settings.max_time = 1e3;
  settings.accuracy = accuracy;
  settings.engine = engine;
  long done = 0, steps = 0, realizations = 0, witness_evaluations = 0;
  for (auto _ : state) {
    const RunResult r = hopper.run(sc.initial, settings);
    done += static_cast<long>(r.apexes.size()) - 1;
    steps += r.stats.steps;
    realizations += r.stats.realizations;
    witness_evaluations += r.stats.witness_evaluations;
  }
  state.SetItemsProcessed(done);
  // Seconds per hop, printed with an SI prefix ("2.3m" is 2.3 ms).
  state.counters["s_per_hop"] = benchmark::Counter(static_cast<double>(done),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_hop"] = static_cast<double>(steps) / done;
  state.counters["realize_per_hop"] = static_cast<double>(realizations) / done;
  state.counters["witness_per_hop"] = static_cast<double>(witness_evaluations) / done;
}

constexpr const char* kTslip = VPPSIM_SCENARIO_DIR "/tslip-fig6-vppc-fp.xml";
constexpr const char* kXtslip = VPPSIM_SCENARIO_DIR "/xtslip-fig11-compare.xml";
void BM_TslipHop(benchmark::State& state) { hops(state, kTslip, Engine::Simbody); }
void BM_XtslipHop(benchmark::State& state) { hops(state, kXtslip, Engine::Simbody); }
void BM_TslipHopNative(benchmark::State& state) { hops(state, kTslip, Engine::Native); }
void BM_XtslipHopNative(benchmark::State& state) { hops(state, kXtslip, Engine::Native); }
BENCHMARK(BM_TslipHop)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_XtslipHop)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TslipHopNative)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_XtslipHopNative)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
