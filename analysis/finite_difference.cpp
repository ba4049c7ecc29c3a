// Central-difference Jacobians, Newton fixed-point search and eigenvalue
// summaries for the apex-map analyses ([P1] 2.2.2, eqs. 5-6); see
// finite_difference.h.
#include "analysis/finite_difference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vppsim {
namespace {

// Every evaluation of the map goes through here: a non-finite result is a
// failure like nullopt, because it cannot be differenced or compared.
template <class Map, class... Args>
std::optional<Eigen::VectorXd> evaluate(const Map& f, const Args&... args) {
  std::optional<Eigen::VectorXd> y = f(args...);
  if (y && !y->allFinite()) return std::nullopt;
  return y;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
  return s + "]";
}

void checkSteps(const char* who, const Eigen::VectorXd& x, const Eigen::VectorXd& steps) {
  if (x.size() == 0) throw std::invalid_argument(std::string(who) + ": empty point x");
  if (!x.allFinite())
    throw std::invalid_argument(std::string(who) + ": non-finite point x = " + vectorText(x));
  if (steps.size() != x.size())
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(steps.size()) + " steps for " +
                                std::to_string(x.size()) + " coordinates");
  for (Eigen::Index j = 0; j < steps.size(); ++j)
    if (!(steps[j] > 0) || !std::isfinite(steps[j]))
      throw std::invalid_argument(std::string(who) + ": step " + std::to_string(j) + " = " +
                                  number(steps[j]) + ", must be finite and > 0");
}

double maxAbs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

JacobianResult centralDifferenceJacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                         const Eigen::VectorXd& steps) {
  checkSteps("centralDifferenceJacobian", x, steps);
  const Eigen::Index n = x.size();
  JacobianResult result;
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += steps[j];
    minus[j] -= steps[j];
    // A step below the resolution of x_j (1e-20 at x_j = 1.125) leaves both
    // points at x, and the quotient 0 / 0: a failure, not a NaN column.
    if (plus[j] == minus[j]) {
      result.failure = "column " + std::to_string(j) + ": the step h_" + std::to_string(j) + " = " +
                       number(steps[j]) + " is below the resolution of x_" + std::to_string(j) + " = " +
                       number(x[j]) + " (x + h and x - h round to x)";
      return result;
    }
    const std::optional<Eigen::VectorXd> f_plus = evaluate(f, plus);
    if (!f_plus) {
      result.failure = "column " + std::to_string(j) + ", side +h: map failed at x + h_" + std::to_string(j) +
                       " e_" + std::to_string(j) + " = " + vectorText(plus);
      return result;
    }
    const std::optional<Eigen::VectorXd> f_minus = evaluate(f, minus);
    if (!f_minus) {
      result.failure = "column " + std::to_string(j) + ", side -h: map failed at x - h_" + std::to_string(j) +
                       " e_" + std::to_string(j) + " = " + vectorText(minus);
      return result;
    }
    if (j == 0) result.jacobian.resize(f_plus->size(), n);
    if (f_plus->size() != result.jacobian.rows() || f_minus->size() != result.jacobian.rows())
      throw std::invalid_argument("centralDifferenceJacobian: the map returned vectors of different sizes (" +
                                  std::to_string(result.jacobian.rows()) + ", " +
                                  std::to_string(f_plus->size()) + ", " + std::to_string(f_minus->size()) +
                                  ")");
    // Divide by the step actually taken: x_j + h_j is rounded, and for a
    // linear or quadratic map this keeps the column exact to the rounding of f.
    result.jacobian.col(j) = (*f_plus - *f_minus) / (plus[j] - minus[j]);
    if (!result.jacobian.col(j).allFinite()) {
      result.failure = "column " + std::to_string(j) + ": non-finite difference quotient with step h_" +
                       std::to_string(j) + " = " + number(steps[j]);
      return result;
    }
  }
  result.ok = true;
  return result;
}

