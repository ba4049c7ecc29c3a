// The one pi of vppsim, and the degree in radians. Scenario files write
// angles in rad or deg (docs/conventions.md, "Units"); everything inside is radians.
#pragma once

namespace vppsim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;       // rad per degree
inline constexpr double kRadToDeg = 180.0 / kPi;  // degrees per rad

}  // namespace vppsim
