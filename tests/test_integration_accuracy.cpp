// The integration accuracy that issue 6 asks of a hop, checked against a
// second, far tighter integration of the same run: after 10 hops at
// accuracy 1e-8 every apex-state component (m, rad, m/s, rad/s) is within
// 1e-7 of the run at accuracy 1e-12, for the two gaits `vppsim bench`
// times ([P1] Fig. 6 TSLIP and Fig. 11 XTSLIP, VPPC-FP with height
// control). XTSLIP's flight hip torque saturates after every takeoff; the
// kink it makes is located as an event (events/hop_events.h), without
// which this error was 3.6e-7. Both engines are held to the bound
// (docs/engines.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/hop_benchmark.h"
#include "scenario/scenario.h"

namespace vppsim {
namespace {

double apexErrorAfterTenHops(const char* file, Engine engine = Engine::Simbody) {
  const Scenario sc = readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/" + file);
  const HopBenchmarkCase c{sc.name, sc.model, ControlSelection(sc.control.begin(), sc.control.end()),
                           sc.initial, engine};
  HopBenchmarkSettings settings;
  settings.accuracies = {1e-8};
  settings.hops = 1;
  settings.repetitions = 1;
  const HopBenchmarkRow row = benchmarkHops(c, settings).front();
  std::printf("[IntegrationAccuracy] %s on %s: apex error after 10 hops at 1e-8: %.2e\n", file,
              engineName(engine), row.apex_error);
  return row.apex_error;
}

TEST(IntegrationAccuracy, TslipApexAfterTenHopsWithinBound) {
  EXPECT_LE(apexErrorAfterTenHops("tslip-fig6-vppc-fp.xml"), 1e-7);
}

TEST(IntegrationAccuracy, XtslipApexAfterTenHopsWithinBound) {
  EXPECT_LE(apexErrorAfterTenHops("xtslip-fig11-compare.xml"), 1e-7);
}

TEST(IntegrationAccuracy, NativeTslipApexAfterTenHopsWithinBound) {
  EXPECT_LE(apexErrorAfterTenHops("tslip-fig6-vppc-fp.xml", Engine::Native), 1e-7);
}

TEST(IntegrationAccuracy, NativeXtslipApexAfterTenHopsWithinBound) {
  EXPECT_LE(apexErrorAfterTenHops("xtslip-fig11-compare.xml", Engine::Native), 1e-7);
}

}  // namespace
}  // namespace vppsim
