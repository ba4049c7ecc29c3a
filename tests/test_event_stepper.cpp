// Tests of the integration seam (sim/event_stepper.h) on a system with
// a closed-form solution, and of the DOP853 tableau it uses.
//
// The system: a 2 kg body on a Slider joint with a 50 N/m linear spring,
// x(t) = A cos(w t), w = 5 rad/s. A witness x(t) falling through zero fires
// at t* = pi / (2 w) and ends the run; a second run goes to a fixed end
// time. Expectations are the closed forms, and the tableau's order
// conditions computed from its own numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Simbody.h>

#include "sim/dop853_tableau.h"
#include "sim/event_stepper.h"
#include "simbody_stepper.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kMass = 2.0, kStiffness = 50.0, kAmplitude = 0.3;
const double kOmega = std::sqrt(kStiffness / kMass);  // 5 rad/s

class ZeroCrossing : public WitnessedEvent {
 public:
  ZeroCrossing() : WitnessedEvent(SimTK::Stage::Position) {
    getTriggerInfo().setTriggerOnRisingSignTransition(false);
    getTriggerInfo().setTriggerOnFallingSignTransition(true);
  }
  SimTK::Real witness(const SimTK::State& s) const override { return s.getQ()[0]; }
  void handleEvent(SimTK::State& s, SimTK::Real, bool& terminate) const override {
    fired_at = s.getTime();
    terminate = stop;
  }
  mutable double fired_at = -1;
  bool stop = true;
};

struct Oscillator {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  ZeroCrossing* event = new ZeroCrossing;  // owned by the system
  SimTK::State state;
  Oscillator() {
    const SimTK::Body::Rigid body(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::Inertia(1)));
    const SimTK::MobilizedBody::Slider slider(matter.Ground(), body);
    SimTK::Force::MobilityLinearSpring(forces, slider, SimTK::MobilizerQIndex(0), kStiffness, 0.0);
    system.addEventHandler(event);
    state = system.realizeTopology();
    state.updQ()[0] = kAmplitude;
    state.updU()[0] = 0.0;
  }
};

struct Outcome {
  double t, x, v, error;
  StepperStats stats;
};

Outcome integrate(RkMethod method, double accuracy, double t_end, bool stop_at_event) {
  Oscillator o;
  o.event->stop = stop_at_event;
  SimbodyStepper stepper(o.system, {o.event});
  StepperSettings settings;
  settings.method = method;
  settings.accuracy = accuracy;
  settings.t_end = t_end;
  stepper.run(o.state, settings);
  const double t = o.state.getTime(), x = o.state.getQ()[0], v = o.state.getU()[0];
  const double error = std::max(std::fabs(x - kAmplitude * std::cos(kOmega * t)),
                                std::fabs(v + kAmplitude * kOmega * std::sin(kOmega * t)));
  return {t, x, v, error, stepper.stats()};
}

TEST(EventStepper, BothMethodsFollowTheClosedFormAndConverge) {
  // Over 4 s (3.2 periods) the global error must fall with the tolerance:
  // below 100 acc (the local tolerance accumulated over tens of steps) at
  // each accuracy, for both methods.
  for (RkMethod method : {RkMethod::Dop853, RkMethod::Dopri5}) {
    for (double acc : {1e-6, 1e-8, 1e-10}) {
      const Outcome r = integrate(method, acc, 4.0, false);
      std::printf("[EventStepper] %s acc %.0e: %ld steps, %ld rejected, %ld realizations, error %.2e\n",
                  method == RkMethod::Dop853 ? "DOP853" : "DOPRI5", acc, r.stats.steps, r.stats.rejected,
                  r.stats.realizations, r.error);
      EXPECT_NEAR(r.t, 4.0, 1e-12);
      EXPECT_LT(r.error, 100 * acc);
    }
  }
}

TEST(EventStepper, EighthOrderTakesFewerStepsThanFifth) {
  // Over the same interval and accuracy the 8th-order pair needs far fewer
  // steps; with 12 against 6 realisations a step, fewer realisations too
  // once the accuracy is tight.
  const Outcome eighth = integrate(RkMethod::Dop853, 1e-10, 4.0, false);
  const Outcome fifth = integrate(RkMethod::Dopri5, 1e-10, 4.0, false);
  EXPECT_LT(2 * eighth.stats.steps, fifth.stats.steps);
  EXPECT_LT(eighth.stats.realizations, fifth.stats.realizations);
}

