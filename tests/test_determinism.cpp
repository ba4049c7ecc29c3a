// Determinism of the results a user gets from the command line: the same
// scenario run twice gives byte-identical CSV files, and a sweep gives the
// same sweep.csv bytes on one and on two threads. Covered: XTSLIP with leg
// damping, the flight PD and an LQR gain designed before the run (a
// <compare>), TSLIP running with force-modulated hip springs on Simbody's
// TimeStepper, and maps with failed points (a fixed point not found; a fall
// and a missed touchdown) whose outcome and reason are in the rows.
// summary.json is left out: it holds wall-clock times.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>

namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

// Every CSV file below dir, by path relative to dir, with its bytes.
std::map<std::string, std::string> csvFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      files[fs::relative(entry.path(), dir).string()] = readFile(entry.path());
  return files;
}

// Runs `vppsim run` twice into two folders and compares every CSV file.
void expectIdenticalRuns(const std::string& test, const std::string& scenario_and_sets,
                         std::initializer_list<const char*> expected_files) {
  const fs::path base = scratchDir(test);
  for (const char* name : {"a", "b"}) {
    const CommandResult r =
        runVppsim("run " + scenario_and_sets + " --no-plots --quiet --out " + (base / name).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const auto a = csvFiles(base / "a");
  const auto b = csvFiles(base / "b");
  for (const char* file : expected_files) {
    ASSERT_TRUE(a.count(file)) << file << " not written";
    EXPECT_GT(std::count(a.at(file).begin(), a.at(file).end(), '\n'), 1) << file << " has no rows";
  }
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [file, bytes] : a) {
    ASSERT_TRUE(b.count(file)) << file;
    EXPECT_TRUE(bytes == b.at(file)) << file << " differs between two runs of the same scenario";
  }
}

TEST(Determinism, XtslipComparisonWithDesignedLqrRunsIdentically) {
  expectIdenticalRuns(
      "xtslip", std::string(VPPSIM_SCENARIO_DIR) + "/xtslip-fig11-compare.xml --set simulate@max_time=2",
      {"compare.csv", "variants/1-vppc-fp-mu-0-27/apex.csv", "variants/1-vppc-fp-mu-0-27/trajectory.csv",
       "variants/1-vppc-fp-mu-0-27/events.csv", "variants/2-vppc-lqr-mu-0-29/apex.csv",
       "variants/2-vppc-lqr-mu-0-29/trajectory.csv", "variants/2-vppc-lqr-mu-0-29/events.csv"});
}

TEST(Determinism, TslipRunningOnSimbodysStepperRunsIdentically) {
  expectIdenticalRuns("tslip-merson",
                      std::string(VPPSIM_SCENARIO_DIR) +
                          "/tslip-running-force-modulated-hip.xml --set simulate@max_time=2 "
                          "--set simulate@integrator=simbody_merson",
                      {"apex.csv", "trajectory.csv", "events.csv"});
}

// sweep.csv of `vppsim sweep FILE` on one and on two threads.
std::string sweepOnThreads(const fs::path& base, const std::string& file, const char* threads) {
  const fs::path out = base / (std::string("threads-") + threads);
  const CommandResult r =
      runVppsim("sweep " + file + " --threads " + threads + " --quiet --no-plots --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return readFile(out / "sweep.csv");
}

// The Fig. 12 file: its three <compare> variants crossed with two damping
// ratios, six (variant, point) jobs, in variant blocks on any thread count.
TEST(Determinism, StabilityMapWithAFailedPointIsThreadIndependent) {
  const fs::path base = scratchDir("determinism-sweep-stability");
  const std::string map =
      std::string(VPPSIM_SCENARIO_DIR) + "/xtslip-fig12-damping.xml --set 'sweep/parameter@values=0.2 0.3'";
  const std::string one = sweepOnThreads(base, map, "1");
  EXPECT_EQ(one, sweepOnThreads(base, map, "2"));
  // Three variants x two damping ratios and the header; at 0.3 no fixed point is found.
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7) << one;
  EXPECT_EQ(one.rfind("variant,model/leg@damping_ratio,outcome,lambda_max,", 0), 0u) << one;
  EXPECT_NE(one.find("\navppc,0.2,ok,"), std::string::npos) << one;
  EXPECT_NE(one.find("\nevppc,0.2,ok,"), std::string::npos) << one;
  EXPECT_NE(one.find("\nfp,0.3,no_stability,,"), std::string::npos) << one;
  EXPECT_LT(one.find("\navppc,"), one.find("\nevppc,"));
  EXPECT_LT(one.find("\nevppc,"), one.find("\nfp,"));
}

// Run metrics over mu x initial trunk angle: points that fall or miss the
// ground between points that complete, so that the threads finish out of
// grid order.
TEST(Determinism, RunMetricMapWithFailuresIsThreadIndependent) {
  const fs::path base = scratchDir("determinism-sweep-run");
  const fs::path file = base / "map.xml";
  std::ofstream(file) << R"(<scenario name="run-metric-map">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="1" trunk_angle="110deg"/></initial>
  <simulate hops="15" max_time="20"/>
  <sweep metrics="hops final_apex.vx max_trunk_deviation">
    <parameter path="control/leg_placement/vbla@mu" values="0.05 0.3 0.4"/>
    <parameter path="initial/apex@trunk_angle" values="100deg 150deg"/>
  </sweep>
</scenario>
)";
  const std::string one = sweepOnThreads(base, file.string(), "1");
  EXPECT_EQ(one, sweepOnThreads(base, file.string(), "2"));
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 7) << one;
  EXPECT_NE(one.find(",fell,"), std::string::npos) << one;
  EXPECT_NE(one.find(",no_touchdown,"), std::string::npos) << one;
  EXPECT_NE(one.find(",ok,15,"), std::string::npos) << one;
}
}  // namespace
