// Tests of the [P1] section 2.5 robustness evaluation (analysis/robustness.h)
// on synthetic return maps whose limits are known in closed form: a linear
// contraction (entry hop solved from |p| lambda^k < w), a map that falls
// beyond a threshold, a map that converges everywhere, maps that enter the
// region and leave it, and decoupled 4-D and 6-D apex maps for the three
// tolerable amounts, including the Delta phi_0 / 10 and 5 deg/s rules.
//
// Tolerances: a bisection brackets the true limit L by a converged p_s and a
// non-converged p_f with p_f - p_s <= tolerance, so L - tolerance <= limit
// < L exactly, as long as the map's own threshold is computed to well below
// the tolerance (here: at most a few hundred roundings of 1e-16 relative).
// Probe counts and perturbation sequences are exact (dyadic arithmetic from
// the scan grid, derived by hand in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/robustness.h"
#include "map_support.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

using test_support::linearMap;

ProbeSpec scalarSpec(double w, int horizon, int hold_hops) {
  ProbeSpec spec;
  spec.fixed_point = Eigen::VectorXd::Zero(1);
  spec.half_widths = Eigen::VectorXd::Constant(1, w);
  spec.horizon = horizon;
  spec.hold_hops = hold_hops;
  return spec;
}

// Number of bisection steps that shrink an interval of width `width` to
// <= tol: the smallest m with width / 2^m <= tol.
int bisections(double width, double tol) { return static_cast<int>(std::ceil(std::log2(width / tol))); }

// --- runProbe on x_{k+1} = 0.9 x_k, w = 1, horizon 20 ------------------------
// x_k = p 0.9^k decreases, so the state enters |x| < 1 at the first k with
// p 0.9^k < 1 and never leaves: it converges iff p 0.9^20 < 1, i.e.
// p < L = 0.9^-20 = 8.2252633399699...

const double kLambda = 0.9;
const double kL20 = std::pow(kLambda, -20);

TEST(RobustnessProbe, LinearContractionEntersAtClosedFormHop) {
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kLambda));
  ProbeSpec spec = scalarSpec(1.0, 20, 20);

  // p = 3: entry at ceil(ln(1/3) / ln 0.9) = ceil(10.43) = 11; settling
  // (|x| < 0.01) would need ceil(ln(1/300) / ln 0.9) = 55 > 20 + 20 hops, so
  // the probe runs to the end of the hold window.
  spec.perturbation = 3;
  ProbeResult r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(probeOutcomeName(r), "converged");
  EXPECT_EQ(r.entered_at, static_cast<int>(std::ceil(std::log(1.0 / 3) / std::log(kLambda))));
  EXPECT_EQ(r.entered_at, 11);
  EXPECT_EQ(r.hops, 40);
  EXPECT_TRUE(r.reason.empty());

  // Just below L: enters exactly at the horizon.
  spec.perturbation = kL20 * (1 - 1e-6);
  r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(r.entered_at, 20);
  EXPECT_EQ(r.hops, 40);

  // Same with a long hold window: it stops as settled at hop 20 + j, j the
  // smallest with (1 - 1e-6) 0.9^j < 0.01: ceil(43.71) = 44.
  spec.hold_hops = 100;
  r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(r.hops, 20 + static_cast<int>(std::ceil(std::log(0.01 / (1 - 1e-6)) / std::log(kLambda))));
  EXPECT_EQ(r.hops, 64);

  // Just above L: still outside at hop 20, decided there.
  spec.perturbation = kL20 * (1 + 1e-6);
  r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::TooSlow);
  EXPECT_EQ(probeOutcomeName(r), "too_slow");
  EXPECT_EQ(r.hops, 20);
  EXPECT_EQ(r.entered_at, -1);
  EXPECT_NE(r.reason.find("S[0]"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("outside at hop 20"), std::string::npos) << r.reason;

  // Inside already at hop 0.
  spec.perturbation = 0.5;
  r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(r.entered_at, 0);
}

