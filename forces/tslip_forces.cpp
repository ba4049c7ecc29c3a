// The TSLIP leg spring and hip actuator on Simbody; see tslip_forces.h.
#include "forces/tslip_forces.h"

#include "forces/hip_torque.h"
#include "forces/leg_forces.h"

namespace vppsim {

void LegSpringForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const ModelState x = bodies_.read(s);
  if (!inStance(x.hybrid.phase)) return;
  const TslipModel& model = bodies_.tslip();
  const StanceLeg leg = model.stanceLeg(x);
  const Force2 f = legSpringForce(leg, model.legForce(leg, x.hybrid.rest_length));
  bodies_.trunk().applyForceToBodyPoint(s, bodies_.hipStation(), SimTK::Vec3(f.x, f.y, 0), body_forces);
}

SimTK::Real LegSpringForce::calcPotentialEnergy(const SimTK::State& s) const {
  const ModelState x = bodies_.read(s);
  if (!inStance(x.hybrid.phase)) return 0.0;
  const double compression = x.hybrid.rest_length - bodies_.tslip().stanceLeg(x).length;
  return 0.5 * bodies_.tslip().params().leg.stiffness * compression * compression;
}

void HipActuatorForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const ModelState x = bodies_.read(s);
  if (!inStance(x.hybrid.phase)) return;
  const StanceLeg leg = bodies_.tslip().stanceLeg(x);
  const double tau = stanceHipTorque(law_, bodies_.tslip().stanceSignals(x, leg));
  if (tau == 0.0) return;
  const Force2 f = masslessLegHipForce(leg, tau);
  bodies_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau), body_forces);
  bodies_.trunk().applyForceToBodyPoint(s, bodies_.hipStation(), SimTK::Vec3(f.x, f.y, 0), body_forces);
}

}  // namespace vppsim
