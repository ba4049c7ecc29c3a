#include "controllers/fixed_angle.h"
#include "bodies/units.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {

void checkAngle(double angle_of_attack) {
  if (!(angle_of_attack > 0.0 && angle_of_attack < kPi))
    throw std::invalid_argument("fixed_angle: angle_of_attack must be in (0, 180deg), got " +
                                std::to_string(angle_of_attack * 180.0 / kPi) + "deg");
}
}  // namespace

Direction2 fixedAngleDirection(double angle_of_attack, double vx) {
  checkAngle(angle_of_attack);
  // The foot goes ahead of the hip in the direction of travel; standing
  // still (vx = 0) counts as forward.
  const double ahead = vx < 0.0 ? -1.0 : 1.0;
  return {ahead * std::cos(angle_of_attack), -std::sin(angle_of_attack)};
}

FixedAngle::FixedAngle(double angle_of_attack) : angle_of_attack_(angle_of_attack) {
  checkAngle(angle_of_attack);
}

}  // namespace vppsim
