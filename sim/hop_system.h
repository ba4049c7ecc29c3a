// A hopper as the event stepper's SteppedSystem: y = [q, u] of the model
// (bodies/model_state.h), the hybrid state in force kept here, the
// derivatives from the engine (ModelDynamics) and the hop events of
// events/hop_events.h. The same for both engines.
#pragma once

#include "bodies/model_dynamics.h"
#include "events/hop_events.h"
#include "sim/stepped_system.h"

namespace vppsim {

class HopSystem : public SteppedSystem {
 public:
  explicit HopSystem(HopContext& context) : context_(context) {}

  // Starts a run at x on an engine; y of the stepper is then stateVector(x).
  void start(ModelDynamics& dynamics, const ModelState& x);
  // y = [q, u] of x, the stepper's state vector.
  void stateVector(const ModelState& x, std::vector<double>& y) const;
  // The model state at (t, y) in the hybrid state in force. It becomes
  // last(): the point the run was at when it stopped, failed or threw.
  const ModelState& at(double t, const double* y);
  const ModelState& last() const { return last_; }

  int size() const override { return 2 * n_; }
  int eventCount() const override { return kHopEvents; }
  EventTrigger trigger(int event) const override { return hopEventTrigger(event); }
  void derivative(double t, const double* y, double* dy) override;
  double witness(int event, double t, const double* y) override;
  bool handle(int event, double t, double* y, double accuracy) override;
  bool project(double t, double* y, double tolerance) override;

 private:
  // Puts x's q and u into y.
  void store(const ModelState& x, double* y) const;

  HopContext& context_;
  ModelDynamics* dynamics_ = nullptr;
  int n_ = 0;
  HybridState hybrid_;
  ModelState last_;
};

}  // namespace vppsim
