// The controller registry: one explicit, sorted table per slot from the XML
// element name to a factory and the law's declaration (parameters with unit,
// default and range; sensors). No self-registration: every law is listed in
// registry.cpp, so reading that file tells what exists; a plugin's laws
// are added by the loader at start-up (controllers/plugins.h). What an entry holds
// is in controllers/law_entry.h.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bodies/parameters.h"
#include "controllers/law_entry.h"

namespace vppsim {

// Entries of a slot, sorted by name: the built-in laws and those of the
// plugins loaded (controllers/plugins.h).
const std::vector<LawEntry>& lawsOf(Slot slot);
// nullptr if the name is not registered in that slot.
const LawEntry* findLaw(Slot slot, const std::string& name);
// The slot of the first registered law of this name, in slot order; none
// when no slot has one.
std::optional<Slot> slotOfLawNamed(const std::string& name);
// Adds a plugin's law to its slot's table, sorted in. Only the plugin loader
// calls it, checked entry by entry (controllers/plugins.cpp), at start-up
// before anything reads the registry: the tables are not locked, and a
// pointer findLaw returned before would dangle.
void addPluginLaw(LawEntry entry);
// "none, vppc" for error messages.
std::string lawNames(Slot slot);

// The examples that messages and the generated reference show, taken from
// the registry so that no file outside controllers/ names a law: the path
// of the default leg-placement law's first parameter
// ("control/leg_placement/vbla@mu"), and a law element with one attribute
// (<vppc r_vpp="0.08"/>) and a list attribute (weights="8 1 1").
std::string exampleParameterPath();
std::string exampleLawElement();
std::string exampleListAttribute();

// A chosen law: its registered name and every declared parameter, with the
// defaults filled in; one per slot.
struct LawSelection {
  std::string name;
  ParamValues params;
};
using ControlSelection = std::map<Slot, LawSelection>;

}  // namespace vppsim
