// Physically impossible parameters are rejected when the scenario is read,
// before any hopper is built: non-positive mass, inertia, stiffness or rest
// length; a damping ratio of 1 or more (d^2 >= 4 k m); mu outside [0, 1];
// an initial apex at which the foot is already on or below the ground; a
// VPP angle outside (-90deg, 90deg); LQR lists of the wrong length. Each
// message names file, line, element, attribute and the allowed range or
// count. The foot rule is checked against the hopper's own decision at the
// start of a run (sim/hopper.cpp), on both sides of the bound.
#include <gtest/gtest.h>

#include "reader_support.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/hopper.h"
#include "scenario/scenario.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

using test_support::errorOf;
using test_support::scenarioWith;

#define EXPECT_REJECTED(xml, expected)                              \
  do {                                                              \
    const std::string message = errorOf(xml);                       \
    EXPECT_NE(message.find(expected), std::string::npos)            \
        << "expected: " << (expected) << "\n     got: " << message; \
  } while (0)

TEST(ParametersRejection, NonPositiveMassOrInertia) {
  EXPECT_REJECTED(scenarioWith({"<model>", "<trunk mass=\"0\"/>", "</model>"}),
                  "t.xml:3: <trunk> mass: must be in (0, 10000] kg, got 0");
  EXPECT_REJECTED(scenarioWith({"<model>", "<trunk inertia=\"-10.5\"/>", "</model>"}),
                  "t.xml:3: <trunk> inertia: must be in (0, 10000] kg m^2, got -10.5");
  EXPECT_REJECTED(scenarioWith({"<model type=\"xtslip\">", "<leg mass=\"0\"/>", "</model>"}),
                  "t.xml:3: <leg> mass: must be in (0, 10000] kg, got 0");
  EXPECT_REJECTED(scenarioWith({"<model type=\"xtslip\">", "<leg inertia=\"0\"/>", "</model>"}),
                  "t.xml:3: <leg> inertia: must be in (0, 10000] kg m^2, got 0");
}

TEST(ParametersRejection, NonPositiveStiffnessOrRestLength) {
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg stiffness=\"0\"/>", "</model>"}),
                  "t.xml:3: <leg> stiffness: must be in (0, 100000000] N/m, got 0");
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg relative_stiffness=\"-20\"/>", "</model>"}),
                  "t.xml:3: <leg> relative_stiffness: must be in (0, 10000], got -20");
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg rest_length=\"0\"/>", "</model>"}),
                  "t.xml:3: <leg> rest_length: must be in (0, 10] m, got 0");
}

// d~ = d / (2 sqrt(m k)) >= 1 is d^2 >= 4 k m: an overdamped stance never
// reaches takeoff.
TEST(ParametersRejection, DampingRatioOfOneOrMore) {
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg damping_ratio=\"1\"/>", "</model>"}),
                  "t.xml:3: <leg> damping_ratio: must be in [0, 1), got 1");
  EXPECT_REJECTED(scenarioWith({"<model type=\"xtslip\">", "<leg damping_ratio=\"1.5\"/>", "</model>"}),
                  "t.xml:3: <leg> damping_ratio: must be in [0, 1), got 1.5");
  EXPECT_EQ(errorOf(scenarioWith({"<model>", "<leg damping_ratio=\"0.99\"/>", "</model>"})), "");
  // The check behind the range, on d itself, for parameters set in code.
  ModelParams p = defaultTslipParams();
  p.leg.damping_ratio = 1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

TEST(ParametersRejection, MuOutsideZeroToOne) {
  for (const char* mu : {"1.01", "-0.1"})
    EXPECT_REJECTED(
        scenarioWith({"<control>", std::string("<leg_placement><vbla mu=\"") + mu + "\"/></leg_placement>",
                      "</control>"}),
        std::string("t.xml:3: <vbla> mu: must be in [0, 1], got ") + mu);
  EXPECT_EQ(
      errorOf(scenarioWith({"<control>", "<leg_placement><vbla mu=\"1\"/></leg_placement>", "</control>"})),
      "");
}

TEST(ParametersRejection, VppAngleOutsideQuarterTurns) {
  for (const char* gamma : {"90deg", "-90deg", "1.5708rad"})
    EXPECT_REJECTED(
        scenarioWith({"<control>", std::string("<hip_torque><vppc gamma=\"") + gamma + "\"/></hip_torque>",
                      "</control>"}),
        "t.xml:3: <vppc> gamma: must be in (-90deg, 90deg), got ");
  EXPECT_REJECTED(scenarioWith({"<model type=\"xtslip\"/>", "<control>",
                                "<hip_torque><evppc gamma=\"-100deg\"/></hip_torque>", "</control>"}),
                  "t.xml:4: <evppc> gamma: must be in (-90deg, 90deg), got -100deg");
  EXPECT_EQ(
      errorOf(scenarioWith({"<control>", "<hip_torque><vppc gamma=\"89deg\"/></hip_torque>", "</control>"})),
      "");
}

