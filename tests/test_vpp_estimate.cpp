// Tests of the least-squares VPP estimate ([P2] II.C, App. B; resolution of
// eqs. 16-19 in analysis/vpp_estimate.h) on synthetic stances whose GRF lines
// are built in the ground frame from a point fixed in the trunk frame:
// exact recovery while the trunk rotates, the signs of the frame against a
// hand-computed pose, moment weighting against a hand-solved three-line case,
// unbiasedness and the predicted scatter under centre-of-pressure noise,
// failures, and a brute-force grid search of the same objective written in
// the ground frame.
//
// Measured values are printed ("[VppEstimate...]" lines).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/vpp_estimate.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

struct Point {
  double x, y;
};

// R(phi) p: trunk-frame coordinates (along t, along n_t) to a ground vector.
Point toGround(double phi, double along, double across) {
  return {along * std::cos(phi) - across * std::sin(phi), along * std::sin(phi) + across * std::cos(phi)};
}

// A stance of n samples over 0.2 s: foot fixed at (0.05, 0), CoM moving
// forward and dipping, trunk angle phi0 + 0.1 sin(2 pi s) (it rotates by
// 0.2 rad, so the VPP moves in the ground frame), |GRF| a half sine plus
// 100 N. Every GRF line passes through CoM + R(phi) (along, across).
std::vector<GrfSample> exactStance(double phi0, double along, double across, int n = 200) {
  std::vector<GrfSample> samples;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n;
    GrfSample g;
    g.t = 0.2 * s;
    g.cop_x = 0.05;
    g.cop_y = 0.0;
    g.com_x = -0.15 + 0.4 * s;
    g.com_y = 0.95 - 0.05 * std::sin(kPi * s);
    g.trunk_angle = phi0 + 0.1 * std::sin(2.0 * kPi * s);
    const Point v = toGround(g.trunk_angle, along, across);
    const double dx = g.com_x + v.x - g.cop_x, dy = g.com_y + v.y - g.cop_y;
    const double magnitude = 2000.0 * std::sin(kPi * s) + 100.0;
    g.grf_x = magnitude * dx / std::hypot(dx, dy);
    g.grf_y = magnitude * dy / std::hypot(dx, dy);
    samples.push_back(g);
  }
  return samples;
}

// The objective written independently in the ground frame:
// sum_i ((cop_i - (com_i + R(phi_i) P)) x GRF_i)^2.
double groundObjective(const std::vector<GrfSample>& samples, double along, double across) {
  double sum = 0.0;
  for (const GrfSample& g : samples) {
    const Point v = toGround(g.trunk_angle, along, across);
    const double rx = g.cop_x - g.com_x - v.x, ry = g.cop_y - g.com_y - v.y;
    const double moment = rx * g.grf_y - ry * g.grf_x;
    sum += moment * moment;
  }
  return sum;
}

// Exact lines: rounding only. Lengths are ~1 m, the normal matrix's
// condition number is below 1e3 here, so errors are ~1e-16 * 1e3 m; 1e-12 m
// is the required accuracy.
TEST(VppEstimate, ExactLinesRecoverTheTrunkFixedPointAtSeveralTrunkAngles) {
  const double phis[] = {kPi / 2, kPi / 2 - 0.3, kPi / 2 + 0.4, 1.0};
  const Point points[] = {{0.08, 0.0}, {0.12, -0.03}, {-0.05, 0.02}, {0.34, 0.05}};
  double worst = 0.0;
  for (double phi0 : phis) {
    for (const Point& p : points) {
      const std::vector<GrfSample> samples = exactStance(phi0, p.x, p.y);
      // Precondition: the VPP really moves in the ground frame (relative to
      // the CoM; the trunk turns by 0.2 rad between these samples), so a
      // frame error could not go unnoticed.
      const Point first = toGround(samples[150].trunk_angle, p.x, p.y);
      const Point mid = toGround(samples[50].trunk_angle, p.x, p.y);
      ASSERT_GT(std::hypot(first.x - mid.x, first.y - mid.y), 0.1 * std::hypot(p.x, p.y));

      const VppEstimate e = estimateVpp(samples);
      ASSERT_TRUE(e.ok) << e.failure;
      EXPECT_EQ(e.samples, samples.size());
      EXPECT_NEAR(e.along, p.x, 1e-12);
      EXPECT_NEAR(e.across, p.y, 1e-12);
      EXPECT_NEAR(e.r_vpp, std::hypot(p.x, p.y), 1e-12);
      EXPECT_NEAR(e.gamma, std::atan2(p.y, p.x), 1e-12 / std::hypot(p.x, p.y));
      EXPECT_LT(e.rms_miss, 1e-12);
      EXPECT_LT(e.max_miss, 1e-12);
      worst = std::max({worst, std::abs(e.along - p.x), std::abs(e.across - p.y), e.max_miss});
    }
  }
  std::printf("[VppEstimate exact] worst error or miss over 16 cases: %.3g m\n", worst);
}

