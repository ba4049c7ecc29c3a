// Checkpoint and resume of sweeps (study/sweep_journal.h, study/sweep_run.h,
// docs/distributed-sweeps.md): the real vppsim binary is killed with
// SIGKILL in the middle of a map and started again with the same command;
// the final sweep.csv must be byte-identical to an uninterrupted run, and
// the journal must hold every grid index exactly once. Also: a torn last
// line is dropped and its point recomputed, a journal of another sweep is
// refused with exit status 2, the journal line format round-trips exactly,
// and the distributed protocol (runDistributedSweep) gives the same map
// over an in-process transport as runSweep does on threads.
//
// The map is tslip-fig4-fp-map.xml cut to 4 x 5 points (about 80 ms each).
#include <gtest/gtest.h>

#include "cli_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "scenario/scenario.h"
#include "study/sweep_journal.h"
#include "output/sweep_output.h"
#include "study/sweep_run.h"

namespace vppsim {
namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

const std::string kMap = std::string(VPPSIM_SCENARIO_DIR) + "/tslip-fig4-fp-map.xml";
const std::string kCut = "sweep/parameter@steps=4";
// The Simbody engine: the kills must land in the middle of the sweep, and
// on the map's native engine its 20 points take a few milliseconds.
const std::string kSlowEngine = "simulate@engine=simbody";
constexpr std::size_t kPoints = 20;

// A fresh folder per test and process (other build trees may run the same
// tests at the same time), removed when the test ends.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("vppsim-resume-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Starts `vppsim sweep <map> --out out ...` with its output in out.log.
pid_t startSweep(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {VPPSIM_BINARY, "sweep", kMap,         "--set",      kCut,     "--set",
                                   kSlowEngine,   "--out", out.string(), "--no-plots", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = out.string() + ".log";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int runSweepToEnd(const fs::path& out, const std::vector<std::string>& extra = {}) {
  return finish(startSweep(out, extra));
}

// Complete lines after the header: the records fsync'ed so far.
std::size_t recordsIn(const fs::path& journal) {
  const std::string text = readFile(journal);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// Lets the sweep run until its journal holds at least `records` points,
// then kills it with SIGKILL. Returns the number of records at the kill.
std::size_t killAfter(const fs::path& out, std::size_t records, const std::vector<std::string>& extra) {
  const pid_t pid = startSweep(out, extra);
  const fs::path journal = out / SweepJournal::kFileName;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (recordsIn(journal) < records && std::chrono::steady_clock::now() < deadline) {
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "the sweep ended before it could be killed: " << readFile(out.string() + ".log");
      return recordsIn(journal);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid), 128 + SIGKILL);
  return recordsIn(journal);
}

// Every grid index exactly once, every line well-formed.
void expectEachIndexOnce(const fs::path& journal) {
  std::ifstream in(journal);
  std::string line;
  std::getline(in, line);  // header
  std::vector<int> seen(kPoints, 0);
  while (std::getline(in, line)) {
    JournalRecord r;
    ASSERT_TRUE(parseJournalLine(line, r)) << line;
    ASSERT_LT(r.index, kPoints);
    ++seen[r.index];
  }
  for (std::size_t i = 0; i < kPoints; ++i) EXPECT_EQ(seen[i], 1) << "grid index " << i;
}

// summary.json without its wall time, the one line that differs between
// any two runs.
std::string summaryWithoutSeconds(const fs::path& file) {
  std::istringstream in(readFile(file));
  std::string kept, line;
  while (std::getline(in, line))
    if (line.find("\"seconds\"") == std::string::npos) kept += line + "\n";
  return kept;
}

TEST(SweepResume, KilledTwiceWithSigkillGivesTheUninterruptedFiles) {
  const ScratchDir scratch("kill");
  const fs::path& dir = scratch.path();
  ASSERT_EQ(runSweepToEnd(dir / "reference", {"--threads", "2"}), 0);
  const std::string reference = readFile(dir / "reference" / "sweep.csv");
  ASSERT_EQ(std::count(reference.begin(), reference.end(), '\n'), static_cast<long>(kPoints + 1));

  const fs::path out = dir / "killed";
  const std::size_t first = killAfter(out, 1, {"--threads", "2"});
  EXPECT_GE(first, 1u);
  EXPECT_LT(first, kPoints);
  const std::size_t second = killAfter(out, first + 3, {"--threads", "2"});
  EXPECT_GE(second, first + 3);
  EXPECT_LT(second, kPoints);
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  ASSERT_EQ(runSweepToEnd(out, {"--threads", "2"}), 0) << readFile(out.string() + ".log");

  EXPECT_EQ(readFile(out / "sweep.csv"), reference);
  EXPECT_EQ(summaryWithoutSeconds(out / "summary.json"),
            summaryWithoutSeconds(dir / "reference" / "summary.json"));
  expectEachIndexOnce(out / SweepJournal::kFileName);
  EXPECT_NE(readFile(out.string() + ".log").find("sweep: resuming from"), std::string::npos);

  // A finished sweep started again computes nothing and rewrites the same files.
  ASSERT_EQ(runSweepToEnd(out, {"--threads", "2"}), 0);
  EXPECT_EQ(readFile(out / "sweep.csv"), reference);
  expectEachIndexOnce(out / SweepJournal::kFileName);
}

TEST(SweepResume, TornLastLineIsDroppedAndItsPointRecomputed) {
  const ScratchDir scratch("torn");
  const fs::path out = scratch.path() / "out";
  ASSERT_EQ(runSweepToEnd(out, {"--threads", "2"}), 0);
  const std::string reference = readFile(out / "sweep.csv");
  // Keep the header and 7 records, and half of the 8th: a kill in the
  // middle of a write.
  const fs::path journal = out / SweepJournal::kFileName;
  const std::string text = readFile(journal);
  std::size_t cut = 0;
  for (int line = 0; line < 8; ++line) cut = text.find('\n', cut) + 1;
  cut += (text.find('\n', cut) - cut) / 2;
  fs::resize_file(journal, cut);
  fs::remove(out / "sweep.csv");

  ASSERT_EQ(runSweepToEnd(out, {"--threads", "2"}), 0) << readFile(out.string() + ".log");
  EXPECT_EQ(readFile(out / "sweep.csv"), reference);
  expectEachIndexOnce(journal);
  EXPECT_NE(readFile(out.string() + ".log").find("7 of 20 points done, a torn last line dropped"),
            std::string::npos)
      << readFile(out.string() + ".log");
}

TEST(SweepResume, JournalOfAnotherSweepIsRefusedWithExitTwo) {
  const ScratchDir scratch("other");
  const fs::path out = scratch.path() / "out";
  { SweepJournal other(out.string(), "0123456789abcdef", "another-map", kPoints); }
  const std::string before = readFile(out / SweepJournal::kFileName);
  EXPECT_EQ(runSweepToEnd(out), 2);
  const std::string log = readFile(out.string() + ".log");
  EXPECT_NE(log.find("sweep.journal: belongs to another sweep (fingerprint 0123456789abcdef"),
            std::string::npos)
      << log;
  EXPECT_EQ(readFile(out / SweepJournal::kFileName), before);
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
}

TEST(SweepJournalFormat, LinesRoundTripExactly) {
  JournalRecord r;
  r.index = 12345;
  r.point.values = {0.1, -0.0, 1e-300, 5e-324, 0.36};
  r.point.outcome = "ok";
  r.point.metrics = {{"lambda_max", 0.98309123456789012},
                     {"settling_time.vx", std::numeric_limits<double>::quiet_NaN()},
                     {"dvx_max", std::numeric_limits<double>::infinity()},
                     {"final_apex.phi", -1.0 / 3.0}};
  r.point.reason = "tab\there, newline\nthere, back\\slash, cr\r";
  const std::string line = journalLine(r);
  ASSERT_EQ(line.back(), '\n');
  ASSERT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  JournalRecord back;
  ASSERT_TRUE(parseJournalLine(line, back));
  EXPECT_EQ(back.index, r.index);
  ASSERT_EQ(back.point.values.size(), r.point.values.size());
  for (std::size_t i = 0; i < r.point.values.size(); ++i) {
    EXPECT_EQ(back.point.values[i], r.point.values[i]);
    EXPECT_EQ(std::signbit(back.point.values[i]), std::signbit(r.point.values[i]));
  }
  EXPECT_EQ(back.point.outcome, "ok");
  EXPECT_EQ(back.point.reason, r.point.reason);
  ASSERT_EQ(back.point.metrics.size(), 4u);
  EXPECT_EQ(back.point.metrics["lambda_max"], 0.98309123456789012);
  EXPECT_EQ(back.point.metrics["final_apex.phi"], -1.0 / 3.0);
  EXPECT_TRUE(std::isnan(back.point.metrics["settling_time.vx"]));
  EXPECT_EQ(back.point.metrics["dvx_max"], std::numeric_limits<double>::infinity());
  EXPECT_EQ(journalLine(back), line);

  // Any changed byte, or a cut, fails the checksum or the format.
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    std::string bad = line;
    bad[i] = bad[i] == '7' ? '8' : '7';
    EXPECT_FALSE(parseJournalLine(bad, back)) << "byte " << i;
  }
  EXPECT_FALSE(parseJournalLine(line.substr(0, line.size() / 2), back));
}

TEST(SweepJournalFormat, DamagedLineBeforeValidOnesRepeatsAndLocksAreRefused) {
  const ScratchDir scratch("journal");
  const fs::path& dir = scratch.path();
  const std::string fp = "00000000000000aa";
  auto point = [](std::size_t i) {
    JournalRecord r;
    r.index = i;
    r.point.values = {static_cast<double>(i)};
    r.point.outcome = "fell";
    r.point.reason = "fell at hop 3";
    return r;
  };
  {
    SweepJournal j(dir.string(), fp, "map", 5);
    j.append(point(0));
    j.append(point(3));
    // A second vppsim on the same folder must not append at the same time.
    try {
      SweepJournal second(dir.string(), fp, "map", 5);
      ADD_FAILURE() << "a locked journal was opened twice";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another vppsim sweep"), std::string::npos) << e.what();
    }
  }
  {
    SweepJournal j(dir.string(), fp, "map", 5);
    ASSERT_EQ(j.records().size(), 2u);
    EXPECT_EQ(j.records()[1].index, 3u);
    EXPECT_EQ(j.records()[1].point.reason, "fell at hop 3");
    EXPECT_EQ(j.droppedBytes(), 0u);
  }
  const fs::path file = dir / SweepJournal::kFileName;
  const std::string good = readFile(file);

  // A damaged line followed by a valid one: not a torn tail.
  std::string damaged = good;
  damaged[damaged.find("\n0\t") + 1] = '4';
  std::ofstream(file, std::ios::binary | std::ios::trunc) << damaged;
  try {
    SweepJournal j(dir.string(), fp, "map", 5);
    ADD_FAILURE() << "a damaged middle line was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.journal:2: damaged, and valid records follow it"),
              std::string::npos)
        << e.what();
  }

