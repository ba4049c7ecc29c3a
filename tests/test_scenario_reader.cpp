// Scenario reader: SI values, defaults, degree conversion and derived
// stiffness of a valid file; for each kind of bad input, an error that names
// file, line, element and attribute; --set overrides on the document.
#include <gtest/gtest.h>

#include "reader_support.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>

#include "scenario/scenario.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

const char* kFull = R"(<scenario name="full">
  <description>  [P1] Fig. 6 </description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20" damping_ratio="0.1"/>
    <gravity g="9.81"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.25"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="10deg"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.2"/></height>
  </control>
  <initial><apex height="1.125" vx="2" trunk_angle="110deg" trunk_rate="50deg/s"/></initial>
  <simulate hops="100" max_time="200" accuracy="1e-9" integrator="simbody_merson"/>
  <output trajectory_interval="0" plots="false"/>
  <expect outcome="completed">
    <near metric="final_apex.y" value="1.125" tolerance="1e-3"/>
    <less metric="max_trunk_deviation" than="1"/>
    <greater metric="hops" than="99"/>
    <settling_time signal="trunk_angle" below="2.0" above="0.5"/>
  </expect>
</scenario>
)";

using test_support::errorOf;
using test_support::scenarioWith;

void expectContains(const std::string& message, std::initializer_list<const char*> parts) {
  EXPECT_FALSE(message.empty()) << "no error";
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

TEST(ScenarioReader, FullScenarioInSiUnits) {
  const Scenario s = readScenarioText(kFull, "full.xml");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "[P1] Fig. 6");
  EXPECT_EQ(s.file, "");
  EXPECT_DOUBLE_EQ(s.model.trunk.mass, 80.0);
  EXPECT_DOUBLE_EQ(s.model.trunk.inertia, 10.5);
  EXPECT_DOUBLE_EQ(s.model.trunk.hip_to_com, 0.075);
  EXPECT_DOUBLE_EQ(s.model.leg.rest_length, 1.0);
  EXPECT_NEAR(s.model.leg.stiffness, 20.0 * 80.0 * 9.81 / 1.0, 1e-9);  // 15696 N/m
  EXPECT_NEAR(s.model.leg.stiffness, 15696.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.model.leg.damping_ratio, 0.1);
  EXPECT_DOUBLE_EQ(s.model.gravity, 9.81);

  ASSERT_EQ(s.control.size(), 4u);  // no flight_hip: the TSLIP leg has no flight state
  EXPECT_EQ(s.control.at(Slot::LegPlacement).name, "vbla");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::LegPlacement).params.at("mu"), 0.25);
  EXPECT_EQ(s.control.at(Slot::HipTorque).name, "vppc");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::HipTorque).params.at("r_vpp"), 0.08);
  EXPECT_NEAR(s.control.at(Slot::HipTorque).params.at("gamma"), 10 * kDeg, 1e-15);
  EXPECT_EQ(s.control.at(Slot::VppAdaptation).name, "fixed");
  EXPECT_EQ(s.control.at(Slot::Height).name, "rest_length_at_mlc");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::Height).params.at("apex_height"), 1.2);

  EXPECT_DOUBLE_EQ(s.initial.y, 1.125);
  EXPECT_DOUBLE_EQ(s.initial.vx, 2.0);
  EXPECT_NEAR(s.initial.phi, 110 * kDeg, 1e-15);
  EXPECT_NEAR(s.initial.phidot, 50 * kDeg, 1e-15);

  EXPECT_EQ(s.simulate.hops, 100);
  EXPECT_DOUBLE_EQ(s.simulate.max_time, 200.0);
  EXPECT_DOUBLE_EQ(s.simulate.accuracy, 1e-9);
  EXPECT_EQ(s.simulate.integrator, Integrator::SimbodyMerson);
  EXPECT_DOUBLE_EQ(s.output.trajectory_interval, 0.0);
  EXPECT_FALSE(s.output.plots);

  ASSERT_EQ(s.expects.size(), 5u);
  EXPECT_EQ(s.expects[0].kind, "outcome");
  EXPECT_EQ(s.expects[0].outcome, "completed");
  EXPECT_EQ(s.expects[0].line, 17);
  EXPECT_EQ(s.expects[1].kind, "near");
  EXPECT_EQ(s.expects[1].metric, "final_apex.y");
  EXPECT_DOUBLE_EQ(s.expects[1].value, 1.125);
  EXPECT_DOUBLE_EQ(s.expects[1].tolerance, 1e-3);
  EXPECT_EQ(s.expects[1].line, 18);
  EXPECT_EQ(s.expects[2].kind, "less");
  EXPECT_EQ(s.expects[2].metric, "max_trunk_deviation");
  EXPECT_DOUBLE_EQ(s.expects[2].value, 1.0);
  EXPECT_EQ(s.expects[3].kind, "greater");
  EXPECT_DOUBLE_EQ(s.expects[3].value, 99.0);
  EXPECT_EQ(s.expects[4].kind, "settling_time");
  EXPECT_EQ(s.expects[4].signal, "trunk_angle");
  EXPECT_DOUBLE_EQ(s.expects[4].fraction, 0.05);
  EXPECT_DOUBLE_EQ(s.expects[4].below, 2.0);
  EXPECT_DOUBLE_EQ(s.expects[4].above, 0.5);
  EXPECT_EQ(s.expects[4].line, 21);
}

// Everything but the name and the two required control slots.
TEST(ScenarioReader, DefaultsForEverythingAbsent) {
  const Scenario s = readScenarioText(
      std::string("<scenario name=\"min\">") + test_support::kRequiredControl + "</scenario>", "min.xml");
  EXPECT_DOUBLE_EQ(s.model.trunk.mass, 80.0);
  EXPECT_NEAR(s.model.leg.stiffness, 15696.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.model.leg.damping_ratio, 0.0);
  ASSERT_EQ(s.control.size(), 4u);
  EXPECT_EQ(s.control.at(Slot::LegPlacement).name, "vbla");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::LegPlacement).params.at("mu"), 0.36);
  EXPECT_EQ(s.control.at(Slot::HipTorque).name, "none");
  EXPECT_EQ(s.control.at(Slot::VppAdaptation).name, "fixed");
  EXPECT_EQ(s.control.at(Slot::Height).name, "none");
  EXPECT_DOUBLE_EQ(s.initial.y, 1.125);
  EXPECT_DOUBLE_EQ(s.initial.vx, 0.0);
  EXPECT_NEAR(s.initial.phi, 90 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.initial.phidot, 0.0);
  EXPECT_EQ(s.simulate.hops, 20);
  EXPECT_DOUBLE_EQ(s.simulate.max_time, 60.0);
  EXPECT_DOUBLE_EQ(s.simulate.accuracy, 1e-8);
  EXPECT_EQ(s.simulate.integrator, Integrator::Dop853);
  EXPECT_DOUBLE_EQ(s.output.trajectory_interval, 0.005);
  EXPECT_TRUE(s.output.plots);
  EXPECT_TRUE(s.expects.empty());
}

