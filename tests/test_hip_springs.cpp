// Tests of the hip springs of [P2] (controllers/hip_springs.h): eq. 8
// (passive springs and damper, the overlap and dead-zone types of [P2]
// III.A), eq. 9 read as k_i = k_i^0 F_s / F_s^n, the App. A duality with
// VPPC through eq. 14, the torque at touchdown and takeoff (F_s = 0), and
// the registry entries.
//
// Expectations are independent of the code under test: hand-computed
// torques (arithmetic in the comments), the spring potential differentiated
// numerically, the power balance of the hip joint, and VPPC's own torque
// (controllers/vppc.h, eq. 7) with the closed-form ratio of App. A.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/hopper.h"
#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/hip_springs.h"
#include "controllers/registry.h"
#include "controllers/vppc.h"
#include "scenario/scenario.h"
#include "study/study.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// [P2] III.A, type 1: k1 = k2 = 300 N m/rad, psi1 = -psi2 = -5deg, d = 0.5.
const HipSpringSet kType1{300.0, 300.0, -5.0 * kDeg, 5.0 * kDeg, 0.5};
// Type 2: k1 = k2 = 350 N m/rad, psi1 = -psi2 = 2deg, d = 0.5.
const HipSpringSet kType2{350.0, 350.0, 2.0 * kDeg, -2.0 * kDeg, 0.5};

// Torques of a few N m to 100 N m from a handful of products and sums:
// relative 1e-14 covers the roundings (the degree factor is rounded once).
constexpr double kRel = 1e-14;

double stance(const HipTorqueLaw& law, double leg_force, double psi, double psi_rate) {
  Signals s;
  s.phase = Phase::StanceCompression;
  s.leg_force = leg_force;
  s.leg_length = 0.95;
  s.hip_angle = psi;
  s.hip_rate = psi_rate;
  return law.stanceTorque(SignalView(s, law.sensors()));
}

TEST(HipSpringCompliant, Type1OverlapHandComputed) {
  const CompliantHip law(kType1);
  // psi = 0: both springs act, 300 (0 + 5deg) + 300 (0 - 5deg) = 0 exactly.
  EXPECT_EQ(stance(law, 0.0, 0.0, 0.0), 0.0);
  // psi = 2deg (overlap): 300 * 7deg + 300 * (-3deg) = 1200deg = 20 pi/3 N m.
  EXPECT_NEAR(stance(law, 0.0, 2.0 * kDeg, 0.0), 20.0 * kPi / 3.0, kRel * 21.0);
  // psi = 10deg: only spring 1, 300 * 15deg = 4500deg = 25 pi N m; with
  // psi' = 2 rad/s the damper adds +0.5 * 2 = 1 N m.
  EXPECT_NEAR(stance(law, 0.0, 10.0 * kDeg, 0.0), 25.0 * kPi, kRel * 80.0);
  EXPECT_NEAR(stance(law, 0.0, 10.0 * kDeg, 2.0), 25.0 * kPi + 1.0, kRel * 80.0);
  // psi = -10deg: only spring 2, 300 * (-15deg) = -25 pi N m.
  EXPECT_NEAR(stance(law, 0.0, -10.0 * kDeg, 0.0), -25.0 * kPi, kRel * 80.0);
  // The leg force does not enter the passive law.
  EXPECT_EQ(stance(law, 3000.0, 10.0 * kDeg, 2.0), stance(law, 0.0, 10.0 * kDeg, 2.0));
}

TEST(HipSpringCompliant, Type2DeadZoneHandComputed) {
  const CompliantHip law(kType2);
  // Inside the dead zone |psi| < 2deg no spring acts: only the damper,
  // 0.5 * (-0.4) = -0.2 N m, and nothing at rest.
  EXPECT_EQ(stance(law, 0.0, 1.0 * kDeg, 0.0), 0.0);
  EXPECT_EQ(stance(law, 0.0, -1.9 * kDeg, 0.0), 0.0);
  EXPECT_NEAR(stance(law, 0.0, 1.0 * kDeg, -0.4), -0.2, 1e-16);
  // psi = 10deg: 350 * 8deg = 2800deg = 140 pi / 9 N m.
  EXPECT_NEAR(stance(law, 0.0, 10.0 * kDeg, 0.0), 140.0 * kPi / 9.0, kRel * 50.0);
  // psi = -6deg: 350 * (-4deg) = -1400deg = -70 pi / 9 N m.
  EXPECT_NEAR(stance(law, 0.0, -6.0 * kDeg, 0.0), -70.0 * kPi / 9.0, kRel * 25.0);
}

