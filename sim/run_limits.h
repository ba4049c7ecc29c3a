// The limits of one run that a scenario's <simulate> element sets: how many
// hops, how much simulated time, how accurately, with which integrator and
// on which engine.
// Plain (no Simbody), so that the scenario layer holds them without the
// engine's headers; sim/hopper.h's RunSettings extends them with what only a
// program sets (trajectory sink, observers, watchdog).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vppsim {

// Dop853 and Dopri5 are vppsim's own event stepper (sim/event_stepper.h)
// with the 8th- or 5th-order pair; the other two are Simbody's TimeStepper.
enum class Integrator { Dop853, Dopri5, SimbodyMerson, SimbodyCpodes };

// The scenario name of an integrator ("dop853", ...), and back.
const char* integratorName(Integrator integrator);
std::optional<Integrator> integratorFromName(const std::string& name);
// Every integrator's name, in the order of the enum.
std::vector<std::string> integratorNames();

// Where the equations of motion come from (docs/engines.md): Simbody, the
// reference and the default, or the native equations written out by hand
// (sim/native_dynamics.h), the same model about 50 times faster. Simbody's
// TimeStepper integrators need the Simbody engine.
enum class Engine { Simbody, Native };
const char* engineName(Engine engine);
std::optional<Engine> engineFromName(const std::string& name);
std::vector<std::string> engineNames();

struct RunLimits {
  int hops = 20;           // stop after this many apex-to-apex hops
  double max_time = 60.0;  // s, stop at this time at the latest
  double accuracy = 1e-8;  // relative accuracy of the integration
  Integrator integrator = Integrator::Dop853;
  Engine engine = Engine::Simbody;
};

}  // namespace vppsim
