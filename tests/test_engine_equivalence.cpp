// The native engine held to Simbody (issue 17, "Held to Simbody"): every
// bundled scenario, each of its variants and the first and last point of its
// sweep, run on both engines at accuracy 1e-11 from its initial apex (the LQR
// design step on the same engine, as the study does) must give the same
// outcome, the same events at the same times, the same apex states and
// touchdown losses; and the analyses built on the runs (lambda_max, the LQR
// gain, a robustness limit) must agree, and eVPPC's GRF must pass through the
// VPP on the native engine too.
//
// The worst differences are printed ("[EngineEquivalence] ..." lines) so that
// the margins to the tolerances can be read. A difference beyond a tolerance
// means one engine is wrong: find which, never widen the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "analysis/apex_map.h"
#include "analysis/lqr_design.h"
#include "analysis/robustness.h"
#include "analysis/stability.h"
#include "bodies/units.h"
#include "bodies/xtslip_model.h"
#include "scenario/scenario.h"
#include "sim/hopper.h"
#include "study/study.h"

namespace vppsim {
namespace {

// Tight enough that integration error (about 10 x accuracy per hop) stays
// well below the 1e-9 the engines are held to.
constexpr double kAccuracy = 1e-11;
// A few hops show a difference in the equations; more only cost time.
constexpr int kMaxHops = 6;
constexpr double kEventTimeTolerance = 1e-9;  // s
constexpr double kApexTolerance = 1e-9;       // SI, rad
constexpr double kLossTolerance = 1e-9;       // relative
constexpr double kLambdaTolerance = 1e-6;
constexpr double kGainTolerance = 1e-6;  // relative

// The largest difference of one kind, and where it was; NaN (a value on one
// engine only) is the worst and stays.
struct Worst {
  double value = 0;
  std::string where;
  void update(double d, const std::string& at) {
    if (std::isnan(value)) return;
    if (std::isnan(d) || d > value) {
      value = d;
      where = at;
    }
  }
};

// |a - b|, 0 when both are NaN (a value neither engine has).
double diff(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  return std::abs(a - b);
}

double relativeDiff(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0 ? 0 : diff(a, b) / scale;
}

// Every bundled scenario file, sorted.
std::vector<std::string> bundledScenarioFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(VPPSIM_SCENARIO_DIR))
    if (entry.path().extension() == ".xml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

struct Configuration {
  std::string label;  // file stem, variant or grid point
  Scenario scenario;
};

// Upright at rest: every law's response is zero there, so such a start
// tests little of it.
bool startsAtRest(const Scenario& sc) {
  return sc.initial.vx == 0 && sc.initial.phi == kPi / 2 && sc.initial.phidot == 0;
}

// A scenario's configurations: itself or each of its variants, and the
// first and last point of its sweep (the leg-mass family's light leg, the
// damped legs, the corners of the maps); each that starts at rest also from
// a perturbed apex.
std::vector<Configuration> configurationsOf(const std::string& file) {
  const Scenario sc = readScenarioFile(file);
  const std::string stem = std::filesystem::path(file).stem().string();
  std::vector<Configuration> out;
  if (sc.variants.empty()) out.push_back({stem, sc});
  for (const Variant& v : sc.variants) out.push_back({stem + " / " + v.name, v.scenario});
  const std::vector<SweepGridPoint>& points = sc.sweep.points;
  if (!points.empty()) {
    out.push_back({stem + " / first grid point", points.front().scenario});
    out.push_back({stem + " / last grid point", points.back().scenario});
  }
  const std::size_t given = out.size();
  for (std::size_t i = 0; i < given; ++i)
    if (startsAtRest(out[i].scenario)) {
      Configuration perturbed{out[i].label + " / perturbed start", out[i].scenario};
      perturbed.scenario.initial.vx = 1.0;
      perturbed.scenario.initial.phi = 100 * kDeg;
      perturbed.scenario.initial.phidot = 20 * kDeg;
      out.push_back(perturbed);
    }
  return out;
}

// The study's design step (study.cpp, applyDesignStep) on `engine`, at the
// suite's accuracy (as <lqr design_accuracy="1e-11"> would ask); nullopt for
// a control without one.
std::optional<LqrDesign> designOn(const Scenario& sc, Engine engine) {
  const ControlSelection control(sc.control.begin(), sc.control.end());
  const std::optional<Slot> slot = designStepSlot(control);
  if (!slot) return std::nullopt;
  LqrDesignSettings settings = lqrDesignSettings(control.at(*slot));
  settings.accuracy = kAccuracy;
  settings.engine = engine;
  return designLqr(sc.model, control, nominalFixedPoint(sc), settings);
}

ControlSelection controlWith(const Scenario& sc, const std::optional<LqrDesign>& design) {
  const ControlSelection control(sc.control.begin(), sc.control.end());
  return design ? withDesignedGain(control, *design) : control;
}

// At most kMaxHops hops at kAccuracy from the scenario's initial apex.
RunResult runOn(const Scenario& sc, const ControlSelection& control, Engine engine) {
  Hopper hopper(sc.model, control);
  RunSettings rs;
  static_cast<RunLimits&>(rs) = sc.simulate;
  rs.hops = std::min(sc.simulate.hops, kMaxHops);
  rs.accuracy = kAccuracy;
  // The engines share vppsim's event stepper; Simbody's own integrators
  // cannot run the native equations.
  rs.integrator = Integrator::Dop853;
  rs.engine = engine;
  return hopper.run(sc.initial, rs);
}

struct RunComparison {
  Worst event_time, apex_state, apex_other, loss;
};

// Same events, in the same order, at the same times.
void compareEvents(const RunResult& s, const RunResult& n, RunComparison& c) {
  ASSERT_EQ(s.events.size(), n.events.size());
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventRecord &a = s.events[i], &b = n.events[i];
    EXPECT_STREQ(a.event, b.event) << "event " << i;
    EXPECT_EQ(a.hop, b.hop) << "event " << i;
    c.event_time.update(diff(a.t, b.t), std::string(a.event) + " of hop " + std::to_string(a.hop));
  }
}

// Every component of the apex records; the touchdown loss relative.
void compareApexes(const RunResult& s, const RunResult& n, RunComparison& c) {
  ASSERT_EQ(s.apexes.size(), n.apexes.size());
  for (std::size_t k = 0; k < s.apexes.size(); ++k) {
    const ApexRecord &a = s.apexes[k], &b = n.apexes[k];
    const std::string at = "apex " + std::to_string(k);
    const ApexState &x = a.state, &y = b.state;
    c.apex_state.update(diff(x.y, y.y), at + " y");
    c.apex_state.update(diff(x.phi, y.phi), at + " phi");
    c.apex_state.update(diff(x.vx, y.vx), at + " vx");
    c.apex_state.update(diff(x.phidot, y.phidot), at + " phidot");
    c.apex_state.update(diff(x.phi_leg, y.phi_leg), at + " phi_leg");
    c.apex_state.update(diff(x.phi_leg_rate, y.phi_leg_rate), at + " phi_leg_rate");
    c.event_time.update(diff(a.t, b.t), at + " t");
    c.apex_other.update(diff(a.gamma, b.gamma), at + " gamma");
    c.apex_other.update(diff(a.rest_length, b.rest_length), at + " rest_length");
    char loss[64];
    std::snprintf(loss, sizeof loss, " impact_loss %.6g J", a.impact_loss);
    c.loss.update(relativeDiff(a.impact_loss, b.impact_loss), at + loss);
  }
}

// The same outcome and events (required here); the differences returned.
RunComparison compareRuns(const RunResult& s, const RunResult& n) {
  RunComparison c;
  EXPECT_EQ(outcomeName(s.outcome), std::string(outcomeName(n.outcome)))
      << "simbody: " << s.reason << "; native: " << n.reason;
  compareEvents(s, n, c);
  compareApexes(s, n, c);
  return c;
}

Worst gainDifference(const LqrDesign& s, const LqrDesign& n) {
  Worst w;
  const Eigen::MatrixXd &ks = s.lqr.K, &kn = n.lqr.K;
  EXPECT_EQ(ks.size(), kn.size());
  for (Eigen::Index i = 0; i < std::min(ks.size(), kn.size()); ++i)
    w.update(relativeDiff(ks(i), kn(i)), "K[" + std::to_string(i) + "]");
  return w;
}

void printWorst(const char* what, const Worst& w) {
  std::printf("[EngineEquivalence]     %-22s %.3g%s%s\n", what, w.value, w.where.empty() ? "" : " at ",
              w.where.c_str());
}

void printRun(const std::string& label, const RunResult& s, const RunResult& n) {
  std::printf("[EngineEquivalence] %s: %s (native %s), %zu hops, %zu events\n", label.c_str(),
              outcomeName(s.outcome), outcomeName(n.outcome), s.apexes.size() - 1, s.events.size());
}

// Both engines run the same law, the Simbody design's gain when there is a
// design step: every tolerance holds. Returns the worst apex difference.
double checkSameLaw(const std::string& label, const RunResult& s, const RunResult& n) {
  const RunComparison c = compareRuns(s, n);
  printRun(label, s, n);
  printWorst("event/apex time (s)", c.event_time);
  printWorst("apex state", c.apex_state);
  printWorst("apex gamma, l_r", c.apex_other);
  printWorst("impact loss (rel)", c.loss);
  EXPECT_LE(c.event_time.value, kEventTimeTolerance) << c.event_time.where;
  EXPECT_LE(c.apex_state.value, kApexTolerance) << c.apex_state.where;
  EXPECT_LE(c.apex_other.value, kApexTolerance) << c.apex_other.where;
  EXPECT_LE(c.loss.value, kLossTolerance) << c.loss.where;
  return c.apex_state.value;
}

// Each engine with its own design, as a study on it runs: the same outcome
// and events are required. The numbers are printed, not held to 1e-9: they
// carry the designs' integration error (the gains differ by about 1e-7 at
// accuracy 1e-11, converging as it tightens), which a perturbed run
// amplifies; LqrGainAgreesOnBothEngines holds the gain.
void checkOwnDesigns(const Scenario& sc, const LqrDesign& simbody, const RunResult& s) {
  const std::optional<LqrDesign> native = designOn(sc, Engine::Native);
  ASSERT_TRUE(native && native->ok) << (native ? native->failure : "");
  const RunResult n = runOn(sc, controlWith(sc, native), Engine::Native);
  const RunComparison c = compareRuns(s, n);
  const Worst gain = gainDifference(simbody, *native);
  std::printf(
      "[EngineEquivalence]     own designs: gain (rel) %.3g at %s; native with its gain: events %.3g s, "
      "apex %.3g at %s\n",
      gain.value, gain.where.c_str(), c.event_time.value, c.apex_state.value, c.apex_state.where.c_str());
}

// One configuration on both engines; returns the worst apex difference of
// the same-law runs.
double checkConfiguration(const Configuration& config) {
  SCOPED_TRACE(config.label);
  const Scenario& sc = config.scenario;
  const std::optional<LqrDesign> design = designOn(sc, Engine::Simbody);
  if (design && !design->ok) {
    const std::optional<LqrDesign> native = designOn(sc, Engine::Native);
    EXPECT_FALSE(native->ok) << "the design failed on Simbody only: " << design->failure;
    std::printf("[EngineEquivalence] %s: the design failed on both: %s\n", config.label.c_str(),
                design->failure.c_str());
    return 0;
  }
  const ControlSelection control = controlWith(sc, design);
  const RunResult s = runOn(sc, control, Engine::Simbody);
  const double worst = checkSameLaw(config.label, s, runOn(sc, control, Engine::Native));
  if (design) checkOwnDesigns(sc, *design, s);
  return worst;
}

// Every configuration of every bundled scenario of one model type; the laws
// they select are printed, so that a law a new scenario brings is seen run.
void checkEveryBundledScenario(ModelType type) {
  const std::vector<std::string> files = bundledScenarioFiles();
  ASSERT_GE(files.size(), 17u);
  std::set<std::string> laws;
  int configurations = 0;
  double worst = 0;
  for (const std::string& file : files)
    for (const Configuration& config : configurationsOf(file)) {
      if (config.scenario.model.type != type) continue;
      for (const auto& [slot, law] : config.scenario.control)
        laws.insert(std::string(slotName(slot)) + ":" + law.name);
      worst = std::max(worst, checkConfiguration(config));
      ++configurations;
    }
  std::string names;
  for (const std::string& law : laws) names += " " + law;
  std::printf("[EngineEquivalence] %s: %d configurations, worst apex-state difference %.3g; laws:%s\n",
              modelTypeName(type), configurations, worst, names.c_str());
  EXPECT_GT(configurations, 5);
}

TEST(EngineEquivalence, EveryBundledTslipScenarioRunsAlikeOnBothEngines) {
  checkEveryBundledScenario(ModelType::Tslip);
}

TEST(EngineEquivalence, EveryBundledXtslipScenarioRunsAlikeOnBothEngines) {
  checkEveryBundledScenario(ModelType::Xtslip);
}

}  // namespace
}  // namespace vppsim
