// Fixed angle of attack: the classic SLIP leg placement ([P2] section
// II.B.1; Seyfarth et al. 2002, "A movement criterion for running").
//
// In flight the leg keeps a fixed angle alpha to the ground, the foot ahead
// of the hip in the direction of travel: for forward speed vx >= 0 the unit
// vector hip -> foot is (cos alpha, -sin alpha), for vx < 0 it is mirrored,
// (-cos alpha, -sin alpha). alpha = 90deg is a vertical leg. For the
// massless TSLIP leg the direction is set instantly, so only its value at
// touchdown matters. At vx = 0 the law points the foot forward (+x).
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// Unit vector hip -> foot for angle of attack alpha in (0, pi) rad and CoM
// forward speed vx; throws std::invalid_argument for alpha outside (0, pi).
Direction2 fixedAngleDirection(double angle_of_attack, double vx);

class FixedAngle : public LegPlacementLaw {
 public:
  // Throws std::invalid_argument for alpha outside (0, pi).
  explicit FixedAngle(double angle_of_attack);
  static constexpr SensorSet kSensors = kComVelocity;
  SensorSet sensors() const override { return kSensors; }
  Direction2 footDirection(const SignalView& s) const override {
    return fixedAngleDirection(angle_of_attack_, s.comVx());
  }

 private:
  double angle_of_attack_;
};

}  // namespace vppsim
