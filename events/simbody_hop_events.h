// The hop events (events/hop_events.h) as Simbody event handlers, for
// Simbody's TimeStepper (Integrator::SimbodyMerson, SimbodyCpodes), which
// the tests use as an independent second integration of the Simbody model.
// Each handler reads the plain state of the State it is given, evaluates the
// shared witness or handler on it, and writes the result back; the
// evaluations that need the equations of motion use that same State
// (SimbodyDynamics::Binding).
#pragma once

#include <vector>

#include "bodies/simbody_bodies.h"
#include "events/hop_events.h"
#include "events/witnessed_event.h"

namespace vppsim {

// Adds the seven handlers to the system (which owns them), in the order of
// HopEvent. Simbody's realize leaves their witnesses unevaluated
// (WitnessedEvent::readBySimbody(false)) until a TimeStepper run turns
// them on.
std::vector<WitnessedEvent*> addSimbodyHopEvents(SimbodyModel& bodies, SimbodyDynamics& dynamics,
                                                 HopContext& ctx);

}  // namespace vppsim
