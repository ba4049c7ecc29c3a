// A scenario's study: everything `vppsim run` and `vppsim check` compute for
// one scenario or for each variant of its <compare>, and what a <sweep>
// computes at each grid point.
//
// Order of work for one configuration:
//   1. VPPC-LQR: if the VPP adaptation is `lqr` without an explicit gain,
//      design K from the linearised VPPC-FP apex map (analysis/lqr_design.h)
//      and put it into the control selection.
//   2. Build the hopper once and, as asked: run the simulation; analyse
//      stability (fixed point, Jacobian, eigenvalues of the closed-loop
//      map); search the robustness limits ([P1] Definition 1).
//   3. Collect the metrics by name: the run metrics (analysis/metrics.h),
//      lambda_max, dvx_max, dphi_max, dphidot_max, vpp.r_vpp, vpp.rms_miss.
//   4. Its <claims>, when asked: each evaluated from probes of its own
//      (study/claims.h), whatever the design step or the run gave.
// The VPP estimate ([P2] App. B) uses the stance samples of the trajectory
// after the first skip_hops hops.
// The fixed point search starts from <analysis fixed_point>, or from
// in-place hopping [y0, 90deg, 0, 0] with y0 the height law's apex height
// (the initial apex height when there is no height law).
//
// Progress (study/progress.h, on stderr) of the two long pieces of work, when
// StudyOptions::progress is not Quiet: the simulation, in hops against the
// hop limit or in simulated seconds against max_time, whichever the hops so
// far predict to end the run; the robustness analysis, in probes run or
// ruled out against the most the three searches can need (the number of
// probes is not known in advance: a scan, then a bisection). Either is shown
// only when, 0.2 s into it, it is predicted to take a second or more; see
// study.cpp.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/lqr_design.h"
#include "analysis/metrics.h"
#include "analysis/robustness.h"
#include "analysis/stability.h"
#include "analysis/vpp_estimate.h"
#include "study/claims.h"
#include "study/progress.h"
#include "scenario/scenario.h"

namespace vppsim {

// Where one run streams its trajectory while it runs. The study knows no
// files: the writers of output/ (trajectoryCsvSinks, output/results.h)
// implement it.
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  virtual void add(const TrajectorySample& sample) = 0;
  virtual void close() = 0;  // the run has ended: keep what was written
};
// Makes the sink of one run, before it starts: variant is the run's index in
// <compare> (none without <compare>), variant_name its name.
using TrajectorySinks = std::function<std::unique_ptr<TrajectorySink>(std::optional<std::size_t> variant,
                                                                      const std::string& variant_name)>;

struct StudyOptions {
  bool simulate = true;
  bool trajectory = true;
  bool stability = false;
  bool robustness = false;
  bool vpp_estimate = false;  // needs the trajectory
  bool claims = false;        // evaluate the scenario's <claims> (study/claims.h)
  // When set, each run streams its trajectory to the sink this makes while it
  // runs; it is never held in memory (RunResult::trajectory stays empty).
  TrajectorySinks trajectory_sinks;
  // Quiet by default: a sweep's grid points show nothing of their own (the
  // sweep counts the points); `vppsim run` and `check` pass --quiet or Auto.
  Progress::Mode progress = Progress::Mode::Quiet;
};

// What the scenario itself asks for: a simulation with trajectory, and the
// analyses of its <analysis> element, with the given progress display.
StudyOptions studyOptionsOf(const Scenario& sc, Progress::Mode progress = Progress::Mode::Quiet);

struct StudyRun {
  std::string name;           // the variant's name; the scenario's name without <compare>
  Scenario scenario;          // the configuration studied
  std::string setup_failure;  // the design step failed: nothing was simulated or analysed
  std::string setup_outcome;  // its outcome name (LinearDesign::failure_outcome)
  std::optional<LqrDesign> lqr;
  bool simulated = false;
  RunResult run;
  std::optional<StabilityResult> stability;
  std::optional<RobustnessResult> robustness;
  std::optional<VppEstimate> vpp_estimate;
  Settling settling;                // of the simulation, against its reference (settlesAgainstOwnFixedPoint)
  std::vector<ClaimResult> claims;  // StudyOptions::claims: each claim, its columns also in metrics
  Metrics metrics;

  // The design step's failure outcome ("lqr_design_failed"), or the run's
  // outcome name, or "analysed" when the study did not simulate.
  std::string outcome() const;
  std::string reason() const;
  // A run that ended at its hop or time limit, and no setup failure.
  bool endedNormally() const;
};

Eigen::VectorXd nominalFixedPoint(const Scenario& sc);
// What a run's settling times are measured against (analysis/metrics.h): a
// scenario that names its gait (<analysis fixed_point>, or a fixed-point
// search that holds a component, a running gait chosen by its speed) is
// measured against that gait's S*: the stability analysis' when it ran, else
// the given point (refine="false") or the one searched from it; the
// upright hop in place otherwise.
bool settlesAgainstOwnFixedPoint(const Scenario& sc);
RunSettings runSettingsOf(const Scenario& sc, bool with_trajectory);
RobustnessSettings robustnessSettingsOf(const Scenario& sc);
// The stability analysis's settings from <analysis> and <stability>.
StabilitySettings stabilitySettingsOf(const Scenario& sc, const ApexLayout& layout);

StudyRun runStudy(const Scenario& sc, const StudyOptions& options, const std::string& name = "");

// The scenario's runs: one per <variant>, or the scenario itself.
std::vector<StudyRun> runScenario(const Scenario& sc, const StudyOptions& options);

}  // namespace vppsim
