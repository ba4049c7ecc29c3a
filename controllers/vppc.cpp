#include "controllers/vppc.h"

#include <cmath>

namespace vppsim {

double vppcTorque(double leg_force, double leg_length, double hip_angle, double r_com, double r_vpp,
                  double gamma) {
  const double num = r_com * std::sin(hip_angle) + r_vpp * std::sin(hip_angle - gamma);
  const double den = leg_length + r_com * std::cos(hip_angle) + r_vpp * std::cos(hip_angle - gamma);
  return leg_force * leg_length * num / den;
}

}  // namespace vppsim
