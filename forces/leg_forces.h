// The forces of the leg on the hip, plain, for both engines' force
// elements: the damped leg spring F_leg e ([P1] 2.1.1-2.1.2, F_leg from
// LeggedModel::legForce), and the hip torque's transmission through a
// massless leg. The opposite torque -tau on a massless leg must be
// balanced by the ground: a force (tau / l) n at the foot, n = e turned
// clockwise = [e_y, -e_x], which the leg transmits unchanged to the hip
// ([P2] eq. 3). So the TSLIP hip actuator applies tau to the trunk and
// (tau / l) n at the hip.
#pragma once

#include "bodies/legged_model.h"

namespace vppsim {

// F_leg e: the spring and damper push the hip away from the foot.
inline Force2 legSpringForce(const StanceLeg& leg, double leg_force) {
  return {leg_force * leg.ex, leg_force * leg.ey};
}

// (tau / l) n at the hip, for a massless leg.
inline Force2 masslessLegHipForce(const StanceLeg& leg, double hip_torque) {
  const double perpendicular = hip_torque / leg.length;
  return {perpendicular * leg.ey, -perpendicular * leg.ex};
}

}  // namespace vppsim
