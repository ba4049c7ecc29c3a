// A hopper as a SteppedSystem; see hop_system.h.
#include "sim/hop_system.h"

#include <vector>

namespace vppsim {

void HopSystem::start(ModelDynamics& dynamics, const ModelState& x) {
  dynamics_ = &dynamics;
  n_ = dynamics.coordinates();
  hybrid_ = x.hybrid;
  last_ = x;
}

void HopSystem::stateVector(const ModelState& x, std::vector<double>& y) const {
  y.assign(2 * n_, 0.0);
  store(x, y.data());
}

void HopSystem::store(const ModelState& x, double* y) const {
  for (int i = 0; i < n_; ++i) {
    y[i] = x.q[i];
    y[n_ + i] = x.u[i];
  }
}

const ModelState& HopSystem::at(double t, const double* y) {
  last_.t = t;
  for (int i = 0; i < n_; ++i) {
    last_.q[i] = y[i];
    last_.u[i] = y[n_ + i];
  }
  last_.hybrid = hybrid_;
  return last_;
}

void HopSystem::derivative(double t, const double* y, double* dy) {
  dynamics_->derivatives(at(t, y), dy, dy + n_);
}

double HopSystem::witness(int event, double t, const double* y) {
  return hopWitness(context_, event, at(t, y));
}

bool HopSystem::handle(int event, double t, double* y, double accuracy) {
  at(t, y);
  const bool stop = handleHopEvent(context_, event, last_, accuracy);
  hybrid_ = last_.hybrid;
  store(last_, y);
  return stop;
}

bool HopSystem::project(double t, double* y, double tolerance) {
  at(t, y);
  if (!dynamics_->project(last_, tolerance)) return false;
  store(last_, y);
  return true;
}

}  // namespace vppsim
