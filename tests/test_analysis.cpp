// Tests of the gait analyses on the real hopper ([P1] 2.2.2, 2.3.3): the
// apex return map against whole runs, the finite-difference step study that
// justifies the default steps, the LQR design checked by a second
// formulation (the eigenvalues of A - B K against the Jacobian of the
// closed-loop hopper's own map), the decoupling of the apex height, and a
// sweep that gives the same numbers on 1 and 2 threads.
//
// Measured values are printed ("[Analysis...]" lines) so that the tolerances
// can be re-justified when the integrator or the model changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/apex_map.h"
#include "analysis/lqr_design.h"
#include "analysis/stability.h"
#include "scenario/scenario.h"
#include "study/study.h"
#include "output/sweep_output.h"
#include "study/sweep_run.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kApexHeight = 1.125;

ControlSelection fpControl(double mu = 0.36) {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", mu}}};
  c[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  c[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", kApexHeight}}};
  return c;
}

ModelParams model() { return defaultTslipParams(); }

const ApexLayout& tslip() { return apexLayoutOf(ModelType::Tslip); }
Eigen::VectorXd apex(double y, double phi, double vx, double phidot) {
  return apexVector(ApexState{y, phi, vx, phidot}, tslip());
}
Eigen::VectorXd inPlace() { return apex(kApexHeight, kPi / 2, 0.0, 0.0); }

TEST(AnalysisApexMap, FixedPointOfInPlaceHoppingMapsToItself) {
  Hopper hopper(model(), fpControl());
  const ApexMap map(hopper, {});
  const ApexStep step = map(inPlace());
  ASSERT_TRUE(step.ok) << step.reason;
  const double err = (step.next - inPlace()).cwiseAbs().maxCoeff();
  std::printf("[AnalysisApexMap] |F(S*) - S*| = %.3g, hop time %.6f s\n", err, step.hop_time);
  // Symmetric in-place hopping returns to itself; the dead-beat height law
  // and the integration (1e-10) bound the error.
  EXPECT_LT(err, 1e-9);
  EXPECT_EQ(map.hops(), 1);
}

TEST(AnalysisApexMap, OneHopAtATimeEqualsAContinuousRun) {
  Hopper hopper(model(), fpControl());
  RunSettings rs;
  rs.hops = 5;
  rs.accuracy = 1e-10;
  const ApexState perturbed{kApexHeight, 100 * kDeg, 0.5, 20 * kDeg};
  const RunResult run = hopper.run(perturbed, rs);
  ASSERT_EQ(run.apexes.size(), 6u);
  const ApexMap map(hopper, {});
  double worst = 0;
  for (int k = 0; k < 5; ++k) {
    const ApexStep step = map(apexVector(run.apexes[k].state, tslip()));
    ASSERT_TRUE(step.ok) << step.reason;
    worst = std::max(worst, (step.next - apexVector(run.apexes[k + 1].state, tslip())).cwiseAbs().maxCoeff());
  }
  std::printf("[AnalysisApexMap] map vs continuous run, worst apex difference %.3g\n", worst);
  // The same dynamics restarted at each apex: only the integrator's step
  // sequence differs, so the difference is of the order of the accuracy.
  EXPECT_LT(worst, 1e-8);
}

TEST(AnalysisApexMap, FailuresAreOutcomesWithReasons) {
  Hopper hopper(model(), fpControl());
  const ApexMap map(hopper, {});
  const ApexStep fallen = map(apex(kApexHeight, kPi, 0.0, 0.0));
  EXPECT_FALSE(fallen.ok);
  EXPECT_EQ(fallen.outcome, Outcome::Fell);
  EXPECT_NE(fallen.reason.find("fallen"), std::string::npos) << fallen.reason;
  const ApexStep low = map(apex(0.5, kPi / 2, 0.0, 0.0));
  EXPECT_FALSE(low.ok);
  EXPECT_EQ(low.outcome, Outcome::NoTouchdown);
  EXPECT_FALSE(low.reason.empty());
}

// The step study behind defaultJacobianSteps(): central differences have a
// truncation error O(h^2), so the change of the Jacobian from one decade of
// h to the next falls by about 100 per decade while truncation dominates;
// below h ~ 1e-5 the integration error, divided by h, takes over and the
// change grows again. The default 1e-4 sits where the change is tiny.
TEST(AnalysisStability, StepSizeStudyJustifiesTheDefaultSteps) {
  Hopper hopper(model(), fpControl());
  const ApexMap map(hopper, {});
  const VectorMap f = vectorMapOf(map);
  const double steps[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  std::vector<Eigen::MatrixXd> j;
  for (double h : steps) {
    const JacobianResult r = centralDifferenceJacobian(f, inPlace(), Eigen::VectorXd::Constant(4, h));
    ASSERT_TRUE(r.ok) << r.failure;
    j.push_back(r.jacobian);
  }
  std::vector<double> change;
  for (std::size_t k = 1; k < j.size(); ++k) {
    change.push_back((j[k] - j[k - 1]).cwiseAbs().maxCoeff());
    std::printf("[AnalysisStability] h %.0e -> %.0e: max |dJ| = %.3g\n", steps[k - 1], steps[k],
                change.back());
  }
  // O(h^2): the 1e-3 -> 1e-4 change is about 1/100 of the 1e-2 -> 1e-3 one.
  EXPECT_GT(change[1] / change[0], 0.005);
  EXPECT_LT(change[1] / change[0], 0.02);
  // At the default the Jacobian is settled to a few 1e-9 ...
  EXPECT_LT(change[2], 1e-8);
  // ... and smaller steps only add integration noise.
  EXPECT_GT(change[4], change[2]);
  EXPECT_EQ(defaultJacobianSteps(4), Eigen::VectorXd::Constant(4, 1e-4));
}

TEST(AnalysisStability, FixedPointFoundByNewtonFromAPerturbedStart) {
  Hopper hopper(model(), fpControl());
  const ApexMap map(hopper, {});
  const Eigen::VectorXd start = apex(1.10, 92 * kDeg, 0.05, 0.05);
  const StabilityResult r = analyseStability(map, start, {});
  ASSERT_TRUE(r.ok) << r.failure;
  std::printf("[AnalysisStability] Newton %d iterations, residual %.3g, lambda_max %.9f\n",
              r.newton_iterations, r.residual, r.eigen.lambda_max);
  // The only fixed point nearby is upright in-place hopping at the height law's 1.125 m.
  EXPECT_LT((r.fixed_point - inPlace()).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LE(r.residual, 1e-10);
  EXPECT_GT(r.newton_iterations, 0);
}

// The decoupling of eq. (7) at in-place hopping holds by symmetry: with the
// trunk upright and no forward speed a change of the apex height changes only
// the height, and the dead-beat height law returns the height to y_d whatever
// the other states.
TEST(AnalysisLqr, HeightDecouplesAtInPlaceHopping) {
  LqrDesignSettings s;
  s.weights = defaultLqrWeights(tslip());
  ControlSelection c = fpControl();
  c[Slot::VppAdaptation] = {"lqr", {}};
  const LqrDesign d = designLqr(model(), c, inPlace(), s);
  ASSERT_TRUE(d.ok) << d.failure;
  std::printf("[AnalysisLqr] dropped height coupling %.3g, |A_S(y,y)| %.3g\n", d.dropped_coupling,
              std::abs(d.A_full(0, 0)));
  EXPECT_LT(d.dropped_coupling, 1e-8);
  EXPECT_LT(std::abs(d.A_full(0, 0)), 1e-8);
  EXPECT_EQ(d.states, (std::vector<int>{1, 2, 3}));
}

// Second formulation: the closed-loop eigenvalues the design predicts,
// eig(A - B K) on the linearised VPPC-FP map, against the eigenvalues of the
// finite-difference Jacobian of the hopper that runs the designed lqr law.
// They differ by the finite-difference and linearisation errors only.
TEST(AnalysisLqr, DesignedClosedLoopMatchesTheClosedLoopHopper) {
  for (double mu : {0.25, 0.36}) {
    ControlSelection c = fpControl(mu);
    c[Slot::VppAdaptation] = {"lqr", {}};
    LqrDesignSettings s;
    s.weights = defaultLqrWeights(tslip());
    const LqrDesign d = designLqr(model(), c, inPlace(), s);
    ASSERT_TRUE(d.ok) << d.failure;
    EXPECT_LE(d.lqr.residual, 1e-10);
    EXPECT_LT(d.lqr.closed_loop.lambda_max, 1.0);
    EXPECT_LT(d.lqr.closed_loop.lambda_max, d.open_loop.lambda_max);

    Hopper closed(model(), withDesignedGain(c, d));
    const ApexMap map(closed, {});
    const StabilityResult r = analyseStability(map, inPlace(), {});
    ASSERT_TRUE(r.ok) << r.failure;
    // The full map has the height eigenvalue (~0, dead beat) besides the three of X.
    std::vector<std::complex<double>> predicted = d.lqr.closed_loop.values;
    predicted.push_back(d.A_full(0, 0));
    double worst = 0;
    for (const auto& z : predicted) {
      double nearest = 1e9;
      for (const auto& w : r.eigen.values) nearest = std::min(nearest, std::abs(z - w));
      worst = std::max(worst, nearest);
    }
    std::printf(
        "[AnalysisLqr] mu %.2f: K = [%.6f %.6f %.6f], lambda_max %.9f vs %.9f, worst |dlambda| %.3g\n", mu,
        d.lqr.K(0, 0), d.lqr.K(0, 1), d.lqr.K(0, 2), d.lqr.closed_loop.lambda_max, r.eigen.lambda_max, worst);
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(AnalysisLqr, WrongNumberOfWeightsIsAFailureWithItsReason) {
  LqrDesignSettings s;
  s.weights = Eigen::VectorXd::Ones(2);
  ControlSelection c = fpControl();
  c[Slot::VppAdaptation] = {"lqr", {}};
  const LqrDesign d = designLqr(model(), c, inPlace(), s);
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.failure.find("need 3 values"), std::string::npos) << d.failure;
}

TEST(AnalysisLqr, LawWithoutGainCannotBeBuiltSilently) {
  ControlSelection c = fpControl();
  c[Slot::VppAdaptation] = {"lqr", {}};
  EXPECT_THROW(Hopper(model(), c), std::invalid_argument);
}

// An explicit gain="..." skips the design; the designed gain written back
// as an explicit one must give the same run to the last bit.
TEST(AnalysisLqr, ExplicitGainReproducesTheDesignedRun) {
  const std::string xml = R"(<scenario name="lqr">
  <control>
    <leg_placement><vbla mu="0.25"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="1" trunk_angle="100deg" trunk_rate="20deg/s"/></initial>
  <simulate hops="8"/>
</scenario>)";
  StudyOptions options;
  options.trajectory = false;
  const StudyRun designed = runStudy(readScenarioText(xml, "lqr.xml"), options);
  ASSERT_TRUE(designed.lqr && designed.lqr->ok);
  const std::vector<double>& gain = designed.scenario.control.at(Slot::VppAdaptation).params.list("gain");
  ASSERT_EQ(gain.size(), 3u);
  char text[200];
  std::snprintf(text, sizeof text, "control/vpp_adaptation/lqr@gain=%.17g %.17g %.17g", gain[0], gain[1],
                gain[2]);
  const StudyRun given = runStudy(readScenarioText(xml, "lqr.xml", {parseOverride(text)}), options);
  EXPECT_FALSE(given.lqr);
  ASSERT_EQ(given.run.apexes.size(), designed.run.apexes.size());
  for (std::size_t k = 0; k < given.run.apexes.size(); ++k) {
    EXPECT_EQ(given.run.apexes[k].gamma, designed.run.apexes[k].gamma) << k;
    EXPECT_EQ(given.run.apexes[k].state.phi, designed.run.apexes[k].state.phi) << k;
  }
  // The feedback acts: gamma departs from gamma* = 0 at the perturbed apex.
  EXPECT_GT(std::abs(designed.run.apexes[0].gamma), 1e-3);
}

// Running ([P2] Table I, VBLA mu 0.43, VPPC r_VPP 0.08 m, no height
// control): every forward speed has its periodic gait, the energy is a
// neutral direction of the apex map. Holding vx = 3 m/s the finder returns
// a gait that the map fixes, the neutral eigenvalue is 1 and stays out of
// lambda_max.
TEST(AnalysisRunning, GaitFinderHoldsTheSpeedAndSetsTheNeutralEigenvalueAside) {
  ModelParams params = defaultTslipParams();
  params.trunk = {80.0, 4.58, 0.1};
  params.leg.stiffness = 16000.0;
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.43}}};
  c[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  c[Slot::Height] = {"none", {}};
  Hopper hopper(params, c);
  const ApexMap map(hopper, {});
  StabilitySettings s;
  s.hold = tslip().vx;
  s.exclude_neutral = true;
  const StabilityResult r = analyseStability(map, apex(1.1, kPi / 2, 3.0, 0.0), s);
  ASSERT_TRUE(r.ok) << r.failure;
  std::printf(
      "[AnalysisRunning] S* = [%.9f, %.9f, %.9f, %.9f], residual %.3g, neutral %.12f, "
      "lambda_max %.6f\n",
      r.fixed_point[0], r.fixed_point[1], r.fixed_point[2], r.fixed_point[3], r.residual, r.neutral.real(),
      r.eigen.lambda_max);
  EXPECT_EQ(r.fixed_point[tslip().vx], 3.0);
  EXPECT_LE(r.residual, 1e-9);
  EXPECT_NEAR(r.neutral.real(), 1.0, 1e-6);
  EXPECT_NEAR(r.neutral.imag(), 0.0, 1e-12);
  EXPECT_LT(r.eigen.lambda_max, 1.0);
  // The same family pinned by its apex height instead: the gait found at
  // y* is the one at 3 m/s.
  StabilitySettings by_height = s;
  by_height.hold = tslip().y;
  const StabilityResult h = analyseStability(map, apex(r.fixed_point[0], kPi / 2, 2.9, 0.0), by_height);
  ASSERT_TRUE(h.ok) << h.failure;
  std::printf("[AnalysisRunning] holding y* = %.9f gives vx = %.9f\n", h.fixed_point[0], h.fixed_point[2]);
  EXPECT_NEAR(h.fixed_point[tslip().vx], 3.0, 1e-6);
  EXPECT_LE(h.residual, 1e-9);
  // Without the exclusion lambda_max is the neutral 1.
  StabilitySettings all = s;
  all.exclude_neutral = false;
  EXPECT_NEAR(analyseStability(map, r.fixed_point, all).eigen.lambda_max, 1.0, 1e-6);
}

const char* const kSweepXml = R"(<scenario name="sweep-test">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0.3" trunk_angle="95deg"/></initial>
  <simulate hops="6" max_time="20"/>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max settling_time.vx final_apex.phi">
    <parameter path="control/leg_placement/vbla@mu" values="0.3 0.36 0.45"/>
    <parameter path="control/hip_torque/vppc@r_vpp" from="0.05" to="0.1" steps="2"/>
  </sweep>
</scenario>)";

TEST(AnalysisSweep, SameNumbersOnOneAndTwoThreads) {
  const Scenario sc = readScenarioText(kSweepXml, "sweep-test.xml");
  SweepRunOptions one;
  one.threads = 1;
  one.progress = Progress::Mode::Quiet;
  SweepRunOptions two = one;
  two.threads = 2;
  const SweepResult a = runSweep(sc, one);
  const SweepResult b = runSweep(sc, two);
  EXPECT_EQ(a.threads, 1u);
  EXPECT_EQ(b.threads, 2u);
  ASSERT_EQ(a.points.size(), 6u);
  EXPECT_EQ(sweepCsv(a), sweepCsv(b));
  // Grid order, first parameter slowest.
  EXPECT_DOUBLE_EQ(a.points[1].values[0], 0.3);
  EXPECT_DOUBLE_EQ(a.points[1].values[1], 0.1);
  EXPECT_DOUBLE_EQ(a.points[2].values[0], 0.36);
  // Each point is the scenario with its values: the point (0.36, 0.05)
  // equals a single study of the scenario with those --set values.
  std::string plain = kSweepXml;
  plain.erase(plain.find("<sweep"), plain.find("</sweep>") + 8 - plain.find("<sweep"));
  const Scenario single = readScenarioText(plain, "plain.xml",
                                           {parseOverride("control/leg_placement/vbla@mu=0.36"),
                                            parseOverride("control/hip_torque/vppc@r_vpp=0.05")});
  StudyOptions options = studyOptionsOf(single);
  options.trajectory = false;
  const StudyRun run = runStudy(single, options);
  EXPECT_EQ(run.metrics.at("lambda_max"), a.points[2].metrics.at("lambda_max"));
  EXPECT_EQ(run.metrics.at("final_apex.phi"), a.points[2].metrics.at("final_apex.phi"));
}

}  // namespace
}  // namespace vppsim

