// The hybrid events of a hop ([P1] 2.2.1), one logic for every engine:
//
//   touchdown        foot height crosses zero downward in descending flight
//   max_compression  leg length rate crosses zero upward in stance (MLC);
//                    the height law may set a new rest length (eqs. 16-17)
//   takeoff          vertical GRF crosses zero downward in stance
//   apex             vertical CoM velocity crosses zero downward in flight;
//                    closes a hop: logs the apex state S_k (eq. 1), resets
//                    the rest length to l_0 and asks the VPP adaptation law
//                    for the next VPP angle
//   fall             the hip reaches the ground or the trunk turns
//                    horizontal: ends the run as "fell"
//   phase_timeout    a flight or a stance lasts kMaxPhaseDuration: the leg
//                    never reaches the ground ("no_touchdown") or takeoff
//                    never comes ("no_takeoff", e.g. a damped leg that has
//                    come to rest); a hop phase lasts well under a second
//   kink             not logged: a hip spring engages in stance
//                    (HipTorqueLaw::kinkMargin) or the XTSLIP flight hip
//                    torque enters or leaves its saturation
//                    (FlightHipLaw::kinkMargin); the integration restarts
//                    there, nothing else changes
//
// Each witness is active only in its phase (a constant 1 elsewhere), so an
// event can only follow the one before it. Witnesses and handlers work on
// a plain ModelState; the engine (HopContext::dynamics) supplies what needs
// the equations of motion: the ground reaction of a leg with mass and the
// touchdown impact; the reader (HopContext::reader) reads the laws once per
// state for all the witnesses. vppsim's event stepper calls them directly (sim/
// hop_system.h); events/simbody_hop_events.h wraps them as Simbody event
// handlers for Simbody's TimeStepper.
#pragma once

#include <string>
#include <vector>

#include "bodies/legged_model.h"
#include "bodies/model_dynamics.h"
#include "controllers/laws.h"
#include "events/event_trigger.h"
#include "events/outcome.h"
#include "forces/state_reading.h"

namespace vppsim {

// The events, in the order the integrator sees them.
enum HopEvent : int { kTouchdown, kMaxCompression, kTakeoff, kApex, kFall, kPhaseTimeout, kKink, kHopEvents };

EventTrigger hopEventTrigger(int event);

// The fall witness: min(hip height, phi, pi - phi); fallen at or below 0.
double fallMargin(const LeggedModel& model, const ModelState& x);

struct EventRecord {
  double t;
  const char* event;  // "touchdown", "max_compression", "takeoff", "apex", "fall", "phase_timeout"
  int hop;            // the hop the event belongs to, 1-based
};

struct ApexRecord {
  int hop;  // 0 for the initial apex
  double t;
  ApexState state;
  double gamma;        // VPP angle chosen for the next stance (rad)
  double rest_length;  // rest length set at the preceding MLC (m); NaN for hop 0
  double impact_loss;  // kinetic energy lost at the preceding touchdown (J); NaN for hop 0
};

// The longest flight or stance before the run ends as no_touchdown or
// no_takeoff (s). Human-sized hoppers spend 0.2-0.5 s in a phase.
constexpr double kMaxPhaseDuration = 5.0;

struct HopLog {
  std::vector<EventRecord> events;
  std::vector<ApexRecord> apexes;
  int hops_done = 0;
  int max_hops = 1;
  double mlc_rest_length = 0;
  double impact_loss = 0;  // kinetic energy the last touchdown removed (J)
  double phase_start = 0;  // time the current flight or stance began (s)
  Outcome outcome = Outcome::Running;
  std::string reason;
  void reset(int max_hops_);
};

// Everything the events read and the log they write.
struct HopContext {
  const LeggedModel& model;
  const ControlSet& control;
  double nominal_gamma;     // gamma* of the hip-torque law
  ModelDynamics* dynamics;  // the engine of the run under way
  StateReader* reader;      // the laws' readings, once per state (forces/state_reading.h)
  HopLog log;
};

// The witness of an event at x: the event fires where it crosses zero in the
// direction of hopEventTrigger(event).
double hopWitness(HopContext& ctx, int event, const ModelState& x);
// Handles an event at x, which it may change (phase, rest length, an
// impact); true when the run should stop.
bool handleHopEvent(HopContext& ctx, int event, ModelState& x, double accuracy);

// Leg direction (hip -> foot) in flight (x in flight), from the leg placement law.
Direction2 flightFootDirection(const HopContext& ctx, const ModelState& x);
// The foot in flight, where the leg placement law puts it.
Point2 footInFlight(const HopContext& ctx, const ModelState& x);
// Vertical GRF in stance (N).
double verticalGrf(HopContext& ctx, const ModelState& x);

}  // namespace vppsim
