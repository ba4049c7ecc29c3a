// Which sign changes of a witness fire its event, and whether the event
// marks a kink of the dynamics (a torque that saturates: the integrator
// restarts there, nothing else changes) rather than a change of phase.
#pragma once

namespace vppsim {

struct EventTrigger {
  bool rising = false, falling = false, kink = false;
};

}  // namespace vppsim