TEST(ScenarioReader, LawDefaultsFilledIn) {
  const Scenario s =
      readScenarioText(scenarioWith({"<control><hip_torque><vppc/></hip_torque></control>"}), "t.xml");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::HipTorque).params.at("r_vpp"), 0.08);
  EXPECT_DOUBLE_EQ(s.control.at(Slot::HipTorque).params.at("gamma"), 0.0);
}

TEST(ScenarioReader, StiffnessGivenDirectly) {
  const Scenario s = readScenarioText(
      scenarioWith({"<model><trunk mass=\"70\"/><leg stiffness=\"20000\"/></model>"}), "t.xml");
  EXPECT_DOUBLE_EQ(s.model.leg.stiffness, 20000.0);
}

TEST(ScenarioReader, RelativeStiffnessUsesMassGravityAndRestLength) {
  // The order of the elements must not matter: k needs all three.
  const Scenario s =
      readScenarioText(scenarioWith({"<model><leg rest_length=\"0.9\" relative_stiffness=\"10\"/>"
                                     "<gravity g=\"9\"/><trunk mass=\"60\"/></model>"}),
                       "t.xml");
  EXPECT_NEAR(s.model.leg.stiffness, 10 * 60 * 9 / 0.9, 1e-9);
}

TEST(ScenarioReader, IntegratorNames) {
  EXPECT_STREQ(integratorName(Integrator::Dop853), "dop853");
  EXPECT_STREQ(integratorName(Integrator::Dopri5), "dopri5");
  EXPECT_STREQ(integratorName(Integrator::SimbodyMerson), "simbody_merson");
  EXPECT_STREQ(integratorName(Integrator::SimbodyCpodes), "simbody_cpodes");
  const Scenario s = readScenarioText(scenarioWith({"<simulate integrator=\"simbody_cpodes\"/>"}), "t.xml");
  EXPECT_EQ(s.simulate.integrator, Integrator::SimbodyCpodes);
}

TEST(ScenarioReader, EngineNames) {
  EXPECT_STREQ(engineName(Engine::Simbody), "simbody");
  EXPECT_STREQ(engineName(Engine::Native), "native");
  EXPECT_EQ(readScenarioText(scenarioWith({"<simulate/>"}), "t.xml").simulate.engine, Engine::Simbody);
  const Scenario s = readScenarioText(scenarioWith({"<simulate engine=\"native\"/>"}), "t.xml");
  EXPECT_EQ(s.simulate.engine, Engine::Native);
}

TEST(ScenarioReaderErrors, SimbodysIntegratorsNeedTheSimbodyEngine) {
  EXPECT_EQ(errorOf(scenarioWith({"<simulate engine=\"native\" integrator=\"simbody_merson\"/>"})),
            "t.xml:2: <simulate> engine: must be simbody with integrator simbody_merson, got native "
            "(Simbody's TimeStepper integrates only the Simbody system)");
  expectContains(errorOf(scenarioWith({"<simulate engine=\"drake\"/>"})),
                 {"t.xml:2: <simulate> engine: got \"drake\", allowed: simbody, native"});
}

TEST(ScenarioReader, ReadsFileAndRecordsPath) {
  const std::string path = testing::TempDir() + "vppsim_reader_full.xml";
  std::ofstream(path) << kFull;
  const Scenario s = readScenarioFile(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "full");
  std::remove(path.c_str());
}