// Hand-computed signs: upright trunk, VPP 10 cm above and 5 cm behind (-x)
// the CoM in the ground frame. n_t = (-1, 0), so across = +0.05 and
// gamma = atan(0.05/0.1) = 0.46364760900080612 rad (CCW, leaning back), and
// CoM + r (cos(phi + gamma), sin(phi + gamma)) is that point.
TEST(VppEstimate, UprightTrunkSignsMatchTheConventions) {
  std::vector<GrfSample> samples;
  const double feet[] = {-0.12, -0.03, 0.04, 0.15};
  for (int i = 0; i < 4; ++i) {
    GrfSample g{0.01 * i, feet[i], 0.0, 0.0, 0.0, 0.02, 1.0, kPi / 2};
    const double dx = 0.02 - 0.05 - feet[i], dy = 1.1;
    g.grf_x = 1500.0 * dx / std::hypot(dx, dy);
    g.grf_y = 1500.0 * dy / std::hypot(dx, dy);
    samples.push_back(g);
  }
  const VppEstimate e = estimateVpp(samples);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.along, 0.10, 1e-12);
  EXPECT_NEAR(e.across, 0.05, 1e-12);
  EXPECT_NEAR(e.gamma, 0.46364760900080612, 1e-12);
  EXPECT_NEAR(e.r_vpp, 0.11180339887498948, 1e-12);
  const double phi = kPi / 2;
  EXPECT_NEAR(0.02 + e.r_vpp * std::cos(phi + e.gamma), 0.02 - 0.05, 1e-12);
  EXPECT_NEAR(1.0 + e.r_vpp * std::sin(phi + e.gamma), 1.10, 1e-12);
}

// Hand-solved three-line case in the trunk frame (a = 0.1 m): A, F = (2000, 0)
// at (0, a); B, F = (1000, 0) at (0.5, -a); C, F = (0, 1000) at (0, 0.2).
// Moments (c - P) x F are -2000 (a - p2), -1000 (-a - p2), 1000 (0 - p1):
// minimising 4 (a - p2)^2 + (a + p2)^2 + p1^2 gives p2 = 0.6 a, p1 = 0
// (equal-weight distances would give p2 = 0). Misses 0.04, 0.16, 0 m:
// rms sqrt(0.0272 / 3), max 0.16. Placed in the ground frame with
// phi = 1.2 and the CoM at (0.3, 1.0).
TEST(VppEstimate, MomentWeightingMatchesAHandSolvedCase) {
  struct Line {
    double c1, c2, f1, f2;
  };
  const Line lines[] = {{0.0, 0.1, 2000.0, 0.0}, {0.5, -0.1, 1000.0, 0.0}, {0.0, 0.2, 0.0, 1000.0}};
  const double phi = 1.2;
  std::vector<GrfSample> samples;
  double t = 0.0;
  for (const Line& l : lines) {
    const Point c = toGround(phi, l.c1, l.c2), f = toGround(phi, l.f1, l.f2);
    samples.push_back({t, 0.3 + c.x, 1.0 + c.y, f.x, f.y, 0.3, 1.0, phi});
    t += 0.01;
  }
  const VppEstimate e = estimateVpp(samples);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.along, 0.0, 1e-12);
  EXPECT_NEAR(e.across, 0.06, 1e-12);
  EXPECT_NEAR(e.rms_miss, std::sqrt(0.0272 / 3.0), 1e-12);
  EXPECT_NEAR(e.max_miss, 0.16, 1e-12);
  EXPECT_EQ(e.samples, 3u);
  std::printf("[VppEstimate hand] P = (%.17g, %.17g), rms %.17g, max %.17g\n", e.along, e.across, e.rms_miss,
              e.max_miss);
}

