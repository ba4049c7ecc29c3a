// The generic numerics of the apex-map analyses ([P1] 2.2.2, 2.3.3, eqs.
// 3-13) on maps with known answers: central-difference Jacobians against
// analytic ones (exact for linear and quadratic maps, the sin(h)/h factor
// otherwise), Newton fixed points against constructed ones (including a
// neutral direction, where the minimum-norm step has a closed form),
// eigenvalue ordering, and the discrete LQR against the closed-form scalar
// DARE and against the simulated closed-loop cost (optimality checked
// without the Riccati equation).
#include "analysis/finite_difference.h"
#include "analysis/lqr.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// --- Central differences ------------------------------------------------------

// Rounding reasoning shared by the two exactness tests: each evaluation of f
// is off by at most ~(n + 1) eps max|f-terms| (n products summed); the
// quotient divides the difference of two such errors by the step actually
// taken (2 h_j, computed exactly from the rounded abscissae), so the error
// of an entry is <= 2 (n + 1) eps F / (2 h_min) with F the largest term.
// With F ~ 10, n = 3, h_min = 0.125 this is ~7e-14; we assert 1e-12 times
// the largest Jacobian entry (>= 2 here), leaving a margin of ~30.
TEST(NumericsJacobian, LinearMapIsExact) {
  Eigen::Matrix3d M;
  M << 1.5, -0.25, 3.0, 0.7, 2.2, -1.1, -2.5, 0.4, 0.9;
  const Eigen::Vector3d c(0.3, -1.7, 2.9);
  const VectorMap f = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::VectorXd(M * x + c);
  };
  const JacobianResult r = centralDifferenceJacobian(f, vec({0.7, -1.3, 2.1}), vec({0.25, 0.5, 0.125}));
  ASSERT_TRUE(r.ok) << r.failure;
  const double error = maxAbs(r.jacobian - M);
  std::printf("[NumericsJacobian] linear map: max |J - M| = %.3e\n", error);
  EXPECT_LE(error, 1e-12 * maxAbs(M));
}

// f_i(x) = c_i + (M x)_i + x^T T_i x has J_ij = M_ij + ((T_i + T_i^T) x)_j;
// the h^2 terms cancel in the central difference, so even h = 0.5 is exact
// (a cubic term of the same size would give an error ~h^2/6 ~ 4e-2).
TEST(NumericsJacobian, QuadraticMapIsExact) {
  Eigen::Matrix3d M;
  M << 0.5, 1.0, -0.3, 0.0, -1.2, 0.8, 2.0, 0.1, 0.6;
  Eigen::Matrix3d T[3];
  T[0] << 0.2, -0.1, 0.0, 0.3, 0.5, -0.4, 0.0, 0.1, 0.25;
  T[1] << -0.6, 0.0, 0.2, 0.1, 0.3, 0.0, 0.4, -0.2, 0.1;
  T[2] << 0.1, 0.2, 0.3, -0.3, 0.0, 0.15, 0.05, 0.4, -0.5;
  const Eigen::Vector3d c(1.0, -2.0, 0.5);
  const VectorMap f = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd y = M * x + c;
    for (int i = 0; i < 3; ++i) y[i] += x.dot(T[i] * x);
    return y;
  };
  const Eigen::VectorXd x = vec({0.9, -0.4, 1.6});
  Eigen::Matrix3d expected;
  for (int i = 0; i < 3; ++i) expected.row(i) = M.row(i) + ((T[i] + T[i].transpose()) * x).transpose();
  const JacobianResult r = centralDifferenceJacobian(f, x, vec({0.5, 0.5, 0.5}));
  ASSERT_TRUE(r.ok) << r.failure;
  const double error = maxAbs(r.jacobian - expected);
  std::printf("[NumericsJacobian] quadratic map, h = 0.5: max |J - analytic| = %.3e\n", error);
  EXPECT_LE(error, 1e-12 * maxAbs(expected));
}