TEST(ScenarioReaderErrors, UnreadableFile) {
  try {
    readScenarioFile("/nonexistent/dir/x.xml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    expectContains(e.what(), {"/nonexistent/dir/x.xml: cannot read: "});
  }
}

TEST(ScenarioReaderErrors, UnknownElement) {
  const std::string m = errorOf(
      scenarioWith({"<control>", "  <leg_placement><vbla/></leg_placement>", "", "  <foo/>", "</control>"}));
  EXPECT_EQ(m,
            "t.xml:5: <control> unknown element <foo>; allowed: leg_placement, hip_torque, "
            "vpp_adaptation, height, flight_hip");
}

TEST(ScenarioReaderErrors, UnknownElementAtTopLevel) {
  expectContains(errorOf(scenarioWith({"<simulate/>", "<simulation/>"})),
                 {"t.xml:3: <scenario> unknown element <simulation>; allowed: description"});
}

TEST(ScenarioReaderErrors, DuplicateElement) {
  expectContains(errorOf(scenarioWith({"<simulate/>", "<output/>", "<simulate/>"})),
                 {"t.xml:4: <scenario> duplicate element <simulate>"});
}

TEST(ScenarioReaderErrors, UnknownAttribute) {
  const std::string m = errorOf(scenarioWith(
      {"<model>", "  <trunk mass=\"80\"/>", "  <leg/>", "  <gravity g=\"9.81\" h=\"1\"/>", "</model>"}));
  EXPECT_EQ(m, "t.xml:5: <gravity> h: unknown attribute; allowed: g");
}

TEST(ScenarioReaderErrors, UnknownLawAttributeListsParameters) {
  expectContains(errorOf(scenarioWith({"<control>", "<hip_torque>", "", "<vppc r_vpp=\"0.1\" rvpp=\"1\"/>",
                                       "</hip_torque>", "</control>"})),
                 {"t.xml:5: <vppc> rvpp: unknown attribute; allowed: r_vpp, gamma"});
}

TEST(ScenarioReaderErrors, MissingScenarioName) {
  const std::string m = errorOf("<scenario>\n</scenario>\n");
  EXPECT_EQ(m.rfind("t.xml:1: <scenario> name: required", 0), 0u) << m;
}

TEST(ScenarioReaderErrors, MissingRequiredExpectValue) {
  expectContains(errorOf(scenarioWith({"<expect>", "", "", "  <settling_time signal=\"vx\"/>", "</expect>"})),
                 {"t.xml:5: <settling_time> below: required"});
}

TEST(ScenarioReaderErrors, MalformedNumbers) {
  for (const char* bad : {"1.2.3", "abc", "", "nan", "inf", " 1", "1 ", "0x10", "1e", "2m"}) {
    const std::string m = errorOf(
        scenarioWith({"<model>", "", "", "  <trunk mass=\"" + std::string(bad) + "\"/>", "</model>"}));
    expectContains(m, {"t.xml:5: <trunk> mass: malformed number", "kg"});
    EXPECT_NE(m.find("\"" + std::string(bad) + "\""), std::string::npos) << m;
  }
}

TEST(ScenarioReaderErrors, OutOfRange) {
  EXPECT_EQ(errorOf(scenarioWith(
                {"<control>", "", "", "<leg_placement><vbla mu=\"1.7\"/></leg_placement>", "</control>"})),
            "t.xml:5: <vbla> mu: must be in [0, 1], got 1.7");
}

TEST(ScenarioReaderErrors, AngleOutOfRangeInDegrees) {
  expectContains(errorOf(scenarioWith({"", "", "", "<initial><apex trunk_angle=\"180deg\"/></initial>"})),
                 {"t.xml:5: <apex> trunk_angle: must be in (0deg, 180deg), got 180deg"});
}

TEST(ScenarioReaderErrors, UnknownLaw) {
  EXPECT_EQ(errorOf(scenarioWith(
                {"<control>", "<hip_torque>", "", "  <vpc r_vpp=\"0.1\"/>", "</hip_torque>", "</control>"})),
            "t.xml:5: <hip_torque> unknown law <vpc>; registered: " + lawNames(Slot::HipTorque));
}

TEST(ScenarioReaderErrors, SlotWithoutOrWithTwoLaws) {
  expectContains(errorOf(scenarioWith({"<control><height/></control>"})),
                 {"t.xml:2: <height> needs one law element; registered: none, rest_length_at_mlc"});
  expectContains(errorOf(scenarioWith({"<control><height>", "<none/>", "<none/>", "</height></control>"})),
                 {"t.xml:4: <height> second law element <none>"});
}

TEST(ScenarioReaderErrors, StiffnessTogetherWithRelativeStiffness) {
  expectContains(
      errorOf(scenarioWith(
          {"<model>", "", "", "  <leg stiffness=\"20000\" relative_stiffness=\"20\"/>", "</model>"})),
      {"t.xml:5: <leg> stiffness:", "relative_stiffness"});
}

TEST(ScenarioReaderErrors, DampingRatioOne) {
  EXPECT_EQ(errorOf(scenarioWith({"<model>", "", "", "  <leg damping_ratio=\"1.0\"/>", "</model>"})),
            "t.xml:5: <leg> damping_ratio: must be in [0, 1), got 1");
}

TEST(ScenarioReaderErrors, XmlSyntaxError) {
  const std::string m = errorOf(scenarioWith({"<model>", "", "", "  <trunk mass=\"80\">", "</model>"}));
  expectContains(m, {"t.xml:5: XML syntax error: XML_ERROR_MISMATCHED_ELEMENT"});
}

TEST(ScenarioReaderErrors, WrongRootElement) {
  EXPECT_EQ(errorOf("<?xml version=\"1.0\"?>\n<scenarios name=\"x\"/>\n"),
            "t.xml:2: root element is <scenarios>; expected <scenario>");
}

TEST(ScenarioReaderErrors, DegreesOnALength) {
  expectContains(errorOf(scenarioWith({"<model>", "", "", "  <leg rest_length=\"1deg\"/>", "</model>"})),
                 {"t.xml:5: <leg> rest_length:", "deg", "\"1deg\"", "m"});
}

TEST(ScenarioReaderErrors, DegreeSuffixMustMatchAngleOrRate) {
  expectContains(errorOf(scenarioWith({"<initial><apex trunk_rate=\"50deg\"/></initial>"})),
                 {"t.xml:2: <apex> trunk_rate:", "deg/s"});
  expectContains(errorOf(scenarioWith({"<initial><apex trunk_angle=\"90deg/s\"/></initial>"})),
                 {"t.xml:2: <apex> trunk_angle:", "suffix rad or deg"});
}

TEST(ScenarioReaderErrors, NonIntegerHops) {
  EXPECT_EQ(errorOf(scenarioWith({"", "", "", "<simulate hops=\"2.5\"/>"})),
            "t.xml:5: <simulate> hops: must be an integer, got \"2.5\"");
}

TEST(ScenarioReaderErrors, UnknownChoice) {
  expectContains(errorOf(scenarioWith({"<simulate integrator=\"rk4\"/>"})),
                 {"t.xml:2: <simulate> integrator: got \"rk4\", allowed: dop853, dopri5, simbody_merson, "
                  "simbody_cpodes"});
  expectContains(errorOf(scenarioWith({"<output plots=\"yes\"/>"})),
                 {"t.xml:2: <output> plots:", "true, false"});
  expectContains(errorOf(scenarioWith({"<model type=\"slip\"/>"})),
                 {"t.xml:2: <model> type:", "tslip, xtslip"});
}

TEST(ScenarioReaderErrors, SettlingTimeWindow) {
  expectContains(
      errorOf(scenarioWith({"<expect><settling_time signal=\"vx\" below=\"1\" above=\"2\"/></expect>"})),
      {"t.xml:2: <settling_time> above: must be less than below"});
  expectContains(
      errorOf(scenarioWith({"<expect><settling_time signal=\"vx\" below=\"1\" fraction=\"1\"/></expect>"})),
      {"t.xml:2: <settling_time> fraction: must be in (0, 1)"});
}

TEST(ScenarioReaderErrors, TextWhereOnlyElementsBelong) {
  expectContains(errorOf(scenarioWith({"<simulate>", "hops=5", "</simulate>"})),
                 {"t.xml:3: <simulate> unexpected text"});
}

TEST(ScenarioOverrides, ParseOverride) {
  const Override o = parseOverride("control/leg_placement/vbla@mu=0.3");
  EXPECT_EQ(o.path, "control/leg_placement/vbla");
  EXPECT_EQ(o.attribute, "mu");
  EXPECT_EQ(o.value, "0.3");
  EXPECT_EQ(o.text, "control/leg_placement/vbla@mu=0.3");
  const Override root = parseOverride("@name=other");
  EXPECT_EQ(root.path, "");
  EXPECT_EQ(root.attribute, "name");
  EXPECT_EQ(root.value, "other");
}

TEST(ScenarioOverrides, MalformedOverrideText) {
  for (const char* bad :
       {"control/leg_placement/vbla", "control/leg_placement/vbla@mu", "control/leg_placement/vbla=0.3",
        "control//vbla@mu=1", "control/leg_placement/vbla@=1", "/control@x=1", "a b@c=1"}) {
    try {
      parseOverride(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const ScenarioError& e) {
      expectContains(e.what(), {"path@attribute=value"});
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--set ") + bad + ":", 0), 0u) << e.what();
    }
  }
}

TEST(ScenarioOverrides, ChangesValues) {
  const Scenario s = readScenarioText(
      kFull, "full.xml",
      {parseOverride("control/leg_placement/vbla@mu=0.3"), parseOverride("@name=renamed"),
       parseOverride("initial/apex@trunk_angle=100deg"), parseOverride("model/leg@relative_stiffness=10")});
  EXPECT_DOUBLE_EQ(s.control.at(Slot::LegPlacement).params.at("mu"), 0.3);
  EXPECT_EQ(s.name, "renamed");
  EXPECT_NEAR(s.initial.phi, 100 * kDeg, 1e-15);
  EXPECT_NEAR(s.model.leg.stiffness, 10 * 80 * 9.81, 1e-9);
  EXPECT_DOUBLE_EQ(s.initial.vx, 2.0);  // untouched attributes keep their file values
}

TEST(ScenarioOverrides, CreatesMissingElements) {
  const Scenario s = readScenarioText(
      std::string("<scenario name=\"min\">") + test_support::kRequiredControl + "</scenario>", "min.xml",
      {parseOverride("initial/apex@vx=2"), parseOverride("model/leg@stiffness=1e4")});
  EXPECT_DOUBLE_EQ(s.initial.vx, 2.0);
  EXPECT_DOUBLE_EQ(s.model.leg.stiffness, 1e4);
}

// [16] 4: an override changes the law the slot holds; naming another law
// is refused (test_scenario_reader_units.cpp, ScenarioSlots).
TEST(ScenarioOverrides, ChangesTheLawTheSlotHolds) {
  const std::string xml = scenarioWith({"<control><hip_torque><vppc r_vpp=\"0.2\"/></hip_torque></control>"});
  const Scenario s = readScenarioText(xml, "t.xml", {parseOverride("control/hip_torque/vppc@r_vpp=0.1")});
  EXPECT_EQ(s.control.at(Slot::HipTorque).name, "vppc");
  EXPECT_DOUBLE_EQ(s.control.at(Slot::HipTorque).params.at("r_vpp"), 0.1);
  EXPECT_DOUBLE_EQ(s.control.at(Slot::HipTorque).params.at("gamma"), 0.0);
  EXPECT_EQ(s.control.at(Slot::Height).name, "none");
}

TEST(ScenarioOverrides, BadValueNamesTheOverride) {
  EXPECT_EQ(errorOf(kFull, {"control/leg_placement/vbla@mu=1.7"}),
            "--set control/leg_placement/vbla@mu=1.7: <vbla> mu: must be in [0, 1], got 1.7");
  expectContains(errorOf(kFull, {"initial/apex@speed=1"}),
                 {"--set initial/apex@speed=1: <apex> speed: unknown attribute"});
  expectContains(errorOf(kFull, {"control/hip_torque/vpc@r_vpp=0.1"}),
                 {"--set control/hip_torque/vpc@r_vpp=0.1: <hip_torque> unknown law <vpc>"});
  expectContains(errorOf(kFull, {"model/leg@stiffness=1e4"}),
                 {"--set model/leg@stiffness=1e4: <leg> stiffness:", "relative_stiffness"});
  expectContains(errorOf(kFull, {"simulaet@hops=3"}),
                 {"--set simulaet@hops=3: <scenario> unknown element <simulaet>"});
}

TEST(ScenarioOverrides, FileErrorsStillNameTheFileLine) {
  // An override elsewhere in the document does not hide the file's own error.
  expectContains(errorOf(scenarioWith({"<simulate hops=\"0\"/>"}), {"simulate@max_time=5"}),
                 {"t.xml:2: <simulate> hops: must be in [1, 1000000], got 0"});
}

// <expect> names are checked when the file is read, not after the run.
TEST(ScenarioReaderErrors, UnknownMetricInExpect) {
  expectContains(
      errorOf(scenarioWith({"<expect>", "  <less metric=\"lambda_maks\" than=\"1\"/>", "</expect>"})),
      {"t.xml:3: <less> metric: got \"lambda_maks\", allowed: hops, t_end"});
}

TEST(ScenarioReaderErrors, UnknownOutcomeInExpect) {
  expectContains(errorOf(scenarioWith({"<expect outcome=\"complete\"/>"})),
                 {"t.xml:2: <expect> outcome: got \"complete\", allowed: completed, time_limit, fell"});
}

// --- list parameters, <analysis>, <compare>, <sweep> ----------------------

TEST(ScenarioLists, LqrWeightsAndGainAreLists) {
  const Scenario s = readScenarioText(
      scenarioWith({"<control><vpp_adaptation>", "<lqr weights=\"8 1  1\" gain=\"0.1 -0.2 3e-1\"/>",
                    "</vpp_adaptation></control>"}),
      "t.xml");
  const LawSelection& lqr = s.control.at(Slot::VppAdaptation);
  EXPECT_EQ(lqr.name, "lqr");
  EXPECT_EQ(lqr.params.list("weights"), (std::vector<double>{8, 1, 1}));
  EXPECT_EQ(lqr.params.list("gain"), (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_TRUE(lqr.params.list("reference").empty());
  EXPECT_EQ(lqr.params.at("r"), 0.0);
}

TEST(ScenarioLists, BadElementNamesTheAttribute) {
  const auto with = [](const std::string& weights) {
    return errorOf(scenarioWith(
        {"<control><vpp_adaptation>", "<lqr weights=\"" + weights + "\"/>", "</vpp_adaptation></control>"}));
  };
  expectContains(with("8 x 1"), {"t.xml:3: <lqr> weights: malformed number, got \"x\"",
                                 "or a list of them separated by blanks"});
  EXPECT_EQ(with("8 -1 1"), "t.xml:3: <lqr> weights: each element must be in [0, 1000000], got -1");
  EXPECT_EQ(with("  "), "t.xml:3: <lqr> weights: empty list; expected numbers separated by blanks");
}

TEST(ScenarioAnalysis, FixedPointStepsAndRobustnessDefaults) {
  const Scenario s = readScenarioText(
      scenarioWith({"<analysis fixed_point=\"1.1 95deg 0.5 10deg/s\" refine=\"false\" accuracy=\"1e-9\">",
                    "<stability steps=\"1e-5 1e-5 1e-4 1e-4\"/>",
                    "<robustness horizon=\"50\" phi_cap=\"45deg\"/>", "</analysis>"}),
      "t.xml");
  const AnalysisOptions& a = s.analysis;
  ASSERT_EQ(a.fixed_point.size(), 4u);
  EXPECT_DOUBLE_EQ(a.fixed_point[1], 95 * kPi / 180);
  EXPECT_DOUBLE_EQ(a.fixed_point[3], 10 * kPi / 180);
  EXPECT_FALSE(a.refine);
  EXPECT_EQ(a.accuracy, 1e-9);
  EXPECT_TRUE(a.stability);
  EXPECT_EQ(a.steps, (std::vector<double>{1e-5, 1e-5, 1e-4, 1e-4}));
  EXPECT_TRUE(a.robustness);
  EXPECT_EQ(a.robustness_params.at("horizon"), 50);
  EXPECT_DOUBLE_EQ(a.robustness_params.at("phi_cap"), kPi / 4);
  // [P1] 2.5 defaults: A_n and the caps.
  EXPECT_EQ(a.robustness_params.at("neighbourhood_vx"), 0.05);
  EXPECT_EQ(a.robustness_params.at("neighbourhood_y"), 0.005);
  EXPECT_DOUBLE_EQ(a.robustness_params.at("neighbourhood_phi"), 2 * kPi / 180);
  EXPECT_DOUBLE_EQ(a.robustness_params.at("phidot_cap"), 230 * kPi / 180);
  EXPECT_EQ(a.robustness_params.at("vx_cap"), 6);
}

TEST(ScenarioAnalysis, Errors) {
  EXPECT_EQ(errorOf(scenarioWith({"<analysis fixed_point=\"1.1 90deg 0\"/>"})),
            "t.xml:2: <analysis> fixed_point: needs 4 values [y, phi, vx, phidot], got 3");
  EXPECT_EQ(errorOf(scenarioWith({"<analysis><stabilty/></analysis>"})),
            "t.xml:2: <analysis> unknown element <stabilty>; allowed: stability, robustness, vpp_estimate");
  EXPECT_EQ(errorOf(scenarioWith({"<analysis>", "<stability steps=\"1e-4\"/>", "</analysis>"})),
            "t.xml:3: <stability> steps: needs 4 values, one per apex component [y, phi, vx, phidot]");
  expectContains(errorOf(scenarioWith({"<analysis><robustness horizon=\"0\"/></analysis>"})),
                 {"t.xml:2: <robustness> horizon: must be in [1, 100000], got 0"});
}

// xml with the first occurrence of from replaced by to.
std::string replacedText(std::string xml, const std::string& from, const std::string& to) {
  xml.replace(xml.find(from), from.size(), to);
  return xml;
}

// The error of reading that text.
std::string errorOfReplaced(const std::string& xml, const std::string& from, const std::string& to) {
  return errorOf(replacedText(xml, from, to));
}

const char* const kCompare = R"(<scenario name="c">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
  </control>
  <compare>
    <variant name="base"/>
    <variant name="lqr">
      <control><vpp_adaptation><lqr/></vpp_adaptation></control>
      <set path="control/leg_placement/vbla@mu" value="0.25"/>
    </variant>
    <variant name="hzd">
      <control><hip_torque><hzd kp="100"/></hip_torque></control>
    </variant>
  </compare>
  <expect>
    <less variant="lqr" metric="lambda_max" than="1"/>
  </expect>
</scenario>
)";

TEST(ScenarioCompare, VariantsReplaceSlotsAndSetValues) {
  const Scenario s = readScenarioText(kCompare, "c.xml");
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_EQ(s.variants[0].name, "base");
  EXPECT_EQ(s.variants[0].scenario.control.at(Slot::VppAdaptation).name, "fixed");
  EXPECT_EQ(s.variants[0].scenario.control.at(Slot::LegPlacement).params.at("mu"), 0.36);
  EXPECT_EQ(s.variants[1].scenario.control.at(Slot::VppAdaptation).name, "lqr");
  EXPECT_EQ(s.variants[1].scenario.control.at(Slot::LegPlacement).params.at("mu"), 0.25);
  EXPECT_EQ(s.variants[1].scenario.control.at(Slot::HipTorque).name, "vppc");
  EXPECT_EQ(s.variants[2].scenario.control.at(Slot::HipTorque).name, "hzd");
  EXPECT_EQ(s.variants[2].scenario.control.at(Slot::HipTorque).params.at("kp"), 100);
  EXPECT_EQ(s.variants[2].scenario.control.at(Slot::LegPlacement).params.at("mu"), 0.36);
  ASSERT_EQ(s.expects.size(), 1u);
  EXPECT_EQ(s.expects[0].variant, "lqr");
}

TEST(ScenarioCompare, ErrorsNameTheVariantsLines) {
  const auto replaced = [](const std::string& from, const std::string& to) {
    return errorOfReplaced(kCompare, from, to);
  };
  EXPECT_EQ(replaced("value=\"0.25\"", "value=\"1.5\""),
            "t.xml:10: <set path=\"control/leg_placement/vbla@mu\" value=\"1.5\">: <vbla> mu: must be "
            "in [0, 1], got 1.5");
  EXPECT_EQ(replaced("kp=\"100\"", "kp=\"-1\""), "t.xml:13: <hzd> kp: must be in [0, 1000000] 1/s^2, got -1");
  EXPECT_EQ(replaced("path=\"control/leg_placement/vbla@mu\"", "path=\"control/leg_placement/vbla\""),
            "t.xml:10: <set> path: got \"control/leg_placement/vbla\"; expected path@attribute, e.g. "
            "control/leg_placement/vbla@mu");
  EXPECT_EQ(replaced("name=\"hzd\"", "name=\"lqr\""),
            "t.xml:12: <variant> name: duplicate variant name \"lqr\"; names must be unique");
  EXPECT_EQ(replaced("variant=\"lqr\"", "variant=\"LQR\""),
            "t.xml:17: <less> variant: unknown variant \"LQR\"; variants: base, lqr, hzd");
  EXPECT_EQ(replaced("variant=\"lqr\" ", ""),
            "t.xml:17: <less> variant: required in a comparison; variants: base, lqr, hzd");
  EXPECT_EQ(replaced("<set ", "<sett "), "t.xml:10: <variant> unknown element <sett>; allowed: set, control");
}

const char* const kSweep = R"(<scenario name="m">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
  </control>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max final_apex.y" threads="2">
    <parameter path="control/leg_placement/vbla@mu" from="0.2" to="0.4" steps="3"/>
    <parameter path="control/hip_torque/vppc@gamma" values="0deg 5deg"/>
  </sweep>
  <expect>
    <less metric="lambda_max" at="control/leg_placement/vbla@mu=0.3 control/hip_torque/vppc@gamma=5deg" than="1"/>
    <less metric="lambda_max" at="all" than="2"/>
  </expect>
</scenario>
)";

TEST(ScenarioSweep, GridInOrderWithEveryPointRead) {
  const Scenario s = readScenarioText(kSweep, "m.xml");
  const SweepOptions& w = s.sweep;
  ASSERT_EQ(w.parameters.size(), 2u);
  EXPECT_EQ(w.threads, 2u);
  EXPECT_EQ(w.metrics, (std::vector<std::string>{"lambda_max", "final_apex.y"}));
  EXPECT_EQ(w.parameters[0].values.size(), 3u);
  EXPECT_DOUBLE_EQ(w.parameters[0].values[1], 0.3);
  EXPECT_FALSE(w.parameters[0].angle);
  EXPECT_TRUE(w.parameters[1].angle);
  ASSERT_EQ(w.points.size(), 6u);
  // First parameter slowest; each point's scenario carries its values.
  EXPECT_DOUBLE_EQ(w.points[3].values[0], 0.3);
  EXPECT_DOUBLE_EQ(w.points[3].values[1], 5 * kPi / 180);
  EXPECT_DOUBLE_EQ(w.points[3].scenario.control.at(Slot::LegPlacement).params.at("mu"), 0.3);
  EXPECT_DOUBLE_EQ(w.points[3].scenario.control.at(Slot::HipTorque).params.at("gamma"), 5 * kPi / 180);
  EXPECT_TRUE(w.points[3].scenario.sweep.parameters.empty());
  ASSERT_EQ(s.expects.size(), 2u);
  EXPECT_EQ(s.expects[0].at_point, 3);
  EXPECT_TRUE(s.expects[1].at_all);
}

// The plots' axis labels come from the attributes' declarations: element,
// name, and the unit the values are plotted in (degrees as written).
TEST(ScenarioSweep, AxisLabelsFromTheDeclarations) {
  const Scenario s = readScenarioText(kSweep, "m.xml");
  EXPECT_EQ(s.sweep.parameters[0].label, "<vbla> mu");
  EXPECT_EQ(s.sweep.parameters[1].label, "<vppc> gamma [deg]");
  EXPECT_EQ(declarationAt("control/hip_torque/vppc@r_vpp", ModelType::Tslip)->unit, Unit::Meter);
  EXPECT_EQ(declarationAt("model/trunk@mass", ModelType::Tslip)->unit, Unit::Kilogram);
  EXPECT_EQ(declarationAt("model/leg@mass", ModelType::Xtslip)->unit, Unit::Kilogram);
  EXPECT_FALSE(declarationAt("model/leg@mass", ModelType::Tslip)) << "a TSLIP leg has no mass";
  EXPECT_EQ(declarationAt("apex@vx", ModelType::Tslip)->unit, Unit::MeterPerSecond);
  EXPECT_FALSE(declarationAt("control/hip_torque/nolaw@r_vpp", ModelType::Tslip));
  EXPECT_FALSE(declarationAt("control/hip_torque/vppc", ModelType::Tslip));
}

// The last point of from/to/steps is `to` itself: 0.23 + (1 - 0.23) * 7 / 7
// is 1.0000000000000002, outside vbla mu's [0, 1].
TEST(ScenarioSweep, TheLastPointOfARangeIsTo) {
  const Scenario s = readScenarioText(
      replacedText(kSweep, "from=\"0.2\" to=\"0.4\" steps=\"3\"", "from=\"0.23\" to=\"1\" steps=\"8\""),
      "t.xml");
  ASSERT_EQ(s.sweep.parameters[0].values.size(), 8u);
  EXPECT_EQ(s.sweep.parameters[0].values.back(), 1.0);
  EXPECT_EQ(s.sweep.parameters[0].values[1], 0.23 + (1 - 0.23) * 1 / 7);
  EXPECT_EQ(std::stod(s.sweep.parameters[0].texts[1]), s.sweep.parameters[0].values[1]);  // reads back
}

TEST(ScenarioSweep, ErrorsNameTheParameterAndTheValue) {
  const auto replaced = [](const std::string& from, const std::string& to) {
    return errorOfReplaced(kSweep, from, to);
  };
  EXPECT_EQ(replaced("from=\"0.2\" to=\"0.4\"", "from=\"0.3\" to=\"1.3\""),
            "t.xml:8: <parameter path=\"control/leg_placement/vbla@mu\"> value 1.3: "
            "<vbla> mu: must be in [0, 1], got 1.3");
  EXPECT_EQ(replaced("values=\"0deg 5deg\"", "values=\"5deg 100deg\""),
            "t.xml:9: <parameter path=\"control/hip_torque/vppc@gamma\"> value 100deg: "
            "<vppc> gamma: must be in (-90deg, 90deg), got 100deg");
  EXPECT_EQ(replaced("metrics=\"lambda_max final_apex.y\"", "metrics=\"lambda\""),
            "t.xml:7: <sweep> metrics: unknown metric \"lambda\"; known: hops, t_end, final_apex.y, "
            "final_apex.phi, final_apex.vx, final_apex.phidot, max_trunk_deviation, "
            "settling_time.trunk_angle, settling_time.vx, settling_time.trunk_rate, mean_hop_period, "
            "steps_per_hop, lambda_max, dvx_max, dphi_max, dphidot_max, vpp.r_vpp, vpp.rms_miss, "
            "eig_abs (eig_abs_1..n)");
  // A point the grid does not have is not a reading error (a --set may have
  // changed the grid); the expectation fails when checked.
  EXPECT_EQ(
      readScenarioText(replacedText(kSweep, "gamma=5deg\"", "gamma=7deg\""), "t.xml").expects[0].at_point,
      -1);
  EXPECT_EQ(replaced("gamma=5deg\"", "gama=5deg\""),
            "t.xml:12: <less> at: \"control/hip_torque/vppc@gama=5deg\" names no swept parameter; "
            "write path@attr=value with a path of the <sweep>");
  // An at= value is written as the swept attribute is: a bare non-zero
  // angle would name no point, silently (5 rad is not 5deg).
  EXPECT_EQ(replaced("gamma=5deg\"", "gamma=5\""),
            "t.xml:12: <less> at: 5 has no unit: 5rad is 286.5deg; write 5deg or 5rad");
  EXPECT_EQ(replaced("gamma=5deg\"", "gamma=5deg/s\""),
            "t.xml:12: <less> at: got \"5deg/s\"; an angle is written with suffix rad or deg");
  EXPECT_EQ(readScenarioText(replacedText(kSweep, "gamma=5deg\"", "gamma=0.08726646259971647rad\""), "t.xml")
                .expects[0]
                .at_point,
            3);
  EXPECT_EQ(replaced("at=\"all\" ", ""),
            "t.xml:13: <less> at: required in a sweep: \"all\" or path@attr=value for every parameter");
  EXPECT_EQ(replaced("<expect>", "<expect outcome=\"completed\">"),
            "t.xml:11: <expect> outcome: not for a sweep: each grid point's outcome is in sweep.csv, "
            "and a check at a failed point fails");
  EXPECT_EQ(replaced("values=\"0deg 5deg\"", "values=\"0deg 5deg\" from=\"0\""),
            "t.xml:9: <parameter> values: give either values or from/to/steps, not both");
  // A <compare> crosses the grid with its variants ([16] 5): each check names its variant.
  EXPECT_EQ(replaced("<analysis>", "<compare><variant name=\"a\"/></compare><analysis>"),
            "t.xml:12: <less> variant: required in a comparison; variants: a");
}

// XTSLIP models ([P1] 2.1.2, Table 1, 3.2.1): the type's defaults, each
// attribute, the leg-mass family and the errors of the new attributes.
// Expected values are Table 1 or computed by hand; 1e-12 allows a few
// roundings on numbers of order 1-100, 1e-9 on stiffnesses of order 1e4.

TEST(ScenarioXtslip, TypeGivesTable1Defaults) {
  const Scenario s = readScenarioText(scenarioWith({"<model type=\"xtslip\"/>"}), "t.xml");
  EXPECT_EQ(s.model.type, ModelType::Xtslip);
  EXPECT_EQ(s.model.trunk.mass, 54.0);
  EXPECT_EQ(s.model.trunk.inertia, 10.6);
  EXPECT_EQ(s.model.trunk.hip_to_com, 0.33);
  EXPECT_EQ(s.model.leg.mass, 26.0);
  EXPECT_EQ(s.model.leg.inertia, 2.76);
  EXPECT_EQ(s.model.leg.hip_to_com, 0.45);
  EXPECT_NEAR(s.model.leg_mass_ratio, 0.325, 1e-15);
  EXPECT_NEAR(s.model.leg.stiffness, 15696.0, 1e-9);  // k~ = 20 with 80 kg
  EXPECT_NEAR(s.initial.phi_leg, kPi / 2, 1e-15);
  EXPECT_EQ(s.initial.phi_leg_rate, 0.0);
}

TEST(ScenarioXtslip, EveryAttribute) {
  const Scenario s = readScenarioText(
      scenarioWith({"<model type=\"xtslip\">", "  <trunk mass=\"50\" inertia=\"9\" hip_to_com=\"0.3\"/>",
                    "  <leg mass=\"30\" inertia=\"2.5\" hip_to_com=\"0.4\" rest_length=\"0.95\" "
                    "relative_stiffness=\"10\" damping_ratio=\"0.2\"/>",
                    "  <gravity g=\"9.8\"/>", "</model>",
                    "<initial><apex leg_angle=\"100deg\" leg_rate=\"20deg/s\"/></initial>"}),
      "t.xml");
  EXPECT_EQ(s.model.trunk.mass, 50.0);
  EXPECT_EQ(s.model.trunk.inertia, 9.0);
  EXPECT_EQ(s.model.trunk.hip_to_com, 0.3);
  EXPECT_EQ(s.model.leg.mass, 30.0);
  EXPECT_EQ(s.model.leg.inertia, 2.5);
  EXPECT_EQ(s.model.leg.hip_to_com, 0.4);
  EXPECT_EQ(s.model.leg.rest_length, 0.95);
  EXPECT_EQ(s.model.leg.damping_ratio, 0.2);
  EXPECT_EQ(s.model.gravity, 9.8);
  // k = k~ (m_t + m_l) g / l0 = 10 * 80 * 9.8 / 0.95 = 8252.631578947368 N/m.
  EXPECT_NEAR(s.model.leg.stiffness, 8252.631578947368, 1e-9);
  EXPECT_NEAR(s.model.leg_mass_ratio, 0.375, 1e-15);  // 30 / 80
  EXPECT_NEAR(s.initial.phi_leg, 100 * kDeg, 1e-15);
  EXPECT_NEAR(s.initial.phi_leg_rate, 20 * kDeg, 1e-15);
}

TEST(ScenarioXtslip, AbsentAttributesKeepXtslipDefaults) {
  const Scenario s = readScenarioText(
      scenarioWith({"<model type=\"xtslip\"><trunk inertia=\"11\"/><leg stiffness=\"20000\"/></model>"}),
      "t.xml");
  EXPECT_EQ(s.model.trunk.inertia, 11.0);
  EXPECT_EQ(s.model.trunk.mass, 54.0);
  EXPECT_EQ(s.model.trunk.hip_to_com, 0.33);
  EXPECT_EQ(s.model.leg.mass, 26.0);
  EXPECT_EQ(s.model.leg.stiffness, 20000.0);
}

TEST(ScenarioXtslip, LegMassRatioSelectsTheFamilyMember) {
  const Scenario s =
      readScenarioText(scenarioWith({"<model type=\"xtslip\" leg_mass_ratio=\"0.1\"/>"}), "t.xml");
  // m_l = 8, m_t = 72, r_t = (0.075 + 0.1 * 0.45) / 0.9 = 0.12 / 0.9,
  // J_l = (0.1 / 0.325) 2.76, J_t = 10.5 + (0.1 / 0.325) 0.1.
  EXPECT_NEAR(s.model.leg.mass, 8.0, 1e-12);
  EXPECT_NEAR(s.model.trunk.mass, 72.0, 1e-12);
  EXPECT_NEAR(s.model.trunk.hip_to_com, 0.12 / 0.9, 1e-12);
  EXPECT_NEAR(s.model.leg.inertia, 0.849230769230769, 1e-12);
  EXPECT_NEAR(s.model.trunk.inertia, 10.5307692307692, 1e-12);
  EXPECT_EQ(s.model.leg.hip_to_com, 0.45);
  EXPECT_NEAR(s.model.leg_mass_ratio, 0.1, 1e-15);
  EXPECT_NEAR(s.model.leg.stiffness, 15696.0, 1e-9);

  // Explicit attributes override the family; the reported ratio follows.
  const Scenario o =
      readScenarioText(scenarioWith({"<model type=\"xtslip\" leg_mass_ratio=\"0.1\"><leg mass=\"10\"/>"
                                     "<trunk hip_to_com=\"0.2\"/></model>"}),
                       "t.xml");
  EXPECT_EQ(o.model.leg.mass, 10.0);
  EXPECT_NEAR(o.model.trunk.mass, 72.0, 1e-12);
  EXPECT_EQ(o.model.trunk.hip_to_com, 0.2);
  EXPECT_NEAR(o.model.leg_mass_ratio, 10.0 / 82.0, 1e-15);
  // k~ = 20 with the total 82 kg: 20 * 82 * 9.81 = 16088.4 N/m.
  EXPECT_NEAR(o.model.leg.stiffness, 16088.4, 1e-9);
}

TEST(ScenarioXtslip, TypeAndLegStateBySet) {
  const Scenario s =
      readScenarioText(scenarioWith({}), "t.xml",
                       {parseOverride("model@type=xtslip"), parseOverride("initial/apex@leg_angle=80deg")});
  EXPECT_EQ(s.model.type, ModelType::Xtslip);
  EXPECT_NEAR(s.initial.phi_leg, 80 * kDeg, 1e-15);
}

TEST(ScenarioXtslipErrors, UnknownType) {
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"slip\"/>"})),
            "t.xml:2: <model> type: got \"slip\", allowed: tslip, xtslip");
}