TEST(RobustnessProbe, LeavingTheRegionIsNotConverged) {
  // State [x, clock]; the clock counts hops and is unconstrained. x
  // oscillates with factor -0.8 while clock < 10, then with -1.5.
  // From x_0 = 1.5: |x_1| = 1.2, |x_2| = 0.96 (inside), |x_10| = 1.5 0.8^10
  // = 0.1611 (never within 0.01, so never settled), |x_14| = 0.1611 1.5^4 =
  // 0.815, |x_15| = 1.223: left at hop 15, outside at the horizon.
  const ReturnMap map = [](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = Eigen::Vector2d((s[1] < 10 ? -0.8 : -1.5) * s[0], s[1] + 1);
    return step;
  };
  ProbeSpec spec;
  spec.fixed_point = Eigen::Vector2d::Zero();
  spec.half_widths = Eigen::Vector2d(1.0, kInf);
  spec.perturbation = 1.5;
  const ProbeResult r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::TooSlow);
  EXPECT_EQ(r.hops, 100);
  EXPECT_EQ(r.entered_at, -1);
  EXPECT_NE(r.reason.find("inside from hop 2, left the region at hop 15"), std::string::npos) << r.reason;
}

TEST(RobustnessProbe, LeavingInsideTheHoldWindowIsNotConverged) {
  // x oscillates with -0.99 while clock < 100, then -1.5. From 1.5: entry at
  // ceil(ln(1/1.5) / ln 0.99) = ceil(40.34) = 41; |x_100| = 1.5 0.99^100 =
  // 0.5490, |x_101| = 0.8236, |x_102| = 1.2354: inside at the horizon, out at
  // hop 102, inside the 20-hop hold window.
  const ReturnMap map = [](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = Eigen::Vector2d((s[1] < 100 ? -0.99 : -1.5) * s[0], s[1] + 1);
    return step;
  };
  ProbeSpec spec;
  spec.fixed_point = Eigen::Vector2d::Zero();
  spec.half_widths = Eigen::Vector2d(1.0, kInf);
  spec.perturbation = 1.5;
  ProbeResult r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::TooSlow);
  EXPECT_EQ(r.hops, 102);
  EXPECT_NE(r.reason.find("inside from hop 41, left the region at hop 102"), std::string::npos) << r.reason;

  // The finite check's blind spot, as documented: a 1-hop hold window ends
  // at hop 101, before the exit.
  spec.hold_hops = 1;
  r = runProbe(map, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(r.entered_at, 41);
  EXPECT_EQ(r.hops, 101);
}

// --- rule (b): settled by the linearised map -----------------------------------

// S_{k+1} = A S_k for a 2 x 2 matrix A (fixed point 0).
ReturnMap matrixMap(const Eigen::Matrix2d& a) {
  return [a](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = a * s;
    return step;
  };
}

TEST(RobustnessProbe, LinearisedMapSettlesAContractionAtTheClosedFormHop) {
  // x_{k+1} = 0.9 x_k, w = 1, horizon 20, hold 100, margin 0.5, J = 0.9
  // exact. From p = 3 the continuation of x_k only shrinks, so rule (b)
  // holds at the first k with 3 0.9^k < 0.5: ceil(ln(1/6) / ln 0.9) =
  // ceil(17.006) = 18 hops, where rule (a) alone needs 55 (|x| < 0.01).
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kLambda));
  ProbeSpec spec = scalarSpec(1.0, 20, 100);
  spec.perturbation = 3;
  const ProbeResult plain = runProbe(map, spec);
  EXPECT_EQ(plain.hops, static_cast<int>(std::ceil(std::log(0.01 / 3) / std::log(kLambda))));
  spec.jacobian = Eigen::MatrixXd::Constant(1, 1, kLambda);
  const ProbeResult fast = runProbe(map, spec);
  EXPECT_EQ(fast.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(fast.hops, static_cast<int>(std::ceil(std::log(0.5 / 3) / std::log(kLambda))));
  EXPECT_EQ(fast.hops, 18);
  EXPECT_EQ(fast.entered_at, plain.entered_at);
  // A too-slow probe is too slow either way, decided at the horizon.
  spec.perturbation = kL20 * (1 + 1e-6);
  EXPECT_EQ(runProbe(map, spec).verdict, ProbeVerdict::TooSlow);
  EXPECT_EQ(runProbe(map, spec).hops, 20);
  // linear_margin = 0 switches rule (b) off.
  spec.perturbation = 3;
  spec.linear_margin = 0;
  EXPECT_EQ(runProbe(map, spec).hops, plain.hops);
}

