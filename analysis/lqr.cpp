// Discrete LQR by the Riccati difference iteration ([P1] eqs. 10-13 with
// R >= 0); see lqr.h.
#include "analysis/lqr.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace vppsim {
namespace {

// Relative rounding tolerance for symmetry and semi-definiteness of Q and R.
constexpr double kShapeTolerance = 1e-12;
// Below this reciprocal condition number R + B^T P B is treated as singular:
// K = (R + B^T P B)^{-1} B^T P A would keep fewer than ~4 correct digits.
constexpr double kMinRcond = 1e-12;
// Largest relative residual of eq. 13 accepted as converged.
constexpr double kMaxResidual = 1e-10;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string sizeText(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

// Throws unless m is symmetric and positive semi-definite to rounding.
void checkSymmetricPsd(const char* name, const Eigen::MatrixXd& m) {
  const double scale = m.cwiseAbs().maxCoeff();
  const double asymmetry = (m - m.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > kShapeTolerance * scale)
    throw std::invalid_argument(std::string("solveDiscreteLqr: ") + name + " is not symmetric (max |" + name +
                                " - " + name + "^T| = " + number(asymmetry) + ")");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  const double lowest = eig.eigenvalues().minCoeff();
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  if (lowest < -kShapeTolerance * largest)
    throw std::invalid_argument(std::string("solveDiscreteLqr: ") + name +
                                " is not positive semi-definite (smallest eigenvalue " + number(lowest) +
                                ")");
}

// The factorisation of S = R + B^T P B, or nullopt when S is (nearly) singular.
std::optional<Eigen::LDLT<Eigen::MatrixXd>> factorGain(const Eigen::MatrixXd& B, const Eigen::MatrixXd& R,
                                                       const Eigen::MatrixXd& P, double& rcond) {
  Eigen::LDLT<Eigen::MatrixXd> ldlt(R + B.transpose() * P * B);
  rcond = ldlt.info() == Eigen::Success ? ldlt.rcond() : 0.0;
  if (!(rcond > kMinRcond)) return std::nullopt;
  return ldlt;
}

// Q + A^T (P - P B S^{-1} B^T P) A, symmetrised so rounding does not let P
// drift away from symmetry over many iterations.
Eigen::MatrixXd riccatiUpdate(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& P, const Eigen::LDLT<Eigen::MatrixXd>& S) {
  const Eigen::MatrixXd PB = P * B;
  const Eigen::MatrixXd next = Q + A.transpose() * (P - PB * S.solve(PB.transpose())) * A;
  return 0.5 * (next + next.transpose());
}

void validateLqrInputs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const LqrSettings& settings) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0 || A.cols() != n)
    throw std::invalid_argument("solveDiscreteLqr: A must be non-empty square, is " + sizeText(A));
  if (B.rows() != n || m == 0)
    throw std::invalid_argument("solveDiscreteLqr: B must be " + std::to_string(n) + " x m with m >= 1, is " +
                                sizeText(B));
  if (Q.rows() != n || Q.cols() != n)
    throw std::invalid_argument("solveDiscreteLqr: Q must be " + std::to_string(n) + " x " +
                                std::to_string(n) + ", is " + sizeText(Q));
  if (R.rows() != m || R.cols() != m)
    throw std::invalid_argument("solveDiscreteLqr: R must be " + std::to_string(m) + " x " +
                                std::to_string(m) + ", is " + sizeText(R));
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
    throw std::invalid_argument("solveDiscreteLqr: non-finite entry in A, B, Q or R");
  checkSymmetricPsd("Q", Q);
  checkSymmetricPsd("R", R);
  if (!(settings.tolerance >= 0))
    throw std::invalid_argument("solveDiscreteLqr: tolerance = " + number(settings.tolerance) +
                                ", must be >= 0");
  if (settings.max_iterations < 1)
    throw std::invalid_argument(
        "solveDiscreteLqr: max_iterations = " + std::to_string(settings.max_iterations) + ", must be >= 1");
}

void markSingular(LqrResult& result, double rcond) {
  result.failure = "R + B^T P B is singular at iteration " + std::to_string(result.iterations) +
                   " (reciprocal condition number " + number(rcond) + ")";
}

// The Riccati iteration from result.P until it settles or max_iterations;
// false (result.failure set) when it broke down. `settled` and the last
// `change` say how it ended.
bool iterateRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Qs,
                    const Eigen::MatrixXd& Rs, const LqrSettings& settings, LqrResult& result, double& rcond,
                    bool& settled, double& change) {
  while (result.iterations < settings.max_iterations) {
    const std::optional<Eigen::LDLT<Eigen::MatrixXd>> S = factorGain(B, Rs, result.P, rcond);
    if (!S) {
      markSingular(result, rcond);
      return false;
    }
    Eigen::MatrixXd next = riccatiUpdate(A, B, Qs, result.P, *S);
    ++result.iterations;
    if (!next.allFinite()) {
      result.failure =
          "P diverged at iteration " + std::to_string(result.iterations) + " (is (A, B) stabilisable?)";
      return false;
    }
    // stableNorm: a diverging P passes 1e154 long before it overflows, and
    // norm() (sqrt of the sum of squares) would turn both sides into inf.
    change = (next - result.P).stableNorm();
    result.P = std::move(next);
    if (change <= settings.tolerance * result.P.stableNorm()) {
      settled = true;
      break;
    }
  }
  return true;
}

// converged, or the failure: no convergence, a large residual or an
// unstable closed loop.
void judgeLqr(LqrResult& result, bool settled, double change, double p_norm) {
  if (!settled)
    result.failure = "no convergence in " + std::to_string(result.iterations) +
                     " iterations (relative change " + number(p_norm > 0 ? change / p_norm : change) + ")";
  else if (!(result.residual <= kMaxResidual))
    result.failure =
        "residual of the Riccati equation " + number(result.residual) + " > " + number(kMaxResidual);
  else if (!(result.closed_loop.lambda_max < 1))
    result.failure = "closed loop not stable: max |eig(A - B K)| = " + number(result.closed_loop.lambda_max) +
                     " (is (A, W) detectable?)";
  else
    result.converged = true;
}

}  // namespace

LqrResult solveDiscreteLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R, const LqrSettings& settings) {
  validateLqrInputs(A, B, Q, R, settings);
  const Eigen::MatrixXd Qs = 0.5 * (Q + Q.transpose());
  const Eigen::MatrixXd Rs = 0.5 * (R + R.transpose());

  LqrResult result;
  result.P = Qs;
  double rcond = 0;
  bool settled = false;
  double change = 0;
  if (!iterateRiccati(A, B, Qs, Rs, settings, result, rcond, settled, change)) return result;

  const std::optional<Eigen::LDLT<Eigen::MatrixXd>> S = factorGain(B, Rs, result.P, rcond);
  if (!S) {
    markSingular(result, rcond);
    return result;
  }
  result.K = S->solve(B.transpose() * result.P * A);
  const double p_norm = result.P.stableNorm();
  const double absolute = (result.P - riccatiUpdate(A, B, Qs, result.P, *S)).stableNorm();
  result.residual = p_norm > 0 ? absolute / p_norm : absolute;
  result.closed_loop = eigenvaluesOf(A - B * result.K);
  judgeLqr(result, settled, change, p_norm);
  return result;
}

}  // namespace vppsim
