// Issue 16, items 2, 4 and 7: units that cannot be mistaken (a non-zero
// angle or rate carries rad, deg, rad/s or deg/s wherever a number is
// written), explicit control slots checked against the model, overrides
// that cannot switch a law, and a reference that lists every attribute the
// reader accepts. Expected messages and values are worked out by hand in
// the comments.
#include <gtest/gtest.h>

#include "reader_support.h"

#include <string>
#include <vector>

#include "bodies/units.h"
#include "scenario/catalogue.h"
#include "scenario/scenario.h"

namespace vppsim {
namespace {
using test_support::errorOf;
using test_support::scenarioWith;

std::string apex(const std::string& attributes) {
  return scenarioWith({"<initial><apex " + attributes + "/></initial>"});
}

// 1 rad = 57.2958deg, to 4 significant digits 57.3.
TEST(ScenarioUnits, BareAngleIsRefusedWithBothReadings) {
  EXPECT_EQ(errorOf(apex("trunk_angle=\"1\"")),
            "t.xml:2: <apex> trunk_angle: 1 has no unit: 1rad is 57.3deg; write 1deg or 1rad");
}

// 50 rad/s = 2864.79deg/s: 2865.
TEST(ScenarioUnits, BareRateIsRefusedWithBothReadings) {
  EXPECT_EQ(errorOf(apex("trunk_rate=\"50\"")),
            "t.xml:2: <apex> trunk_rate: 50 has no unit: 50rad/s is 2865deg/s; write 50deg/s or 50rad/s");
}

TEST(ScenarioUnits, ZeroMayBeBare) {
  const Scenario s = readScenarioText(
      scenarioWith({"<initial><apex trunk_rate=\"0\" trunk_angle=\"90deg\"/></initial>",
                    "<analysis fixed_point=\"1.1 90deg 0 -0\"/>",
                    "<control><leg_placement><vbla/></leg_placement><hip_torque><vppc gamma=\"0.0\"/>"
                    "</hip_torque></control>"}),
      "t.xml");
  EXPECT_EQ(s.initial.phidot, 0);
  EXPECT_EQ(s.control.at(Slot::HipTorque).params.at("gamma"), 0);
  EXPECT_EQ(s.analysis.fixed_point[3], 0);
}

TEST(ScenarioUnits, RadAndDegreesReadTheSameAngle) {
  const auto gamma = [](const std::string& text) {
    return readScenarioText(scenarioWith({"<control><leg_placement><vbla/></leg_placement><hip_torque><vppc "
                                          "gamma=\"" +
                                          text + "\"/></hip_torque></control>"}),
                            "t.xml")
        .control.at(Slot::HipTorque)
        .params.at("gamma");
  };
  EXPECT_EQ(gamma("1rad"), 1.0);
  EXPECT_DOUBLE_EQ(gamma("57.29577951308232deg"), 1.0);
  const Scenario s = readScenarioText(apex("trunk_rate=\"0.5rad/s\" trunk_angle=\"1.5rad\""), "t.xml");
  EXPECT_EQ(s.initial.phidot, 0.5);
  EXPECT_EQ(s.initial.phi, 1.5);
}

// 95 rad = 5443.1deg; 60 rad/s = 3437.7deg/s.
TEST(ScenarioUnits, OutOfRangeValueInTheUnitWritten) {
  EXPECT_EQ(errorOf(apex("trunk_angle=\"95rad\"")),
            "t.xml:2: <apex> trunk_angle: must be in (0deg, 180deg), got 95rad (5443deg)");
  EXPECT_EQ(errorOf(apex("trunk_angle=\"200deg\"")),
            "t.xml:2: <apex> trunk_angle: must be in (0deg, 180deg), got 200deg");
  EXPECT_EQ(errorOf(apex("trunk_rate=\"60rad/s\"")),
            "t.xml:2: <apex> trunk_rate: must be in [-2864.78897565deg/s, 2864.78897565deg/s], got 60rad/s "
            "(3438deg/s)");
}

TEST(ScenarioUnits, WrongSuffixes) {
  EXPECT_EQ(errorOf(apex("trunk_angle=\"1rad/s\"")),
            "t.xml:2: <apex> trunk_angle: got \"1rad/s\"; an angle is written with suffix rad or deg");
  EXPECT_EQ(
      errorOf(apex("trunk_rate=\"1rad\"")),
      "t.xml:2: <apex> trunk_rate: got \"1rad\"; an angular rate is written with suffix rad/s or deg/s");
  EXPECT_EQ(errorOf(apex("height=\"1rad\"")),
            "t.xml:2: <apex> height: got \"1rad\", but \"rad\" is allowed only on angles and angular rates; "
            "this value is in m, write a plain number in SI units (m)");
}

// 1.2 rad = 68.755deg.
TEST(ScenarioUnits, BareAngleBySetIsRefused) {
  EXPECT_EQ(errorOf(apex("trunk_angle=\"90deg\""), {"initial/apex@trunk_angle=1.2"}),
            "--set initial/apex@trunk_angle=1.2: <apex> trunk_angle: 1.2 has no unit: 1.2rad is 68.75deg; "
            "write 1.2deg or 1.2rad");
  EXPECT_EQ(errorOf(apex("trunk_angle=\"90deg\""), {"initial/apex@trunk_angle=1.2rad"}), "");
}

// 1.5 rad = 85.944deg.
TEST(ScenarioUnits, BareListElementIsRefused) {
  EXPECT_EQ(errorOf(scenarioWith({"<analysis fixed_point=\"1.1 1.5 3 0\"/>"})),
            "t.xml:2: <analysis> fixed_point: 1.5 has no unit: 1.5rad is 85.94deg; write 1.5deg or 1.5rad");
}

TEST(ScenarioUnits, BareAngleInAVariantOrASweepIsRefused) {
  const std::string set = errorOf(
      scenarioWith({"<compare>", "<variant name=\"a\">",
                    "<set path=\"initial/apex@trunk_angle\" value=\"2\"/>", "</variant>", "</compare>"}));
  EXPECT_EQ(
      set,
      "t.xml:4: <set path=\"initial/apex@trunk_angle\" value=\"2\">: <apex> trunk_angle: 2 has no unit: "
      "2rad is 114.6deg; write 2deg or 2rad");
  const std::string sweep =
      errorOf(scenarioWith({"<sweep metrics=\"hops\">",
                            "<parameter path=\"initial/apex@trunk_rate\" values=\"0 0.5\"/>", "</sweep>"}));
  EXPECT_EQ(sweep,
            "t.xml:3: <parameter path=\"initial/apex@trunk_rate\"> value 0.5: <apex> trunk_rate: 0.5 has no "
            "unit: 0.5rad/s is 28.65deg/s; write 0.5deg/s or 0.5rad/s");
}

// from="80deg" to="100deg" steps="3": 80, 90, 100 deg; the points after the
// first are written in SI with their unit, so each reads the swept value.
TEST(ScenarioUnits, SweepRangeInDegreesKeepsItsUnitAtEveryPoint) {
  const Scenario s = readScenarioText(
      scenarioWith({"<sweep metrics=\"hops\">",
                    "<parameter path=\"initial/apex@trunk_angle\" from=\"80deg\" to=\"100deg\" steps=\"3\"/>",
                    "</sweep>"}),
      "t.xml");
  ASSERT_EQ(s.sweep.points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.sweep.points[1].scenario.initial.phi, 90 * kDeg);
  for (const SweepGridPoint& p : s.sweep.points) EXPECT_EQ(p.scenario.initial.phi, p.values[0]);
  EXPECT_EQ(s.sweep.parameters[0].label, "<apex> trunk_angle [deg]");
}

// A TSLIP scenario with this <control> on line 2.
std::string tslipControl(const std::string& slots) {
  return "<scenario name=\"s\">\n<control>" + slots + "</control>\n</scenario>\n";
}

TEST(ScenarioSlots, LegPlacementAndHipTorqueMustBeGiven) {
  EXPECT_EQ(errorOf(tslipControl("<leg_placement><vbla/></leg_placement>")),
            "t.xml:2: <control> needs <hip_torque> with one law element; registered: compliant_hip, evppc, "
            "force_modulated_hip, hzd, none, vppc");
  EXPECT_EQ(errorOf(tslipControl("<hip_torque><none/></hip_torque>")),
            "t.xml:2: <control> needs <leg_placement> with one law element; registered: fixed_angle, vbla");
  EXPECT_EQ(errorOf("<scenario name=\"s\"/>"),
            "t.xml:1: <scenario> has no <control>: needs <leg_placement> with one law element; registered: "
            "fixed_angle, vbla");
  const Scenario s = readScenarioText(
      tslipControl("<leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque>"), "t.xml");
  EXPECT_EQ(s.control.at(Slot::HipTorque).name, "none");
  // The layers on top keep their defaults.
  EXPECT_EQ(s.control.at(Slot::VppAdaptation).name, "fixed");
  EXPECT_EQ(s.control.at(Slot::Height).name, "none");
}

TEST(ScenarioSlots, ExactVppcOnTslipSaysToWriteVppc) {
  EXPECT_EQ(
      errorOf(tslipControl("<leg_placement><vbla/></leg_placement><hip_torque><evppc/></hip_torque>")),
      "t.xml:2: <evppc> is not for <model type=\"tslip\">: the TSLIP leg is massless, so the exact VPPC "
      "is the approximate one ([P1] App. B); write <vppc> instead");
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"xtslip\"/>",
                                  "<control><leg_placement><vbla/></leg_placement><hip_torque><evppc/>"
                                  "</hip_torque></control>"})),
            "");
}

