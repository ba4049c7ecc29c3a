// The stance hip torque of the active hip-torque law at a state: what the
// hip actuators apply and what the ground reaction force and the takeoff
// event of a massless leg depend on. Zero outside stance.
#pragma once

#include <Simbody.h>

#include "bodies/legged_model.h"
#include "controllers/laws.h"

namespace vppsim {

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const SimTK::State& s);
// The same from stance signals already read.
double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals);
// The law's kink margin at this state (HipTorqueLaw::kinkMargin); a
// constant 1 outside stance.
double stanceHipKinkMargin(const LeggedModel& model, const HipTorqueLaw& law, const SimTK::State& s);

}  // namespace vppsim
