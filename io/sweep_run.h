// Running a parameter map (<sweep>): every grid point is a scenario already
// read and validated (io/scenario.h), studied with exactly what its chosen
// metrics need (a simulation for run metrics, the stability analysis for
// lambda_max, the robustness search for dvx_max, dphi_max, dphidot_max).
// Points are spread over worker threads; each point is independent and its
// result is stored by grid index, so the map is identical for any thread
// count. A point that fails (LQR design, fixed point, the run itself) keeps
// its outcome and reason and never stops the map.
#pragma once

#include "analysis/sweep_types.h"
#include "io/progress.h"
#include "io/scenario.h"

namespace vppsim {

struct SweepRunOptions {
  unsigned threads = 0;  // 0: the scenario's <sweep threads>, and if that is 0 every core
  Progress::Mode progress = Progress::Mode::Auto;
};

SweepResult runSweep(const Scenario& scenario, const SweepRunOptions& options);

}  // namespace vppsim
