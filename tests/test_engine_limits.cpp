// Limits on the work and the numbers the engine accepts, checked where the
// scenario is read (issue 14, "Hostile files and faults"): a <robustness>
// whose searches could need more probes than the budget is refused with the
// attribute that asks for the most, and the failure outcomes of runs that
// used to end wrongly (a hip on the ground as no_touchdown, a stability
// analysis that failed after the run as bad input).
#include <gtest/gtest.h>

#include <string>

#include "analysis/robustness.h"
#include "cli_support.h"
#include "reader_support.h"

namespace vppsim {
namespace {
using test_support::errorOf;
using test_support::scenarioWith;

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
  const std::string both = errorOf(robustness("vx_step=\"0.001\" phidot_step=\"0.001\""));
  EXPECT_NE(both.find("<robustness> vx_step: the three searches could need"), std::string::npos) << both;
  // With a value from the command line: the element is named, as for any cross-attribute rule.
  const std::string set = errorOf(robustness("vx_step=\"0.001\""), {"analysis/robustness@phidot_step=0.001"});
  EXPECT_NE(set.find("t.xml:3: <robustness> vx_step: the three searches could need 10037"), std::string::npos)
      << set;
  // The defaults, one fine step and the finest tolerances fit.
  EXPECT_EQ(errorOf(robustness("")), "");
  EXPECT_EQ(errorOf(robustness("vx_step=\"0.001\"")), "");
  EXPECT_EQ(errorOf(robustness("vx_tolerance=\"1e-6\" phi_tolerance=\"1e-6\" phidot_tolerance=\"1e-6\"")),
            "");
}

}  // namespace
}  // namespace vppsim
