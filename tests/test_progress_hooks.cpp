// The hooks that progress displays hang on (issue 7, item 4): the
// robustness analysis reports after every probe (analysis/robustness.h,
// RobustnessSettings::on_probe and searchLimit's after_probe), the hopper
// after every hop (sim/hopper.h, RunSettings::on_apex), and a study
// passes them a Progress only when asked (study/study.h). Each hook is called
// exactly once per unit, in order, with counts that add up; results are the
// same bits with or without it. The synthetic maps are those of
// tests/test_robustness.cpp, so probe counts are exact (dyadic scan grids).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/hopper.h"
#include "analysis/robustness.h"
#include "map_support.h"
#include "scenario/scenario.h"
#include "study/study.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

using test_support::linearMap;

// --- searchLimit: once per probe, probes_left an upper bound down to 0 -----------

TEST(ProgressHooks, SearchReportsEveryProbeWithAShrinkingBound) {
  // x_{k+1} = 0.9 x_k, |x| < 1 within 20 hops: limit L = 0.9^-20 = 8.2253.
  // Scan 1..8 converge, 9 does not, then 7 bisections of [8, 9] (see
  // tests/test_robustness.cpp): 16 probes. The most the search can need:
  // 20 scan points and 7 bisections of one step, 27.
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.9));
  ProbeSpec spec;
  spec.fixed_point = Eigen::VectorXd::Zero(1);
  spec.half_widths = Eigen::VectorXd::Constant(1, 1.0);
  spec.horizon = 20;
  spec.hold_hops = 20;
  const auto probe = [&](double p) {
    spec.perturbation = p;
    return runProbe(map, spec);
  };
  const SearchSettings settings{20.0, 1.0, 0.01};
  EXPECT_EQ(maxSearchProbes(settings), 27);

  std::vector<double> reported;
  std::vector<long long> left;
  const SearchResult s = searchLimit(probe, settings, [&](const ProbeResult& p, long long probes_left) {
    reported.push_back(p.perturbation);
    left.push_back(probes_left);
  });
  ASSERT_EQ(reported.size(), 16u);
  ASSERT_EQ(reported.size(), s.probes.size());
  for (std::size_t i = 0; i < reported.size(); ++i) EXPECT_EQ(reported[i], s.probes[i].perturbation) << i;
  // While scanning: the rest of the grid and a full bisection of one step;
  // after the failure at 9: the 7 bisections, one fewer after each.
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(left[i], static_cast<long long>(20 - (i + 1) + 7)) << i;
  for (std::size_t i = 8; i < 16; ++i) EXPECT_EQ(left[i], static_cast<long long>(15 - i)) << i;
  for (std::size_t i = 0; i < left.size(); ++i)
    EXPECT_LE(static_cast<long long>(i + 1) + left[i], maxSearchProbes(settings)) << i;

  const SearchResult plain = searchLimit(probe, settings);
  EXPECT_EQ(plain.limit, s.limit);
  EXPECT_EQ(plain.hops, s.hops);
  EXPECT_EQ(plain.probes.size(), s.probes.size());
}

TEST(ProgressHooks, CappedSearchEndsWithNothingLeft) {
  // Everything converges: 4 scan points up to the cap 3.5 (1, 2, 3, 3.5).
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.5));
  ProbeSpec spec;
  spec.fixed_point = Eigen::VectorXd::Zero(1);
  spec.half_widths = Eigen::VectorXd::Constant(1, 1.0);
  const SearchSettings settings{3.5, 1.0, 0.25};
  std::vector<long long> left;
  const SearchResult s = searchLimit(
      [&](double p) {
        spec.perturbation = p;
        return runProbe(map, spec);
      },
      settings, [&](const ProbeResult&, long long probes_left) { left.push_back(probes_left); });
  EXPECT_TRUE(s.capped);
  // 4 scan points + 2 bisections of one step (1 -> 0.5 -> 0.25).
  EXPECT_EQ(maxSearchProbes(settings), 6);
  EXPECT_EQ(left, (std::vector<long long>{5, 4, 3, 0}));
}

// --- analyseRobustness: once per probe, increasing counts ------------------------

