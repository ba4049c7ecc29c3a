// The one table of the run outcomes; see outcome.h.
#include "events/outcome.h"

namespace vppsim {
namespace {
struct OutcomeEntry {
  Outcome outcome;
  const char* name;
  int exit_status;
};
// Exit status 4 is an error inside vppsim and 9 a setup (LQR design)
// failure, neither an outcome of a run (app/main.cpp).
constexpr OutcomeEntry kOutcomes[] = {
    {Outcome::Running, "running", 0},
    {Outcome::Completed, "completed", 0},
    {Outcome::TimeLimit, "time_limit", 0},
    {Outcome::Fell, "fell", 3},
    {Outcome::NoTouchdown, "no_touchdown", 5},
    {Outcome::NoTakeoff, "no_takeoff", 6},
    {Outcome::IntegratorFailure, "integrator_failure", 7},
    {Outcome::NonFinite, "non_finite", 8},
    {Outcome::LawFailure, "law_failure", 10},
};

const OutcomeEntry& entryOf(Outcome o) {
  for (const OutcomeEntry& e : kOutcomes)
    if (e.outcome == o) return e;
  return kOutcomes[0];
}
}  // namespace

const char* outcomeName(Outcome o) { return entryOf(o).name; }

int outcomeExitStatus(Outcome o) { return entryOf(o).exit_status; }

std::optional<Outcome> outcomeFromName(const std::string& name) {
  for (const OutcomeEntry& e : kOutcomes)
    if (name == e.name) return e.outcome;
  return std::nullopt;
}

const std::vector<std::string>& finalOutcomeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const OutcomeEntry& e : kOutcomes)
      if (e.outcome != Outcome::Running) out.emplace_back(e.name);
    return out;
  }();
  return names;
}

}  // namespace vppsim
