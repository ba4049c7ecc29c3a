// The hip torques at a state, plain functions both engines call: the stance
// hip torque of the active hip-torque law (what the hip actuators apply and
// what the ground reaction force and the takeoff event of a massless leg
// depend on; zero outside stance), and XTSLIP's flight hip torque of the
// flight-hip law towards the leg placement law's leg angle (zero in stance).
#pragma once

#include "bodies/legged_model.h"
#include "bodies/xtslip_model.h"
#include "controllers/laws.h"

namespace vppsim {

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x);
// The same from stance signals already read.
double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals);
// The law's kink margin at this state (HipTorqueLaw::kinkMargin); a
// constant 1 outside stance.
double stanceHipKinkMargin(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x);

double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const ModelState& x);
// The flight law's kink margin at this state (FlightHipLaw::kinkMargin; a
// constant 1 in stance).
double flightHipKinkMargin(const XtslipModel& model, const LegPlacementLaw& placement,
                           const FlightHipLaw& law, const ModelState& x);

}  // namespace vppsim
