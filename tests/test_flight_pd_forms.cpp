// The flight PD's two forms (controllers/flight_hip.h): the gains k_p, k_d,
// or the leg's natural frequency and damping ratio about the hip,
// omega = sqrt(k_p / I_h), zeta = k_d / (2 sqrt(k_p I_h)). Checked against
// the roots of the linearised leg's characteristic polynomial
// I_h s^2 + k_d s + k_p (|s| = omega, -Re s / |s| = zeta), through the
// reader (either form given, the other derived for the summary), by the
// runs themselves (both forms of the same gains hop alike, bit for bit) and
// for every refusal, with file, line, element and attribute.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "controllers/flight_hip.h"
#include "controllers/registry.h"
#include "reader_support.h"
#include "scenario/scenario.h"
#include "sim/hopper.h"

namespace vppsim {
namespace {

using test_support::errorOf;

// An XTSLIP hopper in place with the flight PD given as pd_attributes, on
// line 4 of the file.
std::string pdScenario(const std::string& pd_attributes) {
  return "<scenario name=\"pd\">\n"
         "<model type=\"xtslip\"/>\n"
         "<control><leg_placement><vbla mu=\"0.27\"/></leg_placement><hip_torque><vppc r_vpp=\"0.05\"/></hip_torque>\n"
         "<flight_hip><pd " +
         pd_attributes +
         "/></flight_hip></control>\n"
         "<initial><apex height=\"1.125\"/></initial>\n"
         "</scenario>\n";
}

const ParamValues& pdParams(const Scenario& sc) { return sc.control.at(Slot::FlightHip).params; }

TEST(FlightPdForms, ModesAreTheLinearisedLegsCharacteristicRoots) {
  for (const double hip_inertia : {8.025, 0.5, 30.0})
    for (const PdGains g : {PdGains{8000, 500}, PdGains{2000, 100}, PdGains{120000, 800}, PdGains{1000, 0}}) {
      // I_h s^2 + k_d s + k_p = 0, under- or over-damped alike in complex numbers.
      const std::complex<double> disc = std::sqrt(std::complex<double>(g.kd * g.kd - 4 * hip_inertia * g.kp, 0));
      const std::complex<double> s1 = (-g.kd + disc) / (2 * hip_inertia), s2 = (-g.kd - disc) / (2 * hip_inertia);
      // omega^2 is the product of the roots, 2 zeta omega minus their sum.
      const double omega = std::sqrt(std::abs(s1 * s2)), zeta = -(s1 + s2).real() / (2 * omega);
      const PdModes m = pdModesOf(g, hip_inertia);
      EXPECT_NEAR(m.omega, omega, 1e-12 * omega);
      EXPECT_NEAR(m.zeta, zeta, 1e-12 * std::max(zeta, 1.0));
      const PdGains back = pdGainsOf(m, hip_inertia);
      EXPECT_NEAR(back.kp, g.kp, 1e-12 * g.kp);
      EXPECT_NEAR(back.kd, g.kd, 1e-12 * std::max(g.kd, 1.0));
    }
  // No inertia about the hip, or no stiffness: no natural frequency.
  EXPECT_TRUE(std::isnan(pdModesOf({8000, 500}, 0.0).omega));
  EXPECT_TRUE(std::isnan(pdModesOf({0, 500}, 8.0).zeta));
}

TEST(FlightPdForms, TheReaderDerivesEachFormFromTheOther) {
  const Scenario modes = readScenarioText(pdScenario("omega=\"20rad/s\" zeta=\"0.7\""), "t.xml");
  const double hip_inertia = modes.model.legInertiaAboutHip();
  // Table 1's leg: 2.76 kg m^2 about its CoM, 26 kg at 0.45 m from the hip.
  EXPECT_NEAR(hip_inertia, 2.76 + 26 * 0.45 * 0.45, 1e-12);
  EXPECT_NEAR(pdParams(modes).at("kp"), 400 * hip_inertia, 1e-9);
  EXPECT_NEAR(pdParams(modes).at("kd"), 2 * 0.7 * 20 * hip_inertia, 1e-9);

  // The default gains, and their modes for the summary: 31.6 rad/s, 0.99.
  const Scenario gains = readScenarioText(pdScenario(""), "t.xml");
  EXPECT_EQ(pdParams(gains).at("kp"), 8000.0);
  EXPECT_EQ(pdParams(gains).at("kd"), 500.0);
  EXPECT_NEAR(pdParams(gains).at("omega") * pdParams(gains).at("omega") * hip_inertia, 8000.0, 1e-9);
  EXPECT_NEAR(2 * pdParams(gains).at("zeta") * pdParams(gains).at("omega") * hip_inertia, 500.0, 1e-9);
  EXPECT_NEAR(pdParams(gains).at("omega"), 31.57, 0.01);
  EXPECT_NEAR(pdParams(gains).at("zeta"), 0.987, 0.001);
}

TEST(FlightPdForms, BothFormsOfTheSameGainsHopAlike) {
  const Scenario modes = readScenarioText(pdScenario("omega=\"20rad/s\" zeta=\"0.7\""), "t.xml");
  char attributes[160];
  std::snprintf(attributes, sizeof attributes, "kp=\"%.17g\" kd=\"%.17g\"", pdParams(modes).at("kp"),
                pdParams(modes).at("kd"));
  const Scenario gains = readScenarioText(pdScenario(attributes), "t.xml");
  RunSettings run;
  run.hops = 3;
  run.engine = Engine::Native;
  ApexState start = modes.initial;
  start.phi_leg_rate = 0.3;  // the leg swings: the PD works in every flight
  const auto apexes = [&](const Scenario& sc) {
    Hopper hopper(sc.model, ControlSelection(sc.control.begin(), sc.control.end()));
    return hopper.run(start, run);
  };
  const RunResult a = apexes(modes), b = apexes(gains);
  ASSERT_EQ(a.outcome, Outcome::Completed) << a.reason;
  ASSERT_EQ(a.apexes.size(), b.apexes.size());
  for (std::size_t k = 0; k < a.apexes.size(); ++k) {
    EXPECT_EQ(a.apexes[k].state.phi_leg, b.apexes[k].state.phi_leg);
    EXPECT_EQ(a.apexes[k].state.phi_leg_rate, b.apexes[k].state.phi_leg_rate);
    EXPECT_EQ(a.apexes[k].state.phidot, b.apexes[k].state.phidot);
  }
  // And the gains matter: other modes hop otherwise.
  const Scenario softer = readScenarioText(pdScenario("omega=\"5rad/s\" zeta=\"0.7\""), "t.xml");
  EXPECT_NE(apexes(softer).apexes.back().state.phi_leg_rate, a.apexes.back().state.phi_leg_rate);
}

TEST(FlightPdForms, RefusesAFormInPartTwoFormsAndGainsOutOfRange) {
  EXPECT_EQ(errorOf(pdScenario("omega=\"20rad/s\"")),
            "t.xml:4: <pd> omega: omega and zeta go together (the leg's natural frequency and damping ratio "
            "about the hip); give both, or the gains kp and kd");
  EXPECT_EQ(errorOf(pdScenario("zeta=\"0.7\"")),
            "t.xml:4: <pd> zeta: omega and zeta go together (the leg's natural frequency and damping ratio "
            "about the hip); give both, or the gains kp and kd");
  EXPECT_EQ(errorOf(pdScenario("omega=\"20rad/s\" zeta=\"0.7\" kd=\"100\"")),
            "t.xml:4: <pd> kd: the gains are given twice: as omega and zeta, and as kp and kd; give one form");
  const std::string high = errorOf(pdScenario("omega=\"1000rad/s\" zeta=\"0.7\""));
  EXPECT_NE(high.find("t.xml:4: <pd> omega: gives kp = 8025000 N m/rad on this leg (I_h 8.025 kg m^2), "
                      "outside kp's range [0, 1000000] N m/rad"),
            std::string::npos)
      << high;
  // Through --set like any value, with the override named.
  EXPECT_EQ(errorOf(pdScenario(""), {"control/flight_hip/pd@omega=20rad/s"}),
            "--set control/flight_hip/pd@omega=20rad/s: <pd> omega: omega and zeta go together (the leg's "
            "natural frequency and damping ratio about the hip); give both, or the gains kp and kd");
  // A leg without inertia about the hip has no natural frequency.
  const LawEntry* pd = findLaw(Slot::FlightHip, "pd");
  ASSERT_TRUE(pd && pd->resolve);
  ModelParams massless = readScenarioText(pdScenario(""), "t.xml").model;
  massless.leg.mass = massless.leg.inertia = 0;
  ParamValues p = pdParams(readScenarioText(pdScenario("omega=\"20rad/s\" zeta=\"0.7\""), "t.xml"));
  const std::optional<ParamProblem> problem = pd->resolve(p, {"omega", "zeta"}, massless);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->param, "omega");
  EXPECT_NE(problem->message.find("no inertia about the hip"), std::string::npos) << problem->message;
}

}  // namespace
}  // namespace vppsim
