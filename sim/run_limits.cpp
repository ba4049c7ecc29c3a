// The one name table of the integrators, and of the engines; see run_limits.h.
#include "sim/run_limits.h"

#include <utility>

#include "bodies/name_table.h"

namespace vppsim {
namespace {
constexpr std::pair<Integrator, const char*> kIntegratorNames[] = {
    {Integrator::Dop853, "dop853"},
    {Integrator::Dopri5, "dopri5"},
    {Integrator::SimbodyMerson, "simbody_merson"},
    {Integrator::SimbodyCpodes, "simbody_cpodes"},
};
constexpr std::pair<Engine, const char*> kEngineNames[] = {
    {Engine::Simbody, "simbody"},
    {Engine::Native, "native"},
};
}  // namespace

const char* integratorName(Integrator integrator) { return nameIn(kIntegratorNames, integrator); }

std::optional<Integrator> integratorFromName(const std::string& name) {
  return valueIn(kIntegratorNames, name);
}

std::vector<std::string> integratorNames() { return namesIn(kIntegratorNames); }

const char* engineName(Engine engine) { return nameIn(kEngineNames, engine); }

std::optional<Engine> engineFromName(const std::string& name) { return valueIn(kEngineNames, name); }

std::vector<std::string> engineNames() { return namesIn(kEngineNames); }

}  // namespace vppsim
