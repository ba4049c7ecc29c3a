// The command line as a user meets it: exit statuses, bad input rejected
// with file:line and nothing written, results written for a good run.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

TEST(Cli, BadScenarioExitsTwoWithLineAndWritesNothing) {
  const fs::path dir = scratchDir("cli-bad");
  const fs::path file = dir / "bad.xml";
  std::ofstream(file) << "<scenario name=\"bad\">\n"
                         "  <control>\n"
                         "    <leg_placement><vbla mu=\"1.7\"/></leg_placement>\n"
                         "  </control>\n"
                         "</scenario>\n";
  const fs::path out = dir / "out";
  const CommandResult r = runVppsim("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.xml:3: <vbla> mu: must be in [0, 1], got 1.7"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadOverrideExitsTwoNamingTheOverride) {
  const CommandResult r =
      runVppsim(std::string("validate ") + VPPSIM_SCENARIO_DIR +
                "/tslip-hop-in-place.xml --set control/height/rest_length_at_mlc@apex_height=-1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--set control/height/rest_length_at_mlc@apex_height=-1"), std::string::npos)
      << r.output;
}

TEST(Cli, RunWritesResultFilesWithDocumentedColumns) {
  const fs::path out = scratchDir("cli-run") / "out";
  const CommandResult r =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR + "/tslip-hop-in-place.xml --no-plots --out " +
                out.string() + " --set simulate@hops=3");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string apex = readFile(out / "apex.csv");
  EXPECT_EQ(apex.substr(0, apex.find('\n')), "hop,t,y,phi,vx,phidot,gamma,rest_length");
  // Header, the initial apex and three hops.
  EXPECT_EQ(std::count(apex.begin(), apex.end(), '\n'), 5);
  const std::string events = readFile(out / "events.csv");
  EXPECT_EQ(events.substr(0, events.find('\n')), "t,event,hop");
  const std::string traj = readFile(out / "trajectory.csv");
  EXPECT_EQ(traj.substr(0, traj.find('\n')),
            "t,phase,x,y,phi,vx,vy,phidot,leg_length,leg_angle,leg_force,hip_torque,grf_x,grf_y,"
            "foot_x,rest_length,vpp_angle,energy");
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().extension() == ".tmp", false) << entry.path();
}

TEST(Cli, SameScenarioGivesIdenticalFiles) {
  const fs::path base = scratchDir("cli-determinism");
  for (const char* name : {"a", "b"}) {
    const CommandResult r = runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR +
                                      "/tslip-fig6-vppc-fp.xml --no-plots --set simulate@max_time=5 --out " +
                                      (base / name).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  for (const char* file : {"apex.csv", "events.csv", "trajectory.csv"})
    EXPECT_EQ(readFile(base / "a" / file), readFile(base / "b" / file)) << file;
}

TEST(Cli, CheckFailsWithExpectedAndMeasured) {
  const CommandResult r = runVppsim(std::string("check ") + VPPSIM_SCENARIO_DIR +
                                    "/tslip-hop-in-place.xml --set simulate@hops=3");
  // The scenario expects 20 hops; three hops must fail and say both numbers.
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("hops = 3, expected 20"), std::string::npos) << r.output;
  // The failed line names the file and the line of its <expect>.
  EXPECT_NE(r.output.find("tslip-hop-in-place.xml:22: hops = 3, expected 20"), std::string::npos) << r.output;
}

TEST(Cli, ComparisonWritesOneTableAndEachVariantsFiles) {
  const fs::path out = scratchDir("cli-compare") / "out";
  const CommandResult r =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR + "/tslip-fig8-lqr-vs-hzd.xml --no-plots --out " +
                out.string() + " --set simulate@max_time=3");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table = readFile(out / "compare.csv");
  EXPECT_EQ(table.substr(0, table.find(',', table.find(',') + 1)), "variant,outcome");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
  EXPECT_NE(table.find("\"VPPC-LQR\",time_limit,"), std::string::npos) << table;
  EXPECT_NE(table.find("\"HZD\",time_limit,"), std::string::npos) << table;
  for (const char* folder : {"variants/1-vppc-lqr", "variants/2-hzd"})
    for (const char* file : {"apex.csv", "events.csv", "trajectory.csv"})
      EXPECT_TRUE(fs::exists(out / folder / file)) << folder << "/" << file;
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"variants\""), std::string::npos);
  EXPECT_NE(summary.find("\"closed_loop_eigenvalues\""), std::string::npos);
  EXPECT_NE(summary.find("\"lambda_max\""), std::string::npos);
}

