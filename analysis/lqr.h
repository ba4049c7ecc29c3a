// Discrete infinite-horizon LQR for the event-based VPP control of [P1]
// 2.3.3 (VPPC-LQR): X_{k+1} = A X_k + B u_k (eq. 9), u_k = -K X_k (eq. 10),
// minimising J = sum_k X_k^T Q X_k + u_k^T R u_k (eq. 11), Q = W^T W.
// Eqs. 12-13 are the R = 0 case of what is solved here:
//   P = Q + A^T (P - P B (R + B^T P B)^{-1} B^T P) A        (DARE, eq. 13 with R)
//   K = (R + B^T P B)^{-1} B^T P A                          (eq. 12 with R)
//
// Method: the Riccati difference equation iterated from P = Q, i.e. the
// finite-horizon cost-to-go run backwards until it stops changing. Chosen
// over the structure-preserving doubling algorithm because doubling needs
// B R^{-1} B^T, and [P1] uses R = 0; the iteration needs only
// R + B^T P B to be invertible (for R = 0: B of full column rank and Q
// positive definite on its range, as for W = diag(8, 1, 1)). The price is
// linear convergence, the error shrinking per iteration by about
// rho(A - B K)^2 for the final closed loop: the hopping-like 3x3 example of
// tests/test_numerics.cpp (rho = 0.94) takes 214 iterations with R = 0,
// a scalar one with rho = 0.32 takes 14.
//
// Assumptions: (A, B) stabilisable and (A, W) detectable, so that the
// iteration from P = Q converges to the stabilising solution; otherwise the
// result reports the failure (P diverges or the closed loop is not stable).
#pragma once

#include <Eigen/Dense>

#include <limits>
#include <string>

#include "analysis/finite_difference.h"

namespace vppsim {

struct LqrSettings {
  double tolerance = 1e-13;  // relative change of P between iterations
  int max_iterations = 100000;
};

struct LqrResult {
  bool converged = false;
  Eigen::MatrixXd K;   // m x n, u = -K x (eq. 10); eq. 12 when R = 0
  Eigen::MatrixXd P;   // n x n, symmetric, solution of the DARE (eq. 13 with R)
  int iterations = 0;  // Riccati updates performed
  // || P - (Q + A^T (P - P B (R + B^T P B)^{-1} B^T P) A) ||_F / ||P||_F
  // (absolute when P = 0).
  double residual = std::numeric_limits<double>::quiet_NaN();
  EigenSummary closed_loop;  // eigenvalues of A - B K
  std::string failure;
};

// A n x n, B n x m, Q = W^T W n x n symmetric PSD, R m x m symmetric PSD
// (R = 0 works). Converged when the relative change of P falls below
// settings.tolerance, the residual of eq. 13 is <= 1e-10 and every
// closed-loop eigenvalue has magnitude < 1. Throws std::invalid_argument on
// mismatched sizes, non-finite entries, non-symmetric or indefinite Q or R
// (both to a relative rounding tolerance of 1e-12), or bad settings; reports
// (does not throw) R + B^T P B becoming singular, P diverging, or no
// convergence within max_iterations.
LqrResult solveDiscreteLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R, const LqrSettings& settings = {});

}  // namespace vppsim
