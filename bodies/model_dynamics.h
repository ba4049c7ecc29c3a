// The seam between the shared parts of vppsim (event stepper, hop events,
// laws, analyses) and an engine that supplies a model's equations of motion.
// Two implement it: Simbody (bodies/simbody_dynamics.h, the reference) and
// the native equations written out by hand (sim/native_dynamics.h).
// Everything above it sees only ModelState and these calls.
#pragma once

#include "bodies/geometry.h"
#include "bodies/model_state.h"

namespace vppsim {

struct Force2 {
  double x = 0, y = 0;
};

class ModelDynamics {
 public:
  virtual ~ModelDynamics() = default;
  // The model's coordinates (as many speeds): TSLIP 3, XTSLIP 4.
  virtual int coordinates() const = 0;
  // dq/dt and du/dt at x, with the forces and the stance constraint of
  // x.hybrid.phase; each array holds coordinates() values.
  virtual void derivatives(const ModelState& x, double* qdot, double* udot) = 0;
  // The ground reaction force on the foot in stance. stance_hip_torque must
  // be the hip-torque law's output at x: a massless leg transmits it, the
  // native XTSLIP solves its equations of motion with it, and Simbody's
  // XTSLIP reads the accelerations its force elements produced with the
  // law's torque (and ignores the argument).
  virtual Force2 groundReaction(const ModelState& x, double stance_hip_torque) = 0;
  // Touchdown at x.hybrid.foot_x (already set, phase already stance): the
  // impact of a leg with mass changes x.u; returns the kinetic energy it
  // removed (J).
  virtual double touchDown(ModelState& x) = 0;
  // Projects x onto an enabled stance constraint when it is off by more than
  // tolerance (m, m/s); true when x moved.
  virtual bool project(ModelState& x, double tolerance) = 0;
};

}  // namespace vppsim