TEST(ScenarioXtslipErrors, LegMassRatio) {
  EXPECT_EQ(errorOf(scenarioWith({"<model leg_mass_ratio=\"0.2\"/>"})),
            "t.xml:2: <model> leg_mass_ratio: only for <model type=\"xtslip\">; the TSLIP leg "
            "is massless");
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"tslip\" leg_mass_ratio=\"0.7\"/>"})),
            "t.xml:2: <model> leg_mass_ratio: only for <model type=\"xtslip\">; the TSLIP leg "
            "is massless");
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"xtslip\" leg_mass_ratio=\"0.6\"/>"})),
            "t.xml:2: <model> leg_mass_ratio: must be in (0, 0.5], got 0.6");
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"xtslip\" leg_mass_ratio=\"0\"/>"})),
            "t.xml:2: <model> leg_mass_ratio: must be in (0, 0.5], got 0");
}

TEST(ScenarioXtslipErrors, TslipLegIsMassless) {
  for (const char* attr : {"mass", "inertia", "hip_to_com"})
    EXPECT_EQ(
        errorOf(scenarioWith({"<model>", "", "", std::string("  <leg ") + attr + "=\"0.3\"/>", "</model>"})),
        std::string("t.xml:5: <leg> ") + attr + ": the TSLIP leg is massless; use <model type=\"xtslip\">");
  EXPECT_EQ(errorOf(kFull, {"model/leg@mass=26"}),
            "--set model/leg@mass=26: <leg> mass: the TSLIP leg is massless; use <model "
            "type=\"xtslip\">");
}