// Beyond quadratics the scheme has its O(h^2) truncation error, and its exact
// value tells that it is the central difference with the step of each column:
// (sin(x + h) - sin(x - h)) / (2h) = cos(x) sin(h) / h. Dyadic x and h make the
// abscissae exact, so only the rounding of sin (~eps / h <= 4e-15) remains;
// we assert 2e-14, while the truncation error itself is ~1e-3.
TEST(NumericsJacobian, SineHasCentralDifferenceTruncation) {
  const VectorMap f = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return vec({std::sin(x[0]), std::sin(2 * x[1])});
  };
  const double x0 = 0.75, x1 = 0.5, h0 = 0.125, h1 = 0.0625;
  const JacobianResult r = centralDifferenceJacobian(f, vec({x0, x1}), vec({h0, h1}));
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_NEAR(r.jacobian(0, 0), std::cos(x0) * std::sin(h0) / h0, 2e-14);
  EXPECT_NEAR(r.jacobian(1, 1), 2 * std::cos(2 * x1) * std::sin(2 * h1) / (2 * h1), 2e-14);
  EXPECT_EQ(r.jacobian(0, 1), 0.0);
  EXPECT_EQ(r.jacobian(1, 0), 0.0);
  EXPECT_GT(std::fabs(r.jacobian(0, 0) - std::cos(x0)), 1e-3);  // the truncation error is really there
}

TEST(NumericsJacobian, FailingMapNamesColumnAndSide) {
  // "Falls" when x_1 > 1.05 or x_2 < -0.05, or returns NaN when x_0 > 0.05.
  const VectorMap f = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    if (x[1] > 1.05 || x[2] < -0.05) return std::nullopt;
    if (x[0] > 0.05) return vec({std::nan(""), 0.0, 0.0});
    return Eigen::VectorXd(2 * x);
  };
  const JacobianResult up = centralDifferenceJacobian(f, vec({0.0, 1.0, 0.0}), vec({0.01, 0.1, 0.01}));
  EXPECT_FALSE(up.ok);
  EXPECT_NE(up.failure.find("column 1, side +h"), std::string::npos) << up.failure;
  const JacobianResult down = centralDifferenceJacobian(f, vec({0.0, 1.0, 0.0}), vec({0.01, 0.01, 0.1}));
  EXPECT_FALSE(down.ok);
  EXPECT_NE(down.failure.find("column 2, side -h"), std::string::npos) << down.failure;
  const JacobianResult nan = centralDifferenceJacobian(f, vec({0.0, 1.0, 0.0}), vec({0.1, 0.01, 0.01}));
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.failure.find("column 0, side +h"), std::string::npos) << nan.failure;
  const JacobianResult fine = centralDifferenceJacobian(f, vec({0.0, 1.0, 0.0}), vec({0.01, 0.01, 0.01}));
  ASSERT_TRUE(fine.ok) << fine.failure;
  EXPECT_LE(maxAbs(fine.jacobian - 2 * Eigen::Matrix3d::Identity()), 1e-13);  // eps * 2 / 0.01 ~ 4e-14
}

// dF/du of f(x, u) = [x_0 u + 2, x_1 u^2 - u] is [x_0, 2 x_1 u - 1], exact for
// a quadratic in u; rounding ~ eps * |f| / h ~ 1e-15 for h = 0.25.
TEST(NumericsJacobian, InputColumn) {
  const InputMap f = [](const Eigen::VectorXd& x, double u) -> std::optional<Eigen::VectorXd> {
    if (u > 1.0) return std::nullopt;
    return vec({x[0] * u + 2, x[1] * u * u - u});
  };
  const Eigen::VectorXd x = vec({1.5, -0.8});
  const std::optional<Eigen::VectorXd> b = centralDifferenceInput(f, x, 0.3, 0.25);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR((*b)[0], 1.5, 1e-14);
  EXPECT_NEAR((*b)[1], 2 * -0.8 * 0.3 - 1, 1e-14);
  EXPECT_FALSE(centralDifferenceInput(f, x, 0.9, 0.25).has_value());  // u + h beyond the valid range
  EXPECT_THROW(centralDifferenceInput(f, x, 0.3, 0.0), std::invalid_argument);
}

TEST(NumericsJacobian, BadStepsThrow) {
  const VectorMap f = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> { return x; };
  EXPECT_THROW(centralDifferenceJacobian(f, vec({1, 2}), vec({0.1})), std::invalid_argument);
  EXPECT_THROW(centralDifferenceJacobian(f, vec({1, 2}), vec({0.1, 0.0})), std::invalid_argument);
  EXPECT_THROW(centralDifferenceJacobian(f, vec({1, 2}), vec({0.1, -1})), std::invalid_argument);
  EXPECT_THROW(centralDifferenceJacobian(f, Eigen::VectorXd(), Eigen::VectorXd()), std::invalid_argument);
}

