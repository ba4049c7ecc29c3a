// The checks of a scenario's <expect> elements against what the study ran:
// its runs (one, or one per <compare> variant) or the points of its sweep.
// They read only the study's results; the writers report them
// (output/results.h) and the CLI turns a failed one into its exit status.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "study/study.h"
#include "study/sweep_types.h"

namespace vppsim {

struct ExpectationResult {
  bool passed = false;
  std::string description;  // "final_apex.y = 1.1250003 near 1.125 +- 0.001"
};

// Checks every <expect> of the scenario against its runs (one, or one per
// <compare> variant, chosen by the expectation's variant attribute).
std::vector<ExpectationResult> evaluateExpectations(const Scenario& scenario,
                                                    const std::vector<StudyRun>& runs);
// Checks every <expect> of a <sweep> scenario against the grid points it names.
std::vector<ExpectationResult> evaluateSweepExpectations(const Scenario& scenario, const SweepResult& sweep);

}  // namespace vppsim
