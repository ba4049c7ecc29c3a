// The controller catalogue and the scenario reference, both generated from
// the declarations that the scenario reader checks against: the control laws
// of the registry (controllers/registry.cpp) with their ParamSpecs and
// sensors, the model attributes (bodies/parameters.h) and the <robustness>
// attributes (scenario/scenario.h). Nothing here is written by hand except the
// introductory paragraphs, so the listing cannot drift from what a scenario
// may say.
//
// catalogueText() is what `vppsim list` prints; catalogueMarkdown() is what
// `vppsim list --markdown` prints and what docs/scenario-reference.md holds
// (a test compares the two). For every law, by slot: its element name, one
// line of what it is, the default law of the slot, the signals it reads
// (sensorNames, bodies/signals.h), and per attribute its unit, default,
// valid range ("[" and "]" include the end, "(" and ")" exclude it; angles
// in degrees) and meaning.
#pragma once

#include <string>

namespace vppsim {

// Plain text for a terminal, columns aligned.
std::string catalogueText();
// GitHub-flavoured Markdown with one table per element.
std::string catalogueMarkdown();

}  // namespace vppsim
