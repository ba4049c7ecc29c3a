// Classic SLIP running with a fixed angle of attack ([P2] section II.B.1;
// Seyfarth et al. 2002): the TSLIP hopper with hip_to_com = 0, no hip torque
// and no height control is the point-mass spring-mass runner, since the leg
// force then acts through the CoM and leaves the trunk rotation free
// (phidot = 0 keeps phi constant). Its apex-to-apex map is checked against an
// independent point-mass SLIP written here:
//   flight:  closed-form ballistic fall from the apex until the CoM is at
//            l0 sin(alpha), the foot l0 cos(alpha) ahead;
//   stance:  fixed-step RK4 of m x'' = k (l0 - l) (x - x_f) / l,
//            m y'' = k (l0 - l) y / l - m g, ending at l = l0 (for a massless
//            leg without hip torque the vertical GRF vanishes exactly there),
//            the crossing located by bisection on the length of the last step;
//   flight:  closed-form rise to the next apex.
// Also: the leg direction of the law, energy conservation over several hops,
// mirror symmetry for running backwards, and <gravity g> read from a scenario.
//
// Measured values are printed ("[Slip...]" lines) to re-justify tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/hopper.h"
#include "controllers/fixed_angle.h"
#include "scenario/scenario.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Seyfarth et al. 2002's runner: m 80 kg, k 20 kN/m, l0 1 m.
struct Slip {
  double m = 80, k = 20000, l0 = 1, g = 9.81, alpha = 68 * kDeg;
};

// Next apex of the reference SLIP; y NaN if the runner does not get there.
struct SlipApex {
  double y = kNaN, vx = kNaN, t = kNaN;  // t: time from the previous apex
};

// Point mass relative to the foot.
struct Body {
  double x, y, vx, vy;
};

Body derivative(const Slip& p, const Body& b) {
  const double l = std::hypot(b.x, b.y);
  const double f = p.k * (p.l0 - l) / (p.m * l);
  return {b.vx, b.vy, f * b.x, f * b.y - p.g};
}

Body rk4Step(const Slip& p, const Body& b, double h) {
  const auto add = [](const Body& a, const Body& d, double s) {
    return Body{a.x + s * d.x, a.y + s * d.y, a.vx + s * d.vx, a.vy + s * d.vy};
  };
  const Body k1 = derivative(p, b);
  const Body k2 = derivative(p, add(b, k1, h / 2));
  const Body k3 = derivative(p, add(b, k2, h / 2));
  const Body k4 = derivative(p, add(b, k3, h));
  return {b.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
          b.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
          b.vx + h / 6 * (k1.vx + 2 * k2.vx + 2 * k3.vx + k4.vx),
          b.vy + h / 6 * (k1.vy + 2 * k2.vy + 2 * k3.vy + k4.vy)};
}

// One apex-to-apex step from apex height y0 and forward speed vx0 > 0, with
// stance step h.
SlipApex slipApexMap(const Slip& p, double y0, double vx0, double h) {
  const double y_td = p.l0 * std::sin(p.alpha);
  if (!(y0 > y_td)) return {};
  const double t_fall = std::sqrt(2 * (y0 - y_td) / p.g);
  Body b{-p.l0 * std::cos(p.alpha), y_td, vx0, -p.g * t_fall};
  double t_stance = 0;
  const auto excess = [&](const Body& s) { return std::hypot(s.x, s.y) - p.l0; };
  for (int i = 0;; ++i) {
    if (i * h > 10.0 || b.y <= 0) return {};  // stuck or fallen
    const Body next = rk4Step(p, b, h);
    // The leg is compressed right after touchdown (l' < 0 there), so the
    // first step that ends at l >= l0 contains the takeoff.
    if (excess(next) >= 0) {
      double lo = 0, hi = h;
      for (int j = 0; j < 200 && hi - lo > 1e-16; ++j) {
        const double mid = 0.5 * (lo + hi);
        if (excess(rk4Step(p, b, mid)) < 0)
          lo = mid;
        else
          hi = mid;
      }
      b = rk4Step(p, b, hi);
      t_stance += hi;
      break;
    }
    b = next;
    t_stance += h;
  }
  // Leaving the ground while descending makes takeoff the apex, as the
  // hopper does.
  const double t_rise = b.vy > 0 ? b.vy / p.g : 0.0;
  return {b.y + 0.5 * p.g * t_rise * t_rise, b.vx, t_fall + t_stance + t_rise};
}

