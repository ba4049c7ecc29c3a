// One scenario's LQR design, simulation and analyses; see study.h.
#include "study/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "bodies/units.h"
#include "study/outcomes.h"

namespace vppsim {
namespace {
// The most stance samples the VPP estimate keeps (64 MB): a million is
// hundreds of thousands of hops at the default 5 ms interval.
constexpr std::size_t kMaxVppSamples = 1000000;
// Work predicted to take less than this (wall clock) shows no progress: a
// bar or line for every short run would clutter `vppsim check` and the test
// logs, and Progress's own rate limit still prints its final line.
constexpr double kShowProgressFrom = 1.0;  // s
// The prediction waits this long, so that the first hops, which cost up to
// three times the later ones (measured on XTSLIP after a perturbation), do
// not make short work look long. Work shorter than this is never shown.
constexpr double kJudgeAfter = 0.2;  // s

// A Progress that exists only for long work. Whether the work is long is
// judged once, kJudgeAfter into it, by extrapolating the fraction done so
// far; the Progress starts then, so its elapsed time and ETA leave out those
// first 0.2 s, a fifth at most of work shown and less the longer it runs.
class LongWorkProgress {
 public:
  explicit LongWorkProgress(Progress::Mode mode) : mode_(mode), start_(std::chrono::steady_clock::now()) {}

