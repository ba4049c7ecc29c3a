// Time per hop, for `vppsim bench` and bench/ (Google Benchmark): one hopper
// built once, run from a given apex at several integration accuracies.
// For each accuracy it reports the wall time per hop (the best of a few
// repetitions, so that a busy machine inflates it less), the accepted
// integration steps (and rejected ones) and realize() calls per hop, and the largest apex-state
// error after `error_hops` hops against a run at `reference_accuracy`
// (1e-12), over every apex component (4 for TSLIP, 6 for XTSLIP; m, rad,
// m/s, rad/s mixed, as the apex map is).
#pragma once

#include <string>
#include <vector>

#include "sim/hopper.h"

namespace vppsim {

struct HopBenchmarkCase {
  std::string name;
  ModelParams model;
  ControlSelection control;
  ApexState initial;
  Engine engine = Engine::Simbody;
};

struct HopBenchmarkSettings {
  std::vector<double> accuracies = {1e-6, 1e-8, 1e-10};
  int hops = 200;       // timed hops per accuracy and repetition
  int repetitions = 3;  // the fastest repetition is reported
  int error_hops = 10;
  double reference_accuracy = 1e-12;
};

struct HopBenchmarkRow {
  double accuracy = 0;
  double ms_per_hop = 0;
  double steps_per_hop = 0;
  double rejected_per_hop = 0;  // rejected integration steps
  double realizations_per_hop = 0;
  double witness_evaluations_per_hop = 0;  // each realizes to the witness's stage only
  double apex_error = 0;                   // max |S_10 - S_10(reference)|
  int hops = 0;                            // hops actually timed (fewer if the run ended early)
};

// Throws std::runtime_error if a run ends before its hops (the benchmark
// case must be a gait that keeps hopping).
std::vector<HopBenchmarkRow> benchmarkHops(const HopBenchmarkCase& c, const HopBenchmarkSettings& s);

}  // namespace vppsim
