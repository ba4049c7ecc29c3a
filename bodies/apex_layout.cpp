// The two apex layouts; see apex_layout.h.
#include "bodies/apex_layout.h"

namespace vppsim {

const ApexLayout& apexLayoutOf(ModelType type) {
  static const ApexLayout tslip{{"y", "phi", "vx", "phidot"}, 0, 1, 2, 3};
  static const ApexLayout xtslip{{"y", "phi_leg", "phi", "vx", "phi_leg_rate", "phidot"}, 0, 2, 3, 5, 1, 4};
  return type == ModelType::Tslip ? tslip : xtslip;
}

}  // namespace vppsim
