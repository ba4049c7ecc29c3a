// Velocity-based leg adjustment, VBLA ([P1] section 2.4.1, eq. 14).
//
// During flight the leg points along O = (1 - mu) V + mu G, with V the CoM
// velocity and G = [0, -g]: mu = 0 puts the leg along the velocity, mu = 1
// vertical. For the massless TSLIP leg the direction is set instantly.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// Eq. (14): unit vector along (1 - mu) [vx, vy] + mu [0, -g].
Direction2 vblaDirection(double mu, double vx, double vy, double g);

class Vbla : public LegPlacementLaw {
 public:
  Vbla(double mu, double gravity) : mu_(mu), gravity_(gravity) {}
  static constexpr SensorSet kSensors = kComVelocity;
  SensorSet sensors() const override { return kSensors; }
  Direction2 footDirection(const SignalView& s) const override {
    return vblaDirection(mu_, s.comVx(), s.comVy(), gravity_);
  }

 private:
  double mu_;
  double gravity_;
};

}  // namespace vppsim
