// Fixed point, Jacobian and eigenvalues of the apex map; see stability.h.
#include "analysis/stability.h"

#include <algorithm>
#include <cmath>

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

StabilityResult analyseStability(const ApexMap& map, const Eigen::VectorXd& start,
                                 const StabilitySettings& settings) {
  StabilityResult r;
  r.components = map.layout().names;
  r.start = start;
  r.steps = settings.steps.size() ? settings.steps : defaultJacobianSteps(r.components.size());
  const VectorMap f = vectorMapOf(map);
  r.fixed_point = start;
  if (settings.refine) {
    const FixedPointResult fp =
        findFixedPoint(f, start, r.steps, newtonSettingsFor(map, settings.newton));
    r.refined = true;
    r.newton_iterations = fp.iterations;
    r.fixed_point = fp.x;
    r.residual = fp.residual;
    if (!fp.converged) {
      r.failure = "no fixed point found by Newton iteration from the start apex: " + fp.failure;
      return r;
    }
  } else {
    const ApexStep step = map(start);
    if (!step.ok) {
      r.failure = std::string("the given fixed point does not complete a hop: ") +
                  outcomeName(step.outcome) + ", " + step.reason;
      return r;
    }
    r.residual = (step.next - start).cwiseAbs().maxCoeff();
  }
  const JacobianResult j = centralDifferenceJacobian(f, r.fixed_point, r.steps);
  if (!j.ok) {
    r.failure = "Jacobian by central differences failed: " + j.failure;
    return r;
  }
  r.jacobian = j.jacobian;
  r.eigen = eigenvaluesOf(j.jacobian);
  r.ok = true;
  return r;
}

}  // namespace vppsim
