// What the laws and the hop events read at one state of a run, evaluated
// once per state. The event stepper asks for every witness at the end of
// each step, where it has just evaluated the derivatives, and again after
// each event: without this each of them read the signals, ran the laws and
// (for the takeoff witness) solved for the ground reaction anew, about half
// of a native hop's arithmetic. The native engine's derivatives read the
// same reading, so the witnesses at a step's end cost a comparison of the
// state.
//
// Every value is computed by the same expression as where it is used
// (forces/hip_torque.h, events/hop_events.h), so a reading changes no number.
// The reader remembers one state: the last it was asked about. It forgets
// it when an event may have changed a law's own state (forget()).
#pragma once

#include "bodies/legged_model.h"
#include "bodies/model_dynamics.h"
#include "bodies/xtslip_model.h"
#include "controllers/laws.h"

namespace vppsim {

struct StateReading {
  Signals signals;  // model.readSignals(x, 0, -1): in stance with the leg below
  // Stance (left from the last stance reading in flight).
  StanceLeg leg;          // model.stanceLeg(x)
  double hip_torque = 0;  // the hip-torque law's in stance; XTSLIP's flight hip torque in flight (N m)
  // Flight (left from the last flight reading in stance).
  Direction2 foot_direction{0, -1};  // the leg placement law's hip -> foot
  double desired_leg_angle = 0;      // XTSLIP: the flight hip law's target leg angle (rad)
};

class StateReader {
 public:
  StateReader(const LeggedModel& model, const ControlSet& control);

  // The reading at x, remembered from the last call at the same state
  // (every field of x equal).
  const StateReading& at(const ModelState& x);
  // The ground reaction on the foot in stance with the law's hip torque
  // (ModelDynamics::groundReaction), remembered like the reading.
  Force2 groundReaction(const ModelState& x, ModelDynamics& dynamics);
  // An engine that solved for the ground reaction with its derivatives at
  // the state of the last at() hands it over (no comparison of the state
  // again: this sits in the derivatives of every stance evaluation).
  void rememberGroundReaction(const Force2& grf) {
    grf_ = grf;
    has_grf_ = true;
  }
  // The laws' kink margins at x (HipTorqueLaw/FlightHipLaw::kinkMargin): in
  // stance the hip-torque law's, in XTSLIP's flight the flight law's, else 1.
  double kinkMargin(const ModelState& x);

  // Forget the remembered state: an event handler may change a law's state.
  void forget() { valid_ = false; }

 private:
  bool holds(const ModelState& x) const;
  void read(const ModelState& x);

  const LeggedModel& model_;
  const XtslipModel* xtslip_;  // null for TSLIP, whose massless leg takes no flight torque
  const ControlSet& control_;
  ModelState state_;
  StateReading reading_;
  bool valid_ = false;
  bool has_grf_ = false;
  Force2 grf_;
};

}  // namespace vppsim
