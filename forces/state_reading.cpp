// The reading of a state, once per state; see state_reading.h.
#include "forces/state_reading.h"

#include "forces/hip_torque.h"

namespace vppsim {

StateReader::StateReader(const LeggedModel& model, const ControlSet& control)
    : model_(model), xtslip_(dynamic_cast<const XtslipModel*>(&model)), control_(control) {}

bool StateReader::holds(const ModelState& x) const {
  return valid_ && x.t == state_.t && x.q == state_.q && x.u == state_.u && x.hybrid == state_.hybrid;
}

void StateReader::read(const ModelState& x) {
  StateReading& r = reading_;
  if (inStance(x.hybrid.phase)) {
    r.leg = model_.stanceLeg(x);
    r.signals = model_.stanceSignals(x, r.leg);
    r.hip_torque = stanceHipTorque(*control_.hip_torque, r.signals);
  } else {
    r.signals = model_.readSignals(x, 0.0, -1.0);
    const LegPlacementLaw& placement = *control_.leg_placement;
    r.foot_direction = placement.footDirection(SignalView(r.signals, placement.sensors()));
    if (xtslip_) {
      r.desired_leg_angle = flightTargetLegAngle(r.signals.leg_angle, r.foot_direction);
      const FlightHipLaw& law = *control_.flight_hip;
      r.hip_torque = law.flightTorque(SignalView(r.signals, law.sensors()), r.desired_leg_angle);
    } else {
      r.hip_torque = 0;  // TSLIP's massless leg takes no torque in flight
    }
  }
  state_ = x;
  valid_ = true;
  has_grf_ = false;
}

const StateReading& StateReader::at(const ModelState& x) {
  if (!holds(x)) read(x);
  return reading_;
}

Force2 StateReader::groundReaction(const ModelState& x, ModelDynamics& dynamics) {
  const StateReading& r = at(x);
  if (!has_grf_) rememberGroundReaction(dynamics.groundReaction(x, r.hip_torque));
  return grf_;
}

double StateReader::kinkMargin(const ModelState& x) {
  const StateReading& r = at(x);
  if (inStance(x.hybrid.phase)) {
    const HipTorqueLaw& law = *control_.hip_torque;
    return law.kinkMargin(SignalView(r.signals, law.sensors()));
  }
  if (!xtslip_) return 1.0;
  const FlightHipLaw& law = *control_.flight_hip;
  return law.kinkMargin(SignalView(r.signals, law.sensors()), r.desired_leg_angle);
}

}  // namespace vppsim