// 2000-4000 RK4 steps per stance (~0.2-0.4 s, omega = sqrt(k/m) = 15.8
// rad/s, omega h = 1.6e-3): the global error ~ (omega h)^4 ~ 1e-11 relative;
// step halving measures ~5e-14 (SlipReference below).
constexpr double kStep = 1e-4;

ModelParams slipModel(const Slip& p) {
  ModelParams m = defaultTslipParams();
  m.trunk.mass = p.m;
  m.trunk.inertia = 10.5;  // any: no moment acts on the trunk
  m.trunk.hip_to_com = 0;
  m.leg.rest_length = p.l0;
  m.leg.stiffness = p.k;
  m.leg.damping_ratio = 0;
  m.gravity = p.g;
  return m;
}

ControlSelection slipControl(double alpha) {
  ControlSelection c;
  c[Slot::LegPlacement] = {"fixed_angle", {{"angle_of_attack", alpha}}};
  c[Slot::HipTorque] = {"none", {}};
  c[Slot::Height] = {"none", {}};
  return c;
}

RunSettings slipSettings(int hops, double trajectory_interval = 0) {
  RunSettings rs;
  rs.hops = hops;
  rs.max_time = 100;
  rs.accuracy = 1e-10;
  rs.trajectory_interval = trajectory_interval;
  return rs;
}

ApexState apexAt(double y, double vx) { return {y, kPi / 2, vx, 0.0}; }

std::string describe(const RunResult& r) { return std::string(outcomeName(r.outcome)) + ": " + r.reason; }

// --- The law -----------------------------------------------------------------

TEST(SlipFixedAngle, FootAheadInTheDirectionOfTravel) {
  const double a = 68 * kDeg;
  // Hand values: cos 68deg = 0.374606593..., sin 68deg = 0.927183854...
  const Direction2 fwd = fixedAngleDirection(a, 5.0);
  EXPECT_NEAR(fwd.x, 0.3746065934159120, 1e-15);
  EXPECT_NEAR(fwd.y, -0.9271838545667874, 1e-15);
  const Direction2 back = fixedAngleDirection(a, -5.0);
  EXPECT_NEAR(back.x, -0.3746065934159120, 1e-15);
  EXPECT_NEAR(back.y, -0.9271838545667874, 1e-15);
  const Direction2 still = fixedAngleDirection(a, 0.0);
  EXPECT_EQ(still.x, fwd.x);  // vx = 0 counts as forward
  EXPECT_EQ(still.y, fwd.y);
  const Direction2 vertical = fixedAngleDirection(90 * kDeg, 3.0);
  EXPECT_NEAR(vertical.x, 0.0, 1e-16);
  EXPECT_EQ(vertical.y, -1.0);
  // A flat angle of attack puts the foot almost level with the hip.
  const Direction2 flat = fixedAngleDirection(10 * kDeg, 1.0);
  EXPECT_NEAR(std::hypot(flat.x, flat.y), 1.0, 1e-15);
  EXPECT_NEAR(std::atan2(-flat.y, flat.x), 10 * kDeg, 1e-15);
  // Obtuse: the foot behind the hip, still below it.
  const Direction2 obtuse = fixedAngleDirection(120 * kDeg, 1.0);
  EXPECT_NEAR(obtuse.x, -0.5, 1e-15);
  EXPECT_LT(obtuse.y, 0.0);
}

TEST(SlipFixedAngle, RejectsAnglesOutsideTheOpenRange) {
  for (const double bad : {0.0, kPi, -0.1, 4.0, kNaN}) {
    EXPECT_THROW(fixedAngleDirection(bad, 1.0), std::invalid_argument) << bad;
    EXPECT_THROW(FixedAngle{bad}, std::invalid_argument) << bad;
  }
}