// --- Newton fixed points ------------------------------------------------------

// F(x) = x* + M d + N(d), d = x - x*, with N of second order in d: x* is a
// fixed point by construction and J(x*) = M, with an unstable eigenvalue
// (plain iteration x <- F(x) would diverge; Newton does not care).
TEST(NumericsFixedPoint, NonlinearMapConverges) {
  const Eigen::Vector3d star(1.0, -0.5, 2.0);
  Eigen::Matrix3d M;
  M << 1.3, 0.2, 0.0, -0.1, 0.6, 0.3, 0.2, 0.0, 0.8;
  const VectorMap f = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    const Eigen::VectorXd d = x - star;
    const Eigen::Vector3d n(0.3 * d[1] * d[1], 0.2 * std::sin(d[0]) * d[2],
                            0.1 * d[0] * d[1] + 0.05 * std::pow(d[2], 3));
    return Eigen::VectorXd(star + M * d + n);
  };
  NewtonSettings settings;
  settings.tolerance = 1e-12;
  const FixedPointResult r =
      findFixedPoint(f, star + Eigen::Vector3d(0.2, -0.15, 0.1), vec({1e-5, 1e-5, 1e-5}), settings);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_LE(r.residual, 1e-12);
  EXPECT_LE(r.iterations, 6);  // quadratic convergence from a 0.2 offset: ~5 steps
  // Near x*, G is linear to O(d^2) ~ 1e-24, so |x - x*| <= |(M - I)^{-1}|_inf (|G| + rounding of G ~ 1e-15).
  const double bound = (M - Eigen::Matrix3d::Identity()).inverse().cwiseAbs().rowwise().sum().maxCoeff() *
                       (r.residual + 1e-15);
  const double error = (r.x - star).cwiseAbs().maxCoeff();
  std::printf("[NumericsFixedPoint] nonlinear: %d iterations, residual %.3e, |x - x*| %.3e (bound %.3e)\n",
              r.iterations, r.residual, error, bound);
  EXPECT_LE(error, bound);
}

// A linear map with eigenvalue 1 along v: the fixed points are the line
// x* + s v. (J - I) is singular, and the minimum-norm step solves
// (M - I) dx = -(M - I)(x0 - x*) by dx = -(projection of x0 - x* onto v^perp),
// so one step lands on the orthogonal projection x* + v v^T (x0 - x*) / |v|^2:
// the component along the neutral direction is left alone.
TEST(NumericsFixedPoint, NeutralDirectionOfLinearMapIsLeftAlone) {
  Eigen::Matrix3d V;
  V << 1.0, 0.3, -0.2, 0.5, 1.0, 0.4, -0.3, 0.2, 1.0;
  const Eigen::Matrix3d M = V * Eigen::Vector3d(1.0, 0.5, -0.4).asDiagonal() * V.inverse();
  const Eigen::Vector3d star(0.2, 1.0, -0.7), v = V.col(0);
  const VectorMap f = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::VectorXd(star + M * (x - star));
  };
  const Eigen::Vector3d x0(1.0, 0.0, 0.5);
  const FixedPointResult r = findFixedPoint(f, x0, vec({1e-3, 1e-3, 1e-3}), NewtonSettings{});
  ASSERT_TRUE(r.converged) << r.failure;
  const Eigen::Vector3d expected = star + v * v.dot(x0 - star) / v.squaredNorm();
  const double error = (r.x - expected).cwiseAbs().maxCoeff();
  std::printf("[NumericsFixedPoint] neutral linear: %d iteration(s), |x - projection| %.3e\n", r.iterations,
              error);
  EXPECT_EQ(r.iterations, 1);
  // Rounding: the dropped singular value of (J - I) is ~eps/h ~ 1e-13 against
  // ~0.5 for the others, tilting the computed null space by ~1e-13 rad.
  EXPECT_LE(error, 1e-11);
}