  // Time to call judge(): not judged yet, and kJudgeAfter has passed.
  bool judging() const { return !judged_ && mode_ != Progress::Mode::Quiet && elapsed() >= kJudgeAfter; }
  // Once: shows `label` with `total` units from now on when the work, with
  // fraction_done of it done, is predicted to take kShowProgressFrom or more.
  void judge(const std::string& label, std::size_t total, double fraction_done) {
    if (judged_) return;
    judged_ = true;
    total_ = total;
    if (mode_ != Progress::Mode::Quiet && elapsed() >= kShowProgressFrom * fraction_done)
      progress_ = std::make_unique<Progress>(label, total, mode_);
  }
  void update(std::size_t done) {
    if (progress_) progress_->update(std::min(done, total_));
  }
  // complete: the work ended normally and counts as all done (a run that
  // reached the limit not predicted to end it).
  void finish(bool complete) {
    if (!progress_) return;
    if (complete) progress_->update(total_);
    progress_->finish();
  }

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  Progress::Mode mode_;
  std::chrono::steady_clock::time_point start_;
  bool judged_ = false;
  std::size_t total_ = 0;
  std::unique_ptr<Progress> progress_;
};

// The apex map's failure as the robustness search's MapStep.
ReturnMap returnMapOf(const ApexMap& map) {
  return [&map](const Eigen::VectorXd& s) {
    const ApexStep step = map(s);
    MapStep out;
    out.ok = step.ok;
    out.next = step.next;
    if (!step.ok) {
      out.outcome = step.outcome;
      out.reason = step.reason;
    }
    return out;
  };
}
}  // namespace

StudyOptions studyOptionsOf(const Scenario& sc, Progress::Mode progress) {
  StudyOptions o;
  o.progress = progress;
  o.stability = sc.analysis.stability;
  o.robustness = sc.analysis.robustness;
  o.vpp_estimate = sc.analysis.vpp_estimate;
  o.claims = !sc.claims.empty();
  return o;
}

std::string StudyRun::outcome() const {
  if (!setup_failure.empty()) return setup_outcome;
  if (!simulated) return studyOutcomeName(StudyOutcome::Analysed);
  return outcomeName(run.outcome);
}

std::string StudyRun::reason() const {
  if (!setup_failure.empty()) return setup_failure;
  return simulated ? run.reason : "";
}

bool StudyRun::endedNormally() const {
  if (!setup_failure.empty()) return false;
  return !simulated || run.outcome == Outcome::Completed || run.outcome == Outcome::TimeLimit;
}

bool settlesAgainstOwnFixedPoint(const Scenario& sc) {
  return !sc.analysis.fixed_point.empty() || !sc.analysis.hold.empty();
}

Eigen::VectorXd nominalFixedPoint(const Scenario& sc) {
  const std::vector<double>& given = sc.analysis.fixed_point;
  if (!given.empty())
    return Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
  double y0 = sc.initial.y;
  const LawSelection& height = sc.control.at(Slot::Height);
  const LawEntry* height_law = findLaw(Slot::Height, height.name);
  if (height_law && height_law->apex_height_target)
    if (const std::optional<double> target = height_law->apex_height_target(height.params)) y0 = *target;
  ApexState upright;
  upright.y = y0;
  upright.phi = kPi / 2;
  const ApexLayout& layout = apexLayoutOf(sc.model.type);
  Eigen::VectorXd nominal = apexVector(upright, layout);
  // A search that holds a component (a running gait family, chosen by its
  // speed) starts from the initial apex's value of it: upright at rest
  // would find the gait with vx = 0, hopping in place, for every variant.
  if (!sc.analysis.hold.empty()) {
    const Eigen::VectorXd initial = apexVector(sc.initial, layout);
    for (std::size_t i = 0; i < layout.names.size(); ++i)
      if (layout.names[i] == sc.analysis.hold)
        nominal[static_cast<Eigen::Index>(i)] = initial[static_cast<Eigen::Index>(i)];
  }
  return nominal;
}

RunSettings runSettingsOf(const Scenario& sc, bool with_trajectory) {
  RunSettings rs;
  static_cast<RunLimits&>(rs) = sc.simulate;
  rs.trajectory_interval = with_trajectory ? sc.output.trajectory_interval : 0.0;
  return rs;
}

StabilitySettings stabilitySettingsOf(const Scenario& sc, const ApexLayout& layout) {
  StabilitySettings ss;
  ss.refine = sc.analysis.refine;
  ss.exclude_neutral = sc.analysis.exclude_neutral;
  for (std::size_t i = 0; i < layout.names.size(); ++i)
    if (layout.names[i] == sc.analysis.hold) ss.hold = static_cast<int>(i);
  if (!sc.analysis.steps.empty())
    ss.steps = Eigen::Map<const Eigen::VectorXd>(sc.analysis.steps.data(),
                                                 static_cast<Eigen::Index>(sc.analysis.steps.size()));
  return ss;
}

RobustnessSettings robustnessSettingsOf(const Scenario& sc) {
  RobustnessSettings r;
  const ParamValues& p = sc.analysis.robustness_params;
  if (p.empty()) return r;
  r.horizon = static_cast<int>(p.at("horizon"));
  r.hold_hops = static_cast<int>(p.at("hold"));
  r.settled_fraction = p.at("settled_fraction");
  r.linear_margin = p.at("linear_margin");
  r.vx = p.at("neighbourhood_vx");
  r.y = p.at("neighbourhood_y");
  r.phi = p.at("neighbourhood_phi");
  r.phidot = p.at("neighbourhood_phidot");
  r.phi_reduction = p.at("phi_reduction");
  r.phidot_final = p.at("phidot_final");
  r.vx_search = {p.at("vx_cap"), p.at("vx_step"), p.at("vx_tolerance")};
  r.phi_search = {p.at("phi_cap"), p.at("phi_step"), p.at("phi_tolerance")};
  r.phidot_search = {p.at("phidot_cap"), p.at("phidot_step"), p.at("phidot_tolerance")};
  return r;
}

namespace {
// The law's design step, run before the simulation when the law asks for
// one; false when it failed (out.setup_failure says why). `control` gets
// the designed law.
bool applyDesignStep(const Scenario& sc, const Eigen::VectorXd& start, StudyRun& out,
                     ControlSelection& control) {
  const std::optional<Slot> slot = designStepSlot(control);
  if (slot) {
    const LawSelection& law = control.at(*slot);
    LqrDesignSettings settings = lqrDesignSettings(law);
    settings.engine = sc.simulate.engine;
    out.lqr = designLqr(sc.model, control, start, settings);
    if (!out.lqr->ok) {
      out.setup_failure = out.lqr->failure;
      out.setup_outcome = linearDesignOf(law, *slot)->failure_outcome;
      return false;
    }
    control = withDesignedGain(control, *out.lqr);
    out.scenario.control = {control.begin(), control.end()};
  }
  return true;
}

// The stance samples the VPP estimate reads, at most kMaxVppSamples of them.
struct StanceSamples {
  std::vector<GrfSample> samples;
  bool cut = false;  // more than kMaxVppSamples were offered
};

// Shows a run's progress: the unit is the limit that ends the run first,
// judged from the hops so far: hops against the hop limit, or whole
// simulated seconds against max_time. A run that ends at the other limit
// jumps to done.
void showRunProgress(const Scenario& sc, const std::string& run_name, LongWorkProgress& progress,
                     bool& in_hops, RunSettings& run_settings) {
  run_settings.on_apex = [&sc, &progress, &in_hops, run_name](const ApexRecord& apex) {
    if (progress.judging()) {
      const double hop_fraction = static_cast<double>(apex.hop) / sc.simulate.hops;
      const double time_fraction = apex.t / sc.simulate.max_time;
      in_hops = hop_fraction >= time_fraction;
      progress.judge("run " + run_name + (in_hops ? " (hops)" : " (simulated s)"),
                     in_hops ? static_cast<std::size_t>(sc.simulate.hops)
                             : static_cast<std::size_t>(std::ceil(sc.simulate.max_time)),
                     std::max(hop_fraction, time_fraction));
    }
    progress.update(in_hops ? static_cast<std::size_t>(apex.hop) : static_cast<std::size_t>(apex.t));
  };
}

// The simulation: the trajectory is streamed, never kept whole: to
// trajectory.csv when the results are written, and its stance samples for
// the VPP estimate into `stance`.
void simulateStep(const Scenario& sc, const StudyOptions& options, const std::string& name, Hopper& hopper,
                  StudyRun& out, StanceSamples& stance) {
  RunSettings run_settings = runSettingsOf(sc, options.trajectory);
  std::unique_ptr<TrajectorySink> csv;
  if (options.trajectory && options.trajectory_sinks) csv = options.trajectory_sinks(std::nullopt, name);
  run_settings.trajectory_sink = [&](const TrajectorySample& t) {
    if (csv) csv->add(t);
    if (!options.vpp_estimate || !inStance(t.phase)) return;
    if (stance.samples.size() < kMaxVppSamples)
      stance.samples.push_back({t.t, t.foot_x, 0.0, t.grf_x, t.grf_y, t.x, t.y, t.phi});
    else
      stance.cut = true;
  };
  LongWorkProgress progress(options.progress);
  bool in_hops = true;
  if (options.progress != Progress::Mode::Quiet)
    showRunProgress(sc, out.name, progress, in_hops, run_settings);
  out.run = hopper.run(sc.initial, run_settings);
  if (csv) csv->close();
  progress.finish(out.run.outcome == Outcome::Completed || out.run.outcome == Outcome::TimeLimit);
  out.simulated = true;
  for (const auto& [metric, value] : computeMetrics(out.run)) out.metrics[metric] = value;
}

// The VPP estimate from the stance samples after vpp_skip_hops.
void vppEstimateStep(const Scenario& sc, const StanceSamples& stance, StudyRun& out) {
  const double t_start = sc.analysis.vpp_skip_hops < static_cast<int>(out.run.apexes.size())
                             ? out.run.apexes[static_cast<std::size_t>(sc.analysis.vpp_skip_hops)].t
                             : out.run.t_end;
  std::vector<GrfSample> samples;
  for (const GrfSample& g : stance.samples)
    if (g.t >= t_start) samples.push_back(g);
  if (stance.cut) {
    out.vpp_estimate = VppEstimate{};
    out.vpp_estimate->failure = "more than " + std::to_string(kMaxVppSamples) +
                                " stance samples: choose a larger output@trajectory_interval";
  } else {
    out.vpp_estimate = estimateVpp(samples, sc.analysis.vpp_min_force);
  }
  if (out.vpp_estimate->ok) {
    out.metrics["vpp.r_vpp"] = out.vpp_estimate->r_vpp;
    out.metrics["vpp.rms_miss"] = out.vpp_estimate->rms_miss;
  }
}

// The fixed point, its Jacobian and eigenvalues.
void stabilityStep(const Scenario& sc, Hopper& hopper, const Eigen::VectorXd& start, StudyRun& out) {
  ApexMapSettings ms;
  ms.accuracy = sc.analysis.accuracy;
  ms.engine = sc.simulate.engine;
  const ApexMap map(hopper, ms);
  out.stability = analyseStability(map, start, stabilitySettingsOf(sc, map.layout()));
  if (out.stability->ok) out.metrics["lambda_max"] = out.stability->eigen.lambda_max;
}

// S* for the settling reference and the robustness search: the stability
// analysis's when it ran; otherwise found by its search (a running gait's
// held component kept), at most once a study.
struct StudyFixedPoint {
  std::optional<Eigen::VectorXd> point;
  std::string failure;  // why there is none
};

StudyFixedPoint studyFixedPoint(const Scenario& sc, Hopper& hopper, const Eigen::VectorXd& start,
                                const StudyRun& out) {
  if (out.stability) {
    if (out.stability->ok) return {out.stability->fixed_point, ""};
    return {std::nullopt, out.stability->failure};
  }
  ApexMapSettings ms;
  ms.accuracy = sc.analysis.accuracy;
  ms.engine = sc.simulate.engine;
  const ApexMap map(hopper, ms);
  const StabilityResult found = locateFixedPoint(map, start, stabilitySettingsOf(sc, map.layout()));
  if (!found.ok) return {std::nullopt, found.failure};
  return {found.fixed_point, ""};
}

// The run's settling times: a running gait's against its own S*
// (settlesAgainstOwnFixedPoint), any other against the hop in place.
void settlingStep(const Scenario& sc, const ApexLayout& layout, const StudyFixedPoint& fixed_point,
                  StudyRun& out) {
  SettlingReference reference;
  if (settlesAgainstOwnFixedPoint(sc)) {
    reference.own_fixed_point = true;
    if (fixed_point.point)
      reference.point = apexFromVector(*fixed_point.point, layout);
    else
      reference.failure = "the gait's fixed point was not found: " + fixed_point.failure;
  }
  out.settling = computeSettling(out.run, reference);
  putSettlingMetrics(out.settling, out.metrics);
}

// The robustness search around fixed_point, with its progress: the unit is
// a probe run or ruled out: the total is the most probes the three searches
// can need, and a search that narrows or ends early rules out the rest
// (analysis/robustness.h, RobustnessProgress).
void robustnessStep(const Scenario& sc, const StudyOptions& options, Hopper& hopper,
                    const Eigen::VectorXd& fixed_point, StudyRun& out) {
  ApexMapSettings ms;
  const ParamValues& p = sc.analysis.robustness_params;
  ms.accuracy = p.count("accuracy") ? p.at("accuracy") : RobustnessSettings{}.accuracy;
  ms.engine = sc.simulate.engine;
  const ApexMap map(hopper, ms);
  const ApexLayout& layout = map.layout();
  RobustnessSettings settings = robustnessSettingsOf(sc);
  // The Jacobian at the same fixed point lets probes stop once the
  // linearised map settles them (analysis/robustness.h, rule (b)).
  if (out.stability && out.stability->ok) settings.jacobian = out.stability->jacobian;
  LongWorkProgress progress(options.progress);
  std::size_t most_probes = 0;
  if (options.progress != Progress::Mode::Quiet) {
    most_probes = static_cast<std::size_t>(maxRobustnessProbes(settings));
    settings.on_probe = [&](const RobustnessProgress& p) {
      const std::size_t done = most_probes - std::min(most_probes, static_cast<std::size_t>(p.probes_left));
      if (progress.judging())
        progress.judge("robustness " + out.name + " (probes run or ruled out)", most_probes,
                       static_cast<double>(done) / static_cast<double>(most_probes));
      progress.update(done);
    };
  }
  out.robustness = analyseRobustness(returnMapOf(map), fixed_point,
                                     {layout.y, layout.phi, layout.vx, layout.phidot}, settings);
  progress.finish(true);
  out.metrics["dvx_max"] = out.robustness->dvx.limit;
  out.metrics["dphi_max"] = out.robustness->dphi.limit;
  out.metrics["dphidot_max"] = out.robustness->dphidot.limit;
}
}  // namespace

StudyRun runStudy(const Scenario& sc, const StudyOptions& options, const std::string& name) {
  StudyRun out;
  out.name = name.empty() ? sc.name : name;
  out.scenario = sc;
  // Every metric unknown (NaN) until a step computes it; the map is made
  // once and copied, which is cheaper than building it per sweep point.
  static const Metrics unknown = [] {
    Metrics metrics;
    for (const auto& m : allMetricNames()) metrics[m] = std::numeric_limits<double>::quiet_NaN();
    return metrics;
  }();
  out.metrics = unknown;
  if (options.claims) {
    out.claims = evaluateClaims(sc.claims);
    putClaimMetrics(out.claims, out.metrics);
  }
  const Eigen::VectorXd start = nominalFixedPoint(sc);

  ControlSelection control(sc.control.begin(), sc.control.end());
  if (!applyDesignStep(sc, start, out, control)) return out;

  Hopper hopper(sc.model, control);
  StanceSamples stance;
  if (options.simulate) simulateStep(sc, options, name, hopper, out, stance);
  if (options.vpp_estimate && out.simulated) vppEstimateStep(sc, stance, out);
  if (options.stability) stabilityStep(sc, hopper, start, out);
  StudyFixedPoint fixed_point;
  if ((out.simulated && settlesAgainstOwnFixedPoint(sc)) || options.robustness)
    fixed_point = studyFixedPoint(sc, hopper, start, out);
  if (out.simulated) settlingStep(sc, hopper.model().apexLayout(), fixed_point, out);
  if (options.robustness) robustnessStep(sc, options, hopper, fixed_point.point.value_or(start), out);
  return out;
}

std::vector<StudyRun> runScenario(const Scenario& sc, const StudyOptions& options) {
  std::vector<StudyRun> runs;
  if (sc.variants.empty()) {
    runs.push_back(runStudy(sc, options));
    return runs;
  }
  for (std::size_t k = 0; k < sc.variants.size(); ++k) {
    StudyOptions variant = options;
    if (options.trajectory_sinks)
      variant.trajectory_sinks = [&options, k](std::optional<std::size_t>, const std::string& variant_name) {
        return options.trajectory_sinks(k, variant_name);
      };
    runs.push_back(runStudy(sc.variants[k].scenario, variant, sc.variants[k].name));
  }
  return runs;
}

}  // namespace vppsim
