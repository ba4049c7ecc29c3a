// vppsim's integrator: an adaptive explicit Runge-Kutta method with dense
// output that integrates a SteppedSystem (sim/stepped_system.h: a hopper on
// the Simbody or the native engine) and locates the zero crossings of its
// event witnesses on the interpolant.
//
// Why not Simbody's TimeStepper: on this machine class its integrators spend
// most of a hop copying States and localising events (docs/architecture.md,
// "Simbody 3.7 pitfalls"); this loop works on plain vectors sized once, with
// no allocation per step. The hop events also run as Simbody handlers under
// TimeStepper (Integrator::SimbodyMerson / SimbodyCpodes,
// events/simbody_hop_events.h), which the tests use as an independent
// second integration of the same model.
//
// Methods (Hairer, Norsett, Wanner, Solving ODEs I, 2nd ed., II.4-II.6 and
// II.10):
// - Dop853 (the default): Dormand & Prince 8(5,3), 12 stages, FSAL, its
//   error estimate combining the 5th- and 3rd-order embedded solutions,
//   err = |h| E3 / sqrt(n (E3 + 0.01 E5)) with the E's RMS-summed scaled
//   errors; step factor 0.9 err^(-1/8) clamped to [1/3, 6]. The 7th-order
//   continuous extension needs 3 more stages, computed only in a step that
//   is interpolated (an event or a trajectory sample falls in it).
// - Dopri5: Dormand & Prince RK5(4)7M, FSAL, with Hairer's 4th-order
//   continuous extension; error norm RMS of e_i / (acc + acc max(|y0_i|,
//   |y1_i|)); step factor 0.9 err^(-1/5) clamped to [0.2, 5].
// Both scale the error of component i by acc + acc max(|y0_i|, |y1_i|),
// and start with Hairer's initial step (II.4: from |y0|, |f0| and a
// difference estimate of |y''|). Hops repeat nearly, so the phase after an
// event remembers its steps for the next time: each the size its error
// called for (h 0.9 err^(-1/8)). The phase's first step starts from its
// counterpart (the step the phase before ended with, a flight's 0.1 s in a
// stance, was rejected about once a hop), and no later step is proposed
// larger than its counterpart (late stance gets harder faster than the
// step-size control sees). TSLIP rejected 2.0 steps a hop going on from the
// step before, 1.05 with the first step remembered, 0.06 with all of them;
// Hairer's starting step after every event rejected no fewer and cost a
// realisation more.
// A kink of the dynamics (a torque that saturates: WitnessedEvent::
// marksKink) is an event that changes nothing: the stepper stops there and
// restarts on each side with smooth dynamics. A step that fails across a
// kink is retried to just past it, located on the failed step's
// interpolant (up to 20 rejected steps after an XTSLIP takeoff before).
// An event is located by the Illinois method on the interpolant to a time
// tolerance of min(1e-10, acc/1000) s, but never below 4 spacings of
// doubles at t (at accuracy 1e-13, or at t = 1e3 s with 1e-10, the
// tolerance fell below them and the bracket stopped shrinking), and the state handed to the handler
// is the interpolant's there (a fresh RK step to the event time cost 6
// realisations per event and changed the apex states after 10 hops by less
// than the integration error). A trial point is kept half a tolerance
// inside the bracket, so that an end converged onto the root closes it
// instead of the halvings; of several crossings in one step the likeliest
// first is located, the others only if they have crossed by then. Together
// 45.6 -> 25.4 witness evaluations per TSLIP hop.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "sim/stepped_system.h"