std::string lqr(const std::string& attributes, const char* model = "tslip") {
  return scenarioWith({std::string("<model type=\"") + model + "\"/>", "<control>", "<vpp_adaptation>",
                       "<lqr " + attributes + "/>", "</vpp_adaptation>", "</control>"});
}

// One value per state X of [P1] eq. 8: TSLIP [phi, vx, phidot], XTSLIP
// [phi_leg, phi, vx, phi_leg_rate, phidot].
TEST(ParametersRejection, LqrListsOfTheWrongLength) {
  EXPECT_REJECTED(lqr("weights=\"8 1\""),
                  "t.xml:5: <lqr> weights: needs 3 values, one per state [phi, vx, phidot] of the "
                  "tslip model, got 2");
  EXPECT_REJECTED(lqr("gain=\"0.1 0.2 0.3 0.4\""),
                  "t.xml:5: <lqr> gain: needs 3 values, one per state [phi, vx, phidot] of the "
                  "tslip model, got 4");
  EXPECT_REJECTED(lqr("gain=\"0.1 0.2 0.3\" reference=\"1.5708\""),
                  "t.xml:5: <lqr> reference: needs 3 values");
  EXPECT_REJECTED(lqr("weights=\"8 1 1\"", "xtslip"),
                  "t.xml:5: <lqr> weights: needs 5 values, one per state [phi_leg, phi, vx, "
                  "phi_leg_rate, phidot] of the xtslip model, got 3");
  EXPECT_EQ(errorOf(lqr("weights=\"8 1 1\" gain=\"0.1 0.2 0.3\" reference=\"1.5708 0 0\"")), "");
  EXPECT_EQ(errorOf(lqr("weights=\"0 8 1 0 1\"", "xtslip")), "");
}

// A variant's or a grid point's list is checked like the scenario's, and the
// error names where the list came from.
TEST(ParametersRejection, LqrListLengthOfAnOverride) {
  const std::string message = errorOf(lqr("weights=\"8 1 1\""), {"control/vpp_adaptation/lqr@weights=1 1"});
  EXPECT_NE(message.find("--set control/vpp_adaptation/lqr@weights=1 1: <lqr> weights: needs 3 "
                         "values"),
            std::string::npos)
      << message;
}

// The TSLIP foot at the apex: hip = CoM - r_CoM (cos phi, sin phi), the leg
// at its rest length along the placement law's direction. With vx = 0 VBLA
// points the leg straight down: foot height y - 0.075 - l_0.
TEST(ParametersRejection, InitialFootBelowTheGroundTslip) {
  const std::string xml = scenarioWith({"<model>", "<leg rest_length=\"1.2\"/>", "</model>",
                                        "<initial><apex height=\"1.2\" vx=\"0\"/></initial>"});
  EXPECT_REJECTED(xml,
                  "t.xml:5: <apex> height: must be in (1.275, 100] m, got 1.2: the foot of the leg "
                  "(rest length 1.2 m, placed by <vbla> at leg angle 90deg) would be 0.075 m below "
                  "the ground");
  EXPECT_EQ(errorOf(xml, {"initial/apex@height=1.28"}), "");
  // A slanted leg reaches less deep: fixed_angle 60deg puts the foot
  // 1.2 sin 60deg = 1.039 m below the hip.
  const std::string slanted =
      scenarioWith({"<model>", "<leg rest_length=\"1.2\"/>", "</model>", "<control>",
                    "<leg_placement><fixed_angle angle_of_attack=\"60deg\"/></leg_placement>", "</control>",
                    "<initial><apex height=\"1.2\" vx=\"1\"/></initial>"});
  EXPECT_EQ(errorOf(slanted), "");
  const std::string low = errorOf(slanted, {"initial/apex@height=1.0"});
  EXPECT_NE(low.find("--set initial/apex@height=1.0: <apex> height: must be in (1.11423"), std::string::npos)
      << low;
  // The leg angle runs foot to hip from +x: 180deg - 60deg with the foot ahead.
  EXPECT_NE(low.find("placed by <fixed_angle> at leg angle 120deg"), std::string::npos) << low;
}