// The brief's energy-like example: x_0 is unchanged by F, the rest contracts
// towards a point that depends on x_0. Fixed points: x_1 = 0.2 sin x_0,
// x_2 = (0.2 / 0.7) x_0 x_1, for every x_0.
TEST(NumericsFixedPoint, NeutralDirectionOfNonlinearMapConverges) {
  const VectorMap f = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return vec({x[0], 0.5 * x[1] + 0.1 * std::sin(x[0]), 0.3 * x[2] + 0.2 * x[0] * x[1]});
  };
  NewtonSettings settings;
  settings.tolerance = 1e-12;
  const Eigen::VectorXd x0 = vec({0.7, 1.0, -0.5});
  const FixedPointResult r = findFixedPoint(f, x0, vec({1e-5, 1e-5, 1e-5}), settings);
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_TRUE(r.x.allFinite());
  EXPECT_LE(r.residual, 1e-12);
  // Residual components 2 and 3 are 0.5 (0.2 sin x_0 - x_1) and
  // 0.7 ((0.2/0.7) x_0 x_1 - x_2): the closed form holds to 2 tolerances.
  EXPECT_NEAR(r.x[1], 0.2 * std::sin(r.x[0]), 2.0e-12 + 1e-15);
  EXPECT_NEAR(r.x[2], 0.2 / 0.7 * r.x[0] * r.x[1], 1.5e-12 + 1e-15);
  // No step along the neutral direction: with (J - I) exactly singular there
  // (the first row of J is exactly e_0^T), a step with a null-space component
  // would be of size |G| / rounding. A minimum-norm step is orthogonal to the
  // null vector (1, v_1, v_2) of (J - I), v_1 = 0.2 cos x_0,
  // v_2 = (0.2 x_1 + 0.2 x_0 v_1) / 0.7, so |dx_0| <= |(v_1, v_2)| |(dx_1, dx_2)|
  // (Cauchy-Schwarz). |(v_1, v_2)| is largest at the start (x_1 shrinks from
  // 1 towards 0.2 sin x_0) and the steps head the same way, so the net moves obey
  // the same bound.
  const double v1 = 0.2 * std::cos(x0[0]);
  const double v2 = (0.2 * x0[1] + 0.2 * x0[0] * v1) / 0.7;
  const double moved_neutral = std::fabs(r.x[0] - x0[0]);
  const double moved_rest = (r.x - x0).tail(2).norm();
  std::printf(
      "[NumericsFixedPoint] neutral nonlinear: %d iterations, x_0 %.6f -> %.6f, |dx_0| %.4f "
      "<= %.4f (|v| |(dx_1, dx_2)|)\n",
      r.iterations, x0[0], r.x[0], moved_neutral, std::hypot(v1, v2) * moved_rest);
  EXPECT_LE(moved_neutral, std::hypot(v1, v2) * moved_rest);
  EXPECT_LE(r.iterations, 6);
}

// G(x) = -atan(x): undamped Newton from x = 3 jumps to 3 - 10 atan(3) = -9.49,
// where this map fails (|x| > 5); without failure it would diverge (Newton
// on atan diverges for |x0| > 1.39). Halving the step makes it converge to
// the only fixed point, 0.
TEST(NumericsFixedPoint, BacktrackingOverFailuresAndOvershoot) {
  const VectorMap f = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    if (std::fabs(x[0]) > 5) return std::nullopt;
    return vec({x[0] - std::atan(x[0])});
  };
  NewtonSettings settings;
  settings.tolerance = 1e-12;
  const FixedPointResult r = findFixedPoint(f, vec({3.0}), vec({1e-6}), settings);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_LE(std::fabs(r.x[0]), 1e-12 * (1 + 1e-9));  // residual |atan x| = |x| (1 + O(x^2))
  std::printf("[NumericsFixedPoint] atan from 3: %d iterations, x = %.3e\n", r.iterations, r.x[0]);
}

