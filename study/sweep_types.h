// The result of a parameter map (<sweep>, docs/architecture.md "Scenario files"): a
// grid over parameter paths (the same paths as `--set`), one point per
// combination in grid order (first axis slowest), each with its outcome and
// the chosen metrics, crossed with the variants of a <compare> or a law axis
// when there are some. A point that fails keeps its outcome and reason and
// has no metric values.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "study/outcomes.h"

namespace vppsim {

struct SweepPoint {
  std::vector<double> values;             // one per axis
  std::string outcome;                    // study/outcomes.h: "ok", or the failure outcome name
  std::string reason;                     // empty when ok
  std::map<std::string, double> metrics;  // chosen metric -> value (NaN: undefined)
  std::string variant;                    // its variant ("" without a variant dimension)
};

struct SweepResult {
  std::vector<SweepParameter> axes;  // the <sweep>'s parameters, in grid order
  std::vector<std::string> metrics;  // the chosen metric names, in column order
  // The variant dimension (SweepOptions::variants): empty, or one block of
  // points per variant, in this order.
  std::vector<std::string> variants;
  std::vector<SweepPoint> points;  // grid order: variant slowest, then the first axis
  double seconds = 0;              // wall time of the sweep
  unsigned threads = 1;
};

}  // namespace vppsim