std::optional<Eigen::VectorXd> centralDifferenceInput(const InputMap& f, const Eigen::VectorXd& x, double u,
                                                      double h) {
  if (!(h > 0) || !std::isfinite(h))
    throw std::invalid_argument("centralDifferenceInput: step h = " + number(h) + ", must be finite and > 0");
  if (!std::isfinite(u)) throw std::invalid_argument("centralDifferenceInput: non-finite input u");
  const double u_plus = u + h, u_minus = u - h;
  const std::optional<Eigen::VectorXd> f_plus = evaluate(f, x, u_plus);
  if (!f_plus) return std::nullopt;
  const std::optional<Eigen::VectorXd> f_minus = evaluate(f, x, u_minus);
  if (!f_minus) return std::nullopt;
  if (f_plus->size() != f_minus->size())
    throw std::invalid_argument("centralDifferenceInput: the map returned vectors of sizes " +
                                std::to_string(f_plus->size()) + " and " + std::to_string(f_minus->size()));
  return Eigen::VectorXd((*f_plus - *f_minus) / (u_plus - u_minus));
}

namespace {
// Step halvings the line search of findFixedPoint tries.
constexpr int kMaxHalvings = 10;
// The noise floor measurement's moves, relative to the difference steps
// (1e-4: moves of 1e-12, whose smooth effect on F is of that order), and
// the largest noise a converged search may stop at (a map rougher than this
// has a kink, not integration noise).
constexpr double kNoiseMove = 1e-8;
constexpr double kMaxNoiseFloor = 1e-6;

void validateNewton(const Eigen::VectorXd& x0, const Eigen::VectorXd& steps, const NewtonSettings& settings) {
  checkSteps("findFixedPoint", x0, steps);
  if (!(settings.tolerance >= 0))
    throw std::invalid_argument("findFixedPoint: tolerance = " + number(settings.tolerance) +
                                ", must be >= 0");
  if (settings.max_iterations < 0)
    throw std::invalid_argument(
        "findFixedPoint: max_iterations = " + std::to_string(settings.max_iterations) + ", must be >= 0");
  if (!(settings.rank_threshold >= 0 && settings.rank_threshold < 1))
    throw std::invalid_argument("findFixedPoint: rank_threshold = " + number(settings.rank_threshold) +
                                ", must be in [0, 1)");
}

// The Newton step at result.x, where the map gives fx; nullopt (result.failure
// set) when the Jacobian fails.
std::optional<Eigen::VectorXd> newtonStep(const VectorMap& f, const Eigen::VectorXd& fx,
                                          const Eigen::VectorXd& steps, const NewtonSettings& settings,
                                          FixedPointResult& result) {
  const Eigen::Index n = result.x.size();
  const Eigen::VectorXd g = fx - result.x;
  const JacobianResult jac = centralDifferenceJacobian(f, result.x, steps);
  if (!jac.ok) {
    result.failure = "Jacobian at iteration " + std::to_string(result.iterations) + ": " + jac.failure;
    return std::nullopt;
  }
  if (jac.jacobian.rows() != n)
    throw std::invalid_argument("findFixedPoint: the map returned vectors of different sizes");
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(settings.rank_threshold);  // before compute: the rank fixes the decomposition
  cod.compute(jac.jacobian - Eigen::MatrixXd::Identity(n, n));
  return Eigen::VectorXd(cod.solve(-g));
}

// Takes the longest of dx, dx/2, ... (kMaxHalvings halvings) that lowers
// the residual, into result.x and fx; false when none does.
bool lineSearch(const VectorMap& f, const Eigen::VectorXd& dx, FixedPointResult& result,
                Eigen::VectorXd& fx) {
  const Eigen::Index n = result.x.size();
  bool accepted = false;
  double alpha = 1.0;
  for (int halving = 0; halving <= kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
    const Eigen::VectorXd trial = result.x + alpha * dx;
    const std::optional<Eigen::VectorXd> f_trial = evaluate(f, trial);
    if (!f_trial) continue;
    if (f_trial->size() != n)
      throw std::invalid_argument("findFixedPoint: the map returned vectors of different sizes");
    const double trial_residual = maxAbs(*f_trial - trial);
    if (trial_residual < result.residual) {
      result.x = trial;
      fx = *f_trial;
      result.residual = trial_residual;
      accepted = true;
    }
  }
  return accepted;
}

// The largest change of F - x over moves of each component by +-kNoiseMove
// of its step (see findFixedPoint); NaN when the map fails at one of them.
double noiseFloor(const VectorMap& f, const Eigen::VectorXd& x, const Eigen::VectorXd& fx,
                  const Eigen::VectorXd& steps) {
  const Eigen::VectorXd g = fx - x;
  double noise = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    for (const double side : {1.0, -1.0}) {
      Eigen::VectorXd moved = x;
      moved[i] += side * kNoiseMove * steps[i];
      const std::optional<Eigen::VectorXd> f_moved = evaluate(f, moved);
      if (!f_moved || f_moved->size() != x.size()) return std::numeric_limits<double>::quiet_NaN();
      noise = std::max(noise, maxAbs((*f_moved - moved) - g));
    }
  return noise;
}
}  // namespace

