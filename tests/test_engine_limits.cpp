// Limits on the work and the numbers the engine accepts, checked where the
// scenario is read (issue 14, "Hostile files and faults"): a <robustness>
// whose searches could need more probes than the budget is refused with the
// attribute that asks for the most, and the failure outcomes of runs that
// used to end wrongly (a hip on the ground as no_touchdown, a stability
// analysis that failed after the run as bad input).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "analysis/finite_difference.h"
#include "sim/hopper.h"
#include "analysis/robustness.h"
#include "analysis/stability.h"
#include "cli_support.h"
#include "reader_support.h"

namespace vppsim {
namespace {
using namespace vppsim::test_support;  // errorOf, scenarioWith, runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

const std::string kHopInPlace = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-hop-in-place.xml";

std::string robustness(const std::string& attributes) {
  return scenarioWith({"<model type=\"tslip\"/>", "<analysis><robustness " + attributes + "/></analysis>"});
}

TEST(EngineLimits, RobustnessOverTheProbeBudgetIsRefusedNamingTheAttribute) {
  // vx_step 1e-300 asked for 6e300 probes (2.8 GB in 25 s, no end). The
  // reader's floors (steps >= 0.001, tolerances >= 1e-6) stop that one, but
  // steps at the floor with large caps still ask for 100 000 probes.
  const std::string wide = errorOf(robustness("vx_cap=\"100\" vx_step=\"0.001\""));
  EXPECT_NE(wide.find("t.xml:3: <robustness> vx_step: the three searches could need 100049 probes, more than "
                      "the budget of 10000 (vx_step asks for 100000)"),
            std::string::npos)
      << wide;
  // Each within the budget alone (6 000 and 4 014 scan points), together
  // over it; the larger is named.
  const std::string both = errorOf(robustness("vx_step=\"0.001\" phidot_step=\"0.001rad/s\""));
  EXPECT_NE(both.find("<robustness> vx_step: the three searches could need"), std::string::npos) << both;
  // With a value from the command line: the element is named, as for any cross-attribute rule.
  const std::string set =
      errorOf(robustness("vx_step=\"0.001\""), {"analysis/robustness@phidot_step=0.001rad/s"});
  EXPECT_NE(set.find("t.xml:3: <robustness> vx_step: the three searches could need 10037"), std::string::npos)
      << set;
  // The defaults, one fine step and the finest tolerances fit.
  EXPECT_EQ(errorOf(robustness("")), "");
  EXPECT_EQ(errorOf(robustness("vx_step=\"0.001\"")), "");
  EXPECT_EQ(
      errorOf(robustness("vx_tolerance=\"1e-6\" phi_tolerance=\"1e-6rad\" phidot_tolerance=\"1e-6rad/s\"")),
      "");
}

TEST(EngineLimits, AHipThatHitsTheGroundFellWhicheverEventSeesItFirst) {
  // Dropped from 100 m the hip reaches the ground at 42 m/s with the leg
  // fully compressed; the leg turns over there, the vertical GRF changes
  // sign and the takeoff fired with the fall, then an "apex" with the hip on
  // the ground ended the run as no_touchdown (exit 5).
  const fs::path dir = scratchDir("engine-limits-drop");
  const CommandResult r = runVppsim("run " + kHopInPlace + " --set initial/apex@height=100 --out " +
                                    (dir / "out").string() + " --no-plots --quiet");
  EXPECT_EQ(r.status, 3) << r.output;
  const std::string summary = readFile(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"fell\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("the hip reached the ground"), std::string::npos) << summary;
  const std::string events = readFile(dir / "out" / "events.csv");
  EXPECT_NE(events.find(",fall,1"), std::string::npos) << events;
  EXPECT_EQ(events.find("apex"), std::string::npos) << events;
}

TEST(EngineLimits, ALeglessSpringFallsInsteadOfMissingTheNextTouchdown) {
  // A leg of stiffness 1e-300 N/m carries nothing: the hip goes down to the
  // ground in the first stance.
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  ModelParams params = defaultTslipParams();
  params.leg.stiffness = 1e-300;
  Hopper hopper(params, control);
  RunSettings rs;
  rs.hops = 3;
  const RunResult r = hopper.run(ApexState{1.125, 1.5707963267948966, 0.0, 0.0}, rs);
  EXPECT_EQ(r.outcome, Outcome::Fell) << outcomeName(r.outcome) << ": " << r.reason;
  EXPECT_EQ(r.apexes.size(), 1u);
}

TEST(EngineLimits, FiniteDifferenceStepsBelowTheResolutionOfXAreAFailure) {
  // Steps of 1e-20 at x = 1.125 leave x + h = x - h = x: the quotient was
  // 0 / 0, and eigenvaluesOf then threw "non-finite matrix entry", which
  // reached main as exit 2 after the run.
  const VectorMap twice = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> { return 2 * x; };
  const JacobianResult j =
      centralDifferenceJacobian(twice, Eigen::Vector2d(1.125, 0.0), Eigen::Vector2d(1e-20, 1e-20));
  EXPECT_FALSE(j.ok);
  EXPECT_NE(j.failure.find("column 0: the step h_0 = 1e-20 is below the resolution of x_0 = 1.125"),
            std::string::npos)
      << j.failure;
  // At 0 the same step is resolved, and the column is exact.
  const JacobianResult at_zero =
      centralDifferenceJacobian(twice, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1e-20, 1e-20));
  EXPECT_TRUE(at_zero.ok) << at_zero.failure;
}

TEST(EngineLimits, AStabilityAnalysisWithUnresolvableStepsFailsWithItsReason) {
  // analysis/stability@steps="1e-20 ..." ran the simulation, then exited 2
  // "invalid input: eigenvaluesOf: non-finite matrix entry". The reader now
  // refuses steps below 1e-10; the analysis itself, for an API caller, ends
  // with ok = false and the reason.
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  control[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  Hopper hopper(defaultTslipParams(), control);
  const ApexMap map(hopper, ApexMapSettings{});
  StabilitySettings settings;
  settings.refine = false;
  settings.steps = Eigen::Vector4d::Constant(1e-20);
  const StabilityResult r =
      analyseStability(map, Eigen::Vector4d(1.125, 1.5707963267948966, 0.0, 0.0), settings);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("the step h_0 = 1e-20 is below the resolution of x_0 = 1.125"), std::string::npos)
      << r.failure;
}

}  // namespace
}  // namespace vppsim