TEST(HipSpringCompliant, KinkMarginChangesSignWhereASpringEngages) {
  // Type 1 (psi1 = -5deg, psi2 = 5deg): kinks at both rest angles; the
  // margin (psi - psi1)(psi - psi2) is negative between them, positive
  // outside, zero at each. Where the margin changes sign the torque's slope
  // does: 600 N m/rad inside (both springs), 300 outside.
  const CompliantHip type1(kType1);
  const auto margin = [](const HipTorqueLaw& law, double psi) {
    Signals s;
    s.hip_angle = psi;
    return law.kinkMargin(SignalView(s, law.sensors()));
  };
  EXPECT_NEAR(margin(type1, 0.0), -25.0 * kDeg * kDeg, 1e-15);
  EXPECT_NEAR(margin(type1, 10.0 * kDeg), 75.0 * kDeg * kDeg, 1e-15);
  EXPECT_NEAR(margin(type1, -5.0 * kDeg), 0.0, 1e-18);
  EXPECT_NEAR(margin(type1, 5.0 * kDeg), 0.0, 1e-18);
  const double h = 1e-6;
  const auto slope = [&](double psi) {
    return (stance(type1, 0.0, psi + h, 0.0) - stance(type1, 0.0, psi - h, 0.0)) / (2 * h);
  };
  EXPECT_NEAR(slope(0.0), 600.0, 1e-6);
  EXPECT_NEAR(slope(10.0 * kDeg), 300.0, 1e-6);
  // Type 2 (dead zone between psi2 = -2deg and psi1 = 2deg): (0 - 2deg)
  // (0 + 2deg) = -4 deg^2 in the dead zone, where no spring acts, and
  // (1deg)(5deg) at 3deg.
  EXPECT_NEAR(margin(CompliantHip(kType2), 0.0), -4.0 * kDeg * kDeg, 1e-15);
  EXPECT_NEAR(margin(CompliantHip(kType2), 3.0 * kDeg), 5.0 * kDeg * kDeg, 1e-15);
  // Equal springs meeting at one rest angle make a linear spring: no kink.
  HipSpringSet linear{250, 250, 0, 0, 0};
  EXPECT_EQ(margin(CompliantHip(linear), -0.3), margin(CompliantHip(linear), 0.3));
  // Unequal ones meeting there: one kink, at that angle.
  HipSpringSet unequal{250, 100, 0.1, 0.1, 0};
  EXPECT_NEAR(margin(CompliantHip(unequal), 0.3), 0.2, 1e-15);
  EXPECT_NEAR(margin(CompliantHip(unequal), -0.3), -0.4, 1e-15);
}

TEST(HipSpringCompliant, SpringIsRestoringAndDamperDissipates) {
  // The hip delivers P = tau phi' - tau phi_l' = -tau psi' (tau on the
  // trunk, -tau on the leg). Restoring springs: tau = +dV/dpsi with
  // V = k1/2 max(0, psi - psi1)^2 + k2/2 min(0, psi - psi2)^2, so that
  // P = -dV/dt. V is written here independently; its central difference
  // with step h = 1e-4 rad has truncation error 0 (V is piecewise quadratic;
  // the grid stays 0.25deg = 4.4e-3 rad from every kink) and rounding about
  // 2.2e-16 * V / (2 h) ~ 6e-11 N m for V <= 56 J at |psi| < 30deg.
  for (const HipSpringSet& set : {kType1, kType2}) {
    HipSpringSet springs = set;
    springs.damping = 0.0;
    const CompliantHip law(springs);
    const auto V = [&](double psi) {
      const double a = std::max(0.0, psi - springs.psi1);
      const double b = std::min(0.0, psi - springs.psi2);
      return 0.5 * springs.k1 * a * a + 0.5 * springs.k2 * b * b;
    };
    const double h = 1e-4;
    for (double deg = -29.75; deg < 30.0; deg += 0.5) {
      const double psi = deg * kDeg;
      const double dV = (V(psi + h) - V(psi - h)) / (2 * h);
      EXPECT_NEAR(stance(law, 0.0, psi, 0.0), dV, 1e-9) << deg << "deg";
    }
  }
  // The damper alone: P = -tau psi' = -d psi'^2 < 0 for either sign of psi'.
  const CompliantHip damper(HipSpringSet{0.0, 0.0, 0.0, 0.0, 0.5});
  for (double rate : {-3.0, -0.1, 0.1, 3.0})
    EXPECT_NEAR(-stance(damper, 0.0, 0.3, rate) * rate, -0.5 * rate * rate, 1e-15);
}