TEST(ScenarioXtslipErrors, LegAttributes) {
  const auto leg = [](const std::string& attrs) {
    return errorOf(scenarioWith({"<model type=\"xtslip\">", "", "", "  <leg " + attrs + "/>", "</model>"}));
  };
  EXPECT_EQ(leg("mass=\"0\""), "t.xml:5: <leg> mass: must be in (0, 10000] kg, got 0");
  EXPECT_EQ(leg("inertia=\"-1\""), "t.xml:5: <leg> inertia: must be in (0, 10000] kg m^2, got -1");
  EXPECT_EQ(leg("hip_to_com=\"0\""), "t.xml:5: <leg> hip_to_com: must be in (0, 10) m, got 0");
  EXPECT_EQ(leg("hip_to_com=\"1.2\""),
            "t.xml:5: <leg> hip_to_com: must be in (0, 1) m (below rest_length), got 1.2");
  EXPECT_EQ(leg("rest_length=\"0.4\""),
            "t.xml:5: <leg> rest_length: must be in (0.45, 10] m (above the leg's hip_to_com), "
            "got 0.4");
  EXPECT_EQ(leg("damping_ratio=\"1\""), "t.xml:5: <leg> damping_ratio: must be in [0, 1), got 1");
  EXPECT_EQ(leg("masse=\"1\""),
            "t.xml:5: <leg> masse: unknown attribute; allowed: rest_length, relative_stiffness, "
            "stiffness, damping_ratio, mass, inertia, hip_to_com");
}

