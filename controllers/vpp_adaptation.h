// VPP adaptation at apex ([P1] section 2.3).
//
// `fixed` is VPPC-FP (2.3.2): the VPP stays where the hip-torque law puts it,
// gamma = gamma*.
//
// `lqr` is VPPC-LQR (2.3.3): at each apex the VPP angle for the next stance
// is a linear feedback of the apex state,
//   gamma_k = gamma* - K X_k,   X_k = [phi_k, xdot_k, phidot_k] - X*,   (eqs. 8, 10)
// with X* the fixed point's part of the apex state that gamma can steer (the
// apex height is decoupled and left to the height law, eq. 9). The gain K
// comes from the discrete LQR design on the linearised apex map
// (analysis/lqr_design.h) or is given explicitly. Units are SI and radians:
// K has units rad/rad, rad/(m/s), rad/(rad/s). gamma is not saturated: the
// paper gives no limit, and eq. (2) is defined for any VPP angle.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/laws.h"

namespace vppsim {

class FixedVpp : public VppAdaptationLaw {
 public:
  double vppAngleAtApex(const ApexState&, double nominal_gamma) const override {
    return nominal_gamma;
  }
};

class LqrVpp : public VppAdaptationLaw {
 public:
  static constexpr std::size_t kStates = 3;  // TSLIP: [phi, xdot, phidot]

  // gain: K (kStates values); reference: X* (kStates values).
  LqrVpp(std::vector<double> gain, std::vector<double> reference)
      : gain_(std::move(gain)), reference_(std::move(reference)) {
    if (gain_.size() != kStates || reference_.size() != kStates)
      throw std::invalid_argument("<lqr> gain and reference need " + std::to_string(kStates) +
                                  " values each ([phi, vx, phidot]), got " +
                                  std::to_string(gain_.size()) + " and " +
                                  std::to_string(reference_.size()));
  }
  double vppAngleAtApex(const ApexState& apex, double nominal_gamma) const override {
    const double x[kStates] = {apex.phi - reference_[0], apex.vx - reference_[1],
                               apex.phidot - reference_[2]};
    double kx = 0;
    for (std::size_t i = 0; i < kStates; ++i) kx += gain_[i] * x[i];
    return nominal_gamma - kx;
  }

 private:
  std::vector<double> gain_;
  std::vector<double> reference_;
};

}  // namespace vppsim
