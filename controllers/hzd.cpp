// HZD trunk control; equations and derivation in hzd.h.
#include "controllers/hzd.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vppsim {

double hzdTorque(double leg_force, double leg_length, double hip_angle, double trunk_angle, double trunk_rate,
                 double inertia, double r_com, double kp, double kd, double phi_ref) {
  if (!(leg_length > r_com))
    throw std::logic_error("hzd: leg length l = " + std::to_string(leg_length) +
                           " m is not longer than r_CoM = " + std::to_string(r_com) +
                           " m, so the torque's denominator l + r_CoM cos(psi) may vanish");
  const double v = -kp * (trunk_angle - phi_ref) - kd * trunk_rate;
  return leg_length * (inertia * v + r_com * leg_force * std::sin(hip_angle)) /
         (leg_length + r_com * std::cos(hip_angle));
}

Hzd::Hzd(double kp, double kd, double phi_ref, const TrunkParams& trunk)
    : kp_(kp), kd_(kd), phi_ref_(phi_ref), inertia_(trunk.inertia), r_com_(trunk.hip_to_com) {
  if (!(std::isfinite(kp) && kp >= 0) || !(std::isfinite(kd) && kd >= 0))
    throw std::invalid_argument("hzd: gains must be finite and >= 0, got kp = " + std::to_string(kp) +
                                " 1/s^2, kd = " + std::to_string(kd) + " 1/s");
  if (!std::isfinite(phi_ref)) throw std::invalid_argument("hzd: phi_ref must be finite");
  if (!(inertia_ > 0) || !(r_com_ >= 0))
    throw std::invalid_argument(
        "hzd: needs trunk inertia > 0 and hip_to_com >= 0, got J = " + std::to_string(inertia_) +
        " kg m^2, r_CoM = " + std::to_string(r_com_) + " m");
}

double Hzd::stanceTorque(const SignalView& s) const {
  return hzdTorque(s.legForce(), s.legLength(), s.hipAngle(), s.trunkAngle(), s.trunkRate(), inertia_, r_com_,
                   kp_, kd_, phi_ref_);
}

}  // namespace vppsim
