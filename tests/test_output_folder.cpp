// Hostile results folders (issue 14): text from a file never runs a gnuplot
// command, no write leaves the output folder or follows a planted symlink,
// --force removes only what vppsim wrote, and a killed, interrupted or
// disk-full run leaves the old results as they were and no temporaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <vector>

#include "cli_support.h"
#include "output/output_folder.h"
#include "output/results.h"
#include "scenario/scenario.h"

extern char** environ;

namespace vppsim {
namespace {
namespace fs = std::filesystem;
using test_support::readFile;
using test_support::runVppsim;
using test_support::scratchDir;

const std::string kHop = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-hop-in-place.xml";

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Names in dir that start with .vppsim-staging- (what a run leaves when killed).
std::vector<std::string> stagingLeft(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(".vppsim-staging-", 0) == 0) found.push_back(e.path().string());
  return found;
}

// Every regular file below dir with its bytes, for "left exactly as it was".
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return files;
}

// vppsim started without waiting, its output discarded.
pid_t spawnVppsim(const std::vector<std::string>& args) {
  std::vector<std::string> words{VPPSIM_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, VPPSIM_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Polls until dir holds a staging folder (the run has claimed it and is
// computing); false after 20 s.
bool waitForStaging(const fs::path& dir) {
  for (int i = 0; i < 4000; ++i) {
    if (fs::exists(dir) && !stagingLeft(dir).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// A scenario that runs for many seconds (a million hops), for kill tests.
const std::vector<std::string> kLongRun = {
    "run",     kHop,        "--set", "simulate@hops=1000000", "--set", "simulate@max_time=100000",
    "--quiet", "--no-plots"};

// `vppsim run` of the in-place hopping scenario for a few hops into out, without plots.
test_support::CommandResult shortRun(const fs::path& out, int hops, const std::string& more = "") {
  return runVppsim("run " + kHop + " --set simulate@hops=" + std::to_string(hops) + " --no-plots --quiet " +
                   more + " --out " + quoted(out));
}

// ---- finding 1: gnuplot runs no text of a file ----------------------------

TEST(GnuplotString, ControlCharactersCannotEndTheString) {
  EXPECT_EQ(gpString("it's"), "'it''s'");
  EXPECT_EQ(gpString("a\nsystem(\"touch x\")\rb"), "'a?system(\"touch x\")?b'");
  EXPECT_EQ(gpString(std::string("tab\there\x7f")), "'tab?here?'");
  EXPECT_EQ(gpString("C1 \xC2\x85 end"), "'C1 ? end'");  // U+0085, NEXT LINE
  EXPECT_EQ(gpString("\xff\xfe bad"), "'?? bad'");       // not UTF-8
  EXPECT_EQ(gpString("φ — ok"), "'φ — ok'");
}

// The injected name of the issue: a line break ends the quoted title and
// system() runs when gnuplot reads the script.
std::string injection(const fs::path& marker) {
  return "x\nsystem(\"touch " + marker.string() + "\")\nprint 1\n";
}

TEST(GnuplotString, NamesInPlotScriptsRunNothing) {
  // The writers are safe on their own: the names are set after reading, as
  // a results folder read back never passed the reader.
  const fs::path dir = scratchDir("gp-inject-plots");
  const fs::path marker = dir / "owned";
  Scenario sc = readScenarioFile(kHop, {parseOverride("simulate@hops=2")});
  std::vector<StudyRun> runs = runScenario(sc, studyOptionsOf(sc, Progress::Mode::Quiet));
  sc.name = injection(marker);
  runs.front().name = injection(marker);
  writeStudyOutputs(dir.string(), sc, runs, {});
  writePlots(dir.string(), sc, runs);
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_EQ(readFile(dir / "plots.gp").find("\nsystem("), std::string::npos);
}

TEST(GnuplotString, ScenarioAndVariantNamesRunNothing) {
  const fs::path dir = scratchDir("gp-inject-cli");
  const fs::path marker = dir / "owned";
  const std::string name = "x&#10;system(&quot;touch " + marker.string() + "&quot;)&#10;print 1&#10;";
  std::string xml = readFile(kHop);
  xml.replace(xml.find("tslip-hop-in-place"), 18, name);
  xml.replace(xml.find("<simulate hops=\"20\""), 19, "<simulate hops=\"2\"");
  xml.replace(xml.find("<expect"), xml.find("</expect>") + 9 - xml.find("<expect"),
              "<compare><variant name=\"" + name + "\"/></compare>");
  writeText(dir / "s.xml", xml);
  runVppsim("run " + quoted(dir / "s.xml") + " --out " + quoted(dir / "out") + " --quiet --animate");
  EXPECT_FALSE(fs::exists(marker));
}

TEST(GnuplotString, AnimateRejectsAnEditedSummary) {
  const fs::path dir = scratchDir("gp-inject-animate");
  const fs::path marker = dir / "owned";
  const fs::path out = dir / "out";
  ASSERT_EQ(shortRun(out, 2).status, 0);
  const std::string pristine = readFile(out / "summary.json");
  std::string summary = pristine;
  const std::string was = "\"name\": \"tslip-hop-in-place\"";
  ASSERT_NE(summary.find(was), std::string::npos);
  summary.replace(summary.find(was), was.size(),
                  "\"name\": \"x\\nsystem(\\\"touch " + marker.string() + "\\\")\\nprint 1\\n\"");
  writeText(out / "summary.json", summary);
  const auto r = runVppsim("animate " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((out / "summary.json").string() + ": scenario/name"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_FALSE(fs::exists(out / "animation.gif"));

  // The summary as vppsim wrote it animates, and the GIF joins the manifest.
  writeText(out / "summary.json", pristine);
  const auto ok = runVppsim("animate " + quoted(out) + " --to 0.1");
  ASSERT_EQ(ok.status, 0) << ok.output;
  EXPECT_TRUE(fs::exists(out / "animation.gif"));
  EXPECT_NE(readFile(out / ".vppsim-manifest").find("animation.gif\n"), std::string::npos);
  EXPECT_TRUE(stagingLeft(out).empty());
}

TEST(GnuplotString, AnimateRefusesAVariantFolderOutsideTheResults) {
  const fs::path dir = scratchDir("animate-escape");
  const fs::path victim = scratchDir("animate-escape-victim");
  writeText(dir / "summary.json",
            R"({"scenario": {"name": "s"}, "variants": [{"name": "v", "folder": "../../)" +
                victim.filename().string() + R"("}]})");
  const auto r = runVppsim("animate " + quoted(dir));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("is not variants/<k>-<name>"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(victim));
}

// ---- finding 2: no symlink is followed out of the folder ------------------

TEST(OutputFolderSymlinks, PlantedSymlinksAreNeverFollowed) {
  const fs::path dir = scratchDir("symlink-run");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  writeText(dir / "victim", "victim\n");
  const char* const planted[] = {"apex.csv.tmp",          "summary.json.tmp",
                                 "trajectory.csv.tmp",    "events.csv.tmp",
                                 "plots.gp.tmp",          "time_response.png.tmp",
                                 "apex_sequence.png.tmp", "gnuplot.log",
                                 "summary.json",          "apex.csv",
                                 ".vppsim-manifest.tmp"};
  for (const char* name : planted) fs::create_symlink(dir / "victim", out / name);
  fs::create_symlink(dir / "dangling", out / "events.csv");  // a symlink to where nothing is yet
  const auto r = runVppsim("run " + kHop + " --set simulate@hops=3 --quiet --force --out " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readFile(dir / "victim"), "victim\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "dangling")));
  EXPECT_FALSE(fs::is_symlink(out / "summary.json"));
  EXPECT_FALSE(fs::is_symlink(out / "events.csv"));
  EXPECT_NE(readFile(out / "summary.json").find("tslip-hop-in-place"), std::string::npos);
  EXPECT_TRUE(stagingLeft(out).empty());
}

TEST(OutputFolderSymlinks, ASweepFolderWithAJournalFollowsNoSymlink) {
  const fs::path dir = scratchDir("symlink-sweep");
  const fs::path out = dir / "out";
  writeText(dir / "victim", "victim\n");
  std::string xml = readFile(kHop);
  xml.replace(xml.find("<simulate hops=\"20\""), 19, "<simulate hops=\"2\"");
  xml.replace(xml.find("<expect"), xml.find("</expect>") + 9 - xml.find("<expect"),
              "<sweep metrics=\"hops final_apex.y\"><parameter path=\"control/leg_placement/vbla@mu\" "
              "values=\"0.3 0.36\"/><parameter path=\"control/hip_torque/vppc@r_vpp\" values=\"0.05 0.08\"/>"
              "</sweep>");
  writeText(dir / "map.xml", xml);
  const std::string cmd = "sweep " + quoted(dir / "map.xml") + " --quiet --threads 1 --out " + quoted(out);
  ASSERT_EQ(runVppsim(cmd).status, 0);
  for (const char* name : {"sweep.csv.tmp", "summary.json.tmp", "sweep_plots.gp.tmp", "sweep_hops.png.tmp",
                           "sweep_grid_hops.dat.tmp", "gnuplot.log"})
    fs::create_symlink(dir / "victim", out / name);
  const auto r = runVppsim(cmd);  // no --force: the journal's folder
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readFile(dir / "victim"), "victim\n");
  EXPECT_TRUE(fs::exists(out / "sweep_hops.png"));
}

// ---- finding 3: --force removes only what vppsim wrote --------------------

TEST(OutputFolderForce, KeepsWhatVppsimDidNotWrite) {
  const fs::path dir = scratchDir("force-keeps");
  const fs::path out = dir / "out";
  ASSERT_EQ(shortRun(out, 2, "--force").status, 0);
  fs::create_directories(out / "sweep_results_2023");
  writeText(out / "sweep_results_2023" / "mine.csv", "mine\n");
  fs::create_directories(out / "variants");
  writeText(out / "variants" / "notes.txt", "mine\n");
  writeText(out / "gnuplot.log", "mine\n");
  writeText(out / "sweep_lambda_max.png", "mine\n");
  ASSERT_EQ(shortRun(out, 2, "--force").status, 0);
  EXPECT_EQ(readFile(out / "sweep_results_2023" / "mine.csv"), "mine\n");
  EXPECT_EQ(readFile(out / "variants" / "notes.txt"), "mine\n");
  EXPECT_EQ(readFile(out / "gnuplot.log"), "mine\n");
  EXPECT_EQ(readFile(out / "sweep_lambda_max.png"), "mine\n");

  // A comparison would replace variants/, which is not in the manifest: refused before it runs,
  // nothing changed.
  std::string xml = readFile(kHop);
  xml.replace(xml.find("<expect"), xml.find("</expect>") + 9 - xml.find("<expect"),
              "<compare><variant name=\"a\"/></compare>");
  writeText(dir / "compare.xml", xml);
  const auto before = snapshot(out);
  const auto r =
      runVppsim("run " + quoted(dir / "compare.xml") + " --no-plots --quiet --force --out " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("a folder vppsim did not write"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("outcome"), std::string::npos) << "ran before refusing:\n" << r.output;
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputFolderForce, AManifestThatIsNotAFileListsNothingAndNeverBlocks) {
  const fs::path out = scratchDir("force-fifo-manifest") / "out";
  ASSERT_EQ(shortRun(out, 2).status, 0);
  fs::remove(out / ".vppsim-manifest");
  // A FIFO without a writer blocked the reader of the manifest forever.
  ASSERT_EQ(mkfifo((out / ".vppsim-manifest").c_str(), 0600), 0);
  const auto r = runVppsim(
      "run " + kHop + " --set simulate@hops=2 --no-plots --quiet --force --out " + quoted(out), "timeout 30");
  EXPECT_EQ(r.status, 0) << r.output;  // 124: timed out
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / ".vppsim-manifest")));
}

TEST(OutputFolderForce, RemovesTheOldResultsItListsAndNothingElse) {
  const fs::path dir = scratchDir("force-manifest");
  const fs::path out = dir / "out";
  writeText(dir / "victim", "victim\n");
  ASSERT_EQ(shortRun(out, 2).status, 0);
  // An edited manifest: paths out of the folder and names vppsim never writes.
  std::ofstream(out / ".vppsim-manifest", std::ios::app) << "../victim\n/etc/passwd\n.\n..\nnotes.txt\n"
                                                         << (dir / "victim").string() << "\n";
  writeText(out / "notes.txt", "mine\n");
  fs::create_symlink(dir / "victim", out / "compare.csv");
  std::ofstream(out / ".vppsim-manifest", std::ios::app) << "compare.csv\n";
  // A sweep over the same folder: the run's apex.csv, events.csv and trajectory.csv go.
  std::string xml = readFile(kHop);
  xml.replace(xml.find("<simulate hops=\"20\""), 19, "<simulate hops=\"2\"");
  xml.replace(xml.find("<expect"), xml.find("</expect>") + 9 - xml.find("<expect"),
              "<sweep metrics=\"hops\">"
              "<parameter path=\"control/leg_placement/vbla@mu\" values=\"0.3 0.36\"/></sweep>");
  writeText(dir / "map.xml", xml);
  const auto r =
      runVppsim("sweep " + quoted(dir / "map.xml") + " --no-plots --quiet --force --out " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "apex.csv"));
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(out / "sweep.csv"));
  EXPECT_EQ(readFile(out / "notes.txt"), "mine\n");
  EXPECT_EQ(readFile(dir / "victim"), "victim\n");
  EXPECT_TRUE(fs::exists("/etc/passwd"));
  EXPECT_EQ(readFile(out / ".vppsim-manifest"), "summary.json\nsweep.csv\n");
}

