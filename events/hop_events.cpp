// Witness functions and handlers of the hop events; see hop_events.h.
#include "events/hop_events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bodies/units.h"
#include "bodies/xtslip_model.h"

namespace vppsim {
namespace {
constexpr double kInactive = 1.0;  // witness value outside the event's phase

int currentHop(const HopContext& ctx) { return ctx.log.hops_done + 1; }

void logEvent(HopContext& ctx, const ModelState& x, const char* name) {
  ctx.log.events.push_back({x.t, name, currentHop(ctx)});
}

// Touchdown, takeoff and apex begin a phase (maximum compression does not:
// the stance goes on).
void beginPhase(HopContext& ctx, const ModelState& x) { ctx.log.phase_start = x.t; }

// Records an apex and chooses the next VPP angle; sets the state
// descending. Returns true when the run should stop.
bool closeHopAtApex(HopContext& ctx, ModelState& x) {
  HopLog& log = ctx.log;
  logEvent(ctx, x, "apex");
  ++log.hops_done;
  const ApexState apex = ctx.model.apexState(x);
  const double gamma = ctx.control.vpp_adaptation->vppAngleAtApex(apex, ctx.nominal_gamma);
  log.apexes.push_back({log.hops_done, x.t, apex, gamma, log.mlc_rest_length, log.impact_loss});
  x.hybrid.rest_length = ctx.model.params().leg.rest_length;
  x.hybrid.vpp_angle = gamma;
  x.hybrid.phase = Phase::FlightDescent;
  beginPhase(ctx, x);
  if (log.hops_done >= log.max_hops) {
    log.outcome = Outcome::Completed;
    return true;
  }
  if (footInFlight(ctx, x).y <= 0.0) {
    log.outcome = Outcome::NoTouchdown;
    log.reason = "at the apex of hop " + std::to_string(log.hops_done) +
                 " the leg placement puts the foot below the ground";
    return true;
  }
  return false;
}

// A hip at the ground ends the run as fell, whichever event sees it first.
// The fall witness and the takeoff witness cross together when the hip
// passes the foot (the leg turns over and the vertical GRF changes sign: a
// drop from 100 m), and the takeoff, located first, went on to an "apex"
// with the hip on the ground and ended as no_touchdown. Within `accuracy`
// (m) of the ground counts as on it: the event is located to about that.
bool fellAtEvent(HopContext& ctx, const ModelState& x, double accuracy) {
  if (ctx.model.hipY(x) > accuracy) return false;
  logEvent(ctx, x, "fall");
  ctx.log.outcome = Outcome::Fell;
  ctx.log.reason = "the hip reached the ground";
  return true;
}

bool takeOff(HopContext& ctx, ModelState& x, double accuracy) {
  if (fellAtEvent(ctx, x, accuracy)) return true;
  x.hybrid.phase = Phase::FlightAscent;
  logEvent(ctx, x, "takeoff");
  beginPhase(ctx, x);
  // Leaving the ground while already descending: this instant is the apex.
  return ctx.model.comVy(x) <= 0.0 && closeHopAtApex(ctx, x);
}

void touchDown(HopContext& ctx, ModelState& x) {
  const Point2 foot = footInFlight(ctx, x);
  x.hybrid.phase = Phase::StanceCompression;
  x.hybrid.foot_x = foot.x;
  ctx.log.impact_loss = ctx.dynamics->touchDown(x);
  // A stance that ends before MLC sets no rest length.
  ctx.log.mlc_rest_length = std::numeric_limits<double>::quiet_NaN();
  logEvent(ctx, x, "touchdown");
  beginPhase(ctx, x);
}

bool maxCompression(HopContext& ctx, ModelState& x, double accuracy) {
  const HeightLaw& law = *ctx.control.height;
  const Signals signals = ctx.model.readSignals(x, 0.0, -1.0);
  if (auto rest = law.restLengthAtMaxCompression(SignalView(signals, law.sensors())))
    x.hybrid.rest_length = *rest;
  ctx.log.mlc_rest_length = x.hybrid.rest_length;
  x.hybrid.phase = Phase::StanceDecompression;
  logEvent(ctx, x, "max_compression");
  // A rest length below the current leg length pulls: the foot leaves now.
  return verticalGrf(ctx, x) <= 0.0 && takeOff(ctx, x, accuracy);
}

bool phaseTimeout(HopContext& ctx, const ModelState& x) {
  logEvent(ctx, x, "phase_timeout");
  const bool stance = inStance(x.hybrid.phase);
  ctx.log.outcome = stance ? Outcome::NoTakeoff : Outcome::NoTouchdown;
  std::ostringstream why;
  why << (stance ? "no takeoff: the stance" : "no touchdown: the flight") << " of hop " << currentHop(ctx)
      << " has lasted " << kMaxPhaseDuration << " s (from t = " << ctx.log.phase_start << " s)"
      << (stance ? "; the leg has come to rest under load" : "; the leg never reaches the ground");
  ctx.log.reason = why.str();
  return true;
}

bool fall(HopContext& ctx, const ModelState& x) {
  logEvent(ctx, x, "fall");
  ctx.log.outcome = Outcome::Fell;
  ctx.log.reason = ctx.model.hipY(x) <= 1e-9 ? "the hip reached the ground" : "the trunk turned horizontal";
  return true;
}

// Not a hybrid event: where the hip torque law has a kink (a passive hip
// spring engages in stance, the XTSLIP flight hip torque enters or leaves
// its saturation) an adaptive step that straddles it fails its error test
// until it is tiny (measured: up to 20 rejected steps after an XTSLIP
// takeoff). Stopped there, the integration restarts on each side with
// smooth dynamics. Nothing changes at the event.
double kinkWitness(const HopContext& ctx, const ModelState& x) { return ctx.reader->kinkMargin(x); }

// The handler of an event; handleHopEvent brackets it.
bool handleEvent(HopContext& ctx, int event, ModelState& x, double accuracy) {
  switch (event) {
    case kTouchdown:
      touchDown(ctx, x);
      return false;
    case kMaxCompression:
      return maxCompression(ctx, x, accuracy);
    case kTakeoff:
      return takeOff(ctx, x, accuracy);
    case kApex:
      return fellAtEvent(ctx, x, accuracy) || closeHopAtApex(ctx, x);
    case kFall:
      return fall(ctx, x);
    case kPhaseTimeout:
      return phaseTimeout(ctx, x);
    default:
      return false;
  }
}

}  // namespace

EventTrigger hopEventTrigger(int event) {
  switch (event) {
    case kMaxCompression:
      return {true, false, false};
    case kKink:
      return {true, true, true};
    default:
      return {false, true, false};
  }
}

double hopWitness(HopContext& ctx, int event, const ModelState& x) {
  const Phase phase = x.hybrid.phase;
  switch (event) {
    case kTouchdown:
      return phase == Phase::FlightDescent ? footInFlight(ctx, x).y : kInactive;
    case kMaxCompression:
      return phase == Phase::StanceCompression ? ctx.reader->at(x).signals.leg_rate : -kInactive;
    case kTakeoff:
      return inStance(phase) ? verticalGrf(ctx, x) : kInactive;
    case kApex:
      return phase == Phase::FlightAscent ? ctx.model.comVy(x) : kInactive;
    case kFall:
      return fallMargin(ctx.model, x);
    case kPhaseTimeout:
      return ctx.log.phase_start + kMaxPhaseDuration - x.t;
    default:
      return kinkWitness(ctx, x);
  }
}

bool handleHopEvent(HopContext& ctx, int event, ModelState& x, double accuracy) {
  // A handler may change a law's own state: nothing read before it holds.
  ctx.reader->forget();
  const bool stop = handleEvent(ctx, event, x, accuracy);
  ctx.reader->forget();
  return stop;
}

double fallMargin(const LeggedModel& model, const ModelState& x) {
  const double phi = model.trunkAngle(x);
  return std::min({model.hipY(x), phi, kPi - phi});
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

Direction2 flightFootDirection(const HopContext& ctx, const ModelState& x) {
  return ctx.reader->at(x).foot_direction;
}

Point2 footInFlight(const HopContext& ctx, const ModelState& x) {
  const Direction2 d = flightFootDirection(ctx, x);
  return ctx.model.flightFoot(x, d.x, d.y);
}

double verticalGrf(HopContext& ctx, const ModelState& x) { return ctx.reader->groundReaction(x, *ctx.dynamics).y; }

}  // namespace vppsim
