// The TSLIP leg spring and hip actuator; see tslip_forces.h.
#include "forces/tslip_forces.h"

namespace vppsim {

void LegSpringForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!inStance(model_.phase(s))) return;
  const StanceLeg leg = model_.stanceLeg(s);
  const double f = model_.legForce(leg, model_.restLength(s));
  model_.trunk().applyForceToBodyPoint(s, model_.hipStation(), SimTK::Vec3(f * leg.ex, f * leg.ey, 0),
                                       body_forces);
}

SimTK::Real LegSpringForce::calcPotentialEnergy(const SimTK::State& s) const {
  if (!inStance(model_.phase(s))) return 0.0;
  const double compression = model_.restLength(s) - model_.stanceLeg(s).length;
  return 0.5 * model_.params().leg.stiffness * compression * compression;
}

void HipActuatorForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!inStance(model_.phase(s))) return;
  const StanceLeg leg = model_.stanceLeg(s);
  const double tau = stanceHipTorque(law_, model_.stanceSignals(s, leg));
  if (tau == 0.0) return;
  const double perpendicular = tau / leg.length;
  model_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau), body_forces);
  model_.trunk().applyForceToBodyPoint(
      s, model_.hipStation(), SimTK::Vec3(perpendicular * leg.ey, -perpendicular * leg.ex, 0), body_forces);
}

}  // namespace vppsim