  // The same point twice.
  std::ofstream(file, std::ios::binary | std::ios::trunc) << good << journalLine(point(0));
  try {
    SweepJournal j(dir.string(), fp, "map", 5);
    ADD_FAILURE() << "a repeated grid point was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.journal:4: repeats grid point 0 (first on line 2)"),
              std::string::npos)
        << e.what();
  }

  // Not a journal at all.
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "hop,t,y\n1,2,3\n";
  EXPECT_THROW(SweepJournal(dir.string(), fp, "map", 5), ScenarioError);
}

// A line written by hand with a recomputed checksum (finding 12 of issue
// 14) passes the torn-line check: it is refused for what it holds, naming
// its line, rather than mixed into sweep.csv or silently recomputed.
TEST(SweepJournalFormat, ForgedRecordsAreRefusedNotMixedIn) {
  const ScratchDir scratch("forged");
  const fs::path& dir = scratch.path();
  const fs::path file = dir / SweepJournal::kFileName;
  const std::string fp = "00000000000000bb";
  const auto ok = [](std::size_t i) {
    JournalRecord r;
    r.index = i;
    r.point.values = {0.3};
    r.point.outcome = "ok";
    r.point.metrics = {{"lambda_max", 0.9}, {"settling_time.vx", std::nan("")}};
    return r;
  };
  { SweepJournal j(dir.string(), fp, "map", 5); }
  const std::string header = readFile(file);
  const auto refused = [&](const JournalRecord& forged, const std::string& message) {
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        << header << journalLine(ok(0)) << journalLine(forged);
    try {
      SweepJournal j(dir.string(), fp, "map", 5);
      ADD_FAILURE() << "a forged record was accepted: " << message;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("sweep.journal:3: " + message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not a record vppsim writes"), std::string::npos) << e.what();
    }
  };
  JournalRecord forged = ok(1);
  forged.point.metrics["lambda_max"] = std::nan("");
  refused(forged, "metric lambda_max is not finite at an ok point");
  forged = ok(1);
  forged.point.outcome = "pwned";
  refused(forged, "unknown outcome \"pwned\"");
  forged = ok(1);
  forged.point.outcome = "fell";
  forged.point.reason = "fell\x1b]0;owned\x07";
  forged.point.metrics.clear();
  refused(forged, "reason: control character at byte 5");
  forged.point.reason = "fell at hop 2";
  forged.point.metrics = {{"hops", 2}};
  refused(forged, "metrics at a failed point (fell)");
  // What vppsim writes is accepted: an undefined settling time at an ok
  // point, and a failure with its reason.
  forged.point.metrics.clear();
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      << header << journalLine(ok(0)) << journalLine(forged);
  EXPECT_EQ(SweepJournal(dir.string(), fp, "map", 5).records().size(), 2u);
}

TEST(SweepResume, ForgedJournalLineIsRefusedWithExitTwo) {
  const ScratchDir scratch("forged-cli");
  const fs::path out = scratch.path() / "out";
  // The journal of the command startSweep runs: the same overrides.
  const Scenario sc = readScenarioFile(kMap, {parseOverride(kCut), parseOverride(kSlowEngine)});
  {
    SweepJournal j(out.string(), sweepFingerprint(sc, {kCut, kSlowEngine}), sc.name, kPoints);
    JournalRecord r;
    r.point.values = sc.sweep.points[0].values;
    r.point.outcome = "pwned";
    j.append(r);
  }
  EXPECT_EQ(runSweepToEnd(out), 2);
  const std::string log = readFile(out.string() + ".log");
  EXPECT_NE(log.find("sweep.journal:2: unknown outcome \"pwned\""), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
}

// A journal in a shared results folder may be a link to anywhere: it is
// never written through, nor created at a dangling link's target.
TEST(SweepJournalFormat, ASymbolicLinkIsNeverFollowed) {
  const ScratchDir scratch("symlink");
  const fs::path& dir = scratch.path();
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const fs::path target = dir / "elsewhere";
  std::ofstream(target).close();
  fs::create_symlink(target, out / SweepJournal::kFileName);
  const auto refused = [&] {
    try {
      SweepJournal j(out.string(), "00000000000000cc", "map", 5);
      ADD_FAILURE() << "a symbolic link was followed";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("sweep.journal: is a symbolic link"), std::string::npos)
          << e.what();
    }
  };
  refused();
  EXPECT_EQ(fs::file_size(target), 0u);
  fs::remove(target);
  refused();
  EXPECT_FALSE(fs::exists(target));
  // The command line refuses it with exit status 2 (today already because
  // the folder holds a file that is not a journal) and creates nothing.
  EXPECT_EQ(runSweepToEnd(out), 2);
  EXPECT_FALSE(fs::exists(target));
}

// The processes of a distributed sweep as threads of this test, talking
// through queues: the protocol of runDistributedSweep without MPI.
class Hub {
 public:
  explicit Hub(int size) : index_inbox_(size) {}
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<SweepTransport::Message> coordinator_inbox;
  std::vector<std::deque<long long>> index_inbox_;
};

class ThreadTransport : public SweepTransport {
 public:
  ThreadTransport(Hub& hub, int rank, int size) : hub_(hub), rank_(rank), size_(size) {}
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  Message receiveFromAnyWorker() override {
    std::unique_lock<std::mutex> lock(hub_.mutex);
    hub_.changed.wait(lock, [&] { return !hub_.coordinator_inbox.empty(); });
    Message m = hub_.coordinator_inbox.front();
    hub_.coordinator_inbox.pop_front();
    return m;
  }
  void sendIndex(int worker, long long index) override {
    std::lock_guard<std::mutex> lock(hub_.mutex);
    hub_.index_inbox_[worker].push_back(index);
    hub_.changed.notify_all();
  }
  void sendToCoordinator(const std::string& text) override {
    std::lock_guard<std::mutex> lock(hub_.mutex);
    hub_.coordinator_inbox.push_back({rank_, text});
    hub_.changed.notify_all();
  }
  long long receiveIndex() override {
    std::unique_lock<std::mutex> lock(hub_.mutex);
    hub_.changed.wait(lock, [&] { return !hub_.index_inbox_[rank_].empty(); });
    const long long i = hub_.index_inbox_[rank_].front();
    hub_.index_inbox_[rank_].pop_front();
    return i;
  }
  [[noreturn]] void abortAll(int status) override {
    ADD_FAILURE() << "rank " << rank_ << " aborted the run";
    std::abort();
  }

 private:
  Hub& hub_;
  int rank_, size_;
};

SweepRunOptions quietOptions(const fs::path& dir) {
  SweepRunOptions o;
  o.progress = Progress::Mode::Quiet;
  o.journal_dir = dir.string();
  o.overrides = {"sweep/parameter@steps=2"};
  return o;
}

// The sweep spread over three in-process ranks (one coordinator, two
// workers, as under mpirun -np 3); the coordinator's result.
std::optional<SweepResult> sweepOverThreeProcesses(const Scenario& sc, const SweepRunOptions& options) {
  const int size = 3;
  Hub hub(size);
  std::vector<std::thread> workers;
  for (int rank = 1; rank < size; ++rank)
    workers.emplace_back([&, rank] {
      ThreadTransport t(hub, rank, size);
      EXPECT_FALSE(runDistributedSweep(sc, options, t).has_value());
    });
  ThreadTransport coordinator(hub, 0, size);
  std::optional<SweepResult> result = runDistributedSweep(sc, options, coordinator);
  for (auto& w : workers) w.join();
  return result;
}

TEST(SweepDistributed, ThreeProcessesOverQueuesGiveTheThreadedMap) {
  const ScratchDir scratch("queues");
  const SweepRunOptions options = quietOptions(scratch.path());
  const Scenario sc = readScenarioFile(kMap, {parseOverride(options.overrides[0])});
  const std::optional<SweepResult> distributed = sweepOverThreeProcesses(sc, options);
  ASSERT_TRUE(distributed.has_value());
  EXPECT_EQ(distributed->threads, 3u);

  SweepRunOptions threaded = options;
  threaded.journal_dir.clear();
  threaded.threads = 2;
  EXPECT_EQ(sweepCsv(*distributed), sweepCsv(runSweep(sc, threaded)));
}

// A <compare> crossed with the grid ([16] 5): the (variant, point) jobs,
// handed out over three processes, give the threaded map.
TEST(SweepDistributed, VariantsOverThreeProcessesGiveTheThreadedMap) {
  const ScratchDir scratch("variants");
  const fs::path file = scratch.path() / "variants.xml";
  std::ofstream(file) << R"(<scenario name="variants">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0.2"/></initial>
  <simulate hops="4" max_time="5"/>
  <compare>
    <variant name="a"/>
    <variant name="b"><set path="control/hip_torque/vppc@r_vpp" value="0.1"/></variant>
  </compare>
  <sweep metrics="final_apex.vx">
    <parameter path="control/leg_placement/vbla@mu" values="0.3 0.36 0.4"/>
  </sweep>
</scenario>
)";
  SweepRunOptions options = quietOptions(scratch.path() / "out");
  options.overrides.clear();
  const Scenario sc = readScenarioFile(file.string());
  const std::optional<SweepResult> distributed = sweepOverThreeProcesses(sc, options);
  ASSERT_TRUE(distributed.has_value());
  ASSERT_EQ(distributed->points.size(), 6u);
  EXPECT_EQ(distributed->points[3].variant, "b");

  SweepRunOptions threaded = options;
  threaded.journal_dir.clear();
  threaded.threads = 2;
  const std::string csv = sweepCsv(*distributed);
  EXPECT_EQ(csv, sweepCsv(runSweep(sc, threaded)));
  EXPECT_EQ(csv.rfind("variant,control/leg_placement/vbla@mu,outcome,final_apex.vx,reason\na,0.3,", 0), 0u)
      << csv;
}

TEST(SweepDistributed, WorkerWithAnotherScenarioFailsTheRunWithoutHanging) {
  const ScratchDir scratch("mismatch");
  const SweepRunOptions options = quietOptions(scratch.path());
  const Scenario sc = readScenarioFile(kMap, {parseOverride(options.overrides[0])});
  Hub hub(2);
  std::thread worker([&] {
    SweepRunOptions theirs = options;
    theirs.overrides.push_back("control/leg_placement/vbla@mu=0.3");
    ThreadTransport t(hub, 1, 2);
    EXPECT_FALSE(runDistributedSweep(sc, theirs, t).has_value());
  });
  ThreadTransport coordinator(hub, 0, 2);
  try {
    runDistributedSweep(sc, options, coordinator);
    ADD_FAILURE() << "a worker with another fingerprint was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 read another scenario"), std::string::npos) << e.what();
  }
  worker.join();
}
}  // namespace
}  // namespace vppsim
