// The native engine: the hopper models' equations of motion written out by
// hand (docs/engines.md), behind the same ModelDynamics seam as Simbody
// (bodies/model_dynamics.h), with the forces of forces/ and the laws of the
// control set. No State, no allocation: an evaluation is a few hundred
// floating-point operations.
//
// TSLIP ([P1] 2.1.1): one planar rigid body, the trunk, with the leg forces
// at the hip h = c - r_t (cos phi, sin phi): in stance the spring and damper
// F_leg e and the hip torque's transmission (tau / l) n (the massless
// leg's GRF, masslessLegGrf; forces/leg_forces.h splits it into the two
// Simbody force elements' parts), and the torque tau on the trunk:
//   m x'' = F_x,  m y'' = F_y - m g,  J phi'' = tau + ((h - c) x F)_z.
// XTSLIP ([P1] 2.1.2, App. A): sim/native_xtslip.h.
#pragma once

#include <memory>

#include "bodies/legged_model.h"
#include "bodies/model_dynamics.h"
#include "forces/state_reading.h"

namespace vppsim {

// The native equations of the model (TSLIP or XTSLIP) under the laws the
// reader reads (its model must be this model). The derivatives take the
// laws' outputs from the reader and leave it the ground reaction they
// solved for, which the takeoff witness at the same state reads.
std::unique_ptr<ModelDynamics> makeNativeDynamics(const LeggedModel& model, StateReader& reader);

}  // namespace vppsim
