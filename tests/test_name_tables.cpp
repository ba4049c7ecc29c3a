// The name tables of the enums the scenario names (Unit, ModelType,
// SettlingSignal, ProbeVerdict): every value has a distinct name that parses
// back to it, and the HZD gains carry their units (1/s^2, 1/s) into the
// catalogue, the ranges and the reader's messages.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "analysis/metric_names.h"
#include "analysis/robustness.h"
#include "bodies/parameters.h"
#include "controllers/registry.h"
#include "scenario/catalogue.h"
#include "scenario/scenario.h"

namespace vppsim {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(NameTables, UnitSymbolsRoundTrip) {
  std::set<std::string> seen;
  for (const UnitInfo& info : kUnits) {
    EXPECT_STREQ(unitSymbol(info.unit), info.symbol);
    EXPECT_EQ(unitFromSymbol(unitSymbol(info.unit)), info.unit) << info.symbol;
    EXPECT_TRUE(seen.insert(info.symbol).second) << "duplicate symbol " << info.symbol;
  }
  // Every enumerator up to Count has a row, in declaration order.
  EXPECT_EQ(static_cast<int>(std::size(kUnits)), static_cast<int>(Unit::Count) + 1);
  for (std::size_t i = 0; i < std::size(kUnits); ++i) EXPECT_EQ(static_cast<std::size_t>(kUnits[i].unit), i);
  EXPECT_FALSE(unitFromSymbol("furlong").has_value());
}

TEST(NameTables, UnitWrittenAs) {
  EXPECT_EQ(unitWrittenAs(Unit::None), "a plain number");
  EXPECT_EQ(unitWrittenAs(Unit::Count), "an integer");
  EXPECT_EQ(unitWrittenAs(Unit::Meter), "a plain number in SI units (m)");
  EXPECT_EQ(unitWrittenAs(Unit::PerSecond2), "a plain number in SI units (1/s^2)");
  EXPECT_EQ(unitWrittenAs(Unit::PerSecond), "a plain number in SI units (1/s)");
  EXPECT_EQ(unitWrittenAs(Unit::Radian),
            "a number with suffix rad or deg (e.g. 1.92rad or 110deg); 0 may be bare");
}

TEST(NameTables, ModelTypesRoundTrip) {
  for (const auto& [type, name] : kModelTypeNames) {
    EXPECT_STREQ(modelTypeName(type), name);
    EXPECT_EQ(modelTypeFromName(modelTypeName(type)), type);
  }
  EXPECT_EQ(modelTypeNames(), (std::vector<std::string>{"tslip", "xtslip"}));
  EXPECT_FALSE(modelTypeFromName("slip").has_value());
}

TEST(NameTables, SettlingSignalsRoundTrip) {
  for (const auto& [signal, name] : kSettlingSignalNames) {
    EXPECT_STREQ(settlingSignalName(signal), name);
    EXPECT_EQ(settlingSignalFromName(settlingSignalName(signal)), signal);
  }
  EXPECT_EQ(settlingSignalNames(), (std::vector<std::string>{"trunk_angle", "vx", "trunk_rate"}));
  EXPECT_THROW(settlingSignalFromName("y"), std::invalid_argument);
}

TEST(NameTables, ProbeVerdictNames) {
  EXPECT_STREQ(probeVerdictName(ProbeVerdict::Converged), "converged");
  EXPECT_STREQ(probeVerdictName(ProbeVerdict::TooSlow), "too_slow");
  EXPECT_STREQ(probeVerdictName(ProbeVerdict::Failed), "failed");
}

TEST(NameTables, HzdGainsHaveTheirUnits) {
  const LawEntry* hzd = nullptr;
  for (Slot slot : allSlots())
    for (const LawEntry& law : lawsOf(slot))
      if (law.name == "hzd") hzd = &law;
  ASSERT_NE(hzd, nullptr);
  Unit kp = Unit::None, kd = Unit::None;
  for (const ParamSpec& p : hzd->params) {
    if (p.name == "kp") kp = p.unit;
    if (p.name == "kd") kd = p.unit;
  }
  EXPECT_EQ(kp, Unit::PerSecond2);
  EXPECT_EQ(kd, Unit::PerSecond);
  const std::string text = catalogueText();
  EXPECT_TRUE(contains(text, "[0, 1000000] 1/s^2    stiffness of the trunk-angle error")) << text;
  EXPECT_TRUE(contains(text, "[0, 10000] 1/s        damping of the trunk-angle error")) << text;
  EXPECT_TRUE(contains(catalogueMarkdown(), "| `kp` | 1/s^2 | 400 | [0, 1000000] 1/s^2 |"));
  EXPECT_TRUE(contains(catalogueMarkdown(), "| `kd` | 1/s | 40 | [0, 10000] 1/s |"));
}

TEST(NameTables, HzdGainMessagesNameTheUnit) {
  const auto message = [](const std::string& kp) {
    const std::string xml =
        "<scenario name=\"t\"><control><leg_placement><vbla/></leg_placement><hip_torque><hzd kp=\"" + kp +
        "\"/></hip_torque></control></scenario>";
    try {
      readScenarioText(xml, "t.xml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(message("x"), "expected a plain number in SI units (1/s^2)")) << message("x");
  EXPECT_TRUE(contains(message("-1"), "must be in [0, 1000000] 1/s^2, got -1")) << message("-1");
  EXPECT_TRUE(contains(message("5deg"), "this value is in 1/s^2")) << message("5deg");
}

}  // namespace
}  // namespace vppsim