// Centre-of-pressure noise delta_i (sigma 5 mm, along x) changes only the
// moments, by delta_i GRF_y,i, not the forces: the estimate is linear in it,
// so it is unbiased with covariance C = N^-1 (sum sigma^2 GRF_y,i^2 a_i a_i^T) N^-1,
// N = sum a_i a_i^T, a_i = (F_2, -F_1) in the trunk frame. Over 2000 stances
// the mean error must be within 4 standard errors (sqrt(C_jj / 2000)) of
// zero and the scatter within 10 % of sqrt(C_jj) (the sample standard
// deviation's own relative error is 1/sqrt(2 * 2000) = 1.6 %).
TEST(VppEstimate, CopNoiseGivesAnUnbiasedEstimateWithThePredictedScatter) {
  const double phi0 = kPi / 2 - 0.2, along = 0.1, across = 0.02, sigma = 0.005;
  const std::vector<GrfSample> clean = exactStance(phi0, along, across, 100);

  double n11 = 0.0, n12 = 0.0, n22 = 0.0, m11 = 0.0, m12 = 0.0, m22 = 0.0;
  for (const GrfSample& g : clean) {
    const double c = std::cos(g.trunk_angle), s = std::sin(g.trunk_angle);
    const double f1 = c * g.grf_x + s * g.grf_y, f2 = -s * g.grf_x + c * g.grf_y;
    const double a1 = f2, a2 = -f1, w = sigma * sigma * g.grf_y * g.grf_y;
    n11 += a1 * a1;
    n12 += a1 * a2;
    n22 += a2 * a2;
    m11 += w * a1 * a1;
    m12 += w * a1 * a2;
    m22 += w * a2 * a2;
  }
  const double det = n11 * n22 - n12 * n12;
  const double i11 = n22 / det, i12 = -n12 / det, i22 = n11 / det;
  // C = Ninv M Ninv, diagonal entries.
  const double c11 = i11 * (i11 * m11 + i12 * m12) + i12 * (i11 * m12 + i12 * m22);
  const double c22 = i12 * (i12 * m11 + i22 * m12) + i22 * (i12 * m12 + i22 * m22);

  const int trials = 2000;
  std::mt19937_64 rng(20130901);
  std::normal_distribution<double> noise(0.0, sigma);
  double sum1 = 0.0, sum2 = 0.0, sq1 = 0.0, sq2 = 0.0;
  for (int k = 0; k < trials; ++k) {
    std::vector<GrfSample> noisy = clean;
    for (GrfSample& g : noisy) g.cop_x += noise(rng);
    const VppEstimate e = estimateVpp(noisy);
    ASSERT_TRUE(e.ok) << e.failure;
    const double d1 = e.along - along, d2 = e.across - across;
    sum1 += d1;
    sum2 += d2;
    sq1 += d1 * d1;
    sq2 += d2 * d2;
  }
  const double mean1 = sum1 / trials, mean2 = sum2 / trials;
  const double sd1 = std::sqrt((sq1 - trials * mean1 * mean1) / (trials - 1));
  const double sd2 = std::sqrt((sq2 - trials * mean2 * mean2) / (trials - 1));
  std::printf(
      "[VppEstimate noise] bias (%.3g, %.3g) m, standard error (%.3g, %.3g) m; "
      "scatter (%.4g, %.4g) m, predicted (%.4g, %.4g) m\n",
      mean1, mean2, std::sqrt(c11 / trials), std::sqrt(c22 / trials), sd1, sd2, std::sqrt(c11),
      std::sqrt(c22));
  EXPECT_LT(std::abs(mean1), 4.0 * std::sqrt(c11 / trials));
  EXPECT_LT(std::abs(mean2), 4.0 * std::sqrt(c22 / trials));
  EXPECT_NEAR(sd1 / std::sqrt(c11), 1.0, 0.10);
  EXPECT_NEAR(sd2 / std::sqrt(c22), 1.0, 0.10);
}

