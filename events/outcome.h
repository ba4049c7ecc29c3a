// How a run ends, with the one table of the outcomes' names and of the exit
// status `vppsim run` gives each (README, "Exit status"). Plain: no
// Simbody, so that the scenario reader, the sweep journal and a plugin law
// can name outcomes without the engine.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vppsim {

enum class Outcome {
  Running,            // not finished yet
  Completed,          // the requested number of hops
  TimeLimit,          // max_time reached first
  Fell,               // hip on the ground or trunk horizontal
  NoTouchdown,        // the leg cannot be placed above the ground at apex, or never reaches it
  NoTakeoff,          // a stance that never ends (the leg came to rest loaded)
  IntegratorFailure,  // the integrator could not continue
  NonFinite,          // NaN or infinite state
  LawFailure          // a control law could not compute its output in the state reached
};

// "completed", "time_limit", "fell", ...
const char* outcomeName(Outcome o);
std::optional<Outcome> outcomeFromName(const std::string& name);
// The exit status of `vppsim run` for a run that ended so: 0 for a run that
// ended normally (completed, time limit), 3 and up for a failure.
int outcomeExitStatus(Outcome o);
// The names a finished run can end with (every outcome but "running").
const std::vector<std::string>& finalOutcomeNames();

}  // namespace vppsim