TEST(HipSpringForceModulated, StiffnessGrowsWithLegForce) {
  // Eq. 9 read as k_i = k_i^0 F_s / F_s^n (App. A eq. 13). k^0 = 250,
  // rest angles 0, d = 0, F_n = 1000 N.
  const ForceModulatedHip law(HipSpringSet{250.0, 250.0, 0.0, 0.0, 0.0}, 1000.0);
  // F = 1500 N, psi = 0.2: 1.5 * 250 * 0.2 = 75 N m; psi = -0.1: -37.5 N m.
  EXPECT_NEAR(stance(law, 1500.0, 0.2, 0.0), 75.0, kRel * 75.0);
  EXPECT_NEAR(stance(law, 1500.0, -0.1, 0.0), -37.5, kRel * 37.5);
  // At F = F_n the stiffness is k^0: 250 * 0.2 = 50 N m. Twice the force,
  // twice the torque (eq. 9 as printed, k^0 F_n / F, would halve it).
  EXPECT_NEAR(stance(law, 1000.0, 0.2, 0.0), 50.0, kRel * 50.0);
  EXPECT_NEAR(stance(law, 2000.0, 0.2, 0.0), 100.0, kRel * 100.0);
  // The hip rate does not enter without damping.
  EXPECT_EQ(stance(law, 1500.0, 0.2, 5.0), stance(law, 1500.0, 0.2, 0.0));

  // Modulated overlap springs with an unmodulated damper: k^0 = 250,
  // psi1 = -5deg, psi2 = 5deg, d = 0.5, F = 500 N, F_n = 1000 N, psi = 2deg,
  // psi' = 1 rad/s: 0.5 (250 * 7deg - 250 * 3deg) + 0.5 * 1
  //   = 500deg + 0.5 = 25 pi / 9 + 0.5 N m.
  const ForceModulatedHip overlap(HipSpringSet{250.0, 250.0, -5.0 * kDeg, 5.0 * kDeg, 0.5}, 1000.0);
  EXPECT_NEAR(stance(overlap, 500.0, 2.0 * kDeg, 1.0), 25.0 * kPi / 9.0 + 0.5, kRel * 10.0);
  // Dead zone (psi1 = 2deg, psi2 = -2deg), psi = 1deg: no spring torque at
  // any leg force.
  const ForceModulatedHip dead(HipSpringSet{250.0, 250.0, 2.0 * kDeg, -2.0 * kDeg, 0.0}, 1000.0);
  EXPECT_EQ(stance(dead, 2500.0, 1.0 * kDeg, 0.0), 0.0);
  // psi = -5deg: (2500 / 1000) * 250 * (-3deg) = -1875deg = -125 pi / 12 N m.
  EXPECT_NEAR(stance(dead, 2500.0, -5.0 * kDeg, 0.0), -125.0 * kPi / 12.0, kRel * 33.0);
}