TEST(ProgressHooks, RobustnessReportsEveryProbeWithIncreasingCounts) {
  // The decoupled map of tests/test_robustness.cpp
  // (RobustnessAnalysis.DecoupledLinearMapGivesClosedFormLimits).
  const Eigen::Vector4d fixed(1.125, kPi / 2, 0.0, 0.0);
  const ApexComponents idx{0, 1, 2, 3};
  const ReturnMap map = linearMap(fixed, Eigen::Vector4d(0.5, 0.97, 0.96, 0.98));
  RobustnessSettings settings;
  const RobustnessResult plain = analyseRobustness(map, fixed, idx, settings);

  std::vector<RobustnessProgress> reports;
  settings.on_probe = [&](const RobustnessProgress& p) { reports.push_back(p); };
  const RobustnessResult hooked = analyseRobustness(map, fixed, idx, settings);

  const std::size_t probes =
      hooked.dvx.probes.size() + hooked.dphi.probes.size() + hooked.dphidot.probes.size();
  ASSERT_EQ(reports.size(), probes);
  const long long most = maxRobustnessProbes(settings);
  // The [P1] defaults: 24 + 5 (vx, 0.25 m/s to 6 m/s, 0.01), 18 + 4 (phi, 5
  // deg to 90 deg, 0.5 deg), 23 + 4 (phidot, 10 deg/s to 230 deg/s, 1 deg/s).
  EXPECT_EQ(most, 29 + 22 + 27);
  long long hops = 0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const RobustnessProgress& r = reports[i];
    EXPECT_EQ(r.probes, static_cast<int>(i + 1)) << i;
    const int search = i < hooked.dvx.probes.size()                               ? 0
                       : i < hooked.dvx.probes.size() + hooked.dphi.probes.size() ? 1
                                                                                  : 2;
    EXPECT_EQ(r.search, search) << i;
    const SearchResult& s = search == 0 ? hooked.dvx : search == 1 ? hooked.dphi : hooked.dphidot;
    const std::size_t first = search == 0   ? 0
                              : search == 1 ? hooked.dvx.probes.size()
                                            : hooked.dvx.probes.size() + hooked.dphi.probes.size();
    hops += s.probes[i - first].hops;
    EXPECT_EQ(r.hops, hops) << i;
    EXPECT_LE(r.probes + r.probes_left, most) << i;
    if (i > 0) {
      EXPECT_LT(reports[i].probes_left, reports[i - 1].probes_left) << i;
    }
  }
  EXPECT_EQ(reports.back().probes_left, 0);
  EXPECT_EQ(reports.back().hops, hooked.dvx.hops + hooked.dphi.hops + hooked.dphidot.hops);

  // The hook changes nothing.
  for (const auto& [a, b] : {std::pair<const SearchResult&, const SearchResult&>{plain.dvx, hooked.dvx},
                             {plain.dphi, hooked.dphi},
                             {plain.dphidot, hooked.dphidot}}) {
    EXPECT_EQ(a.limit, b.limit);
    EXPECT_EQ(a.hops, b.hops);
    ASSERT_EQ(a.probes.size(), b.probes.size());
    for (std::size_t i = 0; i < a.probes.size(); ++i)
      EXPECT_EQ(a.probes[i].perturbation, b.probes[i].perturbation);
  }
}

// --- Hopper: once per hop, the same run ------------------------------------------

