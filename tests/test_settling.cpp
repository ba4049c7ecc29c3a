// Settling times that are defined or absent (analysis/metrics.h, [P1] 3.1):
// the walk-back rule on hand-built apex sequences, the reasons for none (a
// signal that starts at the reference, a run that failed, a gait without a
// fixed point, a signal still outside its band), a running gait measured
// against its own fixed point, and what the console, summary.json and
// <expect settling_time> say.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/metrics.h"
#include "bodies/units.h"
#include "output/results.h"
#include "scenario/scenario.h"
#include "study/expectations.h"
#include "study/study.h"

namespace vppsim {
namespace {

// Apexes at t = 0, 1, 2, ... with the given trunk angle deviations from
// upright (rad) and speeds (m/s).
std::vector<ApexRecord> apexes(const std::vector<double>& dphi, const std::vector<double>& vx = {}) {
  std::vector<ApexRecord> out;
  for (std::size_t k = 0; k < dphi.size(); ++k) {
    ApexRecord a{};
    a.hop = static_cast<int>(k);
    a.t = static_cast<double>(k);
    a.state.y = 1.125;
    a.state.phi = kPi / 2 + dphi[k];
    a.state.vx = k < vx.size() ? vx[k] : 0.0;
    out.push_back(a);
  }
  return out;
}

ApexState upright() { return SettlingReference().point; }

TEST(SettlingRule, TheFirstApexAfterWhichTheSignalStaysInItsBand) {
  // Band 0.05 * 0.2 = 0.01: 0.02 at t = 2 is the last apex outside it.
  const SettlingTime s = settlingTime(apexes({0.2, -0.1, 0.02, 0.005, -0.009, 0.004}),
                                      SettlingSignal::TrunkAngle, 0.05, upright());
  ASSERT_TRUE(s.defined()) << s.reason;
  EXPECT_EQ(s.t, 3.0);
  // Entering the band and leaving it again does not count: 0.011 at t = 2.
  EXPECT_EQ(settlingTime(apexes({0.2, 0.005, 0.011, 0.004}), SettlingSignal::TrunkAngle, 0.05, upright()).t,
            3.0);
  // On the band's edge is inside ("at or below"): 0.25 * 0.2 = 0.05, exact
  // in binary for vx (a power-of-two scaling), not for pi/2 + 0.05.
  EXPECT_EQ(settlingTime(apexes({0, 0, 0}, {0.2, 0.1, 0.05}), SettlingSignal::Vx, 0.25, upright()).t, 2.0);
}

TEST(SettlingRule, StillOutsideItsBandAtTheLastApexIsNotSettled) {
  const SettlingTime s =
      settlingTime(apexes({0.2, 0.1, 0.05, 0.02}), SettlingSignal::TrunkAngle, 0.05, upright());
  EXPECT_FALSE(s.defined());
  EXPECT_TRUE(std::isnan(s.t));
  EXPECT_EQ(s.reason, "not settled by t = 3 s");
}

TEST(SettlingRule, ASignalThatStartsAtTheReferenceHasNone) {
  // [16] 3: vx starts at 0 and drifts to -0.0076 m/s; today's rule said 0 s.
  const std::vector<ApexRecord> a = apexes({0.2, 0.001, 0.0}, {0.0, -0.004, -0.0076});
  const SettlingTime s = settlingTime(a, SettlingSignal::Vx, 0.05, upright());
  EXPECT_FALSE(s.defined());
  EXPECT_TRUE(std::isnan(s.t));
  EXPECT_EQ(s.reason, "starts at the reference");
  // The floor: below kSettlingFloor is at the reference, above it is not.
  EXPECT_EQ(
      settlingTime(apexes({0.5 * kSettlingFloor, 0}), SettlingSignal::TrunkAngle, 0.05, upright()).reason,
      "starts at the reference");
  const SettlingTime above =
      settlingTime(apexes({2 * kSettlingFloor, 0}), SettlingSignal::TrunkAngle, 0.05, upright());
  ASSERT_TRUE(above.defined()) << above.reason;
  EXPECT_EQ(above.t, 1.0);
  // A trunk rate of exactly 0 throughout.
  EXPECT_EQ(settlingTime(a, SettlingSignal::TrunkRate, 0.05, upright()).reason, "starts at the reference");
}

TEST(SettlingRule, TheReferenceIsTheGaitsPoint) {
  // A running gait at 3 m/s: against its speed vx settles at t = 2 (band
  // 0.05 * 0.2 = 0.01, 0.05 at t = 1 the last outside); against the hop in
  // place (vx 0) it never does.
  const std::vector<ApexRecord> a = apexes({0, 0, 0, 0}, {3.2, 3.05, 3.001, 2.9995});
  ApexState gait = upright();
  gait.vx = 3.0;
  const SettlingTime own = settlingTime(a, SettlingSignal::Vx, 0.05, gait);
  ASSERT_TRUE(own.defined()) << own.reason;
  EXPECT_EQ(own.t, 2.0);
  EXPECT_EQ(settlingTime(a, SettlingSignal::Vx, 0.05, upright()).reason, "not settled by t = 3 s");
}

RunResult runOf(Outcome outcome, double t_end) {
  RunResult r;
  r.outcome = outcome;
  r.apexes = apexes({0.2, 0.009, 0.001, 0.0001}, {0.5, 0.01, 0.001, 0.0001});
  r.t_end = t_end;
  return r;
}

TEST(SettlingRule, ARunThatFailedHasNone) {
  const RunResult fell = runOf(Outcome::Fell, 3.2);
  const SettlingTime s = settlingTime(fell, SettlingSignal::TrunkAngle, 0.05, SettlingReference());
  EXPECT_FALSE(s.defined());
  EXPECT_EQ(s.reason, "the run fell at t = 3.2 s");
  EXPECT_EQ(
      settlingTime(runOf(Outcome::NoTouchdown, 0.0304), SettlingSignal::Vx, 0.05, SettlingReference()).reason,
      "the run ended no_touchdown at t = 0.03 s");
  // The metrics of the fallen run have no settling time: NaN, the CSV's
  // "undefined"; the other metrics are there.
  const Metrics m = computeMetrics(fell);
  for (const char* name : {"settling_time.trunk_angle", "settling_time.vx", "settling_time.trunk_rate"})
    EXPECT_TRUE(std::isnan(m.at(name))) << name;
  EXPECT_EQ(m.at("hops"), 3.0);
  // The same apexes in a run that ended normally do settle (band 0.01:
  // 0.009 at t = 1 is inside, t = 1 is the first apex in it).
  for (Outcome ok : {Outcome::Completed, Outcome::TimeLimit}) {
    const Settling settled = computeSettling(runOf(ok, 3.0), SettlingReference());
    ASSERT_EQ(settled.times.size(), 3u);
    EXPECT_EQ(settled.times[0].first, SettlingSignal::TrunkAngle);
    EXPECT_EQ(settled.times[0].second.t, 1.0);
    EXPECT_EQ(settled.times[1].second.t, 1.0);  // vx: 0.5 -> band 0.025
    EXPECT_EQ(settled.times[2].second.reason, "starts at the reference");
  }
}

TEST(SettlingRule, AGaitWithoutAFixedPointHasNone) {
  SettlingReference ref;
  ref.own_fixed_point = true;
  ref.failure = "the gait's fixed point was not found: Newton did not converge";
  EXPECT_EQ(settlingTime(runOf(Outcome::Completed, 3.0), SettlingSignal::TrunkAngle, 0.05, ref).reason,
            ref.failure);
  EXPECT_EQ(ref.description(), "the gait's fixed point S*");
  EXPECT_EQ(SettlingReference().description(), "the hop in place");
}

// [P2] III: the force-modulated hip from VPPC's periodic apex at 3 m/s
// converges to its own gait (lambda_max 0.989), whose trunk rate differs
// from VPPC's: measured against that gait's S* the trunk rate settles after
// about 270 hops; against the hop in place (trunk rate 0) it never would.
TEST(SettlingRunning, ARunningGaitSettlesAgainstItsOwnFixedPoint) {
  const Scenario sc =
      readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/tslip-running-force-modulated-hip.xml",
                       {parseOverride("simulate@hops=300"), parseOverride("simulate@max_time=200"),
                        parseOverride("output@trajectory_interval=0")});
  ASSERT_TRUE(settlesAgainstOwnFixedPoint(sc));
  StudyOptions options = studyOptionsOf(sc);
  options.vpp_estimate = false;
  const StudyRun run = runStudy(sc, options);
  ASSERT_EQ(run.outcome(), "completed");
  ASSERT_TRUE(run.stability && run.stability->ok) << run.stability->failure;
  const SettlingReference& ref = run.settling.reference;
  EXPECT_TRUE(ref.own_fixed_point);
  EXPECT_EQ(ref.point.phidot, run.stability->fixed_point[3]);
  EXPECT_EQ(ref.point.vx, 3.0);  // the gait family held at its speed
  ASSERT_EQ(run.settling.times.size(), 3u);
  const SettlingTime& rate = run.settling.times[2].second;
  ASSERT_TRUE(rate.defined()) << rate.reason;
  std::printf("[SettlingRunning] trunk rate settles at %.6g s, S* trunk rate %.9g rad/s\n", rate.t,
              ref.point.phidot);
  EXPECT_EQ(run.metrics.at("settling_time.trunk_rate"), rate.t);
  // The definition on the run's own apexes: the settling apex and every
  // later one within 5 % of the initial deviation, the one before outside.
  const std::vector<ApexRecord>& a = run.run.apexes;
  const double band = 0.05 * std::fabs(a.front().state.phidot - ref.point.phidot);
  std::size_t k = 0;
  while (a[k].t != rate.t) ++k;
  ASSERT_GT(k, 100u);
  EXPECT_GT(std::fabs(a[k - 1].state.phidot - ref.point.phidot), band);
  for (std::size_t i = k; i < a.size(); ++i) EXPECT_LE(std::fabs(a[i].state.phidot - ref.point.phidot), band);
  // The run starts on the speed of its gait: vx has none, with the reason.
  EXPECT_EQ(run.settling.times[1].second.reason, "starts at the reference");
  EXPECT_EQ(run.metrics.count("settling_time.vx"), 1u);
  EXPECT_TRUE(std::isnan(run.metrics.at("settling_time.vx")));
  // Against the hop in place, as before issue 16: not settled.
  const SettlingTime in_place = settlingTime(run.run, SettlingSignal::TrunkRate, 0.05, SettlingReference());
  EXPECT_EQ(in_place.reason.rfind("not settled by t = ", 0), 0u) << in_place.reason;
  // The console says against what, and the time to the millisecond.
  const std::string text = summaryText(sc, {run});
  EXPECT_NE(
      text.find(
          "against the gait's fixed point S* (trunk angle 90 deg, vx 3 m/s, trunk rate -5.64268 deg/s)"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("vx: no settling time (starts at the reference), trunk rate " + formatSeconds(rate.t) + " s"),
      std::string::npos)
      << text;
}

// Without the stability analysis (a sweep of settling times alone), S* is
// found by the same search, the held speed kept: the same reference, to the
// bit, as with the analysis.
TEST(SettlingRunning, WithoutTheStabilityAnalysisTheSameFixedPoint) {
  const Scenario sc =
      readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/tslip-running-force-modulated-hip.xml",
                       {parseOverride("simulate@hops=3"), parseOverride("output@trajectory_interval=0")});
  StudyOptions options = studyOptionsOf(sc);
  options.vpp_estimate = false;
  const StudyRun with = runStudy(sc, options);
  ASSERT_TRUE(with.stability && with.stability->ok) << with.stability->failure;
  options.stability = false;
  const StudyRun without = runStudy(sc, options);
  ASSERT_FALSE(without.stability);
  const SettlingReference& ref = without.settling.reference;
  ASSERT_TRUE(ref.own_fixed_point);
  EXPECT_TRUE(ref.failure.empty()) << ref.failure;
  EXPECT_EQ(ref.point.vx, 3.0);  // held, not moved along the gait family
  EXPECT_EQ(ref.point.phidot, with.settling.reference.point.phidot);
  EXPECT_EQ(ref.point.y, with.settling.reference.point.y);
}

const char* const kFalls = R"(<scenario name="falls">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><none/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0.5" trunk_angle="110deg"/></initial>
  <simulate hops="20" max_time="20"/>
  <expect><settling_time signal="trunk_angle" below="10"/></expect>
</scenario>)";

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Without a hip torque the trunk falls within the first hops: no settling
// time anywhere, and the <expect> fails with the reason.
TEST(SettlingOutputs, AFallenRunHasNoneInTheConsoleTheSummaryAndTheExpectation) {
  const Scenario sc = readScenarioText(kFalls, "falls.xml");
  const std::vector<StudyRun> runs = runScenario(sc, studyOptionsOf(sc));
  ASSERT_EQ(runs.front().outcome(), "fell");
  const std::string t_end = formatSeconds(runs.front().run.t_end);
  const std::string reason = "the run fell at t = " + t_end + " s";
  const std::string text = summaryText(sc, runs);
  EXPECT_NE(text.find("against the hop in place\n          no settling times (" + reason + ")\n"),
            std::string::npos)
      << text;
  const std::vector<ExpectationResult> ex = evaluateExpectations(sc, runs);
  ASSERT_EQ(ex.size(), 1u);
  EXPECT_FALSE(ex[0].passed);
  EXPECT_EQ(ex[0].description, "settling_time(trunk_angle, 0.05) none (" + reason +
                                   ") against the hop in place, expected in [0, 10] s");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vppsim-settling-fell";
  std::filesystem::remove_all(dir);
  writeStudyOutputs(dir.string(), sc, runs, ex);
  const nlohmann::json j = nlohmann::json::parse(readText(dir / "summary.json"));
  for (const char* signal : {"trunk_angle", "vx", "trunk_rate"}) {
    EXPECT_FALSE(j["metrics"].contains(std::string("settling_time.") + signal)) << signal;
    EXPECT_EQ(j["settling_time"][signal], nlohmann::json({{"reason", reason}})) << signal;
  }
  EXPECT_EQ(j["settling_time"]["against"], "hop_in_place");
  EXPECT_EQ(j["settling_time"]["fraction"], 0.05);
  EXPECT_TRUE(j["metrics"].contains("hops"));
  std::filesystem::remove_all(dir);
}

