// Fixed point, Jacobian and eigenvalues of the apex map; see stability.h.
#include "analysis/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vppsim {

Eigen::VectorXd defaultJacobianSteps(std::size_t n) {
  return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), 1e-4);
}

VectorMap vectorMapOf(const ApexMap& map) {
  return [&map](const Eigen::VectorXd& s) -> std::optional<Eigen::VectorXd> {
    const ApexStep step = map(s);
    if (!step.ok) return std::nullopt;
    return step.next;
  };
}

NewtonSettings newtonSettingsFor(const ApexMap& map, NewtonSettings requested) {
  requested.tolerance = std::max(requested.tolerance, 10 * map.settings().accuracy);
  return requested;
}

namespace {
// One component held at its start value: the map's vectors with and
// without it.
struct HeldComponent {
  const Eigen::VectorXd& start;
  Eigen::Index n, h;

  Eigen::VectorXd embed(const Eigen::VectorXd& z) const {
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0, k = 0; i < n; ++i) x[i] = i == h ? start[h] : z[k++];
    return x;
  }
  Eigen::VectorXd reduce(const Eigen::VectorXd& x) const {
    Eigen::VectorXd z(n - 1);
    for (Eigen::Index i = 0, k = 0; i < n; ++i)
      if (i != h) z[k++] = x[i];
    return z;
  }
};

// Newton on the other components, the held one fixed at its start value;
// false (r.failure says why) when there is no periodic gait there.
bool refineHolding(const ApexMap& map, const VectorMap& f, const Eigen::VectorXd& start,
                   const StabilitySettings& settings, StabilityResult& r) {
  const Eigen::Index n = start.size(), h = settings.hold;
  if (h >= n) throw std::invalid_argument("stability: held component out of range");
  const HeldComponent held{start, n, h};
  const VectorMap reduced = [&](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> {
    const std::optional<Eigen::VectorXd> next = f(held.embed(z));
    if (!next) return std::nullopt;
    return held.reduce(*next);
  };
  const FixedPointResult fp = findFixedPoint(reduced, held.reduce(start), held.reduce(r.steps),
                                             newtonSettingsFor(map, settings.newton));
  r.refined = true;
  r.newton_iterations = fp.iterations;
  r.noise_floor = fp.noise_floor;
  r.fixed_point = held.embed(fp.x);
  // A search that stalls just above the tolerance (a non-smooth map, e.g.
  // the kinks of passive hip springs) still shows whether the held
  // component drifts.
  constexpr double kStalledResidual = 1e-6;
  if (!fp.converged && !(fp.residual < kStalledResidual)) {
    r.failure = "no fixed point with " + r.components[static_cast<std::size_t>(h)] +
                " held found by Newton iteration: " + fp.failure;
    return false;
  }
  const std::optional<Eigen::VectorXd> next = f(r.fixed_point);
  if (!next) {
    r.failure = "the fixed point found does not complete a hop";
    return false;
  }
  r.residual = (*next - r.fixed_point).cwiseAbs().maxCoeff();
  // The other equations hold; if the held one does not, there is no
  // periodic gait at this value: the held component drifts every hop.
  const double tolerance = newtonSettingsFor(map, settings.newton).tolerance;
  if (r.residual > tolerance || !fp.converged) {
    char drift[200];
    std::snprintf(drift, sizeof drift,
                  "no periodic gait with %s = %.6g: it drifts by %.3g per hop (residual %.3g)",
                  r.components[static_cast<std::size_t>(h)].c_str(), start[h], (*next)[h] - r.fixed_point[h],
                  r.residual);
    r.failure = drift;
    return false;
  }
  return true;
}

// Newton on every component from the start apex.
bool refineFree(const ApexMap& map, const VectorMap& f, const Eigen::VectorXd& start,
                const StabilitySettings& settings, StabilityResult& r) {
  const FixedPointResult fp = findFixedPoint(f, start, r.steps, newtonSettingsFor(map, settings.newton));
  r.refined = true;
  r.newton_iterations = fp.iterations;
  r.noise_floor = fp.noise_floor;
  r.fixed_point = fp.x;
  r.residual = fp.residual;
  if (!fp.converged) {
    r.failure = "no fixed point found by Newton iteration from the start apex: " + fp.failure;
    return false;
  }
  return true;
}

// The start taken as S*, as given: only its residual.
bool checkGivenFixedPoint(const ApexMap& map, const Eigen::VectorXd& start, StabilityResult& r) {
  const ApexStep step = map(start);
  if (!step.ok) {
    r.failure = std::string("the given fixed point does not complete a hop: ") + outcomeName(step.outcome) +
                ", " + step.reason;
    return false;
  }
  r.residual = (step.next - start).cwiseAbs().maxCoeff();
  return true;
}

// The Jacobian at r.fixed_point and its eigenvalues.
bool linearise(const VectorMap& f, StabilityResult& r) {
  const JacobianResult j = centralDifferenceJacobian(f, r.fixed_point, r.steps);
  if (!j.ok) {
    r.failure = "Jacobian by central differences failed: " + j.failure;
    return false;
  }
  r.jacobian = j.jacobian;
  try {
    r.eigen = eigenvaluesOf(j.jacobian);
  } catch (const std::invalid_argument& e) {
    // The Jacobian is finite here; a Schur iteration that does not converge
    // is a failure of this analysis, reported with the run, not bad input.
    r.failure = std::string("eigenvalues of the Jacobian: ") + e.what();
    return false;
  }
  return true;
}

// Leaves the eigenvalue nearest 1, the family's neutral direction, out of
// lambda_max.
void excludeNeutral(StabilityResult& r) {
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < r.eigen.values.size(); ++k)
    if (std::abs(r.eigen.values[k] - 1.0) < std::abs(r.eigen.values[nearest] - 1.0)) nearest = k;
  r.neutral = r.eigen.values[nearest];
  r.neutral_excluded = true;
  double lambda_max = 0;
  for (std::size_t k = 0; k < r.eigen.values.size(); ++k)
    if (k != nearest) lambda_max = std::max(lambda_max, std::abs(r.eigen.values[k]));
  r.eigen.lambda_max = lambda_max;
}
}  // namespace