TEST(NumericsFixedPoint, ReportsFailures) {
  const VectorMap never = [](const Eigen::VectorXd&) -> std::optional<Eigen::VectorXd> {
    return std::nullopt;
  };
  const FixedPointResult none = findFixedPoint(never, vec({1.0, 2.0}), vec({1e-4, 1e-4}), NewtonSettings{});
  EXPECT_FALSE(none.converged);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_TRUE(std::isnan(none.residual));
  EXPECT_NE(none.failure.find("initial point"), std::string::npos) << none.failure;

  // Defined only at x0 itself: the Jacobian's first column fails.
  const VectorMap only_here = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    if (x != vec({1.0, 2.0})) return std::nullopt;
    return vec({0.0, 0.0});
  };
  const FixedPointResult isolated =
      findFixedPoint(only_here, vec({1.0, 2.0}), vec({1e-4, 1e-4}), NewtonSettings{});
  EXPECT_FALSE(isolated.converged);
  EXPECT_NE(isolated.failure.find("Jacobian at iteration 0: column 0, side +h"), std::string::npos)
      << isolated.failure;

  // A translation has no fixed point and J - I = 0: the minimum-norm step is
  // zero and cannot decrease the residual 1.
  const VectorMap shift = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::VectorXd(x.array() + 1.0);
  };
  const FixedPointResult stuck = findFixedPoint(shift, vec({0.5, -0.5}), vec({1e-3, 1e-3}), NewtonSettings{});
  EXPECT_FALSE(stuck.converged);
  EXPECT_EQ(stuck.residual, 1.0);
  EXPECT_NE(stuck.failure.find("iteration 0: no step along the Newton direction"), std::string::npos)
      << stuck.failure;

  // Newton on x^3 = 2 from x = 2 needs ~5 steps to reach 1e-10; one is not enough.
  const VectorMap cubic = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return vec({x[0] - (x[0] * x[0] * x[0] - 2)});
  };
  NewtonSettings one;
  one.max_iterations = 1;
  const FixedPointResult short_run = findFixedPoint(cubic, vec({2.0}), vec({1e-5}), one);
  EXPECT_FALSE(short_run.converged);
  EXPECT_GT(short_run.residual, one.tolerance);
  EXPECT_NE(short_run.failure.find("not converged after 1 iterations"), std::string::npos)
      << short_run.failure;

  NewtonSettings bad;
  bad.rank_threshold = 1.0;
  EXPECT_THROW(findFixedPoint(cubic, vec({2.0}), vec({1e-5}), bad), std::invalid_argument);
}

// A contraction to x* plus a deterministic jump in [-a, a] that changes
// with the last bit of any coordinate, as an adaptive integrator's step
// sequence changes the map by its global error: no step can push the
// residual below about a, and the search converges at that noise floor,
// which it measures.
// The same jumps at 1e-3 are a kink, not noise: the search fails and says
// how rough the map is there.
std::optional<Eigen::VectorXd> noisyContraction(const Eigen::VectorXd& x, double a) {
  const Eigen::VectorXd star = vec({1.0, -2.0});
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &x[i], sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  }
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  const double jump = a * (2.0 * static_cast<double>(h >> 11) / 9007199254740992.0 - 1.0);
  Eigen::VectorXd next = star + 0.5 * (x - star);
  next[0] += jump;
  return next;
}

TEST(NumericsFixedPoint, ConvergesAtTheNoiseFloorOfARoughMap) {
  NewtonSettings tight;
  tight.tolerance = 1e-14;
  const double a = 1e-9;
  const VectorMap noisy = [&](const Eigen::VectorXd& x) { return noisyContraction(x, a); };
  const FixedPointResult r = findFixedPoint(noisy, vec({1.5, -1.0}), vec({1e-4, 1e-4}), tight);
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_FALSE(std::isnan(r.noise_floor));
  // The floor is what the jumps can change G = F - x by, 2a, plus the smooth
  // change over a move of 1e-12 (|J - I| <= 1); the residual is within it,
  // and the point within a / (1 - 0.5) of x* plus the residual's share.
  EXPECT_LE(r.noise_floor, 2 * a + 1e-12);
  EXPECT_LE(r.residual, r.noise_floor);
  EXPECT_LE((r.x - vec({1.0, -2.0})).cwiseAbs().maxCoeff(), 4 * a);

  const double kink = 1e-3;
  const VectorMap rough = [&](const Eigen::VectorXd& x) { return noisyContraction(x, kink); };
  const FixedPointResult k = findFixedPoint(rough, vec({1.5, -1.0}), vec({1e-4, 1e-4}), tight);
  EXPECT_FALSE(k.converged);
  EXPECT_TRUE(std::isnan(k.noise_floor));
  EXPECT_NE(k.failure.find("noise floor there"), std::string::npos) << k.failure;

  // A smooth map meets its tolerance and reports no noise floor.
  const VectorMap smooth = [&](const Eigen::VectorXd& x) { return noisyContraction(x, 0.0); };
  const FixedPointResult s = findFixedPoint(smooth, vec({1.5, -1.0}), vec({1e-4, 1e-4}), NewtonSettings{});
  EXPECT_TRUE(s.converged);
  EXPECT_TRUE(std::isnan(s.noise_floor));
}

