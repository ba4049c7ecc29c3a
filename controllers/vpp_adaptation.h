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

#include "bodies/apex_layout.h"
#include "controllers/laws.h"

namespace vppsim {

class FixedVpp : public VppAdaptationLaw {
 public:
  double vppAngleAtApex(const ApexState&, double nominal_gamma) const override { return nominal_gamma; }
};

class LqrVpp : public VppAdaptationLaw {
 public:
  // gain: K, reference: X*, one value per apex component but the height
  // (layout order: TSLIP [phi, xdot, phidot], XTSLIP [phi_l, phi, xdot,
  // phi_l dot, phidot]).
  LqrVpp(std::vector<double> gain, std::vector<double> reference, const ApexLayout& layout)
      : gain_(std::move(gain)), reference_(std::move(reference)), layout_(layout) {
    const std::size_t n = layout_.size() - 1;
    if (gain_.size() != n || reference_.size() != n)
      throw std::invalid_argument("<lqr> gain and reference need " + std::to_string(n) + " values each (" +
                                  controlledStateNames(layout_) + "), got " + std::to_string(gain_.size()) +
                                  " and " + std::to_string(reference_.size()));
  }
  double vppAngleAtApex(const ApexState& apex, double nominal_gamma) const override {
    const std::vector<double> s = apexValues(apex, layout_);
    double kx = 0;
    std::size_t i = 0;
    for (std::size_t c = 0; c < s.size(); ++c) {
      if (static_cast<int>(c) == layout_.y) continue;
      kx += gain_[i] * (s[c] - reference_[i]);
      ++i;
    }
    return nominal_gamma - kx;
  }

 private:
  std::vector<double> gain_;
  std::vector<double> reference_;
  const ApexLayout& layout_;
};

// The weights of [P1]: TSLIP W = diag(8, 1, 1) (3.1.2) on [phi, xdot,
// phidot]; XTSLIP W = diag(0, 8, 1, 0, 1) (3.2.3) on [phi_l, phi, xdot,
// phi_l dot, phidot].
inline std::vector<double> lqrDefaultWeights(const ApexLayout& layout) {
  if (layout.phi_leg < 0) return {8, 1, 1};
  return {0, 8, 1, 0, 1};
}

}  // namespace vppsim
