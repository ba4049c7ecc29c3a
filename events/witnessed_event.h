// A Simbody TriggeredEventHandler whose witness function can be read
// directly, without Simbody evaluating it on every realize.
//
// Simbody's System::realize evaluates the witness of every triggered event
// handler at the handler's stage, on every call, and caches the values for
// its TimeStepper. vppsim's own integrator (sim/event_stepper.h) evaluates
// the hop events' witnesses itself (events/hop_events.h), at step ends and
// while locating an event, while the Simbody engine realizes its State for
// the derivatives; evaluated by Simbody as well they were 10 % of a TSLIP
// hop (callgrind, the takeoff witness computing the GRF at all seven stages
// of every Runge-Kutta step). With readBySimbody(false) the cached value is
// a constant 0 and witness() is the only evaluation; a TimeStepper run
// turns it on (sim/hopper.cpp).
#pragma once

#include <Simbody.h>

namespace vppsim {

class WitnessedEvent : public SimTK::TriggeredEventHandler {
 public:
  using SimTK::TriggeredEventHandler::TriggeredEventHandler;

  // The witness: the event fires where it crosses zero in the direction of
  // the trigger info. The state is realized to getRequiredStage().
  virtual SimTK::Real witness(const SimTK::State& s) const = 0;

  SimTK::Real getValue(const SimTK::State& s) const final { return read_by_simbody_ ? witness(s) : 0.0; }
  void readBySimbody(bool on) { read_by_simbody_ = on; }
  // True for a handler that marks a kink of the dynamics (a torque that
  // saturates) rather than a change of phase: the integrator aims a step
  // that failed across it at the kink (sim/event_stepper.h).
  virtual bool marksKink() const { return false; }

 private:
  bool read_by_simbody_ = true;
};

}  // namespace vppsim