TEST(ScenarioSlots, OnlyTheSlotsOfTheModel) {
  const Scenario tslip = readScenarioText(scenarioWith({}), "t.xml");
  EXPECT_EQ(tslip.control.count(Slot::FlightHip), 0u);
  EXPECT_EQ(tslip.control.size(), 4u);
  const Scenario xtslip = readScenarioText(scenarioWith({"<model type=\"xtslip\"/>"}), "t.xml");
  EXPECT_EQ(xtslip.control.at(Slot::FlightHip).name, "pd");
  EXPECT_EQ(slotsOf(ModelType::Tslip).size(), 4u);
  EXPECT_EQ(slotsOf(ModelType::Xtslip).size(), 5u);
}

const std::string kVppcFile =
    scenarioWith({"<control><leg_placement><vbla/></leg_placement><hip_torque><vppc "
                  "r_vpp=\"0.08\"/></hip_torque></control>",
                  "<model type=\"xtslip\"/>"});

TEST(ScenarioSlots, SetIntoAnotherLawIsRefused) {
  EXPECT_EQ(errorOf(kVppcFile, {"control/hip_torque/evppc@r_vpp=0.1"}),
            "--set control/hip_torque/evppc@r_vpp=0.1: <hip_torque> holds <vppc>, not <evppc>; a --set or "
            "<set> changes a parameter of the law the slot holds. To use another law, write it in the file's "
            "<hip_torque> or in a <variant>'s <control>");
  EXPECT_EQ(errorOf(kVppcFile, {"control/hip_torque/vppc@r_vpp=0.1"}), "");
  // A slot left out holds its default law.
  EXPECT_EQ(
      errorOf(kVppcFile, {"control/height/rest_length_at_mlc@apex_height=1.1"}),
      "--set control/height/rest_length_at_mlc@apex_height=1.1: <height> holds <none> (the default), not "
      "<rest_length_at_mlc>; a --set or <set> changes a parameter of the law the slot holds. To use "
      "another law, write it in the file's <height> or in a <variant>'s <control>");
}