StabilityResult locateFixedPoint(const ApexMap& map, const Eigen::VectorXd& start,
                                 const StabilitySettings& settings) {
  StabilityResult r;
  r.components = map.layout().names;
  r.start = start;
  r.steps = settings.steps.size() ? settings.steps : defaultJacobianSteps(r.components.size());
  const VectorMap f = vectorMapOf(map);
  r.fixed_point = start;
  if (settings.refine && settings.hold >= 0)
    r.ok = refineHolding(map, f, start, settings, r);
  else if (settings.refine)
    r.ok = refineFree(map, f, start, settings, r);
  else
    r.ok = checkGivenFixedPoint(map, start, r);
  return r;
}

StabilityResult analyseStability(const ApexMap& map, const Eigen::VectorXd& start,
                                 const StabilitySettings& settings) {
  StabilityResult r = locateFixedPoint(map, start, settings);
  if (!r.ok) return r;
  r.ok = false;
  if (!linearise(vectorMapOf(map), r)) return r;
  if (settings.exclude_neutral && !r.eigen.values.empty()) excludeNeutral(r);
  r.ok = true;
  return r;
}

std::vector<double> sortedEigenvalueMagnitudes(const StabilityResult& r) {
  std::vector<double> magnitudes;
  if (!r.ok) return magnitudes;
  bool neutral_left_out = !r.neutral_excluded;
  for (const std::complex<double>& v : r.eigen.values) {
    // The neutral eigenvalue once (a complex pair holds two equal |v|).
    if (!neutral_left_out && v == r.neutral) {
      neutral_left_out = true;
      continue;
    }
    magnitudes.push_back(std::abs(v));
  }
  // eigenvaluesOf sorts by |v|, largest first; leaving one out keeps the order.
  return magnitudes;
}

}  // namespace vppsim
