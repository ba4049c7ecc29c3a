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
  // The placement law gives hip -> foot; the leg angle is foot -> hip.
  const double desired = std::atan2(-d.y, -d.x);
  return {signals, signals.leg_angle - std::remainder(signals.leg_angle - desired, 2 * kPi)};
}
// The stance signals in one reading: the model evaluates the stance leg and
// its kinematics once (stanceSignals(x, stanceLeg(x)) evaluated XTSLIP's
// twice). The flight direction is unused in stance.
Signals stanceSignalsAt(const LeggedModel& model, const ModelState& x) {
  return model.readSignals(x, 0.0, -1.0);
}
}  // namespace

double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals) {
  return law.stanceTorque(SignalView(stance_signals, law.sensors()));
}

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x) {
  if (!inStance(x.hybrid.phase)) return 0.0;
  return stanceHipTorque(law, stanceSignalsAt(model, x));
}

double stanceHipKinkMargin(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x) {
  if (!inStance(x.hybrid.phase)) return 1.0;
  return law.kinkMargin(SignalView(stanceSignalsAt(model, x), law.sensors()));
}

double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const ModelState& x) {
  if (inStance(x.hybrid.phase)) return 0.0;
  const FlightHipInput in = flightHipInput(model, placement, x);
  return law.flightTorque(SignalView(in.signals, law.sensors()), in.desired_leg_angle);
}

double flightHipKinkMargin(const XtslipModel& model, const LegPlacementLaw& placement,
                           const FlightHipLaw& law, const ModelState& x) {
  if (inStance(x.hybrid.phase)) return 1.0;
  const FlightHipInput in = flightHipInput(model, placement, x);
  return law.kinkMargin(SignalView(in.signals, law.sensors()), in.desired_leg_angle);
}

}  // namespace vppsim