ControlSelection vppcWithHeightControl() {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  c[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  c[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  return c;
}

RunSettings runSettings(int hops, double trajectory_interval, Integrator integrator) {
  RunSettings rs;
  rs.hops = hops;
  rs.max_time = 100;
  rs.accuracy = 1e-8;
  rs.trajectory_interval = trajectory_interval;
  rs.integrator = integrator;
  return rs;
}

void expectSameApexes(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.apexes.size(), b.apexes.size());
  for (std::size_t i = 0; i < a.apexes.size(); ++i) {
    EXPECT_EQ(a.apexes[i].t, b.apexes[i].t) << i;
    EXPECT_EQ(a.apexes[i].state.y, b.apexes[i].state.y) << i;
    EXPECT_EQ(a.apexes[i].state.phi, b.apexes[i].state.phi) << i;
    EXPECT_EQ(a.apexes[i].state.vx, b.apexes[i].state.vx) << i;
    EXPECT_EQ(a.apexes[i].state.phidot, b.apexes[i].state.phidot) << i;
    EXPECT_EQ(a.apexes[i].gamma, b.apexes[i].gamma) << i;
  }
}

TEST(ProgressHooks, HopperReportsEveryHopOnceAndRunsTheSame) {
  const ApexState perturbed{1.125, 100 * kDeg, 0.5, 0.3};
  struct Case {
    double trajectory_interval;
    Integrator integrator;
    const char* name;
  };
  for (const Case& c : {Case{0.0, Integrator::Dop853, "dop853, no trajectory"},
                        Case{0.005, Integrator::Dop853, "dop853, trajectory"},
                        Case{0.0, Integrator::Dopri5, "dopri5, no trajectory"},
                        Case{0.0, Integrator::SimbodyMerson, "merson, no trajectory"},
                        Case{0.05, Integrator::SimbodyMerson, "merson, trajectory"}}) {
    SCOPED_TRACE(c.name);
    const bool own = c.integrator == Integrator::Dop853 || c.integrator == Integrator::Dopri5;
    const int hops = own ? 12 : 4;
    Hopper hopper(defaultTslipParams(), vppcWithHeightControl());
    RunSettings rs = runSettings(hops, c.trajectory_interval, c.integrator);
    const RunResult plain = hopper.run(perturbed, rs);
    ASSERT_EQ(plain.outcome, Outcome::Completed) << plain.reason;

    std::vector<ApexRecord> reported;
    rs.on_apex = [&](const ApexRecord& apex) { reported.push_back(apex); };
    const RunResult hooked = hopper.run(perturbed, rs);
    ASSERT_EQ(reported.size(), static_cast<std::size_t>(hops));
    for (std::size_t i = 0; i < reported.size(); ++i) {
      EXPECT_EQ(reported[i].hop, static_cast<int>(i + 1)) << i;
      EXPECT_EQ(reported[i].t, hooked.apexes[i + 1].t) << i;
      EXPECT_EQ(reported[i].state.vx, hooked.apexes[i + 1].state.vx) << i;
    }
    expectSameApexes(plain, hooked);
    EXPECT_EQ(plain.t_end, hooked.t_end);
    EXPECT_EQ(plain.stats.steps, hooked.stats.steps);
    EXPECT_EQ(plain.trajectory.size(), hooked.trajectory.size());
  }
}

TEST(ProgressHooks, HopperReportsTheHopsOfARunThatFalls) {
  // No hip torque and a tilted trunk: the trunk falls over after a few hops;
  // every hop finished before the fall is reported, none after.
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  c[Slot::HipTorque] = {"none", {}};
  Hopper hopper(defaultTslipParams(), c);
  RunSettings rs = runSettings(50, 0.0, Integrator::Dop853);
  int calls = 0;
  rs.on_apex = [&](const ApexRecord& apex) { EXPECT_EQ(apex.hop, ++calls); };
  const RunResult r = hopper.run(ApexState{1.125, 100 * kDeg, 0.5, 0.3}, rs);
  EXPECT_EQ(r.outcome, Outcome::Fell) << r.reason;
  EXPECT_GE(calls, 2);
  EXPECT_EQ(calls, static_cast<int>(r.apexes.size()) - 1);
}

// --- The study: quiet unless asked, the same results when asked -------------------

const char* const kShortStudy = R"(<scenario name="short">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0.5" trunk_angle="100deg" trunk_rate="10deg/s"/></initial>
  <simulate hops="8" max_time="20"/>
  <analysis>
    <stability/>
    <robustness horizon="6" hold="2" vx_cap="1" vx_step="0.5" vx_tolerance="0.25"
                phi_cap="20deg" phi_step="10deg" phi_tolerance="5deg"
                phidot_cap="40deg/s" phidot_step="20deg/s" phidot_tolerance="10deg/s"/>
  </analysis>
</scenario>
)";

TEST(ProgressHooks, StudiesAreQuietByDefaultAndUnchangedByProgress) {
  // Sweeps run their grid points with default options and rely on this.
  EXPECT_EQ(StudyOptions{}.progress, Progress::Mode::Quiet);
  const Scenario sc = readScenarioText(kShortStudy, "short.xml");
  EXPECT_EQ(studyOptionsOf(sc).progress, Progress::Mode::Quiet);
  EXPECT_EQ(studyOptionsOf(sc, Progress::Mode::Lines).progress, Progress::Mode::Lines);

  const StudyRun quiet = runStudy(sc, studyOptionsOf(sc));
  // Progress goes to stderr; a study this short prints nothing, but that
  // depends on the machine's speed, so it is captured and not asserted.
  testing::internal::CaptureStderr();
  const StudyRun shown = runStudy(sc, studyOptionsOf(sc, Progress::Mode::Lines));
  testing::internal::GetCapturedStderr();
  ASSERT_TRUE(quiet.robustness && shown.robustness);
  expectSameApexes(quiet.run, shown.run);
  for (const auto& [name, value] : quiet.metrics) {
    if (std::isnan(value)) {
      EXPECT_TRUE(std::isnan(shown.metrics.at(name))) << name;
    } else {
      EXPECT_EQ(value, shown.metrics.at(name)) << name;
    }
  }
  EXPECT_EQ(quiet.robustness->dvx.hops, shown.robustness->dvx.hops);
  EXPECT_EQ(quiet.robustness->dphidot.probes.size(), shown.robustness->dphidot.probes.size());
}

}  // namespace
}  // namespace vppsim