// --- Eigenvalues --------------------------------------------------------------

// T diag(-0.95, R(0.9, 0.6), 0.5) T^-1 with R(r, th) = r [[cos, -sin], [sin, cos]],
// eigenvalues r e^{+-i th}. Backward-stable QR: error ~ eps |M| cond(T) ~ 1e-14.
TEST(NumericsEigen, RotationScalingPair) {
  const double r = 0.9, th = 0.6;
  Eigen::Matrix4d D = Eigen::Matrix4d::Zero();
  D(0, 0) = -0.95;
  D(1, 1) = D(2, 2) = r * std::cos(th);
  D(1, 2) = -r * std::sin(th);
  D(2, 1) = r * std::sin(th);
  D(3, 3) = 0.5;
  Eigen::Matrix4d T;
  T << 1.0, 0.2, -0.3, 0.1, 0.0, 1.0, 0.4, -0.2, 0.3, -0.1, 1.0, 0.2, 0.1, 0.2, 0.0, 1.0;
  const EigenSummary s = eigenvaluesOf(T * D * T.inverse());
  ASSERT_EQ(s.values.size(), 4u);
  const std::complex<double> expected[4] = {{-0.95, 0.0}, std::polar(r, th), std::polar(r, -th), {0.5, 0.0}};
  for (int i = 0; i < 4; ++i) EXPECT_LE(std::abs(s.values[i] - expected[i]), 1e-13) << "eigenvalue " << i;
  EXPECT_NEAR(s.lambda_max, 0.95, 1e-13);
}

// Equal magnitudes: 0.5, -0.5 and +-0.5i. Block-diagonal input is already in
// real Schur form, so the eigenvalues come out exact and the ties are real
// ties; two orderings of the blocks must sort to 0.5, 0.5i, -0.5i, -0.5.
TEST(NumericsEigen, TiesAreOrderedDeterministically) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 0) = -0.5;
  a(1, 2) = -0.5;
  a(2, 1) = 0.5;
  a(3, 3) = 0.5;
  Eigen::Matrix4d b = Eigen::Matrix4d::Zero();
  b(0, 1) = 0.5;
  b(1, 0) = -0.5;
  b(2, 2) = 0.5;
  b(3, 3) = -0.5;
  const std::complex<double> expected[4] = {{0.5, 0.0}, {0.0, 0.5}, {0.0, -0.5}, {-0.5, 0.0}};
  for (const Eigen::Matrix4d& m : {a, b}) {
    const EigenSummary s = eigenvaluesOf(m);
    ASSERT_EQ(s.values.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.values[i], expected[i]) << "eigenvalue " << i;
    EXPECT_EQ(s.lambda_max, 0.5);
  }
  EXPECT_THROW(eigenvaluesOf(Eigen::MatrixXd(2, 3)), std::invalid_argument);
}

// --- Discrete LQR -------------------------------------------------------------

