// One controlled hopper, built once and run many times: the TSLIP or XTSLIP
// model, the laws of the five control slots (controllers/law_entry.h), the
// hop events, and the engine a run asks for (RunLimits::engine): the Simbody
// system with its force elements and event handlers, or the native
// equations (sim/native_dynamics.h), each built on first use. A run starts
// from an apex state and produces the apex sequence, the event log, an
// optional trajectory and an outcome. Nothing is rebuilt between runs, so
// the apex return map (one hop from a given apex) costs one hop.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bodies/legged_model.h"
#include "bodies/simbody_bodies.h"
#include "controllers/registry.h"
#include "events/hop_events.h"
#include "events/witnessed_event.h"
#include "sim/event_stepper.h"
#include "sim/hop_system.h"
#include "sim/run_limits.h"

namespace vppsim {

// One trajectory.csv row (SI, radians).
struct TrajectorySample {
  double t;
  Phase phase;
  double x, y, phi, vx, vy, phidot;
  double leg_length, leg_angle, leg_force, hip_torque, grf_x, grf_y;
  double foot_x, rest_length, vpp_angle;
  double energy;
};

// A scenario's RunLimits, and what a program adds to them.
struct RunSettings : RunLimits {
  double trajectory_interval = 0;  // s; 0: no trajectory
  // The watchdog on runaway work (vppsim's integrator only): a flight or
  // stance phase that takes more steps, accepted and rejected, ends the run
  // as integrator_failure. Measured with DOP853: a phase takes at most 31
  // steps at accuracy 1e-8 and 69 at 1e-13 (XTSLIP, [P1] Fig. 11); 10 000
  // leaves a factor of 140 for stiff but honest models, and ends a model too
  // stiff for an explicit method (trunk inertia 1e-12 kg m^2: 240 000
  // realisations for 20 000 steps, 6 s) within a few seconds.
  long max_steps_per_phase = 10000;
  // VPP angle for the first stance (rad); NaN: the VPP adaptation law
  // decides at the initial apex. The apex map's input B_gamma uses it.
  double initial_vpp_angle = std::numeric_limits<double>::quiet_NaN();
  // Called with the state of every trajectory sample (vppsim's integrator
  // only), for checks that need more than a TrajectorySample.
  std::function<void(const ModelState&)> observer;
  // Called once for every hop, in order, with the apex record that closed it
  // (hop 1, 2, ...; not the initial apex), for progress displays; the
  // results do not depend on it. With vppsim's integrator a hop is reported
  // after the step or event that closed it; with a Simbody integrator at the
  // next trajectory sample, or at the end of the run without a trajectory.
  // Every hop is reported before run() returns.
  std::function<void(const ApexRecord&)> on_apex;
  // When set, every trajectory sample is handed to it, in order, instead of
  // being kept in RunResult::trajectory: a long run's trajectory does not fit
  // in memory (study/study.cpp streams it to trajectory.csv). An exception it
  // throws (a full disk) ends the run and leaves run().
  std::function<void(const TrajectorySample&)> trajectory_sink;
};

struct RunResult {
  Outcome outcome = Outcome::Running;
  std::string reason;
  std::vector<ApexRecord> apexes;  // apexes[0] is the initial apex
  std::vector<EventRecord> events;
  std::vector<TrajectorySample> trajectory;  // empty with a trajectory_sink
  std::size_t trajectory_samples = 0;        // samples taken, kept or handed to the sink
  double t_end = 0;
  StepperStats stats;
};

class Hopper {
 public:
  // Throws std::invalid_argument for an unknown law or invalid parameters.
  Hopper(const ModelParams& model, const ControlSelection& control);
  ~Hopper();
  Hopper(const Hopper&) = delete;
  Hopper& operator=(const Hopper&) = delete;

  // Throws std::invalid_argument for a Simbody integrator on the native engine.
  RunResult run(const ApexState& initial, const RunSettings& settings);

  const LeggedModel& model() const { return *model_; }
  const ControlSet& control() const { return control_; }
  double nominalGamma() const { return nominal_gamma_; }
  // The equations of an engine, built on first use.
  ModelDynamics& dynamics(Engine engine);
  // A sample of a state, for trajectories and tests.
  TrajectorySample sample(const ModelState& x, ModelDynamics& dynamics) const;

 private:
  // The Simbody engine: the model's bodies, force elements and handlers.
  struct SimbodyEngine;
  SimbodyEngine& simbody();

  // The steps of run(). report_apexes passes the hops logged so far to
  // RunSettings::on_apex.
  // Resets the log, chooses the first VPP angle, logs the initial apex and
  // returns the state there.
  ModelState startRun(const ApexState& initial, const RunSettings& settings);
  // Whether the run cannot start from x (fallen, or the foot below the
  // ground); sets the outcome then.
  bool initialFailure(const ModelState& x, RunResult& result) const;
  // vppsim's integrator (DOP853, DOPRI5) on either engine, with a law's
  // failure and a Simbody exception as outcomes; returns the state it
  // stopped in.
  ModelState runWithEventStepper(const ModelState& x, ModelDynamics& dynamics, const RunSettings& settings,
                                 const std::function<void()>& report_apexes, RunResult& result);
  // The outcome and reason of the event stepper's stop in state x.
  void outcomeOfStop(StepperStop stop, const ModelState& x, const RunSettings& settings,
                     RunResult& result) const;
  // A Simbody integrator (TimeStepper), with a law's failure as an outcome;
  // returns the state it stopped in.
  ModelState runWithSimbody(const ModelState& x, const RunSettings& settings,
                            const std::function<void()>& report_apexes, RunResult& result);
  RunResult runWithTimeStepper(SimTK::State& s, const RunSettings& settings,
                               const std::function<void()>& report_apexes);

  std::unique_ptr<LeggedModel> model_;
  ControlSet control_;
  double nominal_gamma_ = 0;
  StateReader reader_;  // shared by the hop events and the native engine
  std::unique_ptr<HopContext> context_;
  std::unique_ptr<SimbodyEngine> simbody_;
  std::unique_ptr<ModelDynamics> native_;
  HopSystem system_;
  EventStepper stepper_;
  std::vector<double> y_;  // the stepper's state vector, sized once
};

}  // namespace vppsim
