// Sensor names and the error raised when a law reads an undeclared signal.
#include "bodies/signals.h"

#include <stdexcept>

namespace vppsim {
namespace {
const char* const kSensorNames[] = {"leg_force",    "leg_length",  "leg_rate",     "hip_angle",
                                    "hip_rate",     "trunk_angle", "trunk_rate",   "com_velocity",
                                    "com_position", "leg_angle",   "foot_position"};
}

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::FlightAscent:
      return "flight_ascent";
    case Phase::FlightDescent:
      return "flight_descent";
    case Phase::StanceCompression:
      return "stance_compression";
    case Phase::StanceDecompression:
      return "stance_decompression";
  }
  return "?";
}

std::vector<std::string> sensorNames(SensorSet set) {
  std::vector<std::string> names;
  for (unsigned bit = 0; bit < sizeof(kSensorNames) / sizeof(kSensorNames[0]); ++bit)
    if (set & (1u << bit)) names.emplace_back(kSensorNames[bit]);
  return names;
}

void SignalView::throwUndeclared(Sensor which) {
  const auto names = sensorNames(which);
  throw std::logic_error("control law read the signal '" + (names.empty() ? "?" : names[0]) +
                         "' that it does not declare among its sensors");
}

}  // namespace vppsim
