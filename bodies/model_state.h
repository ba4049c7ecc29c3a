// The state of a hopper as plain numbers, the same for every engine: time,
// the generalised coordinates and speeds, and the hybrid part the events
// change (phase, stance foot point, leg rest length, VPP angle).
//
// q and u follow the Simbody mobilizers of bodies/simbody_bodies.h, so the
// two engines share one layout: TSLIP q = [phi, x, y] of the trunk CoM,
// XTSLIP adds the hip angle psi = phi_l - phi; u = dq/dt in both. A model
// with fewer than kMaxCoordinates leaves the rest zero.
#pragma once

#include <array>

#include "bodies/signals.h"

namespace vppsim {

constexpr int kMaxCoordinates = 4;
using Coordinates = std::array<double, kMaxCoordinates>;

struct HybridState {
  Phase phase = Phase::FlightDescent;
  double foot_x = 0;       // stance foot point on the ground (m)
  double rest_length = 0;  // leg rest length in force (m)
  double vpp_angle = 0;    // VPP angle gamma for this stance (rad)
};

inline bool operator==(const HybridState& a, const HybridState& b) {
  return a.phase == b.phase && a.foot_x == b.foot_x && a.rest_length == b.rest_length &&
         a.vpp_angle == b.vpp_angle;
}
inline bool operator!=(const HybridState& a, const HybridState& b) { return !(a == b); }

struct ModelState {
  double t = 0;
  Coordinates q{}, u{};
  HybridState hybrid;
};

}  // namespace vppsim
