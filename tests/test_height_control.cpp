// Dead-beat hopping-height control ([P1] section 2.4.2, eqs. 15-17,
// Appendix C): the corrected closed form against energy conservation
// (undamped), against an independent RK4 shooting solution of eq. (15)
// (damped), the inconsistency of eq. (16) as printed, unreachable targets,
// and the RestLengthAtMlc law. Human-like numbers: m = 80 kg, k~ = 20 with
// l_0 = 1 m, y_c = 0.93 m, y_d = 1.05 m.
#include "controllers/height_control.h"
#include "bodies/units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace vppsim {
namespace {
constexpr double kG = 9.81;
constexpr double kMass = 80.0;
constexpr double kStiffness = 20.0 * kMass * kG / 1.0;
constexpr double kCompressed = 0.93;
constexpr double kTarget = 1.05;

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", x);
  return text;
}

double dampingForRatio(double ratio) { return 2.0 * ratio * std::sqrt(kMass * kStiffness); }

DeadBeatProblem makeProblem(double damping_ratio, double compressed, double target) {
  DeadBeatProblem p;
  p.mass = kMass;
  p.stiffness = kStiffness;
  p.damping = dampingForRatio(damping_ratio);
  p.gravity = kG;
  p.compressed_length = compressed;
  p.target_height = target;
  return p;
}

// --- Independent shooting solution of eq. (15) from MLC ----------------------

struct Point {
  double y, v;
};

struct Shot {
  bool lifted_off = false;
  double time = 0, y = 0, speed = 0;
  double apex = -std::numeric_limits<double>::infinity();
};

Point derivative(const DeadBeatProblem& p, double rest_length, Point x) {
  return {x.v, -p.gravity + (p.stiffness * (rest_length - x.y) - p.damping * x.v) / p.mass};
}