namespace vppsim {

enum class RkMethod { Dop853, Dopri5 };

struct StepperSettings {
  RkMethod method = RkMethod::Dop853;
  double accuracy = 1e-8;
  // s; bounds steps so that no witness crosses twice in one. A ballistic
  // TSLIP flight (0.2 s) is exact for the integrator: 0.5 s lets it take
  // it in two steps (0.1 s took four).
  double max_step = 0.5;
  double t_end = 60.0;         // s
  double sample_interval = 0;  // s between sampler calls; 0: none
  // A watchdog on runaway work: the most steps, accepted and rejected,
  // between two events (kinks excluded), after which the run ends as
  // StepperStop::TooManySteps; 0: no limit. Stiff dynamics (a trunk
  // inertia of 1e-12 kg m^2) force an explicit method to steps far below
  // the event scale, and would otherwise run for hours without an event.
  long max_steps_per_phase = 0;
  // Called after every accepted step and every handled event, with no
  // state: for progress reports that must not cost interpolation (DOP853
  // evaluates 3 more stages in every step that is sampled).
  std::function<void()> after_step;
};

struct StepperStats {
  long steps = 0;  // accepted steps
  long rejected = 0;
  long realizations = 0;         // derivative evaluations (a realize(Acceleration) on Simbody)
  long witness_evaluations = 0;  // witnesses realized off the step ends (event location)
  long events = 0;
  long phase_steps = 0;  // steps, accepted and rejected, since the last event (kinks excluded)
};

enum class StepperStop { Terminated, TimeLimit, StepSizeTooSmall, NonFinite, TooManySteps };

// The shortest step the stepper takes at time t (s): 1e-14 s up to t = 1 s,
// 1e-14 t after, which is at least 45 times the spacing of doubles at t, so
// that t + h always moves t. A step that must be shorter ends the run
// (StepperStop::StepSizeTooSmall); the last step to t_end may be shorter.
double minStepSize(double t);

class EventStepper {
 public:
  // Called with (t, y) at each sample time.
  using Sampler = std::function<void(double, const double*)>;

  explicit EventStepper(SteppedSystem& system);

  // Advances (t, y) in place until a handler asks to terminate or t_end.
  // The sampler, if any, sees the state at t0 and every sample_interval
  // after (interpolated).
  StepperStop run(double& t, std::vector<double>& y, const StepperSettings& settings,
                  const Sampler& sampler = nullptr);

  const StepperStats& stats() const { return stats_; }

 private:
  void derivative(double t, const std::vector<double>& y, std::vector<double>& dy);
  // One RK step of size h from (t, y0) with k[0] = f(t, y0): fills y1, the
  // stages and the FSAL stage f(t + h, y1), and returns the scaled error
  // norm (accept at <= 1).
  double rkStep(double t, double h, double accuracy);
  double dopri5Step(double t, double h, double accuracy);
  double dop853Step(double t, double h, double accuracy);
  // DOP853 stage i (1-based) into k_[i - 1], from y0 + h sum_j a_ij k_j.
  void dop853Stage(double t, double h, int i);
  // Initial step size from (t, y0, k[0]) at the start of a run
  // (Hairer's starting-step heuristic; one derivative evaluation).
  double initialStep(double t, double max_step, double accuracy);
  // The step factor after an accepted (err <= 1) or rejected step.
  double stepFactor(double err) const;
  // Dense output of the accepted step [t, t + h]; DOP853's extra stages
  // are evaluated on the first call within a step.
  void prepareDenseOutput(double t, double h);
  void interpolate(double theta, std::vector<double>& y) const;
  // A witness evaluated off the step ends (event location), counted.
  double witness(int event, double t, std::vector<double>& y);
  // Whether event j's witness crossed zero from w0 to w1 in its trigger
  // direction.
  bool crossed(int j, double w0, double w1) const;
  // The time just past the zero of event j's witness in [t, hi] within
  // the step [t, t + h] (wlo, whi its values at t and hi), located on the
  // step's interpolant.
  double locateCrossing(int j, double t, double h, double hi, double wlo, double whi, double time_tol);
  // The time just past the first kink (EventTrigger::kink) in the
  // rejected step [t, t + h], or t + h for none.
  double kinkCrossing(double t, double h, double time_tol);

  // run() from (t, y0_).
  StepperStop integrate(double& t, const StepperSettings& settings, const Sampler& sampler);