FixedPointResult findFixedPoint(const VectorMap& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& steps,
                                const NewtonSettings& settings) {
  validateNewton(x0, steps, settings);
  const Eigen::Index n = x0.size();

  FixedPointResult result;
  result.x = x0;
  const std::optional<Eigen::VectorXd> f0 = evaluate(f, x0);
  if (!f0) {
    result.failure = "map failed at the initial point x0 = " + vectorText(x0);
    return result;
  }
  if (f0->size() != n)
    throw std::invalid_argument("findFixedPoint: the map returned " + std::to_string(f0->size()) +
                                " values for " + std::to_string(n) + " coordinates");
  Eigen::VectorXd fx = *f0;
  result.residual = maxAbs(fx - x0);

  while (result.residual > settings.tolerance) {
    if (result.iterations == settings.max_iterations) {
      result.failure = "not converged after " + std::to_string(result.iterations) + " iterations: residual " +
                       number(result.residual) + " > tolerance " + number(settings.tolerance);
      return result;
    }
    const std::optional<Eigen::VectorXd> dx = newtonStep(f, fx, steps, settings, result);
    if (!dx) return result;
    if (!lineSearch(f, *dx, result, fx)) {
      const double noise = noiseFloor(f, result.x, fx, steps);
      if (noise <= kMaxNoiseFloor && result.residual <= noise) {
        result.noise_floor = noise;
        break;
      }
      result.failure = "iteration " + std::to_string(result.iterations) +
                       ": no step along the Newton direction (" + std::to_string(kMaxHalvings) +
                       " halvings) decreased the residual " + number(result.residual) +
                       " or kept the map from failing" +
                       (std::isnan(noise) ? std::string() : " (the map's noise floor there: " + number(noise) + ")");
      return result;
    }
    ++result.iterations;
  }
  result.converged = true;
  return result;
}

EigenSummary eigenvaluesOf(const Eigen::MatrixXd& m) {
  if (m.size() == 0 || m.rows() != m.cols())
    throw std::invalid_argument("eigenvaluesOf: needs a non-empty square matrix, got " +
                                std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  if (!m.allFinite()) throw std::invalid_argument("eigenvaluesOf: non-finite matrix entry");
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("eigenvaluesOf: the real Schur iteration did not converge");
  EigenSummary summary;
  const Eigen::VectorXcd& values = solver.eigenvalues();
  summary.values.assign(values.data(), values.data() + values.size());
  std::sort(summary.values.begin(), summary.values.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) {
              const double ma = std::abs(a), mb = std::abs(b);
              if (ma != mb) return ma > mb;
              if (a.real() != b.real()) return a.real() > b.real();
              return a.imag() > b.imag();
            });
  summary.lambda_max = std::abs(summary.values.front());
  return summary;
}

}  // namespace vppsim