TEST(ScenarioSlots, VariantSetAndSweepPathIntoAnotherLawAreRefused) {
  const std::string head =
      "<scenario name=\"s\">\n<model type=\"xtslip\"/>\n<control><leg_placement><vbla/></leg_placement>"
      "<hip_torque><vppc/></hip_torque></control>\n";
  const std::string variant = errorOf(head +
                                      "<compare><variant name=\"a\">\n"
                                      "<set path=\"control/hip_torque/evppc@r_vpp\" value=\"0.1\"/>\n"
                                      "</variant></compare>\n</scenario>\n");
  EXPECT_EQ(
      variant.rfind("t.xml:5: <set path=\"control/hip_torque/evppc@r_vpp\" value=\"0.1\">: <hip_torque> "
                    "holds <vppc>, not <evppc>",
                    0),
      0u)
      << variant;
  // The variant's own <control> chooses the law; its <set> then changes it.
  EXPECT_EQ(
      errorOf(head + "<compare><variant name=\"a\"><control><hip_torque><evppc/></hip_torque></control>\n"
                     "<set path=\"control/hip_torque/evppc@r_vpp\" value=\"0.1\"/>\n"
                     "</variant></compare>\n</scenario>\n"),
      "");
  const std::string sweep = errorOf(head +
                                    "<sweep metrics=\"hops\">\n"
                                    "<parameter path=\"control/hip_torque/evppc@r_vpp\" values=\"0.1\"/>\n"
                                    "</sweep>\n</scenario>\n");
  EXPECT_EQ(
      sweep.rfind("t.xml:5: <parameter path=\"control/hip_torque/evppc@r_vpp\"> value 0.1: <hip_torque> "
                  "holds <vppc>, not <evppc>",
                  0),
      0u)
      << sweep;
}