// Brute force: the ground-frame objective on a 41 x 41 grid, half-width
// 0.5 m around the origin, re-centred on the best node and shrunk 4x
// (5 old cells either side, enough for this convex quadratic's ellipse)
// until the spacing is below 1e-8 m. Noisy lines (COP and GRF direction
// noise) so the minimum is not a common intersection. The grid's best node
// must be within 5 final spacings (5e-8 m) of the estimate, and the
// estimate's objective no larger than the grid's (relative 1e-12: rounding
// of the sum).
TEST(VppEstimate, AgreesWithABruteForceGridSearchOfTheSameObjective) {
  std::vector<GrfSample> samples = exactStance(kPi / 2 + 0.15, 0.09, -0.02, 100);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> cop(0.0, 0.01), angle(0.0, 0.005);
  for (GrfSample& g : samples) {
    g.cop_x += cop(rng);
    const double a = angle(rng), c = std::cos(a), s = std::sin(a);
    const double fx = c * g.grf_x - s * g.grf_y, fy = s * g.grf_x + c * g.grf_y;
    g.grf_x = fx;
    g.grf_y = fy;
  }
  const VppEstimate e = estimateVpp(samples);
  ASSERT_TRUE(e.ok) << e.failure;

  const int half = 20;
  double cx = 0.0, cy = 0.0, width = 0.5, best = std::numeric_limits<double>::infinity();
  while (true) {
    double bx = cx, by = cy;
    for (int i = -half; i <= half; ++i) {
      for (int j = -half; j <= half; ++j) {
        const double x = cx + width * i / half, y = cy + width * j / half;
        const double value = groundObjective(samples, x, y);
        if (value < best) {
          best = value;
          bx = x;
          by = y;
        }
      }
    }
    cx = bx;
    cy = by;
    if (width / half < 1e-8) break;
    width /= 4.0;
  }
  const double spacing = width / half;
  const double objective = groundObjective(samples, e.along, e.across);
  std::printf(
      "[VppEstimate grid] estimate (%.12f, %.12f), grid (%.12f, %.12f), spacing %.3g m, "
      "distance %.3g m; objective %.15g vs grid %.15g; rms miss %.4g m, max %.4g m\n",
      e.along, e.across, cx, cy, spacing, std::hypot(e.along - cx, e.across - cy), objective, best,
      e.rms_miss, e.max_miss);
  EXPECT_NEAR(e.along, cx, 5.0 * spacing);
  EXPECT_NEAR(e.across, cy, 5.0 * spacing);
  EXPECT_LE(objective, best * (1.0 + 1e-12));
  // The noise really spreads the lines: the misses are not rounding.
  EXPECT_GT(e.rms_miss, 1e-3);
}

