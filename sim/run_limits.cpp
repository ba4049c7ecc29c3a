// The one name table of the integrators; see run_limits.h.
#include "sim/run_limits.h"

#include <utility>

namespace vppsim {
namespace {
constexpr std::pair<Integrator, const char*> kIntegratorNames[] = {
    {Integrator::Dop853, "dop853"},
    {Integrator::Dopri5, "dopri5"},
    {Integrator::SimbodyMerson, "simbody_merson"},
    {Integrator::SimbodyCpodes, "simbody_cpodes"},
};
}  // namespace

const char* integratorName(Integrator integrator) {
  for (const auto& [kind, name] : kIntegratorNames)
    if (kind == integrator) return name;
  return "?";
}

std::optional<Integrator> integratorFromName(const std::string& name) {
  for (const auto& [kind, known] : kIntegratorNames)
    if (name == known) return kind;
  return std::nullopt;
}

std::vector<std::string> integratorNames() {
  std::vector<std::string> names;
  for (const auto& entry : kIntegratorNames) names.push_back(entry.second);
  return names;
}

}  // namespace vppsim