TEST(EventStepper, EventIsLocatedAtTheClosedFormTime) {
  // x falls through zero at t* = pi / (2 w) = pi / 10 s. The location works
  // on the dense output (7th order for DOP853, 4th for DOPRI5) to
  // min(1e-10, acc / 1000) s; its error adds the interpolant's error over the
  // speed at the crossing (A w = 1.5 m/s), a few acc.
  const double t_star = kPi / (2 * kOmega);
  for (RkMethod method : {RkMethod::Dop853, RkMethod::Dopri5})
    for (double acc : {1e-8, 1e-10}) {
      const Outcome r = integrate(method, acc, 10.0, true);
      std::printf("[EventStepper] %s acc %.0e: event at %.15f s, t* %.15f s, |dt| %.2e s\n",
                  method == RkMethod::Dop853 ? "DOP853" : "DOPRI5", acc, r.t, t_star,
                  std::fabs(r.t - t_star));
      EXPECT_EQ(r.stats.events, 1);
      EXPECT_LT(std::fabs(r.t - t_star), 10 * acc);
      EXPECT_LT(std::fabs(r.x), 10 * acc);
    }
}

TEST(EventStepper, EventLocationEndsWhereTheToleranceIsBelowTheResolutionOfTime) {
  // min(1e-10, acc / 1000) s was the bracket tolerance: at accuracy 1e-13
  // it is 1e-16 s, below two spacings of doubles at t* = 0.314 s (5.6e-17
  // s each), and at t0 = 1000 s with accuracy 1e-10 it is 1e-13 s, below
  // the spacing there (1.1e-13 s). The bracket stopped shrinking and the run
  // never ended; now the tolerance is at least 4 spacings.
  const double t_star = kPi / (2 * kOmega);
  struct Start {
    double t0, accuracy;
  };
  for (const Start start : {Start{0.0, 1e-13}, Start{0.0, 1e-14}, Start{1000.0, 1e-10}, Start{1e6, 1e-8}}) {
    SCOPED_TRACE("t0 " + std::to_string(start.t0) + " s, accuracy " + std::to_string(start.accuracy));
    Oscillator o;
    o.state.updTime() = start.t0;
    SimbodyStepper stepper(o.system, {o.event});
    StepperSettings settings;
    settings.accuracy = start.accuracy;
    settings.t_end = start.t0 + 10.0;
    EXPECT_EQ(stepper.run(o.state, settings), StepperStop::Terminated);
    EXPECT_EQ(stepper.stats().events, 1);
    // The event time to the integration error or a few spacings of t.
    EXPECT_NEAR(o.event->fired_at - start.t0, t_star, std::max(10 * start.accuracy, 1e-15 * start.t0));
  }
}

TEST(EventStepper, TooManyStepsInAPhaseStopTheRun) {
  // The watchdog on runaway work: a phase (the time between two events)
  // that takes more steps, accepted and rejected, than max_steps_per_phase
  // ends the run. At accuracy 1e-12 the first quarter period takes more
  // than 5 steps; 1000 is plenty for a run of many events.
  for (const long limit : {5L, 1000L}) {
    Oscillator o;
    o.event->stop = false;
    SimbodyStepper stepper(o.system, {o.event});
    StepperSettings settings;
    settings.accuracy = 1e-12;
    settings.t_end = 10.0;
    settings.max_steps_per_phase = limit;
    const StepperStop stop = stepper.run(o.state, settings);
    std::printf("[EventStepper] limit %ld: %ld steps, %ld rejected, %ld events, stopped at t = %.3f s\n",
                limit, stepper.stats().steps, stepper.stats().rejected, stepper.stats().events,
                o.state.getTime());
    if (limit == 5) {
      EXPECT_EQ(stop, StepperStop::TooManySteps);
      EXPECT_EQ(stepper.stats().steps + stepper.stats().rejected, 5);
      EXPECT_EQ(stepper.stats().events, 0);
    } else {
      EXPECT_EQ(stop, StepperStop::TimeLimit);
      EXPECT_GE(stepper.stats().events, 7);  // one falling zero per period, 1.26 s
    }
  }
}