Point rk4Step(const DeadBeatProblem& p, double rest_length, Point x, double h) {
  const Point k1 = derivative(p, rest_length, x);
  const Point k2 = derivative(p, rest_length, {x.y + 0.5 * h * k1.y, x.v + 0.5 * h * k1.v});
  const Point k3 = derivative(p, rest_length, {x.y + 0.5 * h * k2.y, x.v + 0.5 * h * k2.v});
  const Point k4 = derivative(p, rest_length, {x.y + h * k3.y, x.v + h * k3.v});
  return {x.y + h / 6.0 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
          x.v + h / 6.0 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

double legForce(const DeadBeatProblem& p, double rest_length, Point x) {
  return p.stiffness * (rest_length - x.y) - p.damping * x.v;
}

// Integrates from (y_c, 0) until the leg force first reaches zero; the zero
// is located by bisecting the last RK4 step's length. Then the ballistic apex.
Shot shoot(const DeadBeatProblem& p, double rest_length) {
  constexpr double kStep = 1e-4;    // omega h ~ 1.4e-3: RK4 error far below 1e-9 m
  constexpr double kHorizon = 2.0;  // several stance periods: no lift-off by then means none
  Shot shot;
  Point x{p.compressed_length, 0.0};
  if (legForce(p, rest_length, x) <= 0) {
    shot.lifted_off = true;
    shot.y = x.y;
    shot.apex = x.y;
    return shot;
  }
  for (double t = 0; t < kHorizon; t += kStep) {
    const Point next = rk4Step(p, rest_length, x, kStep);
    if (legForce(p, rest_length, next) > 0) {
      x = next;
      continue;
    }
    double lo = 0, hi = kStep;
    while (hi - lo > 1e-16) {
      const double mid = 0.5 * (lo + hi);
      if (legForce(p, rest_length, rk4Step(p, rest_length, x, mid)) > 0)
        lo = mid;
      else
        hi = mid;
    }
    const Point to = rk4Step(p, rest_length, x, hi);
    shot.lifted_off = true;
    shot.time = t + hi;
    shot.y = to.y;
    shot.speed = to.v;
    shot.apex = to.y + to.v * to.v / (2.0 * p.gravity);
    return shot;
  }
  return shot;
}

// The rest length whose shot apex is the target, by bisection on l_d; apex
// height increases with l_d, and no lift-off counts as too low.
double shootRestLength(const DeadBeatProblem& p) {
  double lo = p.compressed_length, hi = p.compressed_length + 1.0;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    if (shoot(p, mid).apex < p.target_height)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// --- Tests --------------------------------------------------------------------

TEST(DeadBeatHeight, UndampedSatisfiesEnergyBalance) {
  const DeadBeatProblem p = makeProblem(0.0, kCompressed, kTarget);
  const auto sol = solveDeadBeatRestLength(p);
  ASSERT_TRUE(sol.has_value());
  const double l = sol->rest_length, v = sol->takeoff_speed;
  EXPECT_GT(l, kCompressed);
  // Both balances divided by m g, i.e. in metres.
  // Stance MLC -> take-off at l_d: (1/2) k (l_d - y_c)^2 = (1/2) m v^2 + m g (l_d - y_c).
  EXPECT_NEAR(0.5 * kStiffness * (l - kCompressed) * (l - kCompressed) / (kMass * kG),
              0.5 * v * v / kG + (l - kCompressed), 1e-9);
  // Flight take-off -> apex: (1/2) v^2 = g (y_d - l_d).
  EXPECT_NEAR(0.5 * v * v / kG, kTarget - l, 1e-9);
  // Undamped take-off happens at y = l_d after theta = pi - atan(v/(a omega)).
  const double omega = std::sqrt(kStiffness / kMass);
  const double a = kMass * kG / kStiffness;
  EXPECT_NEAR(sol->takeoff_time, (kPi - std::atan(v / (a * omega))) / omega, 1e-9);
}

TEST(DeadBeatHeight, MatchesShootingForDampingRatios) {
  struct Case {
    double damping_ratio, compressed, target;
  };
  // y_d = 1.05 from y_c = 0.93 is out of reach for damping ratios >= 0.2 (see
  // UnreachableTargetsReturnNothing), so those use a higher target. 0.4 at
  // 1.15 m and 0.8 take off with a = (m g - d v_to)/k < 0.
  const Case cases[] = {
      {0.0, 0.93, 1.05}, {0.05, 0.93, 1.05}, {0.1, 0.93, 1.05}, {0.0, 0.93, 1.15}, {0.05, 0.90, 1.10},
      {0.2, 0.93, 1.10}, {0.2, 0.93, 1.15},  {0.4, 0.93, 1.15}, {0.4, 0.85, 1.05}, {0.8, 0.80, 1.20},
  };
  double max_dl = 0, max_dt = 0, max_dv = 0;
  bool saw_negative_a = false;
  for (const Case& c : cases) {
    SCOPED_TRACE("damping ratio " + std::to_string(c.damping_ratio) + ", y_c " +
                 std::to_string(c.compressed) + ", y_d " + std::to_string(c.target));
    const DeadBeatProblem p = makeProblem(c.damping_ratio, c.compressed, c.target);
    const auto sol = solveDeadBeatRestLength(p);
    ASSERT_TRUE(sol.has_value());
    const double shot_l = shootRestLength(p);
    const Shot shot = shoot(p, shot_l);
    ASSERT_TRUE(shot.lifted_off);
    ASSERT_NEAR(shot.apex, c.target, 1e-9);  // the shooting reached the target
    // The closed form's rest length, shot, also reaches the target.
    EXPECT_NEAR(shoot(p, sol->rest_length).apex, c.target, 1e-9);
    EXPECT_NEAR(sol->rest_length, shot_l, 1e-7);
    EXPECT_NEAR(sol->takeoff_time, shot.time, 1e-7);
    EXPECT_NEAR(sol->takeoff_speed, shot.speed, 1e-7);
    max_dl = std::max(max_dl, std::abs(sol->rest_length - shot_l));
    max_dt = std::max(max_dt, std::abs(sol->takeoff_time - shot.time));
    max_dv = std::max(max_dv, std::abs(sol->takeoff_speed - shot.speed));
    saw_negative_a |= p.mass * p.gravity - p.damping * sol->takeoff_speed < 0;
  }
  EXPECT_TRUE(saw_negative_a);  // the a <= 0 regime is covered
  RecordProperty("max_rest_length_diff_m", scientific(max_dl));
  RecordProperty("max_takeoff_time_diff_s", scientific(max_dt));
  RecordProperty("max_takeoff_speed_diff_mps", scientific(max_dv));
}

// For a > 0 the header's P form, l_d = y_c + m g/k + a sqrt((1+P^2)/(1+beta^2))
// exp(beta theta) with theta = pi + atan(beta) - atan(P), is the same closed form.
TEST(DeadBeatHeight, MatchesHeaderFormForPositiveA) {
  for (double ratio : {0.0, 0.05, 0.1}) {
    const DeadBeatProblem p = makeProblem(ratio, kCompressed, kTarget);
    const auto sol = solveDeadBeatRestLength(p);
    ASSERT_TRUE(sol.has_value());
    const double omega = std::sqrt(4 * p.stiffness * p.mass - p.damping * p.damping) / (2 * p.mass);
    const double beta = p.damping / (2 * p.mass * omega);
    const double v = sol->takeoff_speed;
    const double a = (p.mass * p.gravity - p.damping * v) / p.stiffness;
    ASSERT_GT(a, 0);
    const double P = beta + v / (a * omega);
    const double theta = kPi + std::atan(beta) - std::atan(P);
    const double l = p.compressed_length + p.mass * p.gravity / p.stiffness +
                     a * std::sqrt((1 + P * P) / (1 + beta * beta)) * std::exp(beta * theta);
    EXPECT_NEAR(l, sol->rest_length, 1e-12);
    EXPECT_NEAR(theta / omega, sol->takeoff_time, 1e-12);
  }
}

// Eq. (16)/(C.9) as printed, l_d = y_c + m g/k - a sqrt((1+P^2)/(1+beta^2))
// exp(beta (gamma - atan P)), gamma = asin(beta/sqrt(1+beta^2)) = atan(beta),
// with t_to = (gamma - atan P)/omega. Its root is a rest length below y_c: the
// spring would be in tension at MLC, so the stance would already be over (the
// shot lifts off at once, at rest), and its take-off time is negative.
TEST(DeadBeatHeight, PrintedEquation16IsInconsistent) {
  for (double ratio : {0.0, 0.05, 0.1}) {
    SCOPED_TRACE("damping ratio " + std::to_string(ratio));
    const DeadBeatProblem p = makeProblem(ratio, kCompressed, kTarget);
    const double omega = std::sqrt(4 * p.stiffness * p.mass - p.damping * p.damping) / (2 * p.mass);
    const double beta = p.damping / (2 * p.mass * omega);
    const double gamma = std::asin(beta / std::sqrt(1 + beta * beta));
    const double s = p.damping * p.gravity / p.stiffness;
    struct Printed {
      double rest_length, takeoff_time, a;
    };
    const auto printed = [&](double l) {
      const double v = s + std::sqrt(s * s + 2 * p.gravity * (p.target_height - l));
      const double a = (p.mass * p.gravity - p.damping * v) / p.stiffness;
      const double P = beta + v / (a * omega);
      return Printed{
          p.compressed_length + p.mass * p.gravity / p.stiffness -
              a * std::sqrt((1 + P * P) / (1 + beta * beta)) * std::exp(beta * (gamma - std::atan(P))),
          (gamma - std::atan(P)) / omega, a};
    };
    double lo = kCompressed - 0.2, hi = kTarget;
    ASSERT_LT(lo - printed(lo).rest_length, 0);
    ASSERT_GT(hi - printed(hi).rest_length, 0);
    while (hi - lo > 1e-12) {
      const double mid = 0.5 * (lo + hi);
      (mid - printed(mid).rest_length < 0 ? lo : hi) = mid;
    }
    const Printed root = printed(lo);
    ASSERT_GT(root.a, 0);  // the printed form's own assumption holds
    EXPECT_LT(lo, kCompressed - 0.01);
    EXPECT_LT(root.takeoff_time, 0);
    const Shot shot = shoot(p, lo);
    EXPECT_EQ(shot.time, 0);
    EXPECT_NEAR(shot.apex, kCompressed, 1e-12);

    const auto sol = solveDeadBeatRestLength(p);
    ASSERT_TRUE(sol.has_value());
    EXPECT_GT(sol->rest_length, kCompressed);
    EXPECT_GT(sol->takeoff_time, 0);
  }
}

TEST(DeadBeatHeight, UnreachableTargetsReturnNothing) {
  // Damping ratio >= 1: no oscillation, the leg force never returns to zero.
  EXPECT_FALSE(solveDeadBeatRestLength(makeProblem(1.0, kCompressed, kTarget)).has_value());
  EXPECT_FALSE(solveDeadBeatRestLength(makeProblem(1.5, kCompressed, kTarget)).has_value());

  // Undamped, the lowest apex from y_c is y_c + 2 m g/k (take-off at rest).
  const double lowest = kCompressed + 2 * kMass * kG / kStiffness;
  EXPECT_FALSE(solveDeadBeatRestLength(makeProblem(0.0, kCompressed, 1.0)).has_value());
  EXPECT_FALSE(solveDeadBeatRestLength(makeProblem(0.0, kCompressed, lowest - 1e-6)).has_value());
  const auto just_above = solveDeadBeatRestLength(makeProblem(0.0, kCompressed, lowest + 1e-6));
  ASSERT_TRUE(just_above.has_value());
  EXPECT_NEAR(just_above->rest_length, lowest, 1e-5);

  // Damping ratio 0.2 from y_c = 0.93: shooting confirms that even the
  // smallest rest length that lifts off overshoots 1.05 m.
  const DeadBeatProblem damped = makeProblem(0.2, kCompressed, kTarget);
  EXPECT_FALSE(solveDeadBeatRestLength(damped).has_value());
  const Shot lowest_shot = shoot(damped, shootRestLength(damped));
  ASSERT_TRUE(lowest_shot.lifted_off);
  EXPECT_GT(lowest_shot.apex, kTarget + 0.01);
}

TEST(DeadBeatHeight, RejectsNonPhysicalInput) {
  DeadBeatProblem p = makeProblem(0.1, kCompressed, kTarget);
  p.mass = 0;
  EXPECT_THROW(solveDeadBeatRestLength(p), std::invalid_argument);
  p = makeProblem(0.1, kCompressed, kTarget);
  p.damping = -1;
  EXPECT_THROW(solveDeadBeatRestLength(p), std::invalid_argument);
  p = makeProblem(0.1, kCompressed, kTarget);
  p.target_height = std::nan("");
  EXPECT_THROW(solveDeadBeatRestLength(p), std::invalid_argument);
}

TEST(RestLengthAtMlc, SolvesForHipApexFromLegLength) {
  ModelParams model = defaultTslipParams();
  model.leg.damping_ratio = 0.1;
  const double apex = 1.125;
  const RestLengthAtMlc law(apex, model);
  EXPECT_EQ(law.sensors(), SensorSet{kLegLength});

  Signals signals;
  signals.leg_length = kCompressed;
  signals.rest_length = model.leg.rest_length;
  const SignalView view(signals, law.sensors());
  const std::optional<double> rest = law.restLengthAtMaxCompression(view);
  ASSERT_TRUE(rest.has_value());

  DeadBeatProblem p;
  p.mass = model.totalMass();
  p.stiffness = model.leg.stiffness;
  p.damping = model.legDamping();
  p.gravity = model.gravity;
  p.compressed_length = kCompressed;
  p.target_height = apex - model.trunk.hip_to_com;
  const auto sol = solveDeadBeatRestLength(p);
  ASSERT_TRUE(sol.has_value());
  EXPECT_DOUBLE_EQ(*rest, sol->rest_length);
  // The hip apex of the shot stance is the CoM apex less r_CoM.
  EXPECT_NEAR(shoot(p, *rest).apex + model.trunk.hip_to_com, apex, 1e-9);

  // Target below reach: the rest length is left alone.
  const RestLengthAtMlc low(kCompressed + model.trunk.hip_to_com, model);
  EXPECT_FALSE(low.restLengthAtMaxCompression(view).has_value());
}

TEST(RestLengthAtMlc, NoHeightControlKeepsRestLength) {
  Signals signals;
  const NoHeightControl law;
  EXPECT_FALSE(law.restLengthAtMaxCompression(SignalView(signals, law.sensors())).has_value());
}

}  // namespace
}  // namespace vppsim