// Without an <apex height> the default height is checked, and the message
// says so, naming the element that holds the initial state.
TEST(ParametersRejection, InitialFootBelowTheGroundDefaultApex) {
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg rest_length=\"1.2\"/>", "</model>"}),
                  "t.xml:1: <scenario> initial apex height (the default, no <apex height> "
                  "given): must be in (");
  EXPECT_REJECTED(scenarioWith({"<model>", "<leg rest_length=\"1.2\"/>", "</model>",
                                "<initial><apex vx=\"0\"/></initial>"}),
                  "t.xml:5: <apex> height: must be in (1.275, 100] m, got 1.125");
}

// XTSLIP: the leg angle is part of the apex state, whatever the placement
// law; the hip is below the whole-body CoM by (m_t r_CoM sin phi -
// m_l r_leg sin phi_l) / m.
TEST(ParametersRejection, InitialFootBelowTheGroundXtslip) {
  const std::string xml = scenarioWith(
      {"<model type=\"xtslip\"/>", "<initial><apex height=\"1.0\" leg_angle=\"90deg\"/></initial>"});
  // Table 1: (54 * 0.33 - 26 * 0.45) / 80 = 0.0765 m, plus l_0 = 1 m.
  EXPECT_REJECTED(xml,
                  "t.xml:3: <apex> height: must be in (1.0765, 100] m, got 1: the foot of the "
                  "leg (rest length 1 m, at leg_angle 90deg) would be 0.0765 m below");
  EXPECT_EQ(errorOf(xml, {"initial/apex@leg_angle=60deg"}), "");
}

// A swept value that puts the foot into the ground is named by its
// <parameter> and value, before any point runs.
TEST(ParametersRejection, InitialFootBelowTheGroundAtAGridPoint) {
  const std::string xml =
      scenarioWith({"<initial><apex height=\"1.125\" vx=\"0\"/></initial>", "<sweep metrics=\"hops\">",
                    "<parameter path=\"initial/apex@height\" values=\"1.2 1.05 1.1\"/>", "</sweep>"});
  EXPECT_REJECTED(xml,
                  "t.xml:4: <parameter path=\"initial/apex@height\"> value 1.05: <apex> "
                  "height: must be in (1.075, 100] m, got 1.05");
}

// The reader's bound is the hopper's: just above it the run starts, just
// below it (read at a good height, then lowered) the hopper ends the run at
// once with no_touchdown at the initial apex.
void expectBoundIsTheHoppers(const std::string& xml, double bound) {
  char above[64], below[64];
  std::snprintf(above, sizeof above, "initial/apex@height=%.12g", bound + 1e-9);
  std::snprintf(below, sizeof below, "initial/apex@height=%.12g", bound - 1e-9);
  EXPECT_EQ(errorOf(xml, {above}), "");
  EXPECT_NE(errorOf(xml, {below}), "");
  const Scenario sc = readScenarioText(xml, "t.xml", {parseOverride(above)});
  Hopper hopper(sc.model, sc.control);
  RunSettings settings;
  settings.hops = 1;
  settings.max_time = 1e-3;
  ApexState start = sc.initial;
  EXPECT_EQ(hopper.run(start, settings).outcome, Outcome::TimeLimit);
  start.y = bound - 1e-9;
  const RunResult r = hopper.run(start, settings);
  EXPECT_EQ(r.outcome, Outcome::NoTouchdown);
  EXPECT_NE(r.reason.find("initial apex"), std::string::npos) << r.reason;
}

TEST(ParametersRejection, InitialFootBoundIsTheHoppersTslip) {
  // VBLA mu 0.3 at vx 2 m/s: O = (1.4, -2.943), the leg at 64.6deg.
  const std::string xml =
      scenarioWith({"<control>", "<leg_placement><vbla mu=\"0.3\"/></leg_placement>", "</control>",
                    "<initial><apex height=\"1.2\" vx=\"2\" trunk_angle=\"100deg\"/></initial>"});
  const double dir_y = -2.943 / std::hypot(1.4, 2.943);
  expectBoundIsTheHoppers(xml, 0.075 * std::sin(100 * kDeg) - 1.0 * dir_y);
}

TEST(ParametersRejection, InitialFootBoundIsTheHoppersXtslip) {
  const std::string xml =
      scenarioWith({"<model type=\"xtslip\"/>",
                    "<initial><apex height=\"1.2\" trunk_angle=\"80deg\" leg_angle=\"70deg\"/></initial>"});
  const ModelParams p = readScenarioText(xml, "t.xml").model;
  const double m = p.totalMass();
  const double hip_below_com = (p.trunk.mass * p.trunk.hip_to_com * std::sin(80 * kDeg) -
                                p.leg.mass * p.leg.hip_to_com * std::sin(70 * kDeg)) /
                               m;
  expectBoundIsTheHoppers(xml, hip_below_com + p.leg.rest_length * std::sin(70 * kDeg));
}
}  // namespace
}  // namespace vppsim