// Scalar DARE p = q + a^2 p - a^2 b^2 p^2 / (r + b^2 p), multiplied out:
// b^2 p^2 + (r (1 - a^2) - q b^2) p - q r = 0, positive root.
TEST(NumericsLqr, ScalarMatchesClosedForm) {
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;
  const double beta = r * (1 - a * a) - q * b * b;
  const double p = (-beta + std::sqrt(beta * beta + 4 * b * b * q * r)) / (2 * b * b);
  const double k = a * b * p / (r + b * b * p);
  const LqrResult lqr =
      solveDiscreteLqr(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                       Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
  ASSERT_TRUE(lqr.converged) << lqr.failure;
  // The closed loop a - b k ~ 0.32 contracts the error by ~0.1 per iteration:
  // stopping at a relative change of 1e-13 leaves ~1e-14; the closed form
  // itself has no cancellation here (-beta > 0). Assert 1e-12 relative.
  EXPECT_NEAR(lqr.P(0, 0), p, 1e-12 * p);
  EXPECT_NEAR(lqr.K(0, 0), k, 1e-12 * k);
  EXPECT_NEAR(lqr.closed_loop.values[0].real(), a - b * k, 1e-12);
  std::printf("[NumericsLqr] scalar R > 0: p = %.15g, k = %.15g, %d iterations, |dp|/p = %.3e\n", p, k,
              lqr.iterations, std::fabs(lqr.P(0, 0) - p) / p);
}

// R = 0: the DARE reduces to b^2 p (p - q) = 0, p = q; K = a / b puts the
// closed-loop pole at 0 (dead-beat). From P = Q the first update already gives q.
TEST(NumericsLqr, ScalarZeroR) {
  const double a = 1.2, b = 0.5, q = 2.0;
  const LqrResult lqr =
      solveDiscreteLqr(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                       Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Zero(1, 1));
  ASSERT_TRUE(lqr.converged) << lqr.failure;
  EXPECT_NEAR(lqr.P(0, 0), q, 4 * kEps * q);
  EXPECT_NEAR(lqr.K(0, 0), a / b, 4 * kEps * a / b);
  EXPECT_LE(lqr.closed_loop.lambda_max, 4 * kEps * a);
  EXPECT_EQ(lqr.iterations, 1);
}

// A hopping-like pair for X = [dphi, dvx, dphidot] with gamma as the input:
// open-loop eigenvalues near 1, one of them unstable; W = diag(8, 1, 1) as in [P1] 3.1.2.
struct Plant {
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::Matrix3d Q;
};

Plant hoppingLikePlant() {
  Plant p;
  p.A << 1.02, 0.03, 0.12, 0.40, 0.97, 0.05, 0.25, 0.10, 0.95;
  p.B << 0.05, -0.2, 0.6;
  const Eigen::Matrix3d W = Eigen::Vector3d(8, 1, 1).asDiagonal();
  p.Q = W.transpose() * W;
  return p;
}

// sum_{k >= 0} x_k^T Q x_k + u_k^T R u_k along x_{k+1} = (A - B K) x_k,
// u_k = -K x_k, until the state has decayed by 1e-13 (the remaining tail is
// below 1e-26 of the first term). The closed loop must be stable.
double closedLoopCost(const Plant& p, const Eigen::MatrixXd& K, const Eigen::MatrixXd& R,
                      const Eigen::Vector3d& x0) {
  const Eigen::Matrix3d Acl = p.A - p.B * K;
  Eigen::Vector3d x = x0;
  double cost = 0;
  for (int k = 0; k < 1000000 && x.norm() > 1e-13 * x0.norm(); ++k) {
    const Eigen::VectorXd u = -K * x;
    cost += x.dot(p.Q * x) + u.dot(R * u);
    x = Acl * x;
  }
  return cost;
}

void checkThreeByThree(const Plant& p, const Eigen::MatrixXd& R, const char* label) {
  const LqrResult lqr = solveDiscreteLqr(p.A, p.B, p.Q, R);
  ASSERT_TRUE(lqr.converged) << lqr.failure;
  // Eq. 13 (with R), evaluated here with a plain inverse.
  const Eigen::MatrixXd& P = lqr.P;
  const Eigen::MatrixXd S = R + p.B.transpose() * P * p.B;
  const Eigen::MatrixXd rhs = p.Q + p.A.transpose() * (P - P * p.B * S.inverse() * p.B.transpose() * P) * p.A;
  const double residual = (P - rhs).norm() / P.norm();
  EXPECT_LE(residual, 1e-10);
  EXPECT_LE(maxAbs(P - P.transpose()), 0.0);
  EXPECT_LT(lqr.closed_loop.lambda_max, 1.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);

  // Optimality without the Riccati equation: the simulated cost from x0 is
  // x0^T P x0 (the value function), and any 1 % change of an entry of K
  // costs more. Sum rounding ~ (terms) eps ~ 1e-13, P error ~ residual /
  // (1 - rho^2): 1e-9 relative is a wide margin.
  const Eigen::Vector3d x0(0.1, -0.3, 0.5);
  const double value = x0.dot(P * x0);
  const double cost = closedLoopCost(p, lqr.K, R, x0);
  EXPECT_NEAR(cost, value, 1e-9 * value);
  double smallest_increase = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 3; ++j) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::MatrixXd K = lqr.K;
      K(0, j) *= 1 + sign * 0.01;
      ASSERT_LT(eigenvaluesOf(p.A - p.B * K).lambda_max, 1.0);  // the perturbed sum converges
      const double increase = (closedLoopCost(p, K, R, x0) - cost) / cost;
      smallest_increase = std::min(smallest_increase, increase);
      // The increase is quadratic in the perturbation; it must clear the
      // 1e-9 accuracy of the cost comparison above.
      EXPECT_GT(increase, 1e-9) << "K(0," << j << ") scaled by " << 1 + sign * 0.01;
    }
  }
  std::printf(
      "[NumericsLqr] 3x3 %s: %d iterations, residual %.3e (test's %.3e), lambda_max %.4f, "
      "|cost - x0'Px0|/cost %.3e, smallest relative cost increase for 1%% K changes %.3e\n",
      label, lqr.iterations, lqr.residual, residual, lqr.closed_loop.lambda_max,
      std::fabs(cost - value) / value, smallest_increase);
}