TEST(RobustnessProbe, LinearisedMapSeesATransientExcursionAhead) {
  // A non-normal contraction, eigenvalues 0.5 and 0.5:
  //   A = [0.5 4; 0 0.5],  A^j = [0.5^j  8 j 0.5^j; 0  0.5^j].
  // From S_0 = [0, 0.2] (inside the unit box, and inside half of it) the
  // first component grows before it decays: x_1 = 0.8, x_2 = 0.8,
  // x_3 = 0.6, x_4 = 0.4, x_5 = 0.25 (x_j = 8 j 0.5^j 0.2 = 1.6 j 0.5^j).
  // Every iterate stays inside the unit box, so the probe converges. Rule
  // (b) must not settle it before hop 4: at hop 0 its continuation reaches
  // 0.8 >= 0.5, and S_1 to S_3 are not inside half the box. S_4 = [0.4,
  // 0.0125] is, and so is its continuation (0.25, 0.15, ...): settled at 4.
  Eigen::Matrix2d a;
  a << 0.5, 4.0, 0.0, 0.5;
  ProbeSpec spec;
  spec.fixed_point = Eigen::Vector2d::Zero();
  spec.half_widths = Eigen::Vector2d(1.0, 1.0);
  spec.component = 1;
  spec.perturbation = 0.2;
  spec.horizon = 10;
  spec.hold_hops = 10;
  spec.jacobian = a;
  const ProbeResult r = runProbe(matrixMap(a), spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(r.entered_at, 0);
  EXPECT_EQ(r.hops, 4);

  // The start scaled by 1.5 (x_j = 2.4 j 0.5^j) leaves the box at hop 1
  // (x_1 = x_2 = 1.2), re-enters at hop 3 (x_3 = 0.9) and settles by rule
  // (b) at hop 5 (x_5 = 0.375, then 0.225, ...), inside the horizon of 10.
  spec.perturbation = 0.3;
  const ProbeResult out = runProbe(matrixMap(a), spec);
  EXPECT_EQ(out.verdict, ProbeVerdict::Converged);
  EXPECT_EQ(out.entered_at, 3);
  EXPECT_EQ(out.hops, 5);
}

TEST(RobustnessProbe, RejectsABadJacobianOrMargin) {
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.5));
  ProbeSpec spec = scalarSpec(1.0, 20, 20);
  spec.jacobian = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec.jacobian = Eigen::MatrixXd::Constant(1, 1, std::nan(""));
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec.jacobian = Eigen::MatrixXd::Constant(1, 1, 0.5);
  spec.linear_margin = 1.5;
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec.linear_margin = -0.1;
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
}

TEST(RobustnessProbe, MapFailureAndNonFiniteStateAreFailed) {
  ProbeSpec spec = scalarSpec(1.0, 100, 20);
  spec.perturbation = 2;
  const ReturnMap falls = [](const Eigen::VectorXd&) {
    MapStep step;
    step.outcome = Outcome::Fell;
    step.reason = "hip below the ground";
    return step;
  };
  ProbeResult r = runProbe(falls, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Failed);
  EXPECT_EQ(probeOutcomeName(r), "fell");
  EXPECT_EQ(r.hops, 1);
  EXPECT_NE(r.reason.find("hip below the ground"), std::string::npos) << r.reason;

  // x -> 1 / (x - 1): 2 -> 1 (outside, |1| < 1 is false) -> 1/0 = inf at hop 2.
  const ReturnMap blows_up = [](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = Eigen::VectorXd::Constant(1, 1.0 / (s[0] - 1));
    return step;
  };
  r = runProbe(blows_up, spec);
  EXPECT_EQ(r.verdict, ProbeVerdict::Failed);
  EXPECT_EQ(probeOutcomeName(r), "non_finite");
  EXPECT_EQ(r.hops, 2);
}

TEST(RobustnessProbe, RejectsInconsistentInput) {
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.5));
  ProbeSpec spec = scalarSpec(1.0, 100, 20);
  spec.component = 1;
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec = scalarSpec(1.0, 100, 20);
  spec.half_widths = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec = scalarSpec(kInf, 100, 20);
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec = scalarSpec(0.0, 100, 20);
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec = scalarSpec(1.0, -1, 20);
  EXPECT_THROW(runProbe(map, spec), std::invalid_argument);
  spec = scalarSpec(1.0, 100, 20);
  spec.perturbation = 3;
  const ReturnMap wrong_size = [](const Eigen::VectorXd&) {
    MapStep step;
    step.ok = true;
    step.next = Eigen::VectorXd::Zero(2);
    return step;
  };
  EXPECT_THROW(runProbe(wrong_size, spec), std::invalid_argument);
}

