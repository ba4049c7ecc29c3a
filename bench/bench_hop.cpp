// Google Benchmark: time per hop for TSLIP and XTSLIP at three integration
// accuracies, from the same scenarios as `vppsim bench` (the [P1] Fig. 6
// apex with VPPC-FP and dead-beat height control; the Fig. 11 apex on
// XTSLIP), on the Simbody engine and on the native one (the *Native
// benchmarks). Counters report integration steps and derivative evaluations
// (realize() calls on Simbody) per hop; `vppsim bench` prints the same
// figures with the apex-state error and the ratio of the engines.
// BM_ApexMapCall* time one call of the apex return map as the stability
// analysis and the Python module's ApexMap make it (the Fig. 6 scenario at
// <analysis accuracy>, from the hop in place): bench/python_apex_map.py
// times the same call from Python (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>

#include "analysis/apex_map.h"
#include "sim/hopper.h"
#include "scenario/scenario.h"
#include "study/study.h"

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
void apexMapCalls(benchmark::State& state, Engine engine) {
  const Scenario sc = readScenarioFile(kTslip);
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  ApexMapSettings settings;
  settings.accuracy = sc.analysis.accuracy;
  settings.engine = engine;
  const ApexMap map(hopper, settings);
  const Eigen::VectorXd start = nominalFixedPoint(sc);
  for (auto _ : state) benchmark::DoNotOptimize(map(start));
}

void BM_TslipHop(benchmark::State& state) { hops(state, kTslip, Engine::Simbody); }
void BM_XtslipHop(benchmark::State& state) { hops(state, kXtslip, Engine::Simbody); }
void BM_TslipHopNative(benchmark::State& state) { hops(state, kTslip, Engine::Native); }
void BM_XtslipHopNative(benchmark::State& state) { hops(state, kXtslip, Engine::Native); }
void BM_ApexMapCall(benchmark::State& state) { apexMapCalls(state, Engine::Simbody); }
void BM_ApexMapCallNative(benchmark::State& state) { apexMapCalls(state, Engine::Native); }
BENCHMARK(BM_ApexMapCall)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ApexMapCallNative)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TslipHop)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_XtslipHop)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TslipHopNative)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_XtslipHopNative)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