TEST(SlipFixedAngle, RegisteredWithDegreeDefaultAndOpenRange) {
  const LawEntry* e = findLaw(Slot::LegPlacement, "fixed_angle");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sensors, kComVelocity);
  ASSERT_EQ(e->params.size(), 1u);
  const ParamSpec& spec = e->params[0];
  EXPECT_EQ(spec.name, "angle_of_attack");
  EXPECT_EQ(spec.unit, Unit::Radian);
  EXPECT_NEAR(spec.default_value, 68 * kDeg, 1e-15);
  EXPECT_FALSE(spec.inRange(0.0));
  EXPECT_FALSE(spec.inRange(kPi));
  EXPECT_TRUE(spec.inRange(1e-3));
  EXPECT_TRUE(spec.inRange(kPi - 1e-3));
  EXPECT_EQ(spec.rangeText(), "(0deg, 180deg)");
}

// --- The reference SLIP itself ------------------------------------------------

TEST(SlipReference, StepHalvingBoundsTheRk4Error) {
  // Halving h shrinks the RK4 error 16x, so |map(h) - map(h/2)| bounds the
  // error of map(h) to within 16/15. Required: below 1e-10, far under the
  // 1e-7 of the comparison with the hopper.
  const Slip p;
  const SlipApex a = slipApexMap(p, 1.0, 5.0, kStep);
  const SlipApex b = slipApexMap(p, 1.0, 5.0, kStep / 2);
  ASSERT_TRUE(std::isfinite(a.y));
  const double dy = std::fabs(a.y - b.y), dvx = std::fabs(a.vx - b.vx), dt = std::fabs(a.t - b.t);
  std::printf("[SlipReference] h %.0e vs h/2: |dy| %.2e m, |dvx| %.2e m/s, |dt| %.2e s\n", kStep, dy, dvx,
              dt);
  EXPECT_LT(dy, 1e-10);
  EXPECT_LT(dvx, 1e-10);
  EXPECT_LT(dt, 1e-10);
  // The reference conserves energy itself: (1/2) m vx^2 + m g y at apex.
  const double e0 = 0.5 * p.m * 25.0 + p.m * p.g * 1.0;
  const double e1 = 0.5 * p.m * a.vx * a.vx + p.m * p.g * a.y;
  EXPECT_LT(std::fabs(e1 - e0) / e0, 1e-10);
}

// --- Hopper against the reference ----------------------------------------------

struct RunningState {
  double alpha, y, vx;
};

// Seyfarth et al. 2002's self-stable region for k = 20 kN/m, 80 kg, 1 m
// lies around alpha 67-72deg at 4-6 m/s.
const RunningState kStates[] = {{68 * kDeg, 1.0, 5.0},
                                {69 * kDeg, 0.98, 5.0},
                                {70 * kDeg, 1.02, 4.0},
                                {67 * kDeg, 0.97, 6.0},
                                {72 * kDeg, 1.05, 3.0}};

// The hopper integrates with relative accuracy 1e-10 per step over ~10^2
// steps per hop (measured: <= 4e-10); the reference is good to 1e-13 (step
// halving). 1e-7 m, m/s and s leave room for the event location; a wrong leg
// angle, foot position or takeoff condition shifts the apex by >1e-3.
constexpr double kMapTolerance = 1e-7;

