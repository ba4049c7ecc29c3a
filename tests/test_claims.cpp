// <claims> (study/claims.h, docs/claims.md): the reductions against values
// worked out by hand; the reader's refusals, each naming file, line,
// element and attribute; and a second formulation: at vppsim's default
// flight gains the claims of the flight-gain study measure exactly what the
// bundled Fig. 4, 9, 11 and 12 scenarios measure on their own.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reader_support.h"
#include "scenario/scenario.h"
#include "study/claims.h"
#include "study/study.h"
#include "study/sweep_run.h"

namespace vppsim {
namespace {

using test_support::errorOf;
using test_support::scenarioWith;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ClaimProbeResult probeOf(std::vector<double> axis, std::vector<double> values) {
  ClaimProbeResult p;
  p.name = "p";
  p.metrics = {"lambda_max"};
  p.axis = std::move(axis);
  p.values = std::move(values);
  return p;
}

double measure(ClaimMeasure m, const ClaimProbeResult& p, double below = kNaN,
               const ClaimProbeResult* other = nullptr) {
  ClaimCondition c;
  c.measure = m;
  c.below = below;
  return claimMeasure(c, p, other);
}

TEST(Claims, ReductionsMatchHandComputedValues) {
  // lambda_max at mu 0.2 .. 0.6; the point at 0.3 failed (NaN).
  const ClaimProbeResult p = probeOf({0.2, 0.3, 0.4, 0.5, 0.6}, {1.2, kNaN, 0.9, 0.8, 1.1});
  EXPECT_EQ(measure(ClaimMeasure::Min, p), 0.8);
  EXPECT_EQ(measure(ClaimMeasure::Max, p), 1.2);
  EXPECT_EQ(measure(ClaimMeasure::ArgMin, p), 0.5);
  EXPECT_EQ(measure(ClaimMeasure::ArgMax, p), 0.2);
  EXPECT_EQ(measure(ClaimMeasure::Count, p), 4);                 // every defined value
  EXPECT_EQ(measure(ClaimMeasure::Count, p, 1.0), 2);            // 0.9 and 0.8
  EXPECT_NEAR(measure(ClaimMeasure::Span, p, 1.0), 0.1, 1e-15);  // mu 0.4 .. 0.5
  EXPECT_NEAR(measure(ClaimMeasure::Change, p), 1.1 - 1.2, 1e-15);
  EXPECT_EQ(measure(ClaimMeasure::Undefined, p), 1);
  // One stable value spans nothing; none leaves the span undefined.
  EXPECT_EQ(measure(ClaimMeasure::Span, p, 0.85), 0);
  EXPECT_TRUE(std::isnan(measure(ClaimMeasure::Span, p, 0.5)));
  EXPECT_EQ(measure(ClaimMeasure::Count, p, 0.5), 0);
  // An undefined end leaves the change undefined.
  EXPECT_TRUE(std::isnan(measure(ClaimMeasure::Change, probeOf({1, 2}, {kNaN, 1}))));
  // Nothing defined: no min, no argmin.
  EXPECT_TRUE(std::isnan(measure(ClaimMeasure::Min, probeOf({1, 2}, {kNaN, kNaN}))));
  EXPECT_TRUE(std::isnan(measure(ClaimMeasure::ArgMin, probeOf({1, 2}, {kNaN, kNaN}))));
  // |0.5 - 0.52| / 0.5 = 0.04 is the larger of the two differences.
  const ClaimProbeResult a = probeOf({0, 0.1}, {1.0, 0.5});
  const ClaimProbeResult b = probeOf({0, 0.1}, {1.01, 0.52});
  EXPECT_NEAR(measure(ClaimMeasure::MaxRelativeDifference, a, kNaN, &b), 0.04, 1e-12);
  const ClaimProbeResult c = probeOf({0, 0.1}, {1.01, kNaN});
  EXPECT_TRUE(std::isnan(measure(ClaimMeasure::MaxRelativeDifference, a, kNaN, &c)));
}

// A TSLIP hop in place with one claim about VPPC-FP's lambda_max over mu.
std::string claimScenario(const std::string& claim_body, const std::string& sweep = "") {
  return scenarioWith({"<model type=\"tslip\"/>",
                       "<control><leg_placement><vbla mu=\"0.36\"/></leg_placement><hip_torque><vppc "
                       "r_vpp=\"0.08\"/></hip_torque><height><rest_length_at_mlc/></height></control>",
                       "<initial><apex height=\"1.125\"/></initial>", "<simulate engine=\"native\"/>", sweep,
                       "<claims><claim name=\"c\" text=\"a statement\">", claim_body, "</claim></claims>"});
}

const std::string kProbe =
    "<probe name=\"fp\" metrics=\"lambda_max\"><parameter path=\"control/leg_placement/vbla@mu\" "
    "values=\"0.3 0.36 0.45\"/></probe>";

TEST(Claims, TheReaderRefusesWhatCouldNotBeComputedOrCouldNotFail) {
  EXPECT_EQ(errorOf(claimScenario(kProbe + "<condition probe=\"fp\" measure=\"min\" at_most=\"1\"/>")), "");
  EXPECT_EQ(errorOf(claimScenario(kProbe + "<condition probe=\"fp\" measure=\"min\"/>")),
            "t.xml:7: <claim> has no tested <condition> (one with at_least or at_most): it could not fail");
  EXPECT_EQ(errorOf(claimScenario(kProbe + "<condition probe=\"gp\" measure=\"min\" at_most=\"1\"/>")),
            "t.xml:8: <condition> probe: no probe \"gp\" in this claim; its probes: fp");
  EXPECT_EQ(errorOf(claimScenario("<probe name=\"one\" metrics=\"lambda_max\"/>"
                                  "<condition probe=\"one\" measure=\"argmin\" at_most=\"1\"/>")),
            "t.xml:8: <condition> measure: \"argmin\" reads the probe's axis, and probe \"one\" has no "
            "<parameter>");
  EXPECT_EQ(
      errorOf(claimScenario(kProbe + "<condition probe=\"fp\" measure=\"min\" below=\"1\" at_most=\"1\"/>")),
      "t.xml:8: <condition> below: only count and span take a threshold");
  EXPECT_EQ(errorOf(claimScenario(kProbe +
                                  "<condition probe=\"fp\" measure=\"min\" at_least=\"2\" at_most=\"1\"/>")),
            "t.xml:8: <condition> at_least: is above at_most: the condition could never hold");
  EXPECT_EQ(errorOf(claimScenario(kProbe + "<condition probe=\"fp\" measure=\"mean\" at_most=\"1\"/>")),
            "t.xml:8: <condition> measure: got \"mean\", allowed: min, max, argmin, argmax, count, span, "
            "change, undefined, max_relative_difference");
  EXPECT_EQ(
      errorOf(claimScenario("<probe name=\"fp\" metrics=\"lambda_max\"><parameter path=\"control/"
                            "leg_placement/vbla@mu\" values=\"0.3 0.4\"/></probe><probe name=\"q\" "
                            "metrics=\"lambda_max\"/><condition probe=\"fp\" other=\"q\" "
                            "measure=\"max_relative_difference\" at_most=\"1\"/>")),
      "t.xml:8: <condition> other: probe \"q\" has 1 values, \"fp\" 2; they are compared point by point");
  EXPECT_EQ(
      errorOf(claimScenario(kProbe + "<condition name=\"a.b\" probe=\"fp\" measure=\"min\" at_most=\"1\"/>")),
      "t.xml:8: <condition> name: got \"a.b\"; expected 1 to 40 letters, digits and '_' (it names a "
      "column and a plot)");
  // A probe point is read like any scenario: a value out of range names its <parameter>.
  EXPECT_NE(errorOf(claimScenario("<probe name=\"fp\" metrics=\"lambda_max\"><parameter path=\"control/"
                                  "leg_placement/vbla@mu\" values=\"0.3 7\"/></probe>"
                                  "<condition probe=\"fp\" measure=\"min\" at_most=\"1\"/>"))
                .find("<parameter path=\"control/leg_placement/vbla@mu\"> value 7"),
            std::string::npos);
  // A sweep of claim columns needs claims; a file expanding to too many scenarios is refused.
  EXPECT_EQ(errorOf(scenarioWith({"<model type=\"tslip\"/>",
                                  "<sweep metrics=\"claims\"><parameter "
                                  "path=\"control/leg_placement/vbla@mu\" values=\"0.3\"/></sweep>"})),
            "t.xml:3: <sweep> metrics: \"claims\": the scenario has no <claims>");
  EXPECT_EQ(
      errorOf(claimScenario("<probe name=\"fp\" metrics=\"lambda_max\"><parameter path=\"control/"
                            "leg_placement/vbla@mu\" from=\"0.3\" to=\"0.4\" steps=\"10000\"/></probe>"
                            "<condition probe=\"fp\" measure=\"min\" at_most=\"1\"/>",
                            "<sweep metrics=\"claims\"><parameter path=\"control/hip_torque/vppc@r_vpp\" "
                            "from=\"0.02\" to=\"0.2\" steps=\"10\"/></sweep>")),
      "t.xml:7: <claims> has 10000 probe points at each of 11 configurations: more than 100000 "
      "scenarios in all, the most a file may expand to");
  // The variants of a <compare> are configurations too.
  std::string compare = "<compare>";
  for (int k = 1; k <= 10; ++k) compare += "<variant name=\"v" + std::to_string(k) + "\"/>";
  EXPECT_EQ(errorOf(claimScenario("<probe name=\"fp\" metrics=\"lambda_max\"><parameter path=\"control/"
                                  "leg_placement/vbla@mu\" from=\"0.3\" to=\"0.4\" steps=\"10000\"/></probe>"
                                  "<condition probe=\"fp\" measure=\"min\" at_most=\"1\"/>",
                                  compare + "</compare>")),
            "t.xml:7: <claims> has 10000 probe points at each of 11 configurations: more than 100000 "
            "scenarios in all, the most a file may expand to");
}

TEST(Claims, AClaimHoldsOnlyWhenEveryTestedConditionHolds) {
  // TSLIP, VPPC-FP at r_VPP 0.08 m: stable at mu 0.36 (0.98309, docs/reproduction.md), not at 0.3 or 0.45.
  const Scenario sc = readScenarioText(
      claimScenario(
          kProbe +
          "<condition name=\"stable\" probe=\"fp\" measure=\"count\" below=\"1\" at_least=\"1\"/>"
          "<condition name=\"best\" probe=\"fp\" measure=\"argmin\" at_least=\"0.35\" at_most=\"0.37\"/>"
          "<condition name=\"lowest\" probe=\"fp\" measure=\"min\"/>"),
      "t.xml");
  const std::vector<ClaimResult> r = evaluateClaims(sc.claims);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].holds);
  EXPECT_EQ(r[0].conditions[0].value, 1);
  EXPECT_EQ(r[0].conditions[1].value, 0.36);
  EXPECT_NEAR(r[0].conditions[2].value, 0.98309, 1e-5);
  // The same points, one at a time, as a sweep measures them.
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(r[0].probes[0].values[k],
              studyMetrics(sc.claims[0].probes[0].points[k], {"lambda_max"}).metrics.at("lambda_max"));
  Metrics columns;
  putClaimMetrics(r, columns);
  EXPECT_EQ(columns.at("claims_held"), 1);
  EXPECT_EQ(columns.at("claim.c"), 1);
  EXPECT_EQ(columns.at("claim.c.best"), 0.36);
  // A test the values miss: the claim does not hold.
  Claim stricter = sc.claims[0];
  stricter.conditions[1].at_most = 0.355;
  EXPECT_FALSE(evaluateClaims({stricter})[0].holds);
}