// ---- findings 4, 5: a killed, interrupted or full-disk run ----------------

class OldResults : public ::testing::Test {
 protected:
  void writeOld(const std::string& name) {
    out_ = scratchDir(name);
    ASSERT_EQ(shortRun(out_, 3, "--force").status, 0);
    old_ = snapshot(out_);
  }
  std::vector<std::string> args() const {
    std::vector<std::string> a = kLongRun;
    a.insert(a.end(), {"--force", "--out", out_.string()});
    return a;
  }
  fs::path out_;
  std::map<std::string, std::string> old_;
};

TEST_F(OldResults, SurviveASigkillDuringAForceRun) {
  writeOld("killed");
  const pid_t pid = spawnVppsim(args());
  ASSERT_TRUE(waitForStaging(out_));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  for (const auto& e : fs::directory_iterator(out_))  // nothing new but the staging folder
    EXPECT_TRUE(old_.count(e.path().filename().string()) || !stagingLeft(out_).empty()) << e.path();
  for (const auto& [file, bytes] : old_) EXPECT_EQ(readFile(out_ / file), bytes) << file;
  // The next run removes what the killed one left.
  ASSERT_EQ(shortRun(out_, 2, "--force").status, 0);
  EXPECT_TRUE(stagingLeft(out_).empty());
}

