// The apex state as a vector ([P1] eq. 1) and the places of its components:
// TSLIP [y, phi, vx, phidot], XTSLIP [y, phi_leg, phi, vx, phi_leg_rate,
// phidot]. Plain (no Simbody, no Eigen), for the scenario reader and the
// law interface; bodies/legged_model.h converts to and from Eigen vectors.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bodies/export.h"
#include "bodies/parameters.h"

namespace vppsim {

struct ApexLayout {
  std::vector<std::string> names;       // "y", "phi", "vx", "phidot"[, "phi_leg", "phi_leg_rate"]
  int y, phi, vx, phidot;               // indices
  int phi_leg = -1, phi_leg_rate = -1;  // XTSLIP only
  std::size_t size() const { return names.size(); }
};

VPPSIM_API const ApexLayout& apexLayoutOf(ModelType type);

// The apex state as values in the layout's order (as apexVector, plain).
VPPSIM_API std::vector<double> apexValues(const ApexState& a, const ApexLayout& layout);
// "phi, vx, phidot": every component but the height, the states X of
// [P1] eq. (8) a VPP adaptation steers, for messages.
VPPSIM_API std::string controlledStateNames(const ApexLayout& layout);

}  // namespace vppsim
