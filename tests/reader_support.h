// Writing small scenario texts and catching the reader's message: the
// helpers the scenario-reader tests share.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"

namespace vppsim::test_support {

// The laws of the two slots every scenario names (issue 16, item 4) that a
// test's lines may leave out: the paper's leg placement, no hip torque.
inline const std::vector<std::pair<std::string, std::string>>& requiredSlotDefaults() {
  static const std::vector<std::pair<std::string, std::string>> slots = {
      {"leg_placement", "<leg_placement><vbla/></leg_placement>"},
      {"hip_torque", "<hip_torque><none/></hip_torque>"}};
  return slots;
}

// Both, as one <control>.
inline const char* kRequiredControl =
    "<control><leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque></control>";

// "<scenario name="s">" + lines + "</scenario>", one entry a line, so that
// lines[i] is on line i + 2 of the file. A required slot that the lines'
// own <control> (outside <compare>) leaves out is added to it, on the same
// line; lines without a <control> get one after them.
inline std::string scenarioWith(std::vector<std::string> lines) {
  std::string top;
  int control_line = -1;
  bool in_compare = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("<compare") != std::string::npos) in_compare = true;
    if (!in_compare) {
      top += lines[i];
      if (control_line < 0 && lines[i].find("<control>") != std::string::npos)
        control_line = static_cast<int>(i);
    }
    if (lines[i].find("</compare>") != std::string::npos) in_compare = false;
  }
  std::string missing;
  for (const auto& [slot, element] : requiredSlotDefaults())
    if (top.find("<" + slot + ">") == std::string::npos) missing += element;
  if (control_line >= 0) {
    std::string& line = lines[static_cast<std::size_t>(control_line)];
    line.insert(line.find("<control>") + 9, missing);
  } else {
    lines.push_back("<control>" + missing + "</control>");
  }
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
