// The native engine held to Simbody (issue 17, "Held to Simbody"). Every
// bundled scenario, each of its variants and the first and last point of its
// sweep (and each of those that starts at rest also from a perturbed apex)
// runs a few hops at accuracy 1e-11 on both engines with the same law: the
// same outcome and events, event times, apex states and touchdown losses
// within 1e-9. With each engine's own LQR design, as a study on it runs, the
// same outcome and events. Failures fail alike; lambda_max, the LQR gain and
// the robustness limits agree; eVPPC's GRF passes through the VPP on the
// native engine too.
//
// The worst differences are printed ("[EngineEquivalence] ..." lines) so that
// the margins to the tolerances can be read. A difference beyond a tolerance
// means one engine is wrong: find which, never widen the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "analysis/apex_map.h"
#include "analysis/lqr_design.h"
#include "analysis/robustness.h"
#include "analysis/stability.h"
#include "bodies/units.h"
#include "bodies/xtslip_model.h"
#include "forces/hip_torque.h"
#include "scenario/scenario.h"
#include "sim/hopper.h"
#include "study/study.h"

namespace vppsim {
namespace {

// Integration error (about 10 x accuracy per hop) below the 1e-9 the
// engines are held to. The worst measured, 7.9e-10, is the leg rate at the
// apex of the light leg (leg-mass family, p = 0.05) hopping in place, where
// either engine alone moves by up to 2e-10 when its start changes in the
// last bit: the stiff flight PD of a light leg, not the equations.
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

Scenario bundled(const std::string& file, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parseOverride(set));
  return readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/" + file, overrides);
}

// A failure on one engine is the same failure on the other, at the same
// event: a too-small mu, a spinning trunk, a speed the leg placement cannot
// catch.
TEST(EngineEquivalence, AFailureOnOneEngineIsTheSameFailureOnTheOther) {
  struct Case {
    std::string file;
    std::vector<std::string> sets;
    Outcome outcome;
  };
  const std::vector<Case> cases = {
      {"tslip-hop-in-place.xml", {"control/leg_placement/vbla@mu=0.05", "initial/apex@vx=3"}, Outcome::Fell},
      {"tslip-hop-in-place.xml", {"initial/apex@trunk_rate=500deg/s"}, Outcome::Fell},
      {"xtslip-fig4-fp-map.xml", {"control/leg_placement/vbla@mu=0.05", "initial/apex@vx=3"}, Outcome::Fell},
      {"xtslip-fig4-fp-map.xml", {"initial/apex@vx=5"}, Outcome::NoTouchdown},
  };
  for (const Case& c : cases) {
    const Scenario sc = bundled(c.file, c.sets);
    std::string label = c.file;
    for (const std::string& set : c.sets) label += " " + set;
    SCOPED_TRACE(label);
    const ControlSelection control(sc.control.begin(), sc.control.end());
    const RunResult s = runOn(sc, control, Engine::Simbody);
    const RunResult n = runOn(sc, control, Engine::Native);
    EXPECT_EQ(s.outcome, c.outcome) << s.reason;
    EXPECT_EQ(n.outcome, c.outcome) << n.reason;
    checkSameLaw(label, s, n);
  }
}

// The study's own stability settings.
StabilitySettings stabilitySettingsOf(const Scenario& sc) {
  return vppsim::stabilitySettingsOf(sc, apexLayoutOf(sc.model.type));
}

// The stability analysis of a scenario without a design step at its
// <analysis> settings, on one engine.
StabilityResult stabilityOn(const Scenario& sc, Hopper& hopper, Engine engine) {
  ApexMapSettings ms;
  ms.accuracy = sc.analysis.accuracy;
  ms.engine = engine;
  const ApexMap map(hopper, ms);
  return analyseStability(map, nominalFixedPoint(sc), stabilitySettingsOf(sc));
}

// lambda_max at the scenario's <analysis> settings (accuracy 1e-10, Newton
// from its fixed point): TSLIP hopping in place, a running gait with its
// speed held and the neutral eigenvalue set aside, and XTSLIP with a damped
// leg after [P1] Fig. 11.
TEST(EngineEquivalence, LambdaMaxAgreesOnBothEngines) {
  const std::vector<std::pair<std::string, Scenario>> cases = {
      {"tslip-fig4-fp-map", bundled("tslip-fig4-fp-map.xml")},
      {"tslip-running-vppc", bundled("tslip-running-vppc.xml")},
      {"xtslip-fig11-compare / VPPC-FP", bundled("xtslip-fig11-compare.xml").variants.at(0).scenario},
  };
  for (const auto& [label, sc] : cases) {
    SCOPED_TRACE(label);
    ASSERT_FALSE(designStepSlot(ControlSelection(sc.control.begin(), sc.control.end())));
    Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
    const StabilityResult s = stabilityOn(sc, hopper, Engine::Simbody);
    const StabilityResult n = stabilityOn(sc, hopper, Engine::Native);
    ASSERT_TRUE(s.ok) << s.failure;
    ASSERT_TRUE(n.ok) << n.failure;
    const double d = std::abs(s.eigen.lambda_max - n.eigen.lambda_max);
    std::printf(
        "[EngineEquivalence] %s: lambda_max %.10f (simbody) %.10f (native), difference %.3g; "
        "S* differs by %.3g\n",
        label.c_str(), s.eigen.lambda_max, n.eigen.lambda_max, d,
        (s.fixed_point - n.fixed_point).cwiseAbs().maxCoeff());
    EXPECT_LE(d, kLambdaTolerance);
    // The difference is the map's integration error: it shrinks with the
    // accuracy (XTSLIP: 6.7e-7 at 1e-10, 3.4e-8 at 1e-11, 3e-10 at 1e-12).
    Scenario tighter = sc;
    tighter.analysis.accuracy = kAccuracy;
    std::printf("[EngineEquivalence]     at accuracy %.0e: difference %.3g\n", kAccuracy,
                std::abs(stabilityOn(tighter, hopper, Engine::Simbody).eigen.lambda_max -
                         stabilityOn(tighter, hopper, Engine::Native).eigen.lambda_max));
  }
}

// Where Newton on the native map used to stop at the residual 1.6e-9 (the
// point (mu 0.34, r_VPP 0.12 m) of xtslip-fig4-fp-map): a start apex 1e-12
// away changes the step sequence and the map by 3e-9, so the search ends at
// the map's noise floor (docs/engines.md) on the native engine and meets the
// tolerance on Simbody, with the same lambda_max.
TEST(EngineEquivalence, TheMapsNoiseFloorPointHasOneLambdaMaxOnBothEngines) {
  Scenario sc = bundled("xtslip-fig4-fp-map.xml");
  sc.control.at(Slot::LegPlacement).params.at("mu") = 0.34;
  sc.control.at(Slot::HipTorque).params.at("r_vpp") = 0.12;
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  const StabilityResult s = stabilityOn(sc, hopper, Engine::Simbody);
  const StabilityResult n = stabilityOn(sc, hopper, Engine::Native);
  ASSERT_TRUE(s.ok) << s.failure;
  ASSERT_TRUE(n.ok) << n.failure;
  EXPECT_TRUE(std::isnan(s.noise_floor));
  ASSERT_FALSE(std::isnan(n.noise_floor));
  EXPECT_LE(n.residual, n.noise_floor);
  EXPECT_LE(std::abs(s.eigen.lambda_max - n.eigen.lambda_max), kLambdaTolerance);
}

// The study's own path on each engine (runStudy with <simulate engine>):
// the VPPC-LQR design, then lambda_max of the closed loop, for the leg-mass
// family's heaviest and lightest leg ([P1] Fig. 9), with the design and the
// analysis at the suite's accuracy. At the scenario's own 1e-10 the engines
// differ by a few 1e-6 (each about 2e-6 from the converged value), printed.
double studyLambdaMax(Scenario sc, Engine engine, double accuracy) {
  sc.simulate.engine = engine;
  sc.analysis.accuracy = accuracy;
  sc.control[Slot::VppAdaptation].params["design_accuracy"] = accuracy;
  StudyOptions options;
  options.simulate = false;
  options.stability = true;
  const StudyRun run = runStudy(sc, options);
  EXPECT_TRUE(run.setup_failure.empty()) << run.setup_failure;
  EXPECT_TRUE(run.stability && run.stability->ok) << (run.stability ? run.stability->failure : "");
  return run.stability ? run.stability->eigen.lambda_max : std::numeric_limits<double>::quiet_NaN();
}

TEST(EngineEquivalence, StudyLambdaMaxOfTheLqrClosedLoopAgrees) {
  const Scenario family = bundled("xtslip-fig9-leg-mass.xml");
  for (const SweepGridPoint* point : {&family.sweep.points.front(), &family.sweep.points.back()}) {
    const Scenario& sc = point->scenario;
    const double s = studyLambdaMax(sc, Engine::Simbody, kAccuracy);
    const double n = studyLambdaMax(sc, Engine::Native, kAccuracy);
    const double given = sc.analysis.accuracy;
    std::printf(
        "[EngineEquivalence] xtslip-fig9-leg-mass p %.3f: lambda_max %.10f (simbody) %.10f (native), "
        "difference %.3g; at accuracy %.0e: %.3g\n",
        sc.model.leg_mass_ratio, s, n, std::abs(s - n), given,
        std::abs(studyLambdaMax(sc, Engine::Simbody, given) - studyLambdaMax(sc, Engine::Native, given)));
    EXPECT_LE(std::abs(s - n), kLambdaTolerance) << "p " << sc.model.leg_mass_ratio;
  }
}

// The VPPC-LQR design on each engine at the suite's accuracy, TSLIP and
// XTSLIP. At the law's default design_accuracy (1e-10) the XTSLIP gains
// differ by up to a few 1e-6, each engine's own integration error in the
// finite differences (it shrinks about 20-fold at 1e-11, to 1e-9 at 1e-12);
// printed so that the studies' margin can be read.
TEST(EngineEquivalence, LqrGainAgreesOnBothEngines) {
  const std::vector<std::pair<std::string, Scenario>> cases = {
      {"tslip-fig7-lqr-map", bundled("tslip-fig7-lqr-map.xml")},
      {"xtslip-fig11-compare / VPPC-LQR", bundled("xtslip-fig11-compare.xml").variants.at(1).scenario},
  };
  for (const auto& [label, sc] : cases) {
    SCOPED_TRACE(label);
    const std::optional<LqrDesign> s = designOn(sc, Engine::Simbody);
    const std::optional<LqrDesign> n = designOn(sc, Engine::Native);
    ASSERT_TRUE(s && s->ok) << (s ? s->failure : "no design step");
    ASSERT_TRUE(n && n->ok) << n->failure;
    const Worst gain = gainDifference(*s, *n);
    std::printf("[EngineEquivalence] %s: K differs by %.3g (rel) at %s; at design_accuracy 1e-10: ",
                label.c_str(), gain.value, gain.where.c_str());
    const ControlSelection control(sc.control.begin(), sc.control.end());
    LqrDesignSettings settings = lqrDesignSettings(control.at(Slot::VppAdaptation));
    settings.engine = Engine::Native;
    const LqrDesign n10 = designLqr(sc.model, control, nominalFixedPoint(sc), settings);
    settings.engine = Engine::Simbody;
    const LqrDesign s10 = designLqr(sc.model, control, nominalFixedPoint(sc), settings);
    std::printf("%.3g\n", gainDifference(s10, n10).value);
    EXPECT_LE(gain.value, kGainTolerance) << gain.where;
  }
}

// The robustness search of a study (study.cpp, robustnessStep) on one
// engine: the stability analysis's S* and Jacobian, the probes at
// <robustness accuracy>.
RobustnessResult robustnessOn(const Scenario& sc, Engine engine) {
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  const StabilityResult stability = stabilityOn(sc, hopper, engine);
  EXPECT_TRUE(stability.ok) << stability.failure;
  RobustnessSettings settings = robustnessSettingsOf(sc);
  settings.jacobian = stability.jacobian;
  ApexMapSettings ms;
  const ParamValues& p = sc.analysis.robustness_params;
  ms.accuracy = p.count("accuracy") ? p.at("accuracy") : RobustnessSettings{}.accuracy;
  ms.engine = engine;
  const ApexMap map(hopper, ms);
  const ReturnMap step = [&map](const Eigen::VectorXd& s) {
    const ApexStep a = map(s);
    MapStep out;
    out.ok = a.ok;
    out.next = a.next;
    if (!a.ok) out.outcome = a.outcome;
    out.reason = a.reason;
    return out;
  };
  const ApexLayout& layout = map.layout();
  return analyseRobustness(step, stability.fixed_point, {layout.y, layout.phi, layout.vx, layout.phidot},
                           settings);
}

void expectSameLimit(const char* name, const SearchResult& s, const SearchResult& n, double tolerance) {
  std::printf(
      "[EngineEquivalence]     %-12s %.6g (simbody) %.6g (native), %zu and %zu probes, resolution %.3g\n",
      name, s.limit, n.limit, s.probes.size(), n.probes.size(), tolerance);
  EXPECT_LE(std::abs(s.limit - n.limit), tolerance) << name;
  // The same probes with the same verdicts: the searches took the same path.
  ASSERT_EQ(s.probes.size(), n.probes.size()) << name;
  for (std::size_t i = 0; i < s.probes.size(); ++i)
    EXPECT_EQ(probeOutcomeName(s.probes[i]), probeOutcomeName(n.probes[i]))
        << name << " probe " << i << " at " << s.probes[i].perturbation;
}

// [P1] Definition 1 at the coarse resolution of the bundled TSLIP robustness
// scenario (VPPC-FP: every probe runs up to 120 hops).
TEST(EngineEquivalence, RobustnessLimitsAgreeAtTheSearchResolution) {
  const Scenario sc = bundled("tslip-robustness-fp-vs-lqr.xml").variants.at(0).scenario;
  const RobustnessResult s = robustnessOn(sc, Engine::Simbody);
  const RobustnessResult n = robustnessOn(sc, Engine::Native);
  const RobustnessSettings settings = robustnessSettingsOf(sc);
  std::printf("[EngineEquivalence] tslip-robustness-fp-vs-lqr / VPPC-FP:\n");
  expectSameLimit("dvx_max", s.dvx, n.dvx, settings.vx_search.tolerance);
  expectSameLimit("dphi_max", s.dphi, n.dphi, settings.phi_search.tolerance);
  expectSameLimit("dphidot_max", s.dphidot, n.dphidot, settings.phidot_search.tolerance);
}

// The distance of the VPP from the GRF line through the foot over every
// stance sample of a perturbed eVPPC run on `engine`, with the GRF from that
// engine's equations at the law's stance hip torque (on Simbody:
// tests/test_xtslip_physics.cpp, worstVppMiss); grf_difference is the
// largest difference of the two engines' GRFs at those states, and the run
// is returned for the comparison of the engines.
double worstVppMiss(Engine engine, RunResult& run, double& grf_difference) {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.27}}};
  c[Slot::HipTorque] = {"evppc", {{"r_vpp", 0.05}, {"gamma", 0.0}}};
  c[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  c[Slot::FlightHip] = {"pd", {}};
  Hopper hopper(defaultXtslipParams(), c);
  const auto& model = static_cast<const XtslipModel&>(hopper.model());
  const double r_t = model.params().trunk.hip_to_com;
  ModelDynamics& dynamics = hopper.dynamics(engine);
  ModelDynamics& other = hopper.dynamics(engine == Engine::Native ? Engine::Simbody : Engine::Native);
  double worst = 0;
  grf_difference = 0;
  long n = 0;
  RunSettings rs;
  rs.hops = 4;
  rs.accuracy = kAccuracy;
  rs.engine = engine;
  rs.trajectory_interval = 2e-3;
  rs.observer = [&](const ModelState& x) {
    if (!inStance(x.hybrid.phase)) return;
    // The law's torque, as the program passes it: the native equations
    // take the stance hip torque from the argument, Simbody's from its
    // force element (0 here made the native GRF miss the VPP by 1 m).
    const double tau = stanceHipTorque(model, *hopper.control().hip_torque, x);
    const Force2 grf = dynamics.groundReaction(x, tau), theirs = other.groundReaction(x, tau);
    grf_difference = std::max(grf_difference, std::hypot(grf.x - theirs.x, grf.y - theirs.y));
    if (grf.y < 50.0) return;  // the line of a vanishing force is undefined
    const double phi = model.trunkAngle(x), gamma = x.hybrid.vpp_angle;
    const double vx = model.hipX(x) + r_t * std::cos(phi) + 0.05 * std::cos(phi + gamma);
    const double vy = model.hipY(x) + r_t * std::sin(phi) + 0.05 * std::sin(phi + gamma);
    const double dx = vx - x.hybrid.foot_x, dy = vy;
    worst = std::max(worst, std::abs(dx * grf.y - dy * grf.x) / std::hypot(grf.x, grf.y));
    ++n;
  };
  ApexState start;
  start.y = 1.125;
  start.phi = 100 * kDeg;
  start.vx = 0.8;
  start.phidot = 20 * kDeg;
  start.phi_leg = 80 * kDeg;
  start.phi_leg_rate = -1.0;
  run = hopper.run(start, rs);
  EXPECT_EQ(run.outcome, Outcome::Completed) << run.reason;
  EXPECT_GT(n, 200);
  return worst;
}

// eVPPC ([P1] App. B) points the whole GRF, the leg's inertial and
// constraint forces included, at the VPP: on the native engine as on Simbody.
TEST(EngineEquivalence, ExactVppcPointsTheGrfAtTheVppOnTheNativeEngine) {
  RunResult s, n;
  double simbody_grf = 0, native_grf = 0;
  const double simbody = worstVppMiss(Engine::Simbody, s, simbody_grf);
  const double native = worstVppMiss(Engine::Native, n, native_grf);
  std::printf(
      "[EngineEquivalence] eVPPC: the GRF line misses the VPP by at most %.3g m (native), %.3g m (simbody); "
      "the engines' GRFs at the same stance states differ by at most %.3g N\n",
      native, simbody, std::max(simbody_grf, native_grf));
  EXPECT_LE(native, 1e-8);
  // Of a force of about 2 kN: the same equations to rounding.
  EXPECT_LE(std::max(simbody_grf, native_grf), 1e-8);
  checkSameLaw("eVPPC, perturbed XTSLIP", s, n);
}

}  // namespace
}  // namespace vppsim