  // The steps of run().
  // Sizes the work arrays for the system and the method, and clears the
  // statistics.
  void prepare(const StepperSettings& set);
  // (Re)starts at (t, y0) after the initial state or an event: f(t, y0) and
  // the witnesses.
  void restart(double t);
  // Samples the initial state and starts the sample clock.
  void startSampling(double t, const StepperSettings& set, const Sampler& sampler);
  // Samples in (t0, t_stop] of the step [t0, t0 + h] from its interpolant.
  void sampleThrough(double t0, double h, double t_stop);
  // Before a step of size h from t: shortens the last step to t_end, or
  // stops the run (a step too short, too many steps in the phase).
  std::optional<StepperStop> guardStep(double t, double& h, const StepperSettings& set);
  // The size to retry a rejected step with: just past a kink it crosses, or
  // as the error calls for.
  double retryAcrossKink(double t, double h, double err, double time_tol);
  // Counts an accepted step and records its size for the phase's next time.
  void acceptStep(double h, double err, const StepperSettings& set);
  struct EventInStep {
    int handler;  // -1: none
    double t;     // its time, t + h for none
  };
  // The earliest triggered witness in the accepted step [t, t + h],
  // located on the interpolant.
  EventInStep firstEventInStep(double t, double h, double time_tol);
  // Moves to the end of an accepted step with no event (projecting onto an
  // enabled constraint) and proposes the next step size.
  void advance(double& t, double& h, double err, const StepperSettings& set);
  // Moves to the event in the accepted step and handles it; true when the
  // handler ends the run.
  bool fireEvent(double& t, double& h, const EventInStep& event, const StepperSettings& set);
  // Samples at t_start + index * interval.
  struct SampleClock {
    const Sampler* sampler = nullptr;
    double interval = 0;
    double t_start = 0;
    long index = 0;
  };
  // Hops repeat nearly: the phase after an event (not a kink) takes the
  // steps it took the last time, each the size its error called for
  // (h 0.9 err^(-1/8); 0 for a step aimed at a kink, which says nothing).
  // The first step of a phase starts from there, rather than from the last
  // step of the phase that just ended (a flight's step in a stance gets
  // rejected), and no later step is proposed larger than its counterpart
  // (the step-size control cannot see late stance get harder, and was
  // rejected there once a hop). steps[j] is the phase after event j the
  // last time, recording[j] the one under way.
  struct PhaseStepMemory {
    std::vector<std::vector<double>> steps, recording;
    int event = -1;        // the event the current phase began with; -1: none yet
    std::size_t step = 0;  // accepted steps in it so far
    void reset(std::size_t events);
    // An accepted step's size for the phase's next time.
    void record(double h);
    // h, but no larger than the counterpart of the next step.
    double cap(double h) const;
    // A phase begins with event `fired`; h becomes its remembered first step.
    void begin(int fired, double& h);
  };
  // Rejected steps retried to just past a kink.
  struct KinkRetry {
    int aims = 0;  // consecutive retries aimed at a kink
    // The step size tried before the first aim at a kink: the dynamics are
    // as smooth past the kink as before it, so the step after it goes on
    // from there rather than from the short aimed step.
    double h_past = 0;
  };

  SteppedSystem& system_;
  std::vector<EventTrigger> triggers_;
  int n_ = 0;
  std::vector<double> y0_, y1_, ytmp_, err_;
  RkMethod method_ = RkMethod::Dop853;
  std::vector<std::vector<double>> k_;  // stage i in k_[i - 1]; FSAL stage at k_[fsal_]
  int fsal_ = 0;
  std::vector<std::vector<double>> dense_;  // continuous extension coefficients
  bool dense_ready_ = false;
  std::vector<double> w0_, w1_;                    // witness values at step ends
  std::vector<std::pair<double, int>> crossings_;  // (linear estimate, handler) in a step
  StepperStats stats_;
  SampleClock clock_;
  PhaseStepMemory memory_;
  KinkRetry kink_;
};

}  // namespace vppsim