// A second witness, x + 0.1 m falling through zero, crosses at t2 with
// cos(w t2) = -1/3 (t2 = 0.3822 s), after x's zero at t* = 0.3142 s.
class LaterCrossing : public WitnessedEvent {
 public:
  LaterCrossing() : WitnessedEvent(SimTK::Stage::Position) {
    getTriggerInfo().setTriggerOnRisingSignTransition(false);
    getTriggerInfo().setTriggerOnFallingSignTransition(true);
  }
  SimTK::Real witness(const SimTK::State& s) const override { return s.getQ()[0] + 0.1; }
  void handleEvent(SimTK::State&, SimTK::Real, bool& terminate) const override {
    fired = true;
    terminate = true;
  }
  mutable bool fired = false;
};

TEST(EventStepper, LocatesTheFirstCrossingInFewEvaluations) {
  // With one step over both crossings (max_step 0.5 s, a loose accuracy so
  // that the step is long), the first is located and the second is only
  // checked at it: its witness has not crossed there yet, so it is not
  // located at all (locating it too took 13 evaluations, against 6).
  Oscillator o;
  auto* later = new LaterCrossing;  // owned by the system
  o.system.addEventHandler(later);
  o.state = o.system.realizeTopology();
  o.state.updQ()[0] = kAmplitude;
  o.state.updU()[0] = 0.0;
  SimbodyStepper stepper(o.system, {later, o.event});
  StepperSettings settings;
  settings.accuracy = 1e-4;
  settings.t_end = 10.0;
  stepper.run(o.state, settings);
  const double t_star = kPi / (2 * kOmega);
  std::printf(
      "[EventStepper] first crossing at %.12f s (t* %.12f s) after %ld steps and %ld witness "
      "evaluations\n",
      o.state.getTime(), t_star, stepper.stats().steps, stepper.stats().witness_evaluations);
  EXPECT_FALSE(later->fired);
  EXPECT_EQ(stepper.stats().events, 1);
  EXPECT_NEAR(o.state.getTime(), t_star, 1e-4);
  EXPECT_LE(stepper.stats().witness_evaluations, 8);
}

TEST(EventStepper, SamplesFromTheDenseOutputFollowTheClosedForm) {
  // Trajectory samples every 0.01 s come from the interpolant between steps
  // (no extra steps): each must match the closed form to the tolerance scale.
  for (RkMethod method : {RkMethod::Dop853, RkMethod::Dopri5}) {
    Oscillator o;
    o.event->stop = false;
    SimbodyStepper stepper(o.system, {o.event});
    StepperSettings settings;
    settings.method = method;
    settings.accuracy = 1e-10;
    settings.t_end = 2.0;
    settings.sample_interval = 0.01;
    double worst = 0;
    int samples = 0;
    stepper.run(o.state, settings, [&](const SimTK::State& s) {
      worst = std::max(worst, std::fabs(s.getQ()[0] - kAmplitude * std::cos(kOmega * s.getTime())));
      ++samples;
    });
    std::printf("[EventStepper] %s: %d samples, worst |x - x(t)| %.2e\n",
                method == RkMethod::Dop853 ? "DOP853" : "DOPRI5", samples, worst);
    EXPECT_EQ(samples, 201);
    EXPECT_LT(worst, 1e-8);
  }
}

// The same body on a spring whose force saturates, F = -clamp(k x, -F_max,
// F_max) with F_max = 5 N: from x0 = 0.3 m at rest the force is a constant
// -5 N until k x = F_max at x_s = 0.1 m, t_s = sqrt(2 m (x0 - x_s) / F_max)
// = 0.4 s, v_s = -F_max t_s / m = -1 m/s; then x = x_s cos(w tau) +
// (v_s / w) sin(w tau), tau = t - t_s, which stays above -x_s until
// tau = 0.185 s. The force has a kink at t_s.
constexpr double kMaxForce = 5.0, kStart = 0.3, kKinkX = kMaxForce / kStiffness;
const double kKinkTime = std::sqrt(2 * kMass * (kStart - kKinkX) / kMaxForce);  // 0.4 s
const double kKinkSpeed = -kMaxForce * kKinkTime / kMass;                       // -1 m/s

