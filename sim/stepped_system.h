// What vppsim's event stepper (sim/event_stepper.h) integrates: a state
// vector y with y' = f(t, y), event witnesses whose zero crossings it
// locates, handlers that may change y at an event, and a projection onto
// constraints between steps. sim/hop_system.h implements it for a hopper
// on either engine; the stepper itself knows no model.
#pragma once

#include "events/event_trigger.h"

namespace vppsim {

class SteppedSystem {
 public:
  virtual ~SteppedSystem() = default;
  virtual int size() const = 0;
  virtual int eventCount() const = 0;
  virtual EventTrigger trigger(int event) const = 0;
  // dy = f(t, y).
  virtual void derivative(double t, const double* y, double* dy) = 0;
  virtual double witness(int event, double t, const double* y) = 0;
  // Handles the event at (t, y), which may change y; true ends the run.
  virtual bool handle(int event, double t, double* y, double accuracy) = 0;
  // Moves y onto the system's constraints when it is off them by more than
  // tolerance; true when y moved.
  virtual bool project(double t, double* y, double tolerance) = 0;
};

}  // namespace vppsim