std::string scenarioFile(const std::string& name) { return std::string(VPPSIM_SCENARIO_DIR) + "/" + name; }

// lambda_max of a bundled sweep scenario at one point, on the native engine.
double sweptLambda(const std::string& file, const std::vector<std::string>& sets) {
  std::vector<Override> overrides = {parseOverride("simulate@engine=native")};
  for (const std::string& s : sets) overrides.push_back(parseOverride(s));
  Scenario sc = readScenarioFile(scenarioFile(file), overrides);
  sc.sweep = SweepOptions{};
  sc.variants.clear();
  const SweepPoint p = studyMetrics(sc, {"lambda_max"});
  return isOkOutcome(p.outcome) ? p.metrics.at("lambda_max") : kNaN;
}

TEST(Claims, AtTheDefaultGainsTheStudyMeasuresWhatTheBundledScenariosMeasure) {
  const Scenario study = readScenarioFile(scenarioFile("studies/xtslip-flight-gain-claims.xml"));
  const std::vector<ClaimResult> r = evaluateClaims(study.claims);
  Metrics m;
  putClaimMetrics(r, m);
  // (a): Fig. 4's XTSLIP map at mu 0.28, r_VPP 0.05 m, its best point.
  EXPECT_EQ(m.at("claim.a_fp_stable_set.best_mu"), 0.28);
  EXPECT_NEAR(m.at("claim.a_fp_stable_set.best_lambda"),
              sweptLambda("xtslip-fig4-fp-map.xml", {"control/leg_placement/vbla@mu=0.28"}), 1e-12);
  // (c): Fig. 9, lambda_max at p 0.325 minus p 0.05 (the gains kp, kd are the defaults on both).
  EXPECT_NEAR(m.at("claim.c_leg_mass.change"),
              sweptLambda("xtslip-fig9-leg-mass.xml", {"model@leg_mass_ratio=0.325"}) -
                  sweptLambda("xtslip-fig9-leg-mass.xml", {"model@leg_mass_ratio=0.05"}),
              1e-12);
  // (d): Fig. 12, each curve from d~ 0 to 0.2; the file's own variants.
  const auto fig12 = [](const std::string& hip, const std::string& adaptation, const char* d) {
    std::vector<Override> o = {parseOverride("simulate@engine=native"),
                               parseOverride(std::string("model/leg@damping_ratio=") + d)};
    Scenario sc = readScenarioFile(scenarioFile("xtslip-fig12-damping.xml"), o);
    for (const Variant& v : sc.variants)
      if (v.name == (hip == "evppc" ? "evppc" : adaptation == "fixed" ? "fp" : "avppc")) {
        Scenario point = v.scenario;
        return studyMetrics(point, {"lambda_max"}).metrics.at("lambda_max");
      }
    return kNaN;
  };
  EXPECT_NEAR(m.at("claim.d_damping.alqr_change"), fig12("vppc", "lqr", "0.2") - fig12("vppc", "lqr", "0"),
              1e-12);
  EXPECT_NEAR(m.at("claim.d_damping.elqr_change"), fig12("evppc", "lqr", "0.2") - fig12("evppc", "lqr", "0"),
              1e-12);
  EXPECT_NEAR(m.at("claim.d_damping.fp_change"), fig12("vppc", "fixed", "0.2") - fig12("vppc", "fixed", "0"),
              1e-12);
  // (f): Fig. 11, the slowest signal of each variant.
  std::vector<Override> native = {parseOverride("simulate@engine=native")};
  const Scenario fig11 = readScenarioFile(scenarioFile("xtslip-fig11-compare.xml"), native);
  StudyOptions options = studyOptionsOf(fig11);
  options.trajectory = false;
  const std::vector<StudyRun> runs = runScenario(fig11, options);
  const auto slowest = [](const StudyRun& run) {
    double t = 0;
    for (const auto& [signal, time] : run.settling.times) t = std::max(t, time.t);
    return t;
  };
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NEAR(m.at("claim.f_fig11_settling.fp_slowest"), slowest(runs[0]), 1e-12);
  EXPECT_NEAR(m.at("claim.f_fig11_settling.lqr_slowest"), slowest(runs[1]), 1e-12);
}

}  // namespace
}  // namespace vppsim