TEST_F(OldResults, SurviveASigtermAndNoStagingIsLeft) {
  writeOld("terminated");
  for (int sig : {SIGTERM, SIGINT}) {
    const pid_t pid = spawnVppsim(args());
    ASSERT_TRUE(waitForStaging(out_));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    EXPECT_TRUE(stagingLeft(out_).empty());
    EXPECT_EQ(snapshot(out_), old_);
  }
}

TEST_F(OldResults, SurviveAFullDisk) {
  writeOld("full-disk");
  // A 200-block (100 kB) file size limit: trajectory.csv (580 kB) fails with EFBIG.
  const auto r = runVppsim("run " + kHop + " --no-plots --quiet --force --out " + quoted(out_),
                           "trap '' XFSZ; ulimit -f 200;");
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_TRUE(stagingLeft(out_).empty());
  EXPECT_EQ(snapshot(out_), old_);
}

// ---- finding 6: one folder, one run at a time -----------------------------

TEST(OutputFolderLock, ASecondClaimIsRefused) {
  const fs::path dir = scratchDir("lock-claim");
  OutputFolder first = OutputFolder::claim((dir / "out").string(), false, OutputFolder::Kind::Run);
  try {
    OutputFolder::claim((dir / "out").string(), true, OutputFolder::Kind::Run);
    FAIL() << "claimed twice";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another vppsim"), std::string::npos) << e.what();
  }
}