TEST(SlipHopper, ApexMapMatchesPointMassSlip) {
  for (const RunningState& st : kStates) {
    Slip p;
    p.alpha = st.alpha;
    Hopper h(slipModel(p), slipControl(p.alpha));
    const RunResult r = h.run(apexAt(st.y, st.vx), slipSettings(1));
    ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
    ASSERT_EQ(r.apexes.size(), 2u);
    const SlipApex ref = slipApexMap(p, st.y, st.vx, kStep);
    ASSERT_TRUE(std::isfinite(ref.y));
    const ApexState& got = r.apexes[1].state;
    const double dy = std::fabs(got.y - ref.y), dvx = std::fabs(got.vx - ref.vx);
    const double dt = std::fabs(r.apexes[1].t - r.apexes[0].t - ref.t);
    std::printf(
        "[SlipHopper] alpha %.0fdeg y %.2f vx %.1f -> y %.9f vx %.9f: |dy| %.2e m, "
        "|dvx| %.2e m/s, |dt| %.2e s\n",
        st.alpha / kDeg, st.y, st.vx, ref.y, ref.vx, dy, dvx, dt);
    EXPECT_LT(dy, kMapTolerance);
    EXPECT_LT(dvx, kMapTolerance);
    EXPECT_LT(dt, kMapTolerance);
    // The map does something: the step changes the apex by more than the
    // tolerance (speed is traded against height).
    EXPECT_GT(std::fabs(ref.y - st.y), 1e3 * kMapTolerance);
    // No moment on the trunk: it keeps phi = 90deg and phidot = 0.
    EXPECT_NEAR(got.phi, kPi / 2, 1e-9);
    EXPECT_NEAR(got.phidot, 0.0, 1e-9);
  }
}

TEST(SlipHopper, EveryApexOfARunFollowsTheMap) {
  // Over several hops, each apex is the reference map of the one before it
  // (so the comparison does not accumulate differences).
  const Slip p;
  Hopper h(slipModel(p), slipControl(p.alpha));
  const int hops = 8;
  const RunResult r = h.run(apexAt(1.0, 5.0), slipSettings(hops));
  ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
  ASSERT_EQ(r.apexes.size(), std::size_t(hops + 1));
  double worst = 0;
  for (int i = 0; i < hops; ++i) {
    const ApexState& a = r.apexes[i].state;
    const SlipApex ref = slipApexMap(p, a.y, a.vx, kStep);
    ASSERT_TRUE(std::isfinite(ref.y)) << "hop " << i + 1;
    const ApexState& b = r.apexes[i + 1].state;
    worst = std::max({worst, std::fabs(b.y - ref.y), std::fabs(b.vx - ref.vx)});
  }
  std::printf("[SlipHopper] %d hops: worst apex difference to the map %.2e\n", hops, worst);
  EXPECT_LT(worst, kMapTolerance);
}

TEST(SlipHopper, EnergyIsConservedOverSeveralHops) {
  // No damping, no torque, no impact (massless leg): E = (1/2) m v^2 + m g y
  // + (1/2) k (l0 - l)^2 in stance, computed here from the recorded samples.
  const Slip p;
  Hopper h(slipModel(p), slipControl(p.alpha));
  const int hops = 10;
  const RunResult r = h.run(apexAt(1.0, 5.0), slipSettings(hops, 0.001));
  ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
  const double e0 = 0.5 * p.m * 25.0 + p.m * p.g * 1.0;
  double worst = 0, worst_apex = 0, max_spring = 0;
  for (const TrajectorySample& s : r.trajectory) {
    double e = 0.5 * p.m * (s.vx * s.vx + s.vy * s.vy) + p.m * p.g * s.y;
    if (inStance(s.phase)) {
      const double c = p.l0 - s.leg_length;
      e += 0.5 * p.k * c * c;
      max_spring = std::max(max_spring, 0.5 * p.k * c * c);
    }
    worst = std::max(worst, std::fabs(e - e0));
  }
  for (const ApexRecord& a : r.apexes)
    worst_apex =
        std::max(worst_apex, std::fabs(0.5 * p.m * a.state.vx * a.state.vx + p.m * p.g * a.state.y - e0));
  std::printf(
      "[SlipHopper] %d hops, E0 %.3f J: max |E - E0| %.2e J along the trajectory, "
      "%.2e J at apexes; max spring energy %.1f J\n",
      hops, e0, worst, worst_apex, max_spring);
  // Non-trivial: energy moves through the spring.
  EXPECT_GT(max_spring, 100.0);
  EXPECT_GT(r.trajectory.size(), 1000u);
  // E0 ~ 1.8e3 J; relative integration accuracy 1e-10 over ten hops gives
  // ~1e-6 J. 1e-5 J; a lost touchdown or takeoff energy would be >1 J.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(worst_apex, 1e-5);
}

