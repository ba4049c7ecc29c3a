// The hop events as Simbody TriggeredEventHandlers; see simbody_hop_events.h.
#include "events/simbody_hop_events.h"

namespace vppsim {
namespace {

// The Simbody stage an event's witness needs realized.
SimTK::Stage witnessStage(int event, const SimbodyModel& bodies) {
  switch (event) {
    case kTakeoff:
      return bodies.groundReactionStage();
    case kFall:
      return SimTK::Stage::Position;
    case kPhaseTimeout:
      return SimTK::Stage::Time;
    default:
      return SimTK::Stage::Velocity;
  }
}

class SimbodyHopEvent : public WitnessedEvent {
 public:
  SimbodyHopEvent(SimbodyModel& bodies, SimbodyDynamics& dynamics, HopContext& ctx, int event)
      : WitnessedEvent(witnessStage(event, bodies)),
        bodies_(bodies),
        dynamics_(dynamics),
        ctx_(ctx),
        event_(event),
        trigger_(hopEventTrigger(event)) {
    getTriggerInfo().setTriggerOnRisingSignTransition(trigger_.rising);
    getTriggerInfo().setTriggerOnFallingSignTransition(trigger_.falling);
    // vppsim's event stepper evaluates the shared witnesses itself; Simbody
    // reads these only while its TimeStepper runs (readBySimbody(true)).
    readBySimbody(false);
  }
  SimTK::Real witness(const SimTK::State& s) const override {
    const SimbodyDynamics::Binding bound(dynamics_, s);
    return hopWitness(ctx_, event_, bodies_.read(s));
  }
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& terminate) const override {
    const SimbodyDynamics::Binding bound(dynamics_, s);
    ModelState x = bodies_.read(s);
    terminate = handleHopEvent(ctx_, event_, x, accuracy);
    bodies_.write(x, s);
  }
  bool marksKink() const override { return trigger_.kink; }

 private:
  SimbodyModel& bodies_;
  SimbodyDynamics& dynamics_;
  HopContext& ctx_;
  int event_;
  EventTrigger trigger_;
};

}  // namespace

std::vector<WitnessedEvent*> addSimbodyHopEvents(SimbodyModel& bodies, SimbodyDynamics& dynamics,
                                                 HopContext& ctx) {
  std::vector<WitnessedEvent*> handlers;
  for (int event = 0; event < kHopEvents; ++event) {
    handlers.push_back(new SimbodyHopEvent(bodies, dynamics, ctx, event));
    bodies.system().addEventHandler(handlers.back());
  }
  return handlers;
}

}  // namespace vppsim
