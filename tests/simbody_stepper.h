// vppsim's event stepper on any Simbody system with WitnessedEvent handlers,
// for the stepper's own tests on systems with closed-form solutions (a
// spring on a slider): a SteppedSystem whose y is the State's [q, u], whose
// derivatives are realize(Acceleration) and whose witnesses and handlers
// are the Simbody handlers'.
#pragma once

#include <functional>
#include <vector>

#include <Simbody.h>

#include "events/witnessed_event.h"
#include "sim/event_stepper.h"

namespace vppsim {

class SimbodySteppedSystem : public SteppedSystem {
 public:
  SimbodySteppedSystem(const SimTK::MultibodySystem& system, std::vector<WitnessedEvent*> handlers,
                       SimTK::State& state)
      : system_(system), handlers_(std::move(handlers)), s_(state) {}
  int size() const override { return s_.getNQ() + s_.getNU(); }
  int eventCount() const override { return static_cast<int>(handlers_.size()); }
  EventTrigger trigger(int j) const override {
    const auto& info = handlers_[j]->getTriggerInfo();
    return {info.shouldTriggerOnRisingSignTransition(), info.shouldTriggerOnFallingSignTransition(),
            handlers_[j]->marksKink()};
  }
  void derivative(double t, const double* y, double* dy) override {
    load(t, y);
    system_.realize(s_, SimTK::Stage::Acceleration);
    for (int i = 0; i < s_.getNQ(); ++i) dy[i] = s_.getQDot()[i];
    for (int i = 0; i < s_.getNU(); ++i) dy[s_.getNQ() + i] = s_.getUDot()[i];
  }
  double witness(int j, double t, const double* y) override {
    load(t, y);
    system_.realize(s_, handlers_[j]->getRequiredStage());
    return handlers_[j]->witness(s_);
  }
  bool handle(int j, double t, double* y, double accuracy) override {
    load(t, y);
    system_.realize(s_, handlers_[j]->getRequiredStage());
    bool terminate = false;
    handlers_[j]->handleEvent(s_, accuracy, terminate);
    for (int i = 0; i < s_.getNQ(); ++i) y[i] = s_.getQ()[i];
    for (int i = 0; i < s_.getNU(); ++i) y[s_.getNQ() + i] = s_.getU()[i];
    return terminate;
  }
  bool project(double t, double* y, double) override {
    load(t, y);
    return false;
  }
  const SimTK::State& state() const { return s_; }

 private:
  void load(double t, const double* y) {
    s_.updTime() = t;
    for (int i = 0; i < s_.getNQ(); ++i) s_.updQ()[i] = y[i];
    for (int i = 0; i < s_.getNU(); ++i) s_.updU()[i] = y[s_.getNQ() + i];
  }
  const SimTK::MultibodySystem& system_;
  std::vector<WitnessedEvent*> handlers_;
  SimTK::State& s_;
};

// EventStepper::run on a State, as the tests' systems are built: y from the
// State's q and u, and the State at the end where the run stopped.
class SimbodyStepper {
 public:
  SimbodyStepper(const SimTK::MultibodySystem& system, std::vector<WitnessedEvent*> handlers)
      : system_(system), handlers_(std::move(handlers)) {}
  StepperStop run(SimTK::State& s, const StepperSettings& settings,
                  const std::function<void(const SimTK::State&)>& sampler = nullptr) {
    for (auto* h : handlers_) h->readBySimbody(false);
    SimbodySteppedSystem stepped(system_, handlers_, s);
    EventStepper stepper(stepped);
    std::vector<double> y(stepped.size());
    for (int i = 0; i < s.getNQ(); ++i) y[i] = s.getQ()[i];
    for (int i = 0; i < s.getNU(); ++i) y[s.getNQ() + i] = s.getU()[i];
    double t = s.getTime();
    EventStepper::Sampler sample;
    if (sampler)
      sample = [&](double ts, const double* ys) {
        SimTK::State copy = s;
        copy.updTime() = ts;
        for (int i = 0; i < copy.getNQ(); ++i) copy.updQ()[i] = ys[i];
        for (int i = 0; i < copy.getNU(); ++i) copy.updU()[i] = ys[copy.getNQ() + i];
        system_.realize(copy, SimTK::Stage::Velocity);
        sampler(copy);
      };
    const StepperStop stop = stepper.run(t, y, settings, sample);
    s.updTime() = t;
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = y[i];
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = y[s.getNQ() + i];
    stats_ = stepper.stats();
    return stop;
  }
  const StepperStats& stats() const { return stats_; }

 private:
  const SimTK::MultibodySystem& system_;
  std::vector<WitnessedEvent*> handlers_;
  StepperStats stats_;
};

}  // namespace vppsim