TEST(OutputFolderLock, TwoRunsIntoOneNewFolderNeverMix) {
  const fs::path dir = scratchDir("lock-two-runs");
  const fs::path out = dir / "out";
  const std::vector<std::string> base = {"run", kHop, "--no-plots", "--quiet", "--out", out.string()};
  std::vector<std::string> a = base, b = base;
  a.insert(a.end(), {"--set", "simulate@hops=7"});
  b.insert(b.end(), {"--set", "simulate@hops=4"});
  const pid_t pa = spawnVppsim(a), pb = spawnVppsim(b);
  int sa = 0, sb = 0;
  waitpid(pa, &sa, 0);
  waitpid(pb, &sb, 0);
  ASSERT_TRUE(WIFEXITED(sa) && WIFEXITED(sb));
  const std::vector<int> statuses{WEXITSTATUS(sa), WEXITSTATUS(sb)};
  EXPECT_TRUE((statuses == std::vector<int>{0, 2}) || (statuses == std::vector<int>{2, 0}));
  const int hops = WEXITSTATUS(sa) == 0 ? 7 : 4;
  const std::string apex = readFile(out / "apex.csv");
  EXPECT_EQ(std::count(apex.begin(), apex.end(), '\n'), hops + 2);  // header, hop 0 .. hops
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"hops\": " + std::to_string(hops) + ","), std::string::npos);
}