TEST(NumericsLqr, ThreeByThreeZeroR) {
  const Plant p = hoppingLikePlant();
  ASSERT_GT(eigenvaluesOf(p.A).lambda_max, 1.0);  // the example needs the controller
  checkThreeByThree(p, Eigen::MatrixXd::Zero(1, 1), "R = 0");
  // With R = 0, A - B K = (I - B (B^T P B)^{-1} B^T P) A and the bracket is a
  // rank-(n-1) projector: one closed-loop eigenvalue is 0 (to ~eps |A|).
  const LqrResult lqr = solveDiscreteLqr(p.A, p.B, p.Q, Eigen::MatrixXd::Zero(1, 1));
  EXPECT_LE(std::abs(lqr.closed_loop.values.back()), 1e-13);
}

TEST(NumericsLqr, ThreeByThreePositiveR) {
  checkThreeByThree(hoppingLikePlant(), Eigen::MatrixXd::Constant(1, 1, 0.5), "R = 0.5");
}

TEST(NumericsLqr, ReportsFailures) {
  // The unstable mode 2 is not reachable by B: P grows like 4^k until it overflows.
  const Eigen::Matrix2d A = Eigen::Vector2d(2.0, 0.5).asDiagonal();
  const Eigen::Vector2d B(0.0, 1.0);
  const LqrResult unstabilisable =
      solveDiscreteLqr(A, B, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Ones(1, 1));
  EXPECT_FALSE(unstabilisable.converged);
  EXPECT_NE(unstabilisable.failure.find("diverged"), std::string::npos) << unstabilisable.failure;
  // R = 0 and B = 0: R + B^T P B = 0.
  const LqrResult singular =
      solveDiscreteLqr(A, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Zero(1, 1));
  EXPECT_FALSE(singular.converged);
  EXPECT_NE(singular.failure.find("singular"), std::string::npos) << singular.failure;
  LqrSettings few;
  few.max_iterations = 2;
  const Plant p = hoppingLikePlant();
  const LqrResult stopped = solveDiscreteLqr(p.A, p.B, p.Q, Eigen::MatrixXd::Constant(1, 1, 0.5), few);
  EXPECT_FALSE(stopped.converged);
  EXPECT_EQ(stopped.iterations, 2);
  EXPECT_NE(stopped.failure.find("no convergence in 2 iterations"), std::string::npos) << stopped.failure;
}

TEST(NumericsLqr, BadInputThrows) {
  const Plant p = hoppingLikePlant();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Ones(1, 1);
  EXPECT_THROW(solveDiscreteLqr(p.A.topRows(2), p.B, p.Q, R), std::invalid_argument);
  EXPECT_THROW(solveDiscreteLqr(p.A, Eigen::Vector2d(1, 0), p.Q, R), std::invalid_argument);
  EXPECT_THROW(solveDiscreteLqr(p.A, p.B, Eigen::Matrix2d::Identity(), R), std::invalid_argument);
  EXPECT_THROW(solveDiscreteLqr(p.A, p.B, p.Q, Eigen::Matrix2d::Identity()), std::invalid_argument);
  Eigen::Matrix3d asymmetric = p.Q;
  asymmetric(0, 1) = 0.1;
  EXPECT_THROW(solveDiscreteLqr(p.A, p.B, asymmetric, R), std::invalid_argument);
  const Eigen::Matrix3d indefinite = Eigen::Vector3d(1, -1e-3, 1).asDiagonal();
  EXPECT_THROW(solveDiscreteLqr(p.A, p.B, indefinite, R), std::invalid_argument);
  EXPECT_THROW(solveDiscreteLqr(p.A, p.B, p.Q, -R), std::invalid_argument);
}

}  // namespace
}  // namespace vppsim