TEST(SlipHopper, RunningBackwardsIsTheMirrorImage) {
  // The foot goes ahead in the direction of travel, so vx -> -vx mirrors
  // the hop: the same apex height and the negated speed.
  const Slip p;
  Hopper h(slipModel(p), slipControl(p.alpha));
  const RunResult fwd = h.run(apexAt(1.0, 5.0), slipSettings(3));
  const RunResult back = h.run(apexAt(1.0, -5.0), slipSettings(3));
  ASSERT_EQ(fwd.outcome, Outcome::Completed) << describe(fwd);
  ASSERT_EQ(back.outcome, Outcome::Completed) << describe(back);
  ASSERT_EQ(back.apexes.size(), fwd.apexes.size());
  double worst = 0;
  for (std::size_t i = 1; i < fwd.apexes.size(); ++i) {
    worst = std::max({worst, std::fabs(back.apexes[i].state.y - fwd.apexes[i].state.y),
                      std::fabs(back.apexes[i].state.vx + fwd.apexes[i].state.vx)});
    EXPECT_LT(back.apexes[i].state.vx, 0.0);
  }
  std::printf("[SlipHopper] mirrored run: worst difference %.2e\n", worst);
  // Both runs have the same integration error up to rounding of x.
  EXPECT_LT(worst, kMapTolerance);
}

// --- Gravity from a scenario ----------------------------------------------------

std::string slipScenario(double g) {
  return "<scenario name=\"slip\">\n"
         "  <model type=\"tslip\">\n"
         "    <trunk mass=\"80\" inertia=\"10.5\" hip_to_com=\"0\"/>\n"
         "    <leg rest_length=\"1\" stiffness=\"20000\"/>\n"
         "    <gravity g=\"" +
         std::to_string(g) +
         "\"/>\n"
         "  </model>\n"
         "  <control>\n"
         "    <leg_placement><fixed_angle angle_of_attack=\"68deg\"/></leg_placement>\n"
         "    <hip_torque><none/></hip_torque>\n"
         "    <height><none/></height>\n"
         "  </control>\n"
         "  <initial><apex height=\"1\" vx=\"5\" trunk_angle=\"90deg\"/></initial>\n"
         "</scenario>\n";
}

TEST(SlipHopper, ScenarioGravityChangesTheMapAsTheReference) {
  // std::to_string prints 6 decimals: 9.81 and 6.5 are exact in that form.
  const SlipApex earth = slipApexMap(Slip{}, 1.0, 5.0, kStep);
  for (const double g : {9.81, 6.5}) {
    const Scenario s = readScenarioText(slipScenario(g), "slip.xml");
    ASSERT_EQ(s.model.gravity, g);
    ASSERT_EQ(s.model.trunk.hip_to_com, 0.0);
    Hopper h(s.model, s.control);
    const RunResult r = h.run(s.initial, slipSettings(1));
    ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
    Slip p;
    p.g = g;
    const SlipApex ref = slipApexMap(p, 1.0, 5.0, kStep);
    ASSERT_TRUE(std::isfinite(ref.y));
    const ApexState& got = r.apexes[1].state;
    const double dy = std::fabs(got.y - ref.y), dvx = std::fabs(got.vx - ref.vx);
    std::printf(
        "[SlipHopper] scenario g %.2f: y %.9f vx %.9f, |dy| %.2e m, |dvx| %.2e m/s; "
        "shift from g 9.81: %.3e m, %.3e m/s\n",
        g, ref.y, ref.vx, dy, dvx, ref.y - earth.y, ref.vx - earth.vx);
    EXPECT_LT(dy, kMapTolerance);
    EXPECT_LT(dvx, kMapTolerance);
    // The lower gravity changes the apex by far more than the tolerance.
    if (g != 9.81) {
      EXPECT_GT(std::fabs(ref.y - earth.y) + std::fabs(ref.vx - earth.vx), 1e-3);
    }
  }
}

}  // namespace
}  // namespace vppsim