// The section of the reference under "#### `<element>`", up to the next heading.
std::string sectionOf(const std::string& md, const std::string& element) {
  const std::size_t start = md.find("#### `<" + element + ">`");
  if (start == std::string::npos) return "";
  return md.substr(start, md.find("\n###", start + 1) - start);
}

// Every attribute the reader accepts on a scenario element is in the
// reference, under its element: the reader checks each element's
// attributes against the same tables (scenarioSettingsTables).
TEST(ScenarioReference, EveryAcceptedAttributeIsListedUnderItsElement) {
  const std::string md = catalogueMarkdown();
  for (const SettingsTable& t : scenarioSettingsTables(ModelType::Xtslip)) {
    const std::string section = sectionOf(md, t.element);
    ASSERT_FALSE(section.empty()) << t.element;
    EXPECT_NE(section.find(t.meaning), std::string::npos) << t.element;
    for (const ParamSpec& p : t.attributes)
      EXPECT_NE(section.find("| `" + p.name + "` | "), std::string::npos) << t.element << " " << p.name;
    for (const TextSpec& x : t.texts)
      EXPECT_NE(section.find("| `" + x.name + "` | "), std::string::npos) << t.element << " " << x.name;
  }
  EXPECT_NE(sectionOf(md, "simulate").find("| `integrator` | choice | dop853 | dop853, "), std::string::npos);
  EXPECT_NE(sectionOf(md, "variant").find("| `name` | text | required | any text |"), std::string::npos);
}

// The tables are what the reader accepts: an unknown attribute's message
// lists exactly the table's attributes.
TEST(ScenarioReference, TheReaderAcceptsWhatTheTablesDeclare) {
  const auto allowed = [](const std::string& element) {
    std::string names;
    for (const SettingsTable& t : scenarioSettingsTables(ModelType::Tslip))
      if (t.element == element) {
        for (const ParamSpec& p : t.attributes) names += (names.empty() ? "" : ", ") + p.name;
        for (const TextSpec& x : t.texts) names += (names.empty() ? "" : ", ") + x.name;
      }
    return names;
  };
  EXPECT_EQ(errorOf(scenarioWith({"<simulate bogus=\"1\"/>"})),
            "t.xml:2: <simulate> bogus: unknown attribute; allowed: " + allowed("simulate"));
  EXPECT_EQ(errorOf(scenarioWith({"<analysis bogus=\"1\"/>"})),
            "t.xml:2: <analysis> bogus: unknown attribute; allowed: " + allowed("analysis"));
  EXPECT_EQ(errorOf(scenarioWith({"<sweep bogus=\"1\"/>"})),
            "t.xml:2: <sweep> bogus: unknown attribute; allowed: " + allowed("sweep"));
  EXPECT_EQ(errorOf(scenarioWith({"<expect><near bogus=\"1\"/></expect>"})),
            "t.xml:2: <near> bogus: unknown attribute; allowed: " + allowed("near"));
  EXPECT_EQ(allowed("simulate"), "hops, max_time, accuracy, integrator, engine");
}

}  // namespace
}  // namespace vppsim
