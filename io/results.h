// Result files of a run (DESIGN.md, "Outputs"; columns in
// docs/conventions.md): summary.json, apex.csv, events.csv, trajectory.csv
// and PNG plots. Every file is written to a temporary name in the output
// folder and renamed into place, so a reader never sees half a file.
// Numbers are written with 17 significant digits: the same run gives the
// same bytes.
#pragma once

#include <string>
#include <vector>

#include "analysis/hopper.h"
#include "analysis/metrics.h"
#include "io/scenario.h"

namespace vppsim {

struct ExpectationResult {
  bool passed = false;
  std::string description;  // "final_apex.y = 1.1250003 near 1.125 +- 0.001"
};

// Checks every <expect> of the scenario; an unknown metric name fails with
// a message listing the known ones.
std::vector<ExpectationResult> evaluateExpectations(const Scenario& scenario,
                                                    const RunResult& result,
                                                    const Metrics& metrics);

void writeRunOutputs(const std::string& dir, const Scenario& scenario, const RunResult& result,
                     const Metrics& metrics, const std::vector<ExpectationResult>& expectations);

// Renders the PNG plots with gnuplot from the CSV files in dir. Returns an
// explanation when plotting was not possible (gnuplot missing or failing).
std::string writePlots(const std::string& dir, const Scenario& scenario);

// A few lines for a person: outcome, hops, final apex, settling times.
std::string summaryText(const Scenario& scenario, const RunResult& result, const Metrics& metrics);

// Writes text to path atomically (temporary file + rename).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace vppsim
