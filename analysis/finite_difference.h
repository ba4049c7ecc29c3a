// Generic numerics of the apex-map analyses of [P1] 2.2.2 and 2.3.3, on Eigen
// vectors (nothing here knows about Simbody):
//  - central-difference Jacobians: A = dF/dS (eq. 5) and B = dF/dgamma
//    (eq. 6) of the apex return map S_{k+1} = F(S_k) (2.2.2, "A is evaluated
//    numerically");
//  - a Newton search for fixed points S* = F(S*) (2.2.2);
//  - eigenvalues and lambda_max = max_j |lambda_j| (2.2.2, the asymptotic
//    stability condition lambda_max < 1).
//
// Assumptions: a map may fail at some points (the hopper fell, no touchdown),
// reported as std::nullopt; a result with a non-finite entry is treated as a
// failure too, since it cannot be differenced. Central differences have
// truncation error O(h^2) f''' and are exact (up to rounding) for maps that
// are at most quadratic; the caller picks steps h_j that balance this against
// the integration noise of F (rounding error ~ noise / h).
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace vppsim {

// A map R^n -> R^n that may fail at some points (the hopper fell): nullopt.
using VectorMap = std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd&)>;

struct JacobianResult {
  bool ok = false;
  Eigen::MatrixXd jacobian;  // df_i/dx_j
  std::string failure;       // which column and which side failed, when !ok
};

// Central differences, column j: (f(x + h_j e_j) - f(x - h_j e_j)) / (2 h_j),
// with 2 h_j taken as the difference of the two rounded abscissae, so a
// linear or quadratic map gives its Jacobian to the rounding of f.
// steps.size() == x.size(), all > 0. f may map to R^m with m != n (the
// Jacobian is then m x n), but every evaluation must return the same size.
// Throws std::invalid_argument on empty x, bad steps or inconsistent sizes;
// a failing evaluation, a step below the resolution of x_j (x_j + h_j and
// x_j - h_j round to the same number) and a non-finite column are reported
// in failure, not thrown.
JacobianResult centralDifferenceJacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                         const Eigen::VectorXd& steps);

// Same with an extra input u (for B = dF/du of eq. 6): column of dF/du at
// (x, u) by central difference with step h > 0. nullopt when f fails (or is
// non-finite) at u + h or u - h; throws std::invalid_argument on bad h or
// results of different sizes.
using InputMap = std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd& x, double u)>;
std::optional<Eigen::VectorXd> centralDifferenceInput(const InputMap& f, const Eigen::VectorXd& x, double u,
                                                      double h);

struct NewtonSettings {
  double tolerance = 1e-10;  // converged when max_i |F(x)_i - x_i| <= tolerance
  int max_iterations = 20;
  double rank_threshold = 1e-8;  // singular values of (J - I) below this (relative) are treated as zero
};

struct FixedPointResult {
  bool converged = false;
  Eigen::VectorXd x;                                           // best point found
  double residual = std::numeric_limits<double>::quiet_NaN();  // max |F(x) - x|
  int iterations = 0;                                          // Newton steps taken
  std::string failure;                                         // why not converged
  // Set when the search stopped above the tolerance at the map's own noise
  // floor (below): the largest change of F - x over 2n tiny moves of x.
  double noise_floor = std::numeric_limits<double>::quiet_NaN();
};

// Newton iteration on G(x) = F(x) - x = 0 with the Jacobian by central
// differences (steps as above). Each step solves (J - I) dx = -G by
// minimum-norm least squares (Eigen CompleteOrthogonalDecomposition; the
// rank threshold is applied, relative to the largest, to the pivots of its
// column-pivoted QR, which track the singular values), so a neutral direction
// (eigenvalue 1 of J, e.g. the energy of an undamped runner without height
// control) does not make it fail: the step has no component along the null
// space of (J - I) and leaves that direction alone. Backtracking: the step is
// halved (up to 10 times) while F fails or the residual does not decrease.
// A map integrated by an adaptive stepper is not smooth below its global
// integration error: a different accepted step sequence (one more step, a
// rejection) moves F by that error for an arbitrarily small change of x
// (measured: 3e-9 in an XTSLIP apex rate for a change of 1e-12 at accuracy
// 1e-10). Where no step decreases the residual, the search measures that
// noise at x, the largest change of F(x) - x when one component moves by
// +-1e-8 of its difference step (a smooth change far below it), and converges
// at x if the residual is within that noise and the noise below
// kMaxNoiseFloor: no point can be told apart from x by the map.
// FixedPointResult::noise_floor says so.
// Throws std::invalid_argument on bad sizes or settings; every failure of the
// iteration itself is reported in failure.
FixedPointResult findFixedPoint(const VectorMap& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& steps,
                                const NewtonSettings& settings);

struct EigenSummary {
  // Sorted by magnitude, largest first (ties: by real part, then imaginary
  // part, descending — deterministic).
  std::vector<std::complex<double>> values;
  double lambda_max = std::numeric_limits<double>::quiet_NaN();  // max_j |lambda_j| ([P1] 2.2.2)
};

// Eigenvalues of a real square matrix (Eigen::EigenSolver, real Schur form).
// Throws std::invalid_argument for an empty, non-square or non-finite matrix.
EigenSummary eigenvaluesOf(const Eigen::MatrixXd& m);

}  // namespace vppsim
