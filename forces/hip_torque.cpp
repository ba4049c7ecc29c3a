// The stance hip torque at a state; see hip_torque.h.
#include "forces/hip_torque.h"

namespace vppsim {

double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals) {
  return law.stanceTorque(SignalView(stance_signals, law.sensors()));
}

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const SimTK::State& s) {
  if (!inStance(model.phase(s))) return 0.0;
  return stanceHipTorque(law, model.stanceSignals(s, model.stanceLeg(s)));
}

double stanceHipKinkMargin(const LeggedModel& model, const HipTorqueLaw& law, const SimTK::State& s) {
  if (!inStance(model.phase(s))) return 1.0;
  return law.kinkMargin(SignalView(model.stanceSignals(s, model.stanceLeg(s)), law.sensors()));
}

}  // namespace vppsim