// A small map: the same sweep.csv bytes on one and on two threads.
TEST(Cli, SweepGivesIdenticalFilesOnOneAndTwoThreads) {
  const fs::path base = scratchDir("cli-sweep");
  const std::string map = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-fig4-fp-map.xml";
  for (const char* threads : {"1", "2"}) {
    const CommandResult r =
        runVppsim("sweep " + map + " --threads " + threads + " --out " + (base / threads).string() +
                  " --quiet --no-plots --set sweep/parameter@steps=4");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::string one = readFile(base / "1" / "sweep.csv");
  EXPECT_EQ(one, readFile(base / "2" / "sweep.csv"));
  EXPECT_EQ(one.substr(0, one.find('\n')),
            "control/leg_placement/vbla@mu,control/hip_torque/vppc@r_vpp,outcome,lambda_max,reason");
  // 4 values of mu times 5 of r_VPP, and the header.
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 21);
  EXPECT_TRUE(fs::exists(base / "2" / "summary.json"));
}

TEST(Cli, SweepOfAScenarioWithoutSweepIsBadInput) {
  const CommandResult r =
      runVppsim(std::string("sweep ") + VPPSIM_SCENARIO_DIR + "/tslip-hop-in-place.xml --out " +
                (scratchDir("cli-nosweep") / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("has no <sweep>"), std::string::npos) << r.output;
}

TEST(Cli, BadGridValueExitsTwoBeforeAnythingRuns) {
  const fs::path dir = scratchDir("cli-badgrid");
  const fs::path out = dir / "out";
  const CommandResult r =
      runVppsim(std::string("sweep ") + VPPSIM_SCENARIO_DIR + "/tslip-fig4-fp-map.xml --out " + out.string() +
                " --set sweep/parameter@to=1.5");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("<parameter path=\"control/leg_placement/vbla@mu\"> value"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}
}  // namespace

TEST(Cli, ExistingResultsAreNotOverwrittenWithoutForce) {
  // A second run into a folder that holds results is bad input (exit 2, the
  // folder named, nothing changed); --force replaces the results and removes
  // the files an earlier, different run left (here a comparison's variants/).
  const fs::path dir = scratchDir("cli-force");
  const fs::path out = dir / "out";
  const std::string hop = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-hop-in-place.xml";
  const std::string compare = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-fig6-compare.xml";
  const std::string quick = " --no-plots --quiet --set simulate@hops=2";
  ASSERT_EQ(runVppsim("run " + compare + " --out " + out.string() + quick).status, 0);
  ASSERT_TRUE(fs::exists(out / "variants"));
  const std::string summary = readFile(out / "summary.json");

  const CommandResult refused = runVppsim("run " + hop + " --out " + out.string() + quick);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find(out.string() + ": the output folder already holds files; pass --force"),
            std::string::npos)
      << refused.output;
  EXPECT_EQ(readFile(out / "summary.json"), summary);

  const CommandResult forced = runVppsim("run " + hop + " --out " + out.string() + quick + " --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_FALSE(fs::exists(out / "variants"));
  EXPECT_TRUE(fs::exists(out / "apex.csv"));
  EXPECT_NE(readFile(out / "summary.json"), summary);

  // A folder with other files is not a results folder to replace either:
  // --force keeps files vppsim does not write.
  std::ofstream(out / "notes.txt") << "mine\n";
  ASSERT_EQ(runVppsim("run " + hop + " --out " + out.string() + quick + " --force").status, 0);
  EXPECT_EQ(readFile(out / "notes.txt"), "mine\n");
}
