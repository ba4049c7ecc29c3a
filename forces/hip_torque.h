// The hip torques at a state, plain functions both engines call: the stance
// hip torque of the active hip-torque law (what the hip actuators apply and
// what the ground reaction force and the takeoff event of a massless leg
// depend on; zero outside stance), and XTSLIP's flight hip torque of the
// flight-hip law towards the leg placement law's leg angle (zero in stance).
// forces/state_reading.h reads them once per state for the hop events.
#pragma once

#include "bodies/legged_model.h"
#include "bodies/xtslip_model.h"
#include "controllers/laws.h"

namespace vppsim {

double stanceHipTorque(const LeggedModel& model, const HipTorqueLaw& law, const ModelState& x);
// The same from stance signals already read.
double stanceHipTorque(const HipTorqueLaw& law, const Signals& stance_signals);

double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const ModelState& x);
// The flight hip law's target: the placement law's leg angle (foot -> hip,
// from its hip -> foot direction) on the shorter way round from the
// current leg angle.
double flightTargetLegAngle(double leg_angle, const Direction2& foot_direction);

}  // namespace vppsim
