// Writing small scenario texts and catching the reader's message: the
// helpers the scenario-reader tests share.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace vppsim::test_support {

// "<scenario name="s">" + lines + "</scenario>", one entry a line, so that
// lines[i] is on line i + 2 of the file.
inline std::string scenarioWith(const std::vector<std::string>& lines) {
  std::string xml = "<scenario name=\"s\">\n";
  for (const auto& l : lines) xml += l + "\n";
  return xml + "</scenario>\n";
}

// The message of the ScenarioError that reading xml as "t.xml" (with the
// --set overrides given) throws, "" if none.
inline std::string errorOf(const std::string& xml, const std::vector<std::string>& sets = {}) {
  try {
    std::vector<Override> overrides;
    for (const auto& s : sets) overrides.push_back(parseOverride(s));
    readScenarioText(xml, "t.xml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vppsim::test_support