// --- searchLimit ----------------------------------------------------------------

TEST(RobustnessSearch, FindsLinearContractionLimitWithExpectedProbes) {
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kLambda));
  ProbeSpec spec = scalarSpec(1.0, 20, 20);
  const auto probe = [&](double p) {
    spec.perturbation = p;
    return runProbe(map, spec);
  };
  const SearchSettings settings{20.0, 1.0, 0.01};
  const SearchResult s = searchLimit(probe, settings);

  // Scan 1..8 converge (< L = 8.2253), 9 does not. Bisection of [8, 9]:
  // 8.5 no, 8.25 no, 8.125 yes, 8.1875 yes, 8.21875 yes, 8.234375 no,
  // 8.2265625 no; width 1/128 <= 0.01 after 7 = ceil(log2(100)) steps.
  const std::vector<double> expected = {1, 2,   3,    4,     5,      6,       7,        8,
                                        9, 8.5, 8.25, 8.125, 8.1875, 8.21875, 8.234375, 8.2265625};
  ASSERT_EQ(s.probes.size(), expected.size());
  EXPECT_EQ(static_cast<int>(s.probes.size()), 9 + bisections(1.0, 0.01));
  long long hops = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.probes[i].perturbation, expected[i]) << i;  // dyadic: exact
    EXPECT_EQ(s.probes[i].verdict == ProbeVerdict::Converged, expected[i] < kL20) << i;
    if (expected[i] > kL20) {
      EXPECT_EQ(s.probes[i].verdict, ProbeVerdict::TooSlow) << i;
    }
    hops += s.probes[i].hops;
  }
  EXPECT_EQ(s.hops, hops);
  EXPECT_FALSE(s.capped);
  EXPECT_EQ(s.limit, 8.21875);
  EXPECT_LT(s.limit, kL20);
  EXPECT_GE(s.limit, kL20 - settings.tolerance);

  // Deterministic: a second search repeats every probe and hop count.
  const SearchResult again = searchLimit(probe, settings);
  ASSERT_EQ(again.probes.size(), s.probes.size());
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    EXPECT_EQ(again.probes[i].perturbation, s.probes[i].perturbation);
    EXPECT_EQ(again.probes[i].hops, s.probes[i].hops);
  }
  EXPECT_EQ(again.limit, s.limit);
}

TEST(RobustnessSearch, FallingMapLimitIsTheThreshold) {
  // x_{k+1} = 0.5 x_k; a hop from |x| > 3.3 falls. Any start <= 3.3 is
  // inside |x| < 1 by hop 2 (3.3 / 4 = 0.825), far inside 100 hops, so the
  // limit is the threshold 3.3 itself (a start at exactly 3.3 does not fall).
  const double c = 3.3;
  const ReturnMap map = [c](const Eigen::VectorXd& s) {
    MapStep step;
    if (std::fabs(s[0]) > c) {
      step.outcome = Outcome::Fell;
      step.reason = "|x| = " + std::to_string(s[0]) + " > 3.3";
      return step;
    }
    step.ok = true;
    step.next = 0.5 * s;
    return step;
  };
  ProbeSpec spec = scalarSpec(1.0, 100, 20);
  const SearchSettings settings{10.0, 1.0, 0.01};
  const SearchResult s = searchLimit(
      [&](double p) {
        spec.perturbation = p;
        return runProbe(map, spec);
      },
      settings);
  // Scan 1..4, bisection of [3, 4]: 3.5 F, 3.25 ok, 3.375 F, 3.3125 F,
  // 3.28125 ok, 3.296875 ok, 3.3046875 F.
  EXPECT_EQ(static_cast<int>(s.probes.size()), 4 + bisections(1.0, 0.01));
  EXPECT_EQ(s.limit, 3.296875);
  EXPECT_LE(s.limit, c);
  EXPECT_GE(s.limit, c - settings.tolerance);
  for (const ProbeResult& r : s.probes) {
    if (r.perturbation > c) {
      EXPECT_EQ(r.verdict, ProbeVerdict::Failed) << r.perturbation;
      EXPECT_EQ(probeOutcomeName(r), "fell");
      EXPECT_EQ(r.hops, 1);
      EXPECT_NE(r.reason.find("> 3.3"), std::string::npos) << r.reason;
    } else {
      EXPECT_EQ(r.verdict, ProbeVerdict::Converged) << r.perturbation;
    }
  }
}