namespace vppsim {
namespace {
TEST(AnalysisRobustness, LinearisedSettlingGivesTheSameLimitsWithFewerHops) {
  // VPPC-LQR at the centre of the [P1] Fig. 7 map, searched coarsely: the
  // limits with the linearised settled rule (analysis/robustness.h, rule (b))
  // equal those of simulating every hop (linear_margin = 0), in fewer hops
  // (measured 883 against 1959).
  const std::string xml = R"(<scenario name="lm">
    <model type="tslip"><trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
      <leg rest_length="1" relative_stiffness="20"/></model>
    <control><leg_placement><vbla mu="0.36"/></leg_placement><hip_torque><vppc r_vpp="0.08"/></hip_torque>
      <vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation>
      <height><rest_length_at_mlc apex_height="1.125"/></height></control>
    <initial><apex height="1.125"/></initial><simulate hops="1"/>
    <analysis><stability/><robustness vx_step="1" vx_tolerance="0.2" phi_step="15deg" phi_tolerance="3deg"
      phidot_step="40deg/s" phidot_tolerance="10deg/s"/></analysis></scenario>)";
  StudyOptions options;
  options.stability = options.robustness = true;
  const StudyRun fast = runStudy(readScenarioText(xml, "lm.xml"), options);
  const StudyRun full = runStudy(
      readScenarioText(xml, "lm.xml", {parseOverride("analysis/robustness@linear_margin=0")}), options);
  ASSERT_TRUE(fast.robustness && full.robustness);
  const auto hops = [](const RobustnessResult& r) { return r.dvx.hops + r.dphi.hops + r.dphidot.hops; };
  std::printf("[AnalysisRobustness] hops %lld with the linearised rule, %lld without\n",
              hops(*fast.robustness), hops(*full.robustness));
  EXPECT_EQ(fast.robustness->dvx.limit, full.robustness->dvx.limit);
  EXPECT_EQ(fast.robustness->dphi.limit, full.robustness->dphi.limit);
  EXPECT_EQ(fast.robustness->dphidot.limit, full.robustness->dphidot.limit);
  EXPECT_LT(2 * hops(*fast.robustness), hops(*full.robustness));
}
}  // namespace
}  // namespace vppsim