class SaturatedSpring : public SimTK::Force::Custom::Implementation {
 public:
  explicit SaturatedSpring(const SimTK::MobilizedBody::Slider& slider) : slider_(slider) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    const double f = -std::clamp(kStiffness * s.getQ()[0], -kMaxForce, kMaxForce);
    slider_.applyOneMobilityForce(s, 0, f, mobility_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::MobilizedBody::Slider& slider_;
};

class SaturationKink : public WitnessedEvent {
 public:
  SaturationKink() : WitnessedEvent(SimTK::Stage::Position) {
    getTriggerInfo().setTriggerOnRisingSignTransition(true);
    getTriggerInfo().setTriggerOnFallingSignTransition(true);
  }
  SimTK::Real witness(const SimTK::State& s) const override {
    return kMaxForce - std::fabs(kStiffness * s.getQ()[0]);
  }
  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override { fired_at = s.getTime(); }
  bool marksKink() const override { return true; }
  mutable double fired_at = -1;
};

struct SaturatedOscillator {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Slider slider;
  SaturationKink* kink = new SaturationKink;  // owned by the system
  SimTK::State state;
  SaturatedOscillator()
      : slider(matter.Ground(),
               SimTK::Body::Rigid(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::Inertia(1)))) {
    SimTK::Force::Custom(forces, new SaturatedSpring(slider));
    system.addEventHandler(kink);
    state = system.realizeTopology();
    state.updQ()[0] = kStart;
    state.updU()[0] = 0.0;
  }
};

TEST(EventStepper, KinkIsLocatedAndCostsFewRejectedSteps) {
  // With the kink marked, the stepper stops at it (to the event time
  // tolerance) and aims a step that failed across it at the kink, so the
  // result matches the closed form and the rejected steps stay few; the
  // same run without the kink handler halves its steps onto the kink.
  constexpr double kEnd = 0.55, kAccuracy = 1e-8;
  const auto closedFormError = [](const SimTK::State& s) {
    const double tau = s.getTime() - kKinkTime;
    const double x = kKinkX * std::cos(kOmega * tau) + kKinkSpeed / kOmega * std::sin(kOmega * tau);
    const double v = -kKinkX * kOmega * std::sin(kOmega * tau) + kKinkSpeed * std::cos(kOmega * tau);
    return std::max(std::fabs(s.getQ()[0] - x), std::fabs(s.getU()[0] - v));
  };
  StepperSettings settings;
  settings.accuracy = kAccuracy;
  settings.t_end = kEnd;

  SaturatedOscillator marked;
  SimbodyStepper with_kink(marked.system, {marked.kink});
  with_kink.run(marked.state, settings);
  SaturatedOscillator unmarked;
  SimbodyStepper without_kink(unmarked.system, {});
  without_kink.run(unmarked.state, settings);

  std::printf(
      "[EventStepper] kink at %.15f s (t_s %.15f s); rejected steps %ld with the kink "
      "marked, %ld without; errors %.2e and %.2e\n",
      marked.kink->fired_at, kKinkTime, with_kink.stats().rejected, without_kink.stats().rejected,
      closedFormError(marked.state), closedFormError(unmarked.state));
  EXPECT_NEAR(marked.kink->fired_at, kKinkTime, 1e-9);
  EXPECT_EQ(with_kink.stats().events, 1);
  EXPECT_LT(closedFormError(marked.state), 100 * kAccuracy);
  EXPECT_LE(with_kink.stats().rejected, 4);
  EXPECT_GT(without_kink.stats().rejected, 2 * with_kink.stats().rejected);
}

TEST(EventStepper, Dop853TableauSatisfiesItsOrderConditions) {
  using namespace dop853;
  // Every row of a sums to its node: sum_j a_ij = c_i (the stages are
  // consistent), for the 12 step stages and the 3 dense-output stages.
  for (int i = 2; i <= kStages; ++i) {
    if (i == 13) continue;  // the FSAL stage f(t + h, y1) has no row
    double row = 0;
    for (int j = 1; j < i; ++j) row += kA[i][j];
    EXPECT_NEAR(row, kC[i], 1e-14) << "row " << i;
  }
  // The 8th-order weights integrate t^q exactly on [0, 1] for q = 0..7:
  // sum_j b_j c_j^q = 1 / (q + 1).
  for (int q = 0; q <= 7; ++q) {
    double sum = 0;
    for (int j = 1; j <= 12; ++j) sum += kB[j] * std::pow(kC[j], q);
    EXPECT_NEAR(sum, 1.0 / (q + 1), 1e-14) << "q = " << q;
  }
  // The embedded error estimates vanish on constants: the 5th-order
  // comparison weights sum to 1 and the 3rd-order error weights to 0.
  EXPECT_NEAR(kBhh1 + kBhh9 + kBhh12, 1.0, 1e-15);
  double er = 0;
  for (int j = 1; j <= 12; ++j) er += kEr[j];
  EXPECT_NEAR(er, 0.0, 1e-14);
}

}  // namespace
}  // namespace vppsim