TEST(RobustnessSearch, ConvergingEverywhereIsCappedAtTheCap) {
  // 0.5^100 w lets anything up to 2^100 w converge: every probe to the cap
  // does. 90 deg / 5 deg = 18 scan probes, the last exactly the cap.
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.5));
  ProbeSpec spec = scalarSpec(2 * kDeg, 100, 20);
  const SearchSettings settings{90 * kDeg, 5 * kDeg, 0.5 * kDeg};
  const SearchResult s = searchLimit(
      [&](double p) {
        spec.perturbation = p;
        return runProbe(map, spec);
      },
      settings);
  EXPECT_TRUE(s.capped);
  EXPECT_EQ(s.limit, settings.cap);
  ASSERT_EQ(s.probes.size(), 18u);
  EXPECT_EQ(s.probes.back().perturbation, settings.cap);
  for (const ProbeResult& r : s.probes) EXPECT_EQ(r.verdict, ProbeVerdict::Converged);
}

TEST(RobustnessSearch, CapOffTheScanGridBisectsTheLastInterval) {
  // Linear contraction with L = 0.943: w = 0.943 0.9^20. Scan 0.3, 0.6, 0.9
  // converge, the cap 1.0 does not; bisection of [0.9, 1.0] (width 0.1,
  // 4 = ceil(log2(10)) steps): 0.95 F, 0.925 ok, 0.9375 ok, 0.94375 F.
  const double L = 0.943;
  const ReturnMap map = linearMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kLambda));
  ProbeSpec spec = scalarSpec(L / kL20, 20, 20);
  const SearchSettings settings{1.0, 0.3, 0.01};
  const SearchResult s = searchLimit(
      [&](double p) {
        spec.perturbation = p;
        return runProbe(map, spec);
      },
      settings);
  const std::vector<double> expected = {0.3, 0.6, 0.9, 1.0, 0.95, 0.925, 0.9375, 0.94375};
  ASSERT_EQ(s.probes.size(), expected.size());
  EXPECT_EQ(static_cast<int>(s.probes.size()), 4 + bisections(0.1, 0.01));
  // 3 * 0.3 is 0.8999999999999999 in binary; the sequence agrees to rounding.
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(s.probes[i].perturbation, expected[i], 1e-15) << i;
  EXPECT_EQ(s.probes[3].perturbation, 1.0);
  EXPECT_FALSE(s.capped);
  EXPECT_NEAR(s.limit, 0.9375, 1e-15);
  EXPECT_LT(s.limit, L);
  EXPECT_GE(s.limit, L - settings.tolerance);
}

TEST(RobustnessSearch, FirstProbeFailingGivesZero) {
  // Every hop falls: scan stops at 0.25, bisection of [0, 0.25] down to
  // 0.25 / 32 <= 0.01, 5 = ceil(log2(25)) steps, all failing.
  int calls = 0;
  const SearchResult s = searchLimit(
      [&](double p) {
        ++calls;
        ProbeResult r;
        r.verdict = ProbeVerdict::Failed;
        r.outcome = Outcome::Fell;
        r.hops = 1;
        return r;
      },
      SearchSettings{6.0, 0.25, 0.01});
  EXPECT_EQ(calls, 1 + bisections(0.25, 0.01));
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(s.limit, 0.0);
  EXPECT_FALSE(s.capped);
  EXPECT_EQ(s.hops, 6);
  EXPECT_EQ(s.probes.back().perturbation, 0.25 / 32);
}

