// The XTSLIP leg spring and hip actuator; see xtslip_forces.h.
#include "forces/xtslip_forces.h"

#include <cmath>

#include "forces/hip_torque.h"
#include "bodies/units.h"

namespace vppsim {

namespace {
// The flight law's input: the signals, and the placement law's leg angle
// on the shorter way round from the current one.
struct FlightHipInput {
  Signals signals;
  double desired_leg_angle;
};

FlightHipInput flightHipInput(const XtslipModel& model, const LegPlacementLaw& placement,
                              const SimTK::State& s) {
  const Signals signals = model.readSignals(s, 0.0, -1.0);
  const Direction2 d = placement.footDirection(SignalView(signals, placement.sensors()));
  // The placement law gives hip -> foot; the leg angle is foot -> hip.
  const double desired = std::atan2(-d.y, -d.x);
  return {signals, signals.leg_angle - std::remainder(signals.leg_angle - desired, 2 * kPi)};
}
}  // namespace

double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const SimTK::State& s) {
  if (inStance(model.phase(s))) return 0.0;
  const FlightHipInput in = flightHipInput(model, placement, s);
  return law.flightTorque(SignalView(in.signals, law.sensors()), in.desired_leg_angle);
}

double flightHipKinkMargin(const XtslipModel& model, const LegPlacementLaw& placement,
                           const FlightHipLaw& law, const SimTK::State& s) {
  if (inStance(model.phase(s))) return 1.0;
  const FlightHipInput in = flightHipInput(model, placement, s);
  return law.kinkMargin(SignalView(in.signals, law.sensors()), in.desired_leg_angle);
}

void XtslipLegSpring::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!inStance(model_.phase(s))) return;
  const StanceLeg leg = model_.stanceLeg(s);
  const double f = model_.legForce(leg, model_.restLength(s));
  model_.leg().applyForceToBodyPoint(s, SimTK::Vec3(0), SimTK::Vec3(f * leg.ex, f * leg.ey, 0), body_forces);
}

SimTK::Real XtslipLegSpring::calcPotentialEnergy(const SimTK::State& s) const {
  if (!inStance(model_.phase(s))) return 0.0;
  const double compression = model_.restLength(s) - model_.stanceLeg(s).length;
  return 0.5 * model_.params().leg.stiffness * compression * compression;
}

void XtslipHipActuator::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                  SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double tau = inStance(model_.phase(s)) ? stanceHipTorque(model_, stance_, s)
                                               : flightHipTorque(model_, placement_, flight_, s);
  if (tau == 0.0) return;
  model_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau), body_forces);
  model_.leg().applyBodyTorque(s, SimTK::Vec3(0, 0, -tau), body_forces);
}

}  // namespace vppsim
