// Witness functions and handlers of the hop events; see hop_events.h.
#include "events/hop_events.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "forces/hip_torque.h"
#include "forces/xtslip_forces.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kInactive = 1.0;  // witness value outside the event's phase

int currentHop(const HopContext& ctx) { return ctx.log.hops_done + 1; }

void logEvent(HopContext& ctx, const SimTK::State& s, const char* name) {
  ctx.log.events.push_back({s.getTime(), name, currentHop(ctx)});
}

// Touchdown, takeoff and apex begin a phase (maximum compression does not:
// the stance goes on).
void beginPhase(HopContext& ctx, const SimTK::State& s) { ctx.log.phase_start = s.getTime(); }

Point2 footInFlight(const HopContext& ctx, const SimTK::State& s) {
  const Direction2 d = flightFootDirection(ctx, s);
  return ctx.model.flightFoot(s, d.x, d.y);
}

// Base: a handler with a fixed trigger direction and a reference to the hop.
class HopEvent : public WitnessedEvent {
 public:
  HopEvent(HopContext& ctx, SimTK::Stage stage, bool rising) : WitnessedEvent(stage), ctx_(ctx) {
    getTriggerInfo().setTriggerOnRisingSignTransition(rising);
    getTriggerInfo().setTriggerOnFallingSignTransition(!rising);
  }

 protected:
  HopContext& ctx_;
};

// A hip at the ground ends the run as fell, whichever event sees it first.
// The fall witness and the takeoff witness cross together when the hip
// passes the foot (the leg turns over and the vertical GRF changes sign: a
// drop from 100 m), and the takeoff, located first, went on to an "apex"
// with the hip on the ground and ended as no_touchdown. Within `accuracy`
// (m) of the ground counts as on it: the event is located to about that.
bool fellAtEvent(HopContext& ctx, const SimTK::State& s, double accuracy) {
  if (ctx.model.hipY(s) > accuracy) return false;
  logEvent(ctx, s, "fall");
  ctx.log.outcome = Outcome::Fell;
  ctx.log.reason = "the hip reached the ground";
  return true;
}

void takeOff(HopContext& ctx, SimTK::State& s, double accuracy, bool& terminate) {
  if (fellAtEvent(ctx, s, accuracy)) {
    terminate = true;
    return;
  }
  ctx.model.liftOff(s);
  ctx.model.setPhase(s, Phase::FlightAscent);
  logEvent(ctx, s, "takeoff");
  beginPhase(ctx, s);
  // Leaving the ground while already descending: this instant is the apex.
  if (ctx.model.comVy(s) <= 0.0) terminate = closeHopAtApex(ctx, s);
}

class TouchdownEvent : public HopEvent {
 public:
  explicit TouchdownEvent(HopContext& ctx) : HopEvent(ctx, SimTK::Stage::Velocity, false) {}
  SimTK::Real witness(const SimTK::State& s) const override {
    if (ctx_.model.phase(s) != Phase::FlightDescent) return kInactive;
    return footInFlight(ctx_, s).y;
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override {
    const Point2 foot = footInFlight(ctx_, s);
    ctx_.model.setPhase(s, Phase::StanceCompression);
    ctx_.log.impact_loss = ctx_.model.touchDown(s, foot.x);
    // A stance that ends before MLC sets no rest length.
    ctx_.log.mlc_rest_length = std::numeric_limits<double>::quiet_NaN();
    logEvent(ctx_, s, "touchdown");
    beginPhase(ctx_, s);
  }
};

class MaxCompressionEvent : public HopEvent {
 public:
  explicit MaxCompressionEvent(HopContext& ctx) : HopEvent(ctx, SimTK::Stage::Velocity, true) {}
  SimTK::Real witness(const SimTK::State& s) const override {
    if (ctx_.model.phase(s) != Phase::StanceCompression) return -kInactive;
    return ctx_.model.stanceLeg(s).rate;
  }
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& terminate) const override {
    const HeightLaw& law = *ctx_.control.height;
    const Signals signals = ctx_.model.readSignals(s, 0.0, -1.0);
    if (auto rest = law.restLengthAtMaxCompression(SignalView(signals, law.sensors())))
      ctx_.model.setRestLength(s, *rest);
    ctx_.log.mlc_rest_length = ctx_.model.restLength(s);
    ctx_.model.setPhase(s, Phase::StanceDecompression);
    logEvent(ctx_, s, "max_compression");
    // A rest length below the current leg length pulls: the foot leaves now.
    ctx_.model.system().realize(s, ctx_.model.groundReactionStage());
    if (verticalGrf(ctx_, s) <= 0.0) takeOff(ctx_, s, accuracy, terminate);
  }
};

class TakeoffEvent : public HopEvent {
 public:
  explicit TakeoffEvent(HopContext& ctx) : HopEvent(ctx, ctx.model.groundReactionStage(), false) {}
  SimTK::Real witness(const SimTK::State& s) const override {
    if (!inStance(ctx_.model.phase(s))) return kInactive;
    return verticalGrf(ctx_, s);
  }
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& terminate) const override {
    takeOff(ctx_, s, accuracy, terminate);
  }
};

class ApexEvent : public HopEvent {
 public:
  explicit ApexEvent(HopContext& ctx) : HopEvent(ctx, SimTK::Stage::Velocity, false) {}
  SimTK::Real witness(const SimTK::State& s) const override {
    if (ctx_.model.phase(s) != Phase::FlightAscent) return kInactive;
    return ctx_.model.comVy(s);
  }
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& terminate) const override {
    terminate = fellAtEvent(ctx_, s, accuracy) || closeHopAtApex(ctx_, s);
  }
};