// Parallel in the trunk frame (constant trunk angle, one GRF direction,
// different feet and magnitudes): no single intersection.
TEST(VppEstimate, ParallelForcesAreAFailureWithAReason) {
  std::vector<GrfSample> samples;
  for (int i = 0; i < 10; ++i) {
    const double magnitude = 500.0 + 100.0 * i;
    samples.push_back({0.01 * i, -0.1 + 0.02 * i, 0.0, magnitude * std::cos(1.3), magnitude * std::sin(1.3),
                       0.0, 1.0, 1.4});
  }
  const VppEstimate e = estimateVpp(samples);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.failure.find("parallel"), std::string::npos) << e.failure;
  EXPECT_EQ(e.samples, 10u);
  EXPECT_TRUE(std::isnan(e.along));
  EXPECT_TRUE(std::isnan(e.r_vpp));
}

// Vertical ground forces under a rotating trunk are not parallel in the
// trunk frame, so they have a VPP (parallelism is judged where the VPP is
// fixed). Each vertical line x = foot_i passes through CoM + R(phi_i) P,
// P = (0.1, 0), when foot_i = CoM_x + (R(phi_i) P)_x.
TEST(VppEstimate, GroundParallelForcesOnARotatingTrunkStillHaveAVpp) {
  std::vector<GrfSample> samples;
  for (int i = 0; i < 10; ++i) {
    const double phi = kPi / 2 - 0.1 + 0.02 * i;
    const Point v = toGround(phi, 0.1, 0.0);
    samples.push_back({0.01 * i, 0.2 + v.x, 0.0, 0.0, 1000.0, 0.2, 1.0, phi});
  }
  const VppEstimate e = estimateVpp(samples);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.along, 0.1, 1e-12);
  EXPECT_NEAR(e.across, 0.0, 1e-12);
}

TEST(VppEstimate, SmallForcesAreIgnored) {
  std::vector<GrfSample> samples = exactStance(kPi / 2, 0.08, 0.01, 50);
  const VppEstimate reference = estimateVpp(samples);
  ASSERT_TRUE(reference.ok) << reference.failure;
  // Interleave 49 N forces whose lines miss the VPP by metres.
  std::vector<GrfSample> mixed;
  for (const GrfSample& g : samples) {
    mixed.push_back(g);
    GrfSample small = g;
    small.grf_x = 49.0;
    small.grf_y = 0.0;
    small.cop_y = -3.0;
    mixed.push_back(small);
  }
  const VppEstimate e = estimateVpp(mixed);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_EQ(e.samples, 50u);
  EXPECT_EQ(e.along, reference.along);
  EXPECT_EQ(e.across, reference.across);
  EXPECT_EQ(e.max_miss, reference.max_miss);
  // With min_force 0 they count and pull the estimate away.
  const VppEstimate all = estimateVpp(mixed, 0.0);
  ASSERT_TRUE(all.ok) << all.failure;
  EXPECT_EQ(all.samples, 100u);
  EXPECT_GT(all.max_miss, 1.0);
}

TEST(VppEstimate, FewerThanTwoForcesIsAFailure) {
  EXPECT_FALSE(estimateVpp({}).ok);
  std::vector<GrfSample> samples = exactStance(kPi / 2, 0.08, 0.0, 5);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    samples[i].grf_x *= 1e-3;
    samples[i].grf_y *= 1e-3;
  }
  const VppEstimate e = estimateVpp(samples);
  EXPECT_FALSE(e.ok);
  EXPECT_EQ(e.samples, 1u);
  EXPECT_NE(e.failure.find("fewer than 2"), std::string::npos) << e.failure;
}

TEST(VppEstimate, BadInputThrows) {
  const std::vector<GrfSample> good = exactStance(kPi / 2, 0.08, 0.0, 5);
  EXPECT_THROW(estimateVpp(good, -1.0), std::invalid_argument);
  EXPECT_THROW(estimateVpp(good, std::nan("")), std::invalid_argument);
  std::vector<GrfSample> bad = good;
  bad[2].trunk_angle = std::nan("");
  EXPECT_THROW(estimateVpp(bad), std::invalid_argument);
  bad = good;
  bad[3].t = bad[1].t;
  EXPECT_THROW(estimateVpp(bad), std::invalid_argument);
}

}  // namespace
}  // namespace vppsim