TEST(HipSpringForceModulated, Eq14StiffnessAndDefaultNorm) {
  // Eq. 14, k^0 = l r F_n / (l + r): r = 0.08 + 0.075 = 0.155 m, l = 1 m,
  // F_n = 1000 N gives 155 / 1.155 = 134.19913419913... N m/rad.
  EXPECT_NEAR(forceModulatedStiffnessForVpp(0.08, 0.075, 1.0, 1000.0), 155.0 / 1.155, 1e-12);
  // [P2]'s own numbers, r_VPP = 8 cm, r_CoM = 0.1 m, l = 1 m, with the
  // default F_n = 250 * 1.18 / 0.18 N give back its k^0 = 250 N m/rad.
  EXPECT_NEAR(kDefaultHipForceNorm, 1638.8888888888889, 1e-9);
  EXPECT_NEAR(forceModulatedStiffnessForVpp(0.08, 0.1, 1.0, kDefaultHipForceNorm), 250.0, 1e-12);
  // Inverse: k^0 / F_n = 0.18 / 1.18, r = l c / (l - c) = 0.18 m, so with
  // r_CoM = 0.075 m the default is a VPP 0.105 m above the CoM.
  EXPECT_NEAR(vppDistanceForForceModulatedStiffness(250.0, 0.075, 1.0, kDefaultHipForceNorm), 0.105, 1e-14);
  // Round trip at another pose: r_VPP = 0.2 m, r_CoM = 0.05 m, l = 0.9 m.
  const double k0 = forceModulatedStiffnessForVpp(0.2, 0.05, 0.9, 784.8);
  EXPECT_NEAR(vppDistanceForForceModulatedStiffness(k0, 0.05, 0.9, 784.8), 0.2, 1e-14);

  EXPECT_THROW(forceModulatedStiffnessForVpp(-0.2, 0.1, 1.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(forceModulatedStiffnessForVpp(0.08, 0.1, 0.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(forceModulatedStiffnessForVpp(0.08, 0.1, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(forceModulatedStiffnessForVpp(kNaN, 0.1, 1.0, 1000.0), std::invalid_argument);
  // k^0 / F_n >= l: the VPP would be at infinity or beyond.
  EXPECT_THROW(vppDistanceForForceModulatedStiffness(1000.0, 0.1, 1.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(vppDistanceForForceModulatedStiffness(-1.0, 0.1, 1.0, 1000.0), std::invalid_argument);
  EXPECT_THROW(ForceModulatedHip(HipSpringSet{250.0, 250.0, 0.0, 0.0, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(CompliantHip(HipSpringSet{-1.0, 300.0, 0.0, 0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(CompliantHip(HipSpringSet{300.0, 300.0, 0.0, 0.0, -0.5}), std::invalid_argument);
  EXPECT_THROW(CompliantHip(HipSpringSet{300.0, 300.0, kNaN, 0.0, 0.5}), std::invalid_argument);
}

TEST(HipSpringForceModulated, ApproximatesVppcWithinAppendixABound) {
  // App. A: with k^0 from eq. 14 at the same leg length l, the ratio to
  // VPPC (eq. 7, gamma = 0) is R = (psi / sin psi)(l + r cos psi)/(l + r).
  // For |psi| <= 30deg, r >= 0: R - 1 lies in
  //   [-(r (1 - cos 30deg)/(l + r)), 30deg / sin 30deg - 1 = pi/3 - 1],
  // so |R - 1| <= max(pi/3 - 1, r (1 - cos 30deg)/(l + r)) (derivation in
  // hip_springs.h). The worst case on a 0.1deg grid is also checked
  // against R(30deg) - 1 in closed form: R grows with |psi| for these r
  // (leading term psi^2 (1/6 - r / (2 (l + r))) > 0 for r < l/2), so the
  // worst point is the grid end. Both torques are computed to ~1e-15
  // relative, hence 1e-12 on the ratio.
  const double F = 1500.0, F_n = kDefaultHipForceNorm;
  struct Case {
    double r_vpp, r_com, l, expected_worst;
  };
  // expected_worst = R(30deg) - 1, e.g. r = 0.155, l = 1:
  //   (pi/3)(1 + 0.155 cos 30deg)/1.155 - 1 = 0.02838...
  const double c30 = std::cos(30.0 * kDeg);
  const auto R30 = [&](double r, double l) { return (kPi / 3.0) * (l + r * c30) / (l + r) - 1.0; };
  const Case cases[] = {{0.01, 0.0, 1.0, R30(0.01, 1.0)},
                        {0.08, 0.075, 1.0, R30(0.155, 1.0)},
                        {0.08, 0.1, 1.0, R30(0.18, 1.0)},
                        {0.2, 0.1, 1.0, R30(0.3, 1.0)},
                        {0.08, 0.075, 0.9, R30(0.155, 0.9)}};
  for (const Case& c : cases) {
    const double r = c.r_vpp + c.r_com;
    const double k0 = forceModulatedStiffnessForVpp(c.r_vpp, c.r_com, c.l, F_n);
    const ForceModulatedHip law(HipSpringSet{k0, k0, 0.0, 0.0, 0.0}, F_n);
    double worst = 0.0;
    for (int i = -300; i <= 300; ++i) {
      if (i == 0) continue;
      const double psi = 0.1 * i * kDeg;
      Signals s;
      s.leg_force = F;
      s.hip_angle = psi;
      const double tau_h = law.stanceTorque(SignalView(s, law.sensors()));
      const double tau_vpp = vppcTorque(F, c.l, psi, c.r_com, c.r_vpp, 0.0);
      worst = std::max(worst, std::abs(tau_h / tau_vpp - 1.0));
    }
    const double bound = std::max(kPi / 3.0 - 1.0, r * (1.0 - c30) / (c.l + r));
    std::printf(
        "[ HipSpring ] r = %.3f m, l = %.2f m: worst |tau_h/tau_VPP - 1| = %.5f "
        "(bound %.5f)\n",
        r, c.l, worst, bound);
    EXPECT_LE(worst, bound + 1e-12) << "r = " << r;
    EXPECT_NEAR(worst, c.expected_worst, 1e-12) << "r = " << r;
  }
  // psi = 0: both torques are exactly zero.
  Signals s;
  s.leg_force = F;
  const ForceModulatedHip law(HipSpringSet{250.0, 250.0, 0.0, 0.0, 0.0}, F_n);
  EXPECT_EQ(law.stanceTorque(SignalView(s, law.sensors())), 0.0);
  EXPECT_EQ(vppcTorque(F, 1.0, 0.0, 0.1, 0.08, 0.0), 0.0);
}

TEST(HipSpringForceModulated, WholeRunStaysWithinTheAppendixABound) {
  // The torque bound of App. A, checked on the signals of a simulated run
  // rather than on a grid: [P2] running at 3 m/s with the force-modulated
  // hip tuned by eq. 14 to r_VPP = 0.08 m at the rest length l0. In stance
  // the leg is shorter than l0, so the ratio to VPPC (eq. 7, gamma = 0) at
  // the same F_s, l, psi is
  //   R = (psi / sin psi) (1 + r cos psi / l) / (1 + r / l0),  r = r_VPP + r_CoM,
  // which App. A's bound generalises to, for |psi| <= 30deg and l <= l0:
  //   (1 + r cos 30deg / l0) / (1 + r / l0) <= R <= (pi/3)(1 + r / l_min) / (1 + r / l0).
  // The run's applied torque must equal R tau_VPP sample by sample (the
  // law really is what acts on the trunk) and stay inside the bound.
  const std::string xml = R"(<scenario name="appendix-a">
    <model type="tslip"><trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
      <leg rest_length="1" stiffness="16000"/></model>
    <control><leg_placement><vbla mu="0.43"/></leg_placement>
      <hip_torque><force_modulated_hip vpp_distance="0.08" psi1="0" psi2="0" damping="0"/></hip_torque>
      <height><none/></height></control>
    <initial><apex height="1.115106068" vx="3" trunk_angle="90deg" trunk_rate="-0.093538685rad/s"/></initial>
    <simulate hops="6" max_time="10" accuracy="1e-10"/>
    <output trajectory_interval="0.0005"/></scenario>)";
  const Scenario sc = readScenarioText(xml, "appendix-a.xml");
  Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
  const RunResult run = hopper.run(sc.initial, runSettingsOf(sc, true));
  ASSERT_EQ(run.outcome, Outcome::Completed) << run.reason;

  const double l0 = 1.0, r = 0.08 + 0.1;
  double l_min = l0, worst_identity = 0.0, worst_ratio = 0.0, psi_max = 0.0;
  int checked = 0;
  for (const TrajectorySample& t : run.trajectory)
    if (inStance(t.phase)) l_min = std::min(l_min, t.leg_length);
  const double lower = (1.0 + r * std::cos(30.0 * kDeg) / l0) / (1.0 + r / l0);
  const double upper = (kPi / 3.0) * (1.0 + r / l_min) / (1.0 + r / l0);
  for (const TrajectorySample& t : run.trajectory) {
    const double psi = t.leg_angle - t.phi;
    if (!inStance(t.phase) || std::abs(psi) < 1e-3 || t.leg_force < 50.0) continue;
    ASSERT_LT(std::abs(psi), 30.0 * kDeg);
    const double tau_vpp = vppcTorque(t.leg_force, t.leg_length, psi, 0.1, 0.08, 0.0);
    const double R = (psi / std::sin(psi)) * (1.0 + r * std::cos(psi) / t.leg_length) / (1.0 + r / l0);
    worst_identity = std::max(worst_identity, std::abs(t.hip_torque - R * tau_vpp) / std::abs(tau_vpp));
    const double ratio = t.hip_torque / tau_vpp;
    EXPECT_GE(ratio, lower - 1e-12) << "t = " << t.t;
    EXPECT_LE(ratio, upper + 1e-12) << "t = " << t.t;
    worst_ratio = std::max(worst_ratio, std::abs(ratio - 1.0));
    psi_max = std::max(psi_max, std::abs(psi));
    ++checked;
  }
  std::printf(
      "[ HipSpring ] run: %d stance samples, |psi| <= %.2f deg, l >= %.4f m: "
      "worst |tau_h/tau_VPP - 1| = %.5f (bound [%.5f, %.5f]), identity %.1e\n",
      checked, psi_max / kDeg, l_min, worst_ratio, lower - 1.0, upper - 1.0, worst_identity);
  EXPECT_GT(checked, 500);
  EXPECT_LT(worst_identity, 1e-12);
}

TEST(HipSpringForceModulated, ZeroAtTouchdownAndTakeoffUnlikePassiveSprings) {
  // At touchdown and takeoff the leg force is zero. The modulated springs
  // (d = 0, as in [P2]) and VPPC then give no torque at any hip angle, so
  // the torque is continuous with the zero of flight; the passive type-1
  // springs with psi outside their rest band jump to k1 (psi - psi1).
  const ForceModulatedHip modulated(HipSpringSet{250.0, 250.0, 0.0, 0.0, 0.0}, kDefaultHipForceNorm);
  const CompliantHip passive(kType1);
  for (double deg : {-20.0, -8.0, 8.0, 20.0}) {
    const double psi = deg * kDeg;
    EXPECT_EQ(stance(modulated, 0.0, psi, 1.5), 0.0) << deg;
    EXPECT_EQ(vppcTorque(0.0, 1.0, psi, 0.075, 0.08, 0.0), 0.0) << deg;
  }
  // psi = 20deg at touchdown, psi' = 0: 300 * 25deg = 7500deg = 125 pi / 3
  // = 130.9 N m; psi = -8deg: 300 * (-13deg) = -3900deg = -65 pi / 3 N m.
  EXPECT_NEAR(stance(passive, 0.0, 20.0 * kDeg, 0.0), 125.0 * kPi / 3.0, kRel * 131.0);
  EXPECT_NEAR(stance(passive, 0.0, -8.0 * kDeg, 0.0), -65.0 * kPi / 3.0, kRel * 69.0);
  // A damper left on the modulated law is not modulated: d psi' remains.
  const ForceModulatedHip damped(HipSpringSet{250.0, 250.0, 0.0, 0.0, 0.5}, kDefaultHipForceNorm);
  EXPECT_NEAR(stance(damped, 0.0, 0.2, 1.5), 0.75, 1e-15);
}

TEST(HipSpringRegistry, EntriesParamsSensorsAndFactories) {
  const ModelParams model = defaultTslipParams();
  const LawContext context{model};
  const LawEntry* compliant = findLaw(Slot::HipTorque, "compliant_hip");
  const LawEntry* modulated = findLaw(Slot::HipTorque, "force_modulated_hip");
  ASSERT_NE(compliant, nullptr);
  ASSERT_NE(modulated, nullptr);
  EXPECT_EQ(compliant->sensors, kHipAngle | kHipRate);
  EXPECT_EQ(modulated->sensors, kLegForce | kHipAngle | kHipRate);

  const auto spec = [](const LawEntry& e, const std::string& name) -> const ParamSpec& {
    for (const auto& p : e.params)
      if (p.name == name) return p;
    throw std::out_of_range(e.name + " has no parameter " + name);
  };
  ASSERT_EQ(compliant->params.size(), 5u);
  ASSERT_EQ(modulated->params.size(), 7u);
  // compliant_hip: [P2] type 1 by default.
  EXPECT_EQ(spec(*compliant, "k1").unit, Unit::NewtonMeterPerRadian);
  EXPECT_EQ(spec(*compliant, "k1").default_value, 300.0);
  EXPECT_EQ(spec(*compliant, "k2").default_value, 300.0);
  EXPECT_EQ(spec(*compliant, "k1").range.max, 1e5);
  EXPECT_EQ(spec(*compliant, "psi1").unit, Unit::Radian);
  EXPECT_NEAR(spec(*compliant, "psi1").default_value, -5.0 * kDeg, 1e-16);
  EXPECT_NEAR(spec(*compliant, "psi2").default_value, 5.0 * kDeg, 1e-16);
  EXPECT_EQ(spec(*compliant, "damping").unit, Unit::NewtonMeterSecondPerRadian);
  EXPECT_EQ(spec(*compliant, "damping").default_value, 0.5);
  EXPECT_EQ(spec(*compliant, "damping").range.max, 1e4);
  // force_modulated_hip: [P2] III.A, F_n as derived in hip_springs.h.
  EXPECT_EQ(spec(*modulated, "k1").default_value, 250.0);
  EXPECT_EQ(spec(*modulated, "k2").default_value, 250.0);
  EXPECT_EQ(spec(*modulated, "psi1").default_value, 0.0);
  EXPECT_EQ(spec(*modulated, "psi2").default_value, 0.0);
  EXPECT_EQ(spec(*modulated, "damping").default_value, 0.0);
  const ParamSpec& norm = spec(*modulated, "force_norm");
  EXPECT_EQ(norm.unit, Unit::Newton);
  EXPECT_EQ(norm.default_value, kDefaultHipForceNorm);
  EXPECT_FALSE(norm.inRange(0.0));
  EXPECT_TRUE(norm.inRange(1e6));
  EXPECT_FALSE(norm.inRange(1.0000001e6));

  // Built with the defaults, the laws give the hand-computed torques:
  // compliant_hip at psi = 10deg, psi' = 2: 25 pi + 1 N m (as type 1 above);
  // force_modulated_hip at F = kDefaultHipForceNorm, psi = 0.2: 250 * 0.2.
  ParamValues pc, pm;
  for (const auto& p : compliant->params) pc[p.name] = p.default_value;
  for (const auto& p : modulated->params) pm[p.name] = p.default_value;
  const auto c = makeLaw<HipTorqueLaw>(*compliant, pc, context);
  const auto m = makeLaw<HipTorqueLaw>(*modulated, pm, context);
  EXPECT_EQ(c->sensors(), compliant->sensors);
  EXPECT_EQ(m->sensors(), modulated->sensors);
  EXPECT_NEAR(stance(*c, 0.0, 10.0 * kDeg, 2.0), 25.0 * kPi + 1.0, kRel * 80.0);
  EXPECT_NEAR(stance(*m, kDefaultHipForceNorm, 0.2, 0.0), 50.0, kRel * 50.0);
  // vpp_distance derives k1 = k2 from eq. 14 at the rest length: with [P2]'s
  // r_CoM 0.1 m and r_VPP 0.08 m, k0 = l r F_n / (l + r) = 0.18 F_n / 1.18,
  // which is 250 at the default F_n: the torque of the law above.
  ModelParams p2 = defaultTslipParams();
  p2.trunk.hip_to_com = 0.1;
  const LawContext p2_context{p2};
  EXPECT_TRUE(spec(*modulated, "vpp_distance").optional);
  ParamValues pv = pm;
  pv["k1"] = pv["k2"] = 1.0;  // replaced by the derived stiffness
  pv["vpp_distance"] = 0.08;
  const auto derived = makeLaw<HipTorqueLaw>(*modulated, pv, p2_context);
  EXPECT_NEAR(stance(*derived, kDefaultHipForceNorm, 0.2, 0.0), 50.0, kRel * 50.0);
  // The declared sensors are the ones read: without the leg force the
  // modulated law throws, without the hip rate both do.
  Signals s;
  EXPECT_THROW(m->stanceTorque(SignalView(s, kHipAngle | kHipRate)), std::logic_error);
  EXPECT_THROW(m->stanceTorque(SignalView(s, kLegForce | kHipAngle)), std::logic_error);
  EXPECT_THROW(c->stanceTorque(SignalView(s, kHipAngle)), std::logic_error);
  EXPECT_NO_THROW(c->stanceTorque(SignalView(s, kHipAngle | kHipRate)));
  // Out-of-range parameters are caught by the factory's law as well.
  pc["k1"] = -1.0;
  EXPECT_THROW(makeLaw<HipTorqueLaw>(*compliant, pc, context), std::invalid_argument);
}

}  // namespace
}  // namespace vppsim
