// Regression tests for scenario-reader bugs found while fuzzing it
// (fuzz/fuzz_scenario.cpp, docs/hardening.md): each test holds the input
// that showed the bug and checks the clean rejection that replaced it.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario.h"

namespace vppsim {
namespace {

// The message of the ScenarioError that reading xml throws, "" if none.
std::string errorOf(const std::string& xml) {
  try {
    readScenarioText(xml, "t.xml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// Found while bounding the fuzzer's work: the grid size was a product of
// std::size_t that wrapped around. Five axes of 8192 = 2^13 points are 2^65
// points, which wrapped to 0: the file was accepted as a sweep with no grid
// points at all. The count now saturates and the grid is rejected.
TEST(ScenarioReaderFuzzRegressions, GridSizeProductDoesNotWrapAround) {
  const std::string xml = R"(<scenario name="s">
<sweep metrics="hops">
<parameter path="control/leg_placement/vbla@mu" from="0" to="1" steps="8192"/>
<parameter path="initial/apex@vx" from="0" to="1" steps="8192"/>
<parameter path="initial/apex@height" from="1.2" to="2" steps="8192"/>
<parameter path="initial/apex@trunk_rate" from="0rad/s" to="1rad/s" steps="8192"/>
<parameter path="simulate@max_time" from="1" to="2" steps="8192"/>
</sweep>
<control><leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque></control>
</scenario>
)";
  const std::string message = errorOf(xml);
  EXPECT_NE(message.find("t.xml:2: <sweep> grid of 8192 x 8192 x 8192 x 8192 x 8192 points: more "
                         "than 100000, the most a sweep may have"),
            std::string::npos)
      << message;
}

// 317 x 316 = 100172 points, just over the limit: rejected before any point
// is read.
TEST(ScenarioReaderFuzzRegressions, GridJustOverTheLimitIsRejected) {
  const std::string xml = R"(<scenario name="s">
<sweep metrics="hops">
<parameter path="control/leg_placement/vbla@mu" from="0" to="1" steps="317"/>
<parameter path="initial/apex@vx" from="0" to="1" steps="316"/>
</sweep>
<control><leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque></control>
</scenario>
)";
  EXPECT_NE(errorOf(xml).find("<sweep> grid of 317 x 316 points: more than 100000"), std::string::npos)
      << errorOf(xml);
}
}  // namespace
}  // namespace vppsim