// ---- finding 9: the trajectory is streamed, not held -----------------------

// AddressSanitizer keeps freed memory in a quarantine (256 MB) and adds
// shadow memory: a peak-memory bound says nothing about the program there.
#if defined(__SANITIZE_ADDRESS__)
#define VPPSIM_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VPPSIM_UNDER_ASAN 1
#endif
#endif

TEST(TrajectoryStreaming, PeakMemoryDoesNotGrowWithTheTrajectory) {
#ifdef VPPSIM_UNDER_ASAN
  GTEST_SKIP() << "under AddressSanitizer; the bound is checked by the normal build's suite";
#endif
  // 100 000 rows (24 MB of CSV): vppsim 0.x held them as samples and as one
  // string, about 90 MB; streamed, the run stays near its base size (18 MB).
  const fs::path out = scratchDir("trajectory-memory") / "out";
  const pid_t pid =
      spawnVppsim({"run", kHop, "--set", "simulate@hops=2", "--set", "output@trajectory_interval=1e-5",
                   "--no-plots", "--quiet", "--out", out.string()});
  int status = 0;
  struct rusage usage {};
  ASSERT_EQ(wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_GT(fs::file_size(out / "trajectory.csv"), 20u << 20);
  EXPECT_LT(usage.ru_maxrss, 50 * 1024) << "peak RSS kB";  // ru_maxrss is in kB
  const std::string csv = readFile(out / "trajectory.csv");
  EXPECT_EQ(csv.rfind("t,phase,x,y,", 0), 0u);
  EXPECT_EQ(csv.back(), '\n');
}

}  // namespace
}  // namespace vppsim
