// The stance and flight hip torques at a state; see hip_torque.h.
#include "forces/hip_torque.h"

#include <cmath>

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
                              const ModelState& x) {
  const Signals signals = model.readSignals(x, 0.0, -1.0);
  const Direction2 d = placement.footDirection(SignalView(signals, placement.sensors()));
  return {signals, flightTargetLegAngle(signals.leg_angle, d)};
}
// The stance signals in one reading: the model evaluates the stance leg and
// its kinematics once (stanceSignals(x, stanceLeg(x)) evaluated XTSLIP's
// twice). The flight direction is unused in stance.
Signals stanceSignalsAt(const LeggedModel& model, const ModelState& x) {
  return model.readSignals(x, 0.0, -1.0);
}
}  // namespace

double flightTargetLegAngle(double leg_angle, const Direction2& foot_direction) {
  // The placement law gives hip -> foot; the leg angle is foot -> hip.
  const double desired = std::atan2(-foot_direction.y, -foot_direction.x);
  return leg_angle - std::remainder(leg_angle - desired, 2 * kPi);
}

double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals) {
  return law.stanceTorque(SignalView(stance_signals, law.sensors()));
}

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x) {
  if (!inStance(x.hybrid.phase)) return 0.0;
  return stanceHipTorque(law, stanceSignalsAt(model, x));
}

double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const ModelState& x) {
  if (inStance(x.hybrid.phase)) return 0.0;
  const FlightHipInput in = flightHipInput(model, placement, x);
  return law.flightTorque(SignalView(in.signals, law.sensors()), in.desired_leg_angle);
}

}  // namespace vppsim
