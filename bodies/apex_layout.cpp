// The two apex layouts and the apex state in them; see apex_layout.h.
#include "bodies/apex_layout.h"

namespace vppsim {

const ApexLayout& apexLayoutOf(ModelType type) {
  static const ApexLayout tslip{{"y", "phi", "vx", "phidot"}, 0, 1, 2, 3};
  static const ApexLayout xtslip{{"y", "phi_leg", "phi", "vx", "phi_leg_rate", "phidot"}, 0, 2, 3, 5, 1, 4};
  return type == ModelType::Tslip ? tslip : xtslip;
}

std::vector<double> apexValues(const ApexState& a, const ApexLayout& l) {
  std::vector<double> v(l.size());
  v[l.y] = a.y;
  v[l.phi] = a.phi;
  v[l.vx] = a.vx;
  v[l.phidot] = a.phidot;
  if (l.phi_leg >= 0) v[l.phi_leg] = a.phi_leg;
  if (l.phi_leg_rate >= 0) v[l.phi_leg_rate] = a.phi_leg_rate;
  return v;
}

std::string controlledStateNames(const ApexLayout& layout) {
  std::string names;
  for (std::size_t c = 0; c < layout.size(); ++c)
    if (static_cast<int>(c) != layout.y) names += (names.empty() ? "" : ", ") + layout.names[c];
  return names;
}

}  // namespace vppsim
