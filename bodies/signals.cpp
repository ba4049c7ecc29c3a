// Sensor and phase names, and the error raised when a law reads an undeclared signal.
#include "bodies/signals.h"

#include "bodies/name_table.h"

#include <stdexcept>
#include <utility>

namespace vppsim {
namespace {
const char* const kSensorNames[] = {"leg_force",    "leg_length",  "leg_rate",     "hip_angle",
                                    "hip_rate",     "trunk_angle", "trunk_rate",   "com_velocity",
                                    "com_position", "leg_angle",   "foot_position"};
}

namespace {
constexpr std::pair<Phase, const char*> kPhaseNames[] = {
    {Phase::FlightAscent, "flight_ascent"},
    {Phase::FlightDescent, "flight_descent"},
    {Phase::StanceCompression, "stance_compression"},
    {Phase::StanceDecompression, "stance_decompression"},
};
}  // namespace

const char* phaseName(Phase p) { return nameIn(kPhaseNames, p); }

std::optional<Phase> phaseFromName(const std::string& name) { return valueIn(kPhaseNames, name); }

const std::vector<Phase>& allPhases() {
  static const std::vector<Phase> phases = valuesIn(kPhaseNames);
  return phases;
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
