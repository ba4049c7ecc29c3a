// The controller catalogue and the scenario reference (scenario/catalogue.h): every
// registered law with its sensors and every declared attribute appear, ranges
// keep their open and closed ends, Markdown cells are escaped, and
// docs/scenario-reference.md is exactly what `vppsim list --markdown` prints.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/registry.h"
#include "scenario/catalogue.h"
#include "scenario/scenario.h"

namespace vppsim {
namespace {

std::string commandOutput(const std::string& args) {
  const std::string cmd = std::string(VPPSIM_BINARY) + " " + args;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  EXPECT_EQ(pclose(pipe), 0) << cmd;
  return out;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Catalogue, EveryLawWithItsSensorsAndAttributes) {
  const std::string text = catalogueText();
  const std::string md = catalogueMarkdown();
  for (Slot slot : allSlots()) {
    // [16] 4: leg placement and hip torque have no default; the reader requires them.
    const std::string heading = std::string("<") + slotName(slot) + ">  " +
                                (slotRequired(slot) ? std::string("Required: every scenario names its law")
                                                    : "(default: " + std::string(defaultLawName(slot)) + ")");
    EXPECT_TRUE(contains(text, heading)) << slotName(slot);
    EXPECT_TRUE(contains(md, std::string("### `<") + slotName(slot) + ">`")) << slotName(slot);
    for (const LawEntry& law : lawsOf(slot)) {
      EXPECT_TRUE(contains(text, "  <" + law.name + ">  " + law.summary)) << law.name;
      EXPECT_TRUE(contains(md, "#### `<" + law.name + ">`")) << law.name;
      std::string sensors, md_sensors;
      for (const std::string& s : sensorNames(law.sensors)) {
        sensors += (sensors.empty() ? "" : ", ") + s;
        md_sensors += (md_sensors.empty() ? "" : ", ") + ("`" + s + "`");
      }
      EXPECT_TRUE(contains(text, "senses: " + (sensors.empty() ? std::string("nothing") : sensors)))
          << law.name;
      EXPECT_TRUE(contains(md, "Senses: " + (sensors.empty() ? std::string("nothing") : md_sensors) + "."))
          << law.name;
      for (const ParamSpec& p : law.params) {
        EXPECT_TRUE(contains(md, "| `" + p.name + "` | ")) << law.name << " " << p.name;
        EXPECT_TRUE(contains(text, p.rangeText())) << law.name << " " << p.name;
      }
    }
  }
  for (const ParamSpec& p : legParamSpecs(ModelType::Xtslip))
    EXPECT_TRUE(contains(md, "| `" + p.name + "` | ")) << p.name;
  EXPECT_TRUE(contains(md, "| `leg_mass_ratio` | "));
  EXPECT_TRUE(contains(md, "| `horizon` | count | 100 | [1, 100000] |"));
}

// [16] 7: the scenario's own elements are in the reference too, every
// numeric attribute the reader declares for them.
TEST(Catalogue, ScenarioSettingsWithEveryDeclaredAttribute) {
  const std::string md = catalogueMarkdown();
  EXPECT_TRUE(contains(md, "## Scenario settings"));
  for (const SettingsTable& t : scenarioSettingsTables(ModelType::Xtslip)) {
    EXPECT_TRUE(contains(md, "#### `<" + t.element + ">`")) << t.element;
    for (const ParamSpec& p : t.attributes) EXPECT_TRUE(contains(md, "| `" + p.name + "` | ")) << p.name;
  }
  EXPECT_TRUE(contains(md, "| `hops` | count | 20 | [1, 1000000] |"));
  EXPECT_TRUE(contains(md, "| `trajectory_interval` | s | 0.005 | [0, 10] s |"));
  EXPECT_TRUE(contains(catalogueText(), "<simulate>"));
}

TEST(Catalogue, RangesKeepOpenAndClosedEndsAndDefaultsTheirUnits) {
  const std::string md = catalogueMarkdown();
  EXPECT_TRUE(contains(md, "| `mu` | 1 | 0.36 | [0, 1] |"));
  EXPECT_TRUE(contains(md, "| `gamma` | rad | 0deg | (-90deg, 90deg) |"));
  EXPECT_TRUE(contains(md, "| `damping_ratio` | 1 | 0 | [0, 1) |"));
  EXPECT_TRUE(contains(md, "| `apex_height` | m | 1.125 | (0, 10] m |"));
  // No default: the meaning says what happens; a list says so in its unit and range.
  EXPECT_TRUE(contains(md, "| `stiffness` | N/m | — |"));
  EXPECT_TRUE(contains(md, "| `weights` | 1, list | — | each in [0, 1000000] |"));
  // The XTSLIP table has Table 1's XTSLIP trunk.
  EXPECT_TRUE(contains(md, "| `mass` | kg | 54 |"));
}

TEST(Catalogue, MarkdownCellsAreEscaped) {
  const std::string md = catalogueMarkdown();
  EXPECT_TRUE(contains(md, "saturation \\|tau\\| <= max_torque")) << "a bare | would split the cell";
  EXPECT_TRUE(contains(md, "VPP angle gamma\\*"));
  EXPECT_FALSE(contains(md, "saturation |tau|"));
}

TEST(Catalogue, ScenarioReferenceIsCurrent) {
  const std::string path = std::string(VPPSIM_SCENARIO_DIR) + "/../docs/scenario-reference.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " is missing: generate it with "
                  << "`./build/app/vppsim list --markdown > docs/scenario-reference.md`";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string generated = commandOutput("list --markdown");
  EXPECT_EQ(generated, catalogueMarkdown());
  EXPECT_TRUE(doc.str() == generated) << "docs/scenario-reference.md is stale: regenerate it with "
                                         "`./build/app/vppsim list --markdown > docs/scenario-reference.md`";
}

}  // namespace
}  // namespace vppsim