namespace vppsim {
namespace {
TEST(StudyStability, HeldComponentWithoutAGuessStartsFromTheInitialApex) {
  // Running at 3 m/s with VPPC and no height control is a gait family; the
  // stability analysis holds vx. Without a fixed_point guess the search
  // must find the gait at the initial 3 m/s, not at 0 (hopping in place,
  // upright at rest, which every hip law shares): the fixed point has vx 3,
  // maps onto itself, and differs between hip laws.
  const std::string xml = R"(<scenario name="running">
  <model type="tslip">
    <trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
    <leg rest_length="1" stiffness="16000"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.43"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="1.115" vx="3"/></initial>
  <simulate hops="1"/>
  <analysis><stability hold="vx" exclude_neutral="true"/></analysis>
</scenario>)";
  const Scenario sc = readScenarioText(xml, "running.xml");
  StudyOptions options = studyOptionsOf(sc);
  options.simulate = false;
  EXPECT_DOUBLE_EQ(nominalFixedPoint(sc)[2], 3.0);
  const StudyRun vppc = runStudy(sc, options);
  ASSERT_TRUE(vppc.stability && vppc.stability->ok) << (vppc.stability ? vppc.stability->failure : "");
  EXPECT_DOUBLE_EQ(vppc.stability->fixed_point[2], 3.0);
  EXPECT_LT(vppc.stability->residual, 1e-8);
  // [P2]'s VPPC running gait: stable once the neutral eigenvalue is set aside.
  EXPECT_LT(vppc.stability->eigen.lambda_max, 1.0);
  std::string modulated_xml = xml;
  const std::string vppc_law = R"(<vppc r_vpp="0.08"/>)";
  modulated_xml.replace(modulated_xml.find(vppc_law), vppc_law.size(),
                        R"(<force_modulated_hip k1="250" k2="250" psi1="0" psi2="0" damping="0"/>)");
  const StudyRun modulated = runStudy(readScenarioText(modulated_xml, "running.xml"), options);
  ASSERT_TRUE(modulated.stability && modulated.stability->ok)
      << (modulated.stability ? modulated.stability->failure : "");
  EXPECT_GT(std::fabs(modulated.stability->fixed_point[3] - vppc.stability->fixed_point[3]), 1e-4);
}
}  // namespace
}  // namespace vppsim