TEST(ScenarioXtslipErrors, TslipHasNoLegStateInFlight) {
  for (const char* attr : {"leg_angle", "leg_rate"})
    EXPECT_EQ(errorOf(scenarioWith({std::string("<initial><apex ") + attr + "=\"0\"/></initial>"})),
              std::string("t.xml:2: <apex> ") + attr +
                  ": TSLIP has no leg state in flight; use <model type=\"xtslip\">");
}

TEST(ScenarioXtslipErrors, ApexLegState) {
  const auto apex = [](const std::string& attrs) {
    return errorOf(scenarioWith({"<model type=\"xtslip\"/>", "<initial><apex " + attrs + "/></initial>"}));
  };
  EXPECT_EQ(apex("leg_angle=\"180deg\""), "t.xml:3: <apex> leg_angle: must be in (0deg, 180deg), got 180deg");
  EXPECT_EQ(apex("leg_angle=\"0\""), "t.xml:3: <apex> leg_angle: must be in (0deg, 180deg), got 0");
  EXPECT_EQ(apex("leg_rate=\"20deg\""),
            "t.xml:3: <apex> leg_rate: got \"20deg\"; an angular rate is written with suffix rad/s or "
            "deg/s");
  // 60 rad/s = 3437.7deg/s.
  EXPECT_EQ(apex("leg_rate=\"60rad/s\""),
            "t.xml:3: <apex> leg_rate: must be in [-2864.78897565deg/s, 2864.78897565deg/s], got 60rad/s "
            "(3438deg/s)");
}

TEST(ScenarioXtslipErrors, FlightHipOnlyForALegWithMass) {
  EXPECT_EQ(errorOf(scenarioWith({"<control>", "<flight_hip><pd/></flight_hip>", "</control>"})),
            "t.xml:3: <flight_hip> the TSLIP leg is massless and placed without a hip torque in "
            "flight; flight_hip applies to <model type=\"xtslip\">");
  const Scenario s = readScenarioText(
      scenarioWith({"<model type=\"xtslip\"/>", "<control>",
                    "<flight_hip><pd kp=\"100\" max_torque=\"200\"/></flight_hip>", "</control>"}),
      "t.xml");
  EXPECT_EQ(s.control.at(Slot::FlightHip).name, "pd");
  EXPECT_EQ(s.control.at(Slot::FlightHip).params.at("kp"), 100);
  EXPECT_EQ(s.control.at(Slot::FlightHip).params.at("max_torque"), 200);
}

}  // namespace
}  // namespace vppsim
