// The XTSLIP leg spring and hip actuator on Simbody; see xtslip_forces.h.
#include "forces/xtslip_forces.h"

#include "forces/hip_torque.h"
#include "forces/leg_forces.h"

namespace vppsim {

void XtslipLegSpring::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const ModelState x = bodies_.read(s);
  if (!inStance(x.hybrid.phase)) return;
  const XtslipModel& model = bodies_.xtslip();
  const StanceLeg leg = model.stanceLeg(x);
  const Force2 f = legSpringForce(leg, model.legForce(leg, x.hybrid.rest_length));
  bodies_.leg().applyForceToBodyPoint(s, SimTK::Vec3(0), SimTK::Vec3(f.x, f.y, 0), body_forces);
}

SimTK::Real XtslipLegSpring::calcPotentialEnergy(const SimTK::State& s) const {
  const ModelState x = bodies_.read(s);
  if (!inStance(x.hybrid.phase)) return 0.0;
  const double compression = x.hybrid.rest_length - bodies_.xtslip().stanceLeg(x).length;
  return 0.5 * bodies_.xtslip().params().leg.stiffness * compression * compression;
}

void XtslipHipActuator::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                  SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const ModelState x = bodies_.read(s);
  const XtslipModel& model = bodies_.xtslip();
  const double tau = inStance(x.hybrid.phase) ? stanceHipTorque(model, stance_, x)
                                              : flightHipTorque(model, placement_, flight_, x);
  if (tau == 0.0) return;
  bodies_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau), body_forces);
  bodies_.leg().applyBodyTorque(s, SimTK::Vec3(0, 0, -tau), body_forces);
}

}  // namespace vppsim
