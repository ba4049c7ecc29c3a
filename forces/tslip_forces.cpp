#include "forces/tslip_forces.h"

#include <cmath>

namespace vppsim {

double stanceHipTorque(const TslipModel& model, const HipTorqueLaw& law, const SimTK::State& s) {
  if (!inStance(model.phase(s))) return 0.0;
  // Flight direction is irrelevant in stance.
  const Signals signals = model.readSignals(s, 0.0, -1.0);
  return law.stanceTorque(SignalView(signals, law.sensors()));
}

void LegSpringForce::calcForce(const SimTK::State& s,
                               SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!inStance(model_.phase(s))) return;
  const StanceLeg leg = model_.stanceLeg(s);
  const double f = model_.legForce(leg, model_.restLength(s));
  model_.trunk().applyForceToBodyPoint(s, model_.hipStation(),
                                       SimTK::Vec3(f * leg.ex, f * leg.ey, 0), body_forces);
}

SimTK::Real LegSpringForce::calcPotentialEnergy(const SimTK::State& s) const {
  if (!inStance(model_.phase(s))) return 0.0;
  const double compression = model_.restLength(s) - model_.stanceLeg(s).length;
  return 0.5 * model_.params().leg.stiffness * compression * compression;
}

void HipActuatorForce::calcForce(const SimTK::State& s,
                                 SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!inStance(model_.phase(s))) return;
  const Signals signals = model_.readSignals(s, 0.0, -1.0);
  const double tau = law_.stanceTorque(SignalView(signals, law_.sensors()));
  if (tau == 0.0) return;
  // n = e turned clockwise, e = [cos phi_l, sin phi_l] (foot -> hip).
  const double perpendicular = tau / signals.leg_length;
  const double ex = std::cos(signals.leg_angle), ey = std::sin(signals.leg_angle);
  model_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau), body_forces);
  model_.trunk().applyForceToBodyPoint(
      s, model_.hipStation(), SimTK::Vec3(perpendicular * ey, -perpendicular * ex, 0), body_forces);
}

}  // namespace vppsim