TEST(RobustnessSearch, RejectsNonPositiveSettings) {
  const auto probe = [](double) { return ProbeResult{}; };
  EXPECT_THROW(searchLimit(probe, SearchSettings{0.0, 1.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(searchLimit(probe, SearchSettings{1.0, 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(searchLimit(probe, SearchSettings{1.0, 1.0, -0.1}), std::invalid_argument);
}

TEST(RobustnessSearch, AToleranceBelowTheResolutionOfPEndsAtAdjacentDoubles) {
  // vx_tolerance = 1e-300 never ended: once p_s and p_f are adjacent
  // doubles the midpoint rounds onto one of them and the bracket stops
  // shrinking. The bisection now stops there, at the threshold itself.
  const double c = 3.3;
  const auto probe = [c](double p) {
    ProbeResult r;
    r.verdict = p <= c ? ProbeVerdict::Converged : ProbeVerdict::Failed;
    return r;
  };
  const SearchResult s = searchLimit(probe, SearchSettings{10.0, 1.0, 1e-300});
  EXPECT_EQ(s.limit, c);
  EXPECT_TRUE(s.probes.back().perturbation == c || s.probes.back().perturbation == std::nextafter(c, 4.0));
  EXPECT_LE(static_cast<int>(s.probes.size()), 4 + 60);  // 52 bits below 1, 2 above
}

TEST(RobustnessSearch, SettingsOverTheProbeBudgetAreRefusedBeforeAnyProbe) {
  // scan_step = 1e-300 asked for 6e300 probes; each was recorded, 2.8 GB in
  // 25 s. The search refuses settings that could need more than
  // kMaxRobustnessProbes, before the first probe.
  int calls = 0;
  const auto probe = [&calls](double) {
    ++calls;
    ProbeResult r;
    r.verdict = ProbeVerdict::Converged;
    return r;
  };
  try {
    searchLimit(probe, SearchSettings{6.0, 1e-300, 0.01});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than the budget of 10000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(searchLimit(probe, SearchSettings{6.0, 6.0 / kMaxRobustnessProbes / 2, 0.01}),
               std::invalid_argument);
  EXPECT_EQ(calls, 0);
  // At the budget it runs: 9 995 scan points and 5 halvings of 6e-4 to 2e-5.
  const SearchSettings at_budget{6.0, 6.0 / 9995, 2e-5};
  EXPECT_EQ(maxSearchProbes(at_budget), kMaxRobustnessProbes);
  EXPECT_TRUE(searchLimit(probe, at_budget).capped);
}

// --- analyseRobustness -------------------------------------------------------------
// Fixed point [y, phi, vx, phidot] = [1.125, 90 deg, 0, 0]; a perturbation of
// one component leaves the others at the fixed point of a decoupled map.

const Eigen::Vector4d kFixed(1.125, kPi / 2, 0.0, 0.0);
const ApexComponents kIdx{0, 1, 2, 3};

// Expected probe count of a search whose limit L lies strictly between scan
// grid points: ceil(L / step) scan probes, then the bisections of one step.
int expectedProbes(double L, const SearchSettings& s) {
  return static_cast<int>(std::ceil(L / s.scan_step)) + bisections(s.scan_step, s.tolerance);
}

TEST(RobustnessAnalysis, DecoupledLinearMapGivesClosedFormLimits) {
  // Rates y 0.5, phi 0.97, vx 0.96, phidot 0.98, horizon H = 100. With
  // deviation p lambda^k:
  //  vx:     p 0.96^100 < 0.05 m/s            -> L = 0.05 / 0.96^100 = 2.9638 m/s
  //  phi:    p 0.97^100 < min(2 deg, p / 10). For p <= 20 deg this is
  //          0.97^100 < 1/10 (true: 0.0476), for p > 20 deg p < 2 deg / 0.97^100
  //          -> L = 2 deg / 0.97^100 = 42.059 deg (> 20 deg, so consistent)
  //  phidot: p 0.98^100 < min(10, 5) deg/s    -> L = 5 / 0.98^100 = 37.70 deg/s
  //          (A_n alone would give twice that).
  const Eigen::Vector4d lambda(0.5, 0.97, 0.96, 0.98);
  const RobustnessSettings settings;
  const double H = settings.horizon;
  ASSERT_LT(std::pow(0.97, H), settings.phi_reduction);  // the p <= 20 deg branch passes
  const double L_vx = settings.vx / std::pow(0.96, H);
  const double L_phi = settings.phi / std::pow(0.97, H);
  const double L_phidot = settings.phidot_final / std::pow(0.98, H);
  EXPECT_NEAR(L_vx, 2.963785031951498, 1e-12);
  EXPECT_NEAR(L_phi / kDeg, 42.05877013126936, 1e-10);
  EXPECT_NEAR(L_phidot / kDeg, 37.701830369331105, 1e-10);

  const RobustnessResult r = analyseRobustness(linearMap(kFixed, lambda), kFixed, kIdx, settings);
  struct Case {
    const SearchResult& s;
    double L;
    const SearchSettings& search;
    const char* name;
  };
  for (const Case& c :
       {Case{r.dvx, L_vx, settings.vx_search, "vx"}, Case{r.dphi, L_phi, settings.phi_search, "phi"},
        Case{r.dphidot, L_phidot, settings.phidot_search, "phidot"}}) {
    EXPECT_FALSE(c.s.capped) << c.name;
    EXPECT_LT(c.s.limit, c.L) << c.name;
    EXPECT_GE(c.s.limit, c.L - c.search.tolerance) << c.name;
    EXPECT_EQ(static_cast<int>(c.s.probes.size()), expectedProbes(c.L, c.search)) << c.name;
  }
  // The reason of a too-slow vx probe names vx, in m/s.
  const ProbeResult& slow = r.dvx.probes[static_cast<std::size_t>(std::ceil(L_vx / 0.25)) - 1];
  EXPECT_EQ(slow.verdict, ProbeVerdict::TooSlow);
  EXPECT_NE(slow.reason.find("vx"), std::string::npos) << slow.reason;
  EXPECT_NE(slow.reason.find("m/s"), std::string::npos) << slow.reason;
}

TEST(RobustnessAnalysis, PhiReductionRuleCanRuleOutEveryPerturbation) {
  // phi rate 0.978: 0.978^100 = 0.1081 >= 1/10, so no p <= 20 deg is reduced
  // to p / 10, and p > 20 deg would need p < 2 deg / 0.1081 = 18.50 deg.
  // Delta phi_max = 0 although A_n alone would allow 18.50 deg.
  const Eigen::Vector4d lambda(0.5, 0.978, 0.96, 0.98);
  RobustnessSettings settings;
  ASSERT_GE(std::pow(0.978, settings.horizon), settings.phi_reduction);
  const RobustnessResult r = analyseRobustness(linearMap(kFixed, lambda), kFixed, kIdx, settings);
  EXPECT_EQ(r.dphi.limit, 0.0);
  for (const ProbeResult& p : r.dphi.probes) EXPECT_EQ(p.verdict, ProbeVerdict::TooSlow) << p.perturbation;

  // The same map with the rule switched off (reduction factor 1: the
  // half-width is min(2 deg, p) = 2 deg beyond 2 deg) gives the A_n limit.
  settings.phi_reduction = 1.0;
  const double L = 2 * kDeg / std::pow(0.978, settings.horizon);
  EXPECT_NEAR(L / kDeg, 18.49884088565491, 1e-10);
  const RobustnessResult off = analyseRobustness(linearMap(kFixed, lambda), kFixed, kIdx, settings);
  EXPECT_LT(off.dphi.limit, L);
  EXPECT_GE(off.dphi.limit, L - settings.phi_search.tolerance);
}

TEST(RobustnessAnalysis, PhiReductionRuleWithRateLimitedTrunk) {
  // The trunk angle deviation shrinks by delta = 0.1 deg per hop (a
  // saturated correction), d_k = max(p - k delta, 0), decreasing, so
  // convergence means d_100 < min(2 deg, p / 10):
  //   p <= 20 deg: p - 10 deg < p / 10  <=>  p < 10 deg / 0.9 = 11.111 deg;
  //   p >  20 deg: p - 10 deg < 2 deg   <=>  p < 12 deg, impossible.
  // So Delta phi_max = 100 delta / (1 - 1/10), below the 12 deg that A_n
  // alone gives (by more than the 0.5 deg tolerance).
  const double delta = 0.1 * kDeg;
  const ReturnMap map = [delta](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = kFixed + 0.5 * (s - kFixed);
    const double d = s[1] - kFixed[1];
    step.next[1] = kFixed[1] + std::copysign(std::max(std::fabs(d) - delta, 0.0), d);
    return step;
  };
  RobustnessSettings settings;
  const double L = settings.horizon * delta / (1 - settings.phi_reduction);
  EXPECT_NEAR(L / kDeg, 100.0 / 9, 1e-12);
  const RobustnessResult r = analyseRobustness(map, kFixed, kIdx, settings);
  EXPECT_LT(r.dphi.limit, L);
  EXPECT_GE(r.dphi.limit, L - settings.phi_search.tolerance);
  EXPECT_LT(r.dphi.limit, 12 * kDeg - settings.phi_search.tolerance);
  // Scan 5, 10 ok, 15 not; 4 bisections of [10, 15] deg.
  EXPECT_EQ(static_cast<int>(r.dphi.probes.size()), expectedProbes(L, settings.phi_search));
  EXPECT_EQ(r.dphi.probes.size(), 7u);

  // Without the rule (factor 1), the A_n limit 12 deg.
  settings.phi_reduction = 1.0;
  const RobustnessResult off = analyseRobustness(map, kFixed, kIdx, settings);
  EXPECT_LT(off.dphi.limit, 12 * kDeg);
  EXPECT_GE(off.dphi.limit, (12 - 0.5) * kDeg);
}

TEST(RobustnessAnalysis, SixDimensionalStateIgnoresLegComponents) {
  // XTSLIP order [y, phi_l, phi, vx, phi_l_dot, phidot]. The leg angle and
  // its rate follow the trunk deviation with gain 5 and never settle on
  // their own, but they are unconstrained, so the three limits equal those
  // of the 4-D map with the same rates (the previous test's closed forms).
  Eigen::VectorXd fixed(6);
  fixed << 1.125, kPi / 2, kPi / 2, 0.0, 0.0, 0.0;
  const ApexComponents idx{0, 2, 3, 5};
  const ReturnMap map = [fixed](const Eigen::VectorXd& s) {
    const Eigen::VectorXd d = s - fixed;
    Eigen::VectorXd next(6);
    next << 0.5 * d[0], 5 * d[2] + d[1], 0.97 * d[2], 0.96 * d[3], 5 * d[5] + d[4], 0.98 * d[5];
    MapStep step;
    step.ok = true;
    step.next = fixed + next;
    return step;
  };
  const RobustnessSettings settings;
  const double H = settings.horizon;
  const RobustnessResult r = analyseRobustness(map, fixed, idx, settings);
  const double L_vx = settings.vx / std::pow(0.96, H);
  const double L_phi = settings.phi / std::pow(0.97, H);
  const double L_phidot = settings.phidot_final / std::pow(0.98, H);
  EXPECT_LT(r.dvx.limit, L_vx);
  EXPECT_GE(r.dvx.limit, L_vx - settings.vx_search.tolerance);
  EXPECT_LT(r.dphi.limit, L_phi);
  EXPECT_GE(r.dphi.limit, L_phi - settings.phi_search.tolerance);
  EXPECT_LT(r.dphidot.limit, L_phidot);
  EXPECT_GE(r.dphidot.limit, L_phidot - settings.phidot_search.tolerance);
}

TEST(RobustnessAnalysis, ThreeSearchesOverTheProbeBudgetAreRefusedBeforeAnyHop) {
  // Each search alone fits the budget (4 000 scan points), the three
  // together do not: refused before the map is called.
  int calls = 0;
  const ReturnMap map = [&calls](const Eigen::VectorXd& s) {
    ++calls;
    MapStep step;
    step.ok = true;
    step.next = s;
    return step;
  };
  RobustnessSettings settings;
  settings.vx_search = {6.0, 6.0 / 4000, 0.01};
  settings.phi_search = {90 * kDeg, 90 * kDeg / 4000, 0.5 * kDeg};
  settings.phidot_search = {230 * kDeg, 230 * kDeg / 4000, 1 * kDeg};
  EXPECT_GT(maxRobustnessProbes(settings), kMaxRobustnessProbes);
  EXPECT_THROW(analyseRobustness(map, kFixed, kIdx, settings), std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

TEST(RobustnessAnalysis, RejectsBadIndices) {
  const ReturnMap map = linearMap(kFixed, Eigen::Vector4d::Constant(0.5));
  EXPECT_THROW(analyseRobustness(map, kFixed, ApexComponents{0, 1, 2, 4}, RobustnessSettings{}),
               std::invalid_argument);
  EXPECT_THROW(analyseRobustness(map, kFixed, ApexComponents{0, 1, 1, 3}, RobustnessSettings{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace vppsim