class PhaseTimeoutEvent : public HopEvent {
 public:
  explicit PhaseTimeoutEvent(HopContext& ctx) : HopEvent(ctx, SimTK::Stage::Time, false) {}
  SimTK::Real witness(const SimTK::State& s) const override {
    return ctx_.log.phase_start + kMaxPhaseDuration - s.getTime();
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
    logEvent(ctx_, s, "phase_timeout");
    const bool stance = inStance(ctx_.model.phase(s));
    ctx_.log.outcome = stance ? Outcome::NoTakeoff : Outcome::NoTouchdown;
    std::ostringstream why;
    why << (stance ? "no takeoff: the stance" : "no touchdown: the flight") << " of hop " << currentHop(ctx_)
        << " has lasted " << kMaxPhaseDuration << " s (from t = " << ctx_.log.phase_start << " s)"
        << (stance ? "; the leg has come to rest under load" : "; the leg never reaches the ground");
    ctx_.log.reason = why.str();
    terminate = true;
  }
};

// Not a hybrid event: where the hip torque law has a kink (a passive hip
// spring engages in stance, the XTSLIP flight hip torque enters or leaves
// its saturation) an adaptive step that straddles it fails its error test
// until it is tiny (measured: up to 20 rejected steps after an XTSLIP
// takeoff). Stopped there, the integration restarts on each side with
// smooth dynamics. Nothing changes at the event.
class KinkEvent : public WitnessedEvent {
 public:
  explicit KinkEvent(const HopContext& ctx)
      : WitnessedEvent(SimTK::Stage::Velocity),
        ctx_(ctx),
        xtslip_(dynamic_cast<const XtslipModel*>(&ctx.model)) {
    getTriggerInfo().setTriggerOnRisingSignTransition(true);
    getTriggerInfo().setTriggerOnFallingSignTransition(true);
  }
  SimTK::Real witness(const SimTK::State& s) const override {
    if (inStance(ctx_.model.phase(s))) return stanceHipKinkMargin(ctx_.model, *ctx_.control.hip_torque, s);
    // TSLIP's massless leg takes no torque in flight.
    if (!xtslip_) return 1.0;
    return flightHipKinkMargin(*xtslip_, *ctx_.control.leg_placement, *ctx_.control.flight_hip, s);
  }
  void handleEvent(SimTK::State&, SimTK::Real, bool&) const override {}
  bool marksKink() const override { return true; }

 private:
  const HopContext& ctx_;
  const XtslipModel* xtslip_;  // null for TSLIP
};

class FallEvent : public HopEvent {
 public:
  explicit FallEvent(HopContext& ctx) : HopEvent(ctx, SimTK::Stage::Position, false) {}
  SimTK::Real witness(const SimTK::State& s) const override { return fallMargin(ctx_.model, s); }
  void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
    logEvent(ctx_, s, "fall");
    ctx_.log.outcome = Outcome::Fell;
    ctx_.log.reason =
        ctx_.model.hipY(s) <= 1e-9 ? "the hip reached the ground" : "the trunk turned horizontal";
    terminate = true;
  }
};
}  // namespace

double fallMargin(const LeggedModel& model, const SimTK::State& s) {
  const double phi = model.trunkAngle(s);
  return std::min({model.hipY(s), phi, kPi - phi});
}

void HopLog::reset(int max_hops_) {
  events.clear();
  apexes.clear();
  hops_done = 0;
  max_hops = max_hops_;
  mlc_rest_length = std::numeric_limits<double>::quiet_NaN();
  impact_loss = std::numeric_limits<double>::quiet_NaN();
  phase_start = 0;
  outcome = Outcome::Running;
  reason.clear();
}

Direction2 flightFootDirection(const HopContext& ctx, const SimTK::State& s) {
  const LegPlacementLaw& law = *ctx.control.leg_placement;
  const Signals signals = ctx.model.readSignals(s, 0.0, -1.0);
  return law.footDirection(SignalView(signals, law.sensors()));
}

double verticalGrf(const HopContext& ctx, const SimTK::State& s) {
  const double tau = stanceHipTorque(ctx.model, *ctx.control.hip_torque, s);
  return ctx.model.groundReaction(s, tau).y;
}

bool closeHopAtApex(HopContext& ctx, SimTK::State& s) {
  HopLog& log = ctx.log;
  logEvent(ctx, s, "apex");
  ++log.hops_done;
  const ApexState apex = ctx.model.apexState(s);
  const double gamma = ctx.control.vpp_adaptation->vppAngleAtApex(apex, ctx.nominal_gamma);
  log.apexes.push_back({log.hops_done, s.getTime(), apex, gamma, log.mlc_rest_length, log.impact_loss});
  ctx.model.setRestLength(s, ctx.model.params().leg.rest_length);
  ctx.model.setVppAngle(s, gamma);
  ctx.model.setPhase(s, Phase::FlightDescent);
  beginPhase(ctx, s);
  if (log.hops_done >= log.max_hops) {
    log.outcome = Outcome::Completed;
    return true;
  }
  if (footInFlight(ctx, s).y <= 0.0) {
    log.outcome = Outcome::NoTouchdown;
    log.reason = "at the apex of hop " + std::to_string(log.hops_done) +
                 " the leg placement puts the foot below the ground";
    return true;
  }
  return false;
}

std::vector<WitnessedEvent*> addHopEvents(LeggedModel& model, HopContext& ctx) {
  std::vector<WitnessedEvent*> handlers = {
      new TouchdownEvent(ctx), new MaxCompressionEvent(ctx), new TakeoffEvent(ctx), new ApexEvent(ctx),
      new FallEvent(ctx),      new PhaseTimeoutEvent(ctx),   new KinkEvent(ctx)};
  for (auto* h : handlers) model.system().addEventHandler(h);
  return handlers;
}

}  // namespace vppsim
