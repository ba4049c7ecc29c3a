// VPP adaptation at apex ([P1] section 2.3). `fixed` is VPPC-FP (2.3.2): the
// VPP stays where the hip-torque law puts it, gamma = gamma*.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

class FixedVpp : public VppAdaptationLaw {
 public:
  double vppAngleAtApex(const ApexState&, double nominal_gamma) const override {
    return nominal_gamma;
  }
};
}  // namespace vppsim