const char* const kHopInPlace = R"(<scenario name="in-place">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><hzd kp="400" kd="40"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0" trunk_angle="95deg"/></initial>
  <simulate hops="10" max_time="20"/>
  <expect>
    <settling_time signal="vx" below="10"/>
    <settling_time signal="trunk_angle" below="100"/>
    <less metric="settling_time.trunk_rate" than="10"/>
  </expect>
</scenario>)";

// HZD trunk control ([P1] Fig. 8) from the hop in place with the trunk at
// 95 deg; vx starts at 0, the hop in place's: vx has no
// settling time (its expectation fails, never passes with 0 s), the trunk
// angle has one, printed to the millisecond without float noise.
TEST(SettlingOutputs, ASignalStartingAtTheReferenceFailsItsExpectation) {
  const Scenario sc = readScenarioText(kHopInPlace, "in-place.xml");
  ASSERT_FALSE(settlesAgainstOwnFixedPoint(sc));
  const std::vector<StudyRun> runs = runScenario(sc, studyOptionsOf(sc));
  ASSERT_EQ(runs.front().outcome(), "completed");
  const std::vector<ExpectationResult> ex = evaluateExpectations(sc, runs);
  ASSERT_EQ(ex.size(), 3u);
  EXPECT_FALSE(ex[0].passed);
  EXPECT_EQ(ex[0].description,
            "settling_time(vx, 0.05) none (starts at the reference) against the hop in place, expected in "
            "[0, 10] s");
  // A bound on the metric itself fails too, and says why there is none.
  EXPECT_FALSE(ex[2].passed);
  EXPECT_EQ(ex[2].description,
            "settling_time.trunk_rate = nan, expected < 10 (no settling time: starts at the reference)");
  const SettlingTime& angle = runs.front().settling.times[0].second;
  ASSERT_TRUE(angle.defined()) << angle.reason;
  EXPECT_TRUE(ex[1].passed) << ex[1].description;
  // The apex time, exactly as the file holds it, and as a person reads it.
  const std::vector<ApexRecord>& a = runs.front().run.apexes;
  std::printf(
      "[SettlingOutputs] trunk angle settles at %.17g s (apex %d of %zu)\n", angle.t,
      [&] {
        int k = 0;
        while (a[static_cast<std::size_t>(k)].t != angle.t) ++k;
        return k;
      }(),
      a.size() - 1);
  const std::string text = summaryText(sc, runs);
  const std::size_t at = text.find("\n          trunk angle ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  EXPECT_EQ(line,
            "          trunk angle " + formatSeconds(angle.t) +
                " s, vx: no settling time (starts at the reference), trunk rate: no settling time (starts at "
                "the reference)");
  // No float noise: at most 3 decimals, and the time is not an integer
  // number of milliseconds, so %.17g would have shown 17 digits.
  EXPECT_TRUE(std::regex_search(line, std::regex("angle [0-9]+\\.[0-9]{1,3} s,"))) << line;
  EXPECT_GT(formatNumber(angle.t).size(), 8u);
}

}  // namespace
}  // namespace vppsim
