// Tests of the sweep machinery around the simulations: parallelFor
// (study/parallel.h: every index exactly once, results independent of the
// thread count, the lowest-index exception rule), Progress and
// formatDuration (study/progress.h: line format, throttling and ETA under an
// injected clock), and the sweep writers (output/sweep_output.h: exact sweep.csv
// text of a hand-made result, grid validation, gnuplot data and PNGs).
//
// Expectations are hand-computed (ETA = elapsed * (total - done) / done,
// the shortest text of decimal constants, CSV quoting) or closed forms evaluated
// independently of the code under test; no tolerance is needed except where
// stated, because every compared value is an exact string or integer.
#include <array>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "study/parallel.h"
#include "study/progress.h"
#include "output/results.h"
#include "output/sweep_output.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

namespace fs = std::filesystem;

// A deterministic function of the index with an index-dependent cost, so
// that dynamic scheduling interleaves differently for each thread count.
double work(std::size_t i) {
  double x = static_cast<double>(i);
  for (std::size_t k = 0; k < 200 + 50 * (i % 7); ++k) x = std::sin(x) + static_cast<double>(i);
  return x;
}

TEST(Parallel, SameStoredResultsAndEachIndexOnceForAnyThreadCount) {
  constexpr std::size_t n = 400;
  std::vector<double> expected(n);
  for (std::size_t i = 0; i < n; ++i) expected[i] = work(i);

  for (unsigned threads : {1u, 2u, 4u}) {
    std::vector<double> results(n, std::nan(""));
    std::vector<std::atomic<int>> visits(n);
    std::vector<std::atomic<int>> busy(threads);  // per-worker state: in use?
    std::atomic<int> shared_worker{0};
    std::atomic<int> bad_worker{0};
    std::vector<std::size_t> done_calls;
    parallelFor(
        n, threads,
        [&](std::size_t i, unsigned worker) {
          if (worker >= threads) {
            ++bad_worker;
            return;
          }
          // Two bodies never hold the same worker id at once, so per-worker
          // state needs no lock.
          if (busy[worker].exchange(1) != 0) ++shared_worker;
          ++visits[i];
          results[i] = work(i);
          busy[worker] = 0;
        },
        [&](std::size_t done) { done_calls.push_back(done); });

    EXPECT_EQ(bad_worker.load(), 0) << threads;
    EXPECT_EQ(shared_worker.load(), 0) << threads;
    std::size_t once = 0;
    for (std::size_t i = 0; i < n; ++i) once += visits[i].load() == 1;
    EXPECT_EQ(once, n) << threads << " threads";
    // Bitwise equal to the serial evaluation: results are stored by index.
    std::size_t equal = 0;
    for (std::size_t i = 0; i < n; ++i) equal += results[i] == expected[i];
    EXPECT_EQ(equal, n) << threads << " threads";
    // on_done runs under a mutex: 1, 2, ..., n in order, each once.
    ASSERT_EQ(done_calls.size(), n) << threads;
    std::size_t in_order = 0;
    for (std::size_t k = 0; k < n; ++k) in_order += done_calls[k] == k + 1;
    EXPECT_EQ(in_order, n) << threads << " threads";
  }
}

TEST(Parallel, RethrowsLowestThrowingIndexAndStopsTakingNewOnes) {
  // Index 5 throws late (after 30 ms) and index 37 at once, so with several
  // threads 37 throws first in time; the rule still picks index 5. Every
  // other body takes 1 ms, so the 1000 indices would need >= 250 ms on 4
  // threads: stopping after the first throw visits far fewer.
  constexpr std::size_t n = 1000;
  for (unsigned threads : {1u, 2u, 4u}) {
    std::vector<std::atomic<int>> visits(n);
    std::string message;
    try {
      parallelFor(n, threads, [&](std::size_t i, unsigned) {
        ++visits[i];
        if (i == 5) {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          throw std::runtime_error("index 5");
        }
        if (i == 37) throw std::runtime_error("index 37");
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      });
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    EXPECT_EQ(message, "index 5") << threads << " threads";
    std::size_t visited = 0;
    for (std::size_t i = 0; i < n; ++i) visited += visits[i].load();
    std::size_t below_five = 0;
    for (std::size_t i = 0; i <= 5; ++i) below_five += visits[i].load() == 1;
    EXPECT_EQ(below_five, 6u) << threads;  // every index up to the thrower ran once
    if (threads == 1)
      EXPECT_EQ(visited, 6u);  // serial: nothing after index 5 is taken
    else
      EXPECT_LT(visited, n / 2) << threads << " threads";
    std::printf("[Parallel] %u threads: %zu of %zu indices visited before stopping\n", threads, visited, n);
  }
}

TEST(Parallel, OnDoneExceptionCountsForItsIndex) {
  std::size_t bodies = 0;
  EXPECT_THROW(parallelFor(
                   10, 1, [&](std::size_t, unsigned) { ++bodies; },
                   [](std::size_t done) {
                     if (done == 3) throw std::invalid_argument("stop");
                   }),
               std::invalid_argument);
  EXPECT_EQ(bodies, 3u);
}

TEST(Parallel, ThreadCountAndEdgeCases) {
  EXPECT_EQ(resolveThreadCount(3), 3u);
  const unsigned hw = std::thread::hardware_concurrency();
  EXPECT_EQ(resolveThreadCount(0), hw == 0 ? 1u : hw);
  bool called = false;
  parallelFor(0, 4, [&](std::size_t, unsigned) { called = true; });
  EXPECT_FALSE(called);
  EXPECT_THROW(parallelFor(3, 1, {}), std::invalid_argument);
  // More threads than indices: only min(threads, n) workers, ids 0 and 1.
  std::vector<std::atomic<int>> by_worker(8);
  parallelFor(2, 8, [&](std::size_t, unsigned w) { ++by_worker[w]; });
  int high = 0;
  for (unsigned w = 2; w < 8; ++w) high += by_worker[w].load();
  EXPECT_EQ(high, 0);
  EXPECT_EQ(by_worker[0].load() + by_worker[1].load(), 2);
}

// Everything written to a temporary FILE*.
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, got);
  return s;
}

TEST(Progress, FormatDuration) {
  EXPECT_EQ(formatDuration(0), "0s");
  EXPECT_EQ(formatDuration(44.6), "45s");
  EXPECT_EQ(formatDuration(59.4), "59s");
  EXPECT_EQ(formatDuration(59.6), "1m00s");  // rounds up into the next unit
  EXPECT_EQ(formatDuration(192), "3m12s");
  EXPECT_EQ(formatDuration(3599.4), "59m59s");
  EXPECT_EQ(formatDuration(3720), "1h02m");
  EXPECT_EQ(formatDuration(3629), "1h00m");  // 60.48 min
  EXPECT_EQ(formatDuration(3631), "1h01m");  // 60.52 min
  EXPECT_EQ(formatDuration(90000), "25h00m");
  EXPECT_THROW(formatDuration(-1), std::invalid_argument);
  EXPECT_THROW(formatDuration(std::nan("")), std::invalid_argument);
}

TEST(Progress, PlainLinesEveryTenSecondsWithEta) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 100;  // the clock's origin is arbitrary
  {
    Progress p("sweep", 225, Progress::Mode::Lines, f, [&] { return now; });
    now = 105;
    p.update(10);  // 5 s: too early for a line
    now = 116;
    p.update(40);  // 16 s: ETA = 16 * 185 / 40 = 74 s
    now = 120;
    p.update(41);  // 4 s after the last line
    now = 128;
    p.update(100);  // 28 s: ETA = 28 * 125 / 100 = 35 s
    now = 130;
    p.update(90);  // lower than before: ignored
    now = 292;
    p.update(225);  // the end is finish()'s line
    p.finish();     // 192 s in all
    p.finish();     // idempotent
    p.update(225);
  }  // the destructor adds nothing
  EXPECT_EQ(contents(f),
            "sweep: 40/225 (17 %), ETA 1m14s\n"
            "sweep: 100/225 (44 %), ETA 35s\n"
            "sweep: 225/225 (100 %), done in 3m12s\n");
  std::fclose(f);
}

TEST(Progress, StoppedEarlyAndUnknownEta) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0;
  {
    Progress p("robustness", 8, Progress::Mode::Lines, f, [&] { return now; });
    now = 12;
    p.update(0);  // nothing done yet after 12 s: no basis for an ETA
    now = 50;
    p.update(3);  // ETA = 50 * 5 / 3 = 83.3 s
    now = 61.4;
    EXPECT_THROW(p.update(9), std::invalid_argument);
  }  // destructor finishes: 3 of 8 after 61.4 s
  EXPECT_EQ(contents(f),
            "robustness: 0/8 (0 %), ETA unknown\n"
            "robustness: 3/8 (37 %), ETA 1m23s\n"
            "robustness: 3/8 (37 %), stopped after 1m01s\n");
  std::fclose(f);
}

TEST(Progress, BarRedrawnInPlaceAtMostTenTimesPerSecond) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0;
  Progress p("sweep", 225, Progress::Mode::Bar, f, [&] { return now; });
  now = 0.05;
  p.update(1);  // 50 ms after the first draw: skipped
  now = 16;
  p.update(40);  // 40 * 30 / 225 = 5.3: 5 of 30 marks
  now = 192;
  p.update(225);
  p.finish();
  const std::string empty(30, ' ');
  const std::string first = "sweep [" + empty + "] 0/225 (0 %)";
  const std::string second = "sweep [#####" + std::string(25, ' ') + "] 40/225 (17 %), ETA 1m14s";
  // One character shorter than the line before: padded with a blank.
  const std::string third = "sweep [" + std::string(30, '#') + "] 225/225 (100 %), ETA 0s ";
  const std::string last = "sweep [" + std::string(30, '#') + "] 225/225 (100 %), done in 3m12s";
  EXPECT_EQ(contents(f), "\r" + first + "\r" + second + "\r" + third + "\r" + last + "\n");
  std::fclose(f);
}

TEST(Progress, QuietPrintsNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0;
  {
    Progress p("sweep", 4, Progress::Mode::Quiet, f, [&] { return now; });
    for (std::size_t k = 1; k <= 4; ++k) {
      now += 20;
      p.update(k);
    }
    p.finish();
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

SweepResult smallSweep() {
  SweepResult r;
  r.axes = {{"control/leg_placement/vbla@mu", {0.2, 0.25}, {}, false, ""},
            {"initial/apex@trunk_angle", {1.5, 2.0}, {}, true, ""}};
  r.metrics = {"lambda_max", "settling_time.vx"};
  r.points = {
      {{0.2, 1.5}, "ok", "", {{"lambda_max", 0.5}, {"settling_time.vx", 1.25}}, ""},
      {{0.2, 2.0}, "fell", "trunk angle 3.2 rad, below \"limit\"", {}, ""},
      {{0.25, 1.5}, "ok", "", {{"lambda_max", 1.1}, {"settling_time.vx", std::nan("")}}, ""},
      {{0.25, 2.0}, "no_touchdown", "no touchdown within 2 s", {}, ""},
  };
  return r;
}

TEST(SweepOutput, CsvExactText) {
  // 0.2 and 1.1 are not binary fractions: the shortest text that reads back
  // to their nearest doubles is "0.2" and "1.1" (%.17g wrote
  // 0.20000000000000001 and 1.1000000000000001).
  EXPECT_EQ(sweepCsv(smallSweep()),
            "control/leg_placement/vbla@mu,initial/apex@trunk_angle,outcome,lambda_max,"
            "settling_time.vx,reason\n"
            "0.2,1.5,ok,0.5,1.25,\n"
            "0.2,2,fell,,,\"trunk angle 3.2 rad, below \"\"limit\"\"\"\n"
            "0.25,1.5,ok,1.1,nan,\n"
            "0.25,2,no_touchdown,,,no touchdown within 2 s\n");
}

TEST(SweepOutput, CsvFileIsWrittenAtomically) {
  const fs::path dir = fs::temp_directory_path() / "vppsim-sweep-csv-test";
  fs::remove_all(dir);
  writeSweepCsv(dir.string(), smallSweep());
  std::ifstream in(dir / "sweep.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), sweepCsv(smallSweep()));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(SweepOutput, RejectsResultsThatAreNotTheGrid) {
  SweepResult swapped = smallSweep();
  std::swap(swapped.points[1], swapped.points[2]);
  EXPECT_THROW(sweepCsv(swapped), std::invalid_argument);
  SweepResult short_grid = smallSweep();
  short_grid.points.pop_back();
  EXPECT_THROW(sweepCsv(short_grid), std::invalid_argument);
  SweepResult missing = smallSweep();
  missing.points[0].metrics.erase("lambda_max");
  EXPECT_THROW(sweepCsv(missing), std::invalid_argument);
  SweepResult no_outcome = smallSweep();
  no_outcome.points[3].outcome.clear();
  EXPECT_THROW(sweepCsv(no_outcome), std::invalid_argument);
  EXPECT_THROW(sweepCsv(SweepResult{}), std::invalid_argument);
  SweepResult bad_name = smallSweep();
  bad_name.metrics[1] = "../x";
  bad_name.points[0].metrics["../x"] = 1;
  bad_name.points[2].metrics["../x"] = 1;
  EXPECT_THROW(writeSweepPlots("unused", bad_name), std::invalid_argument);
}

bool havePng(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == "\x89PNG\r\n\x1a\n";
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A map like the one of docs/architecture.md "Studies at scale": mu x r_vpp, with a made-up eigenvalue
// field whose |lambda_max| = 1 level is a closed curve inside the grid, one
// failed point, and an angle metric shown in degrees.
SweepResult mapSweep() {
  SweepResult r;
  SweepParameter mu{"control/leg_placement/vbla@mu", {}, {}, false, ""};
  for (int i = 0; i <= 15; ++i) mu.values.push_back(0.2 + 0.02 * i);
  SweepParameter rv{"control/hip_torque/vppc@r_vpp", {0.02, 0.05, 0.08, 0.12, 0.20}, {}, false, ""};
  r.axes = {mu, rv};
  r.metrics = {"lambda_max", "dphi_max"};
  for (double m : mu.values)
    for (double v : rv.values) {
      SweepPoint p;
      p.values = {m, v};
      if (m > 0.279 && m < 0.281 && v == 0.12) {
        p.outcome = "fell";
        p.reason = "trunk fell";
      } else {
        p.outcome = "ok";
        p.metrics["lambda_max"] = 0.4 + 30 * (m - 0.35) * (m - 0.35) + 20 * (v - 0.08) * (v - 0.08);
        p.metrics["dphi_max"] = 0.1 + m * v;  // rad
      }
      r.points.push_back(p);
    }
  return r;
}

TEST(PlotOutput, ImagesAppearOnlyWhenGnuplotSucceeds) {
  // runGnuplot: the script draws to FILE.tmp; a run that succeeds renames
  // every file into place, a run that fails halfway (the second plot reads
  // a missing file) or draws nothing leaves the old image as it was and no
  // temporary.
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = fs::temp_directory_path() / "vppsim-plot-output-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto draw = [](const std::string& file, const std::string& data) {
    return "set terminal pngcairo size 200,150\nset output " + gpString(plotTemporary(file)) + "\nplot " +
           data + "\n";
  };
  EXPECT_EQ(runGnuplot(dir.string(), "ok.gp", draw("a.png", "sin(x)") + draw("b.png", "cos(x)"),
                       {"a.png", "b.png"}),
            "");
  EXPECT_TRUE(havePng(dir / "a.png"));
  EXPECT_TRUE(havePng(dir / "b.png"));
  EXPECT_FALSE(fs::exists(dir / "a.png.tmp"));
  EXPECT_FALSE(fs::exists(dir / "b.png.tmp"));

  const auto old_size = fs::file_size(dir / "a.png");
  std::ofstream(dir / "a.png", std::ios::app) << "old";  // marks the old image
  const std::string failed =
      runGnuplot(dir.string(), "bad.gp", draw("a.png", "cos(x)") + draw("b.png", "'no-such-file.dat'"),
                 {"a.png", "b.png"});
  EXPECT_NE(failed.find("gnuplot failed"), std::string::npos) << failed;
  EXPECT_EQ(fs::file_size(dir / "a.png"), old_size + 3);
  EXPECT_FALSE(fs::exists(dir / "a.png.tmp"));
  EXPECT_FALSE(fs::exists(dir / "b.png.tmp"));

  const std::string nothing = runGnuplot(dir.string(), "none.gp", "print 1\n", {"c.png"});
  EXPECT_NE(nothing.find("gnuplot drew no"), std::string::npos) << nothing;
  EXPECT_FALSE(fs::exists(dir / "c.png"));
  fs::remove_all(dir);
}

TEST(SweepOutput, HeatMapsWithGridDataAndContour) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = fs::temp_directory_path() / "vppsim-sweep-plots-test";
  fs::remove_all(dir);  // left in place afterwards, for a person to look at
  const SweepResult r = mapSweep();
  EXPECT_EQ(writeSweepPlots(dir.string(), r), "");
  EXPECT_TRUE(havePng(dir / "sweep_lambda_max.png"));
  EXPECT_TRUE(havePng(dir / "sweep_dphi_max.png"));

  // Grid format: 16 blocks (one per mu) of 5 lines, each followed by a blank
  // line; z in degrees; each row has its cell and failure index; the failed
  // point (mu = 0.28, r_vpp = 0.12) is NaN and failure 1.
  const std::vector<std::string> grid = lines(dir / "sweep_grid_dphi_max.dat");
  ASSERT_EQ(grid.size(), 16u * 6u);
  for (std::size_t b = 0; b < 16; ++b) EXPECT_EQ(grid[b * 6 + 5], "") << b;
  double x, y, z, x0, x1, y0, y1;
  int failure;
  ASSERT_EQ(std::sscanf(grid[6 + 2].c_str(), "%lf %lf %lf %lf %lf %lf %lf %d", &x, &y, &z, &x0, &x1, &y0, &y1,
                        &failure),
            8);
  EXPECT_EQ(x, 0.2 + 0.02 * 1);
  EXPECT_EQ(y, 0.08);
  // (0.1 + 0.22 * 0.08) rad = 0.1176 rad = 6.73798 deg; the two sides differ
  // by the rounding of 180 / pi vs. 180 then / pi (~1e-15 deg), so 1e-12.
  EXPECT_NEAR(z, (0.1 + 0.22 * 0.08) * 180 / kPi, 1e-12);
  EXPECT_NEAR(x0, 0.21, 1e-15);
  EXPECT_NEAR(x1, 0.23, 1e-15);
  EXPECT_NEAR(y0, 0.065, 1e-15);  // halfway to r_vpp 0.05 and to 0.12
  EXPECT_NEAR(y1, 0.10, 1e-15);
  EXPECT_EQ(failure, 0);
  // 0.2 + 0.02 * 4 is the double nearest 0.28 (%.17g wrote 0.28000000000000003).
  EXPECT_EQ(grid[4 * 6 + 3].rfind("0.28 0.12 NaN ", 0), 0u) << grid[4 * 6 + 3];
  EXPECT_EQ(grid[4 * 6 + 3].back(), '1') << grid[4 * 6 + 3];

  std::ifstream in(dir / "sweep_plots.gp");
  std::stringstream script;
  script << in.rdbuf();
  for (const char* needle :
       {"set contour base", "set cntrparam levels discrete 1", "abs($3)",
        "using 1:2:4:5:6:7:3 with boxxy fc palette", "title 'failed: fell'", "set cblabel 'lambda_max (-)'",
        "set cblabel 'dphi_max (deg)'", "set xlabel 'control/leg_placement/vbla@mu'"})
    EXPECT_NE(script.str().find(needle), std::string::npos) << needle;
  EXPECT_EQ(script.str().find("pm3d"), std::string::npos) << "pm3d averages the corners of a cell";
  EXPECT_EQ(script.str().find("dgrid3d"), std::string::npos);
}

// [16] 1: a 2 x 4 map whose metric depends on the first axis only. Each
// grid point is a cell of its own, coloured by its own value: the cells of
// one first-axis value all carry that value, the cells tile the plot with
// no gap or overlap, and the script colours cells from the value column
// (pm3d's corner averaging drew 1 x 3 cells, bands without the first axis).
TEST(SweepOutput, HeatMapDrawsOneCellPerGridPoint) {
  SweepResult r;
  SweepParameter leg{"model/leg@mass", {4, 8}, {}, false, ""};
  leg.label = "<leg> mass [kg]";
  SweepParameter mu{"control/leg_placement/vbla@mu", {0.2, 0.3, 0.4, 0.6}, {}, false, ""};
  r.axes = {leg, mu};
  r.metrics = {"hops"};
  for (double m : leg.values)
    for (double u : mu.values) {
      SweepPoint p;
      p.values = {m, u};
      p.outcome = "ok";
      p.metrics["hops"] = m;  // the first axis only
      r.points.push_back(p);
    }
  const fs::path dir = fs::temp_directory_path() / "vppsim-sweep-cells-test";
  fs::remove_all(dir);
  const std::string problem = writeSweepPlots(dir.string(), r);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_EQ(problem, "");
  }
  std::vector<std::array<double, 7>> cells;
  for (const std::string& line : lines(dir / "sweep_grid_hops.dat")) {
    if (line.empty()) continue;
    std::array<double, 7> c;
    int failure;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %d", &c[0], &c[1], &c[2], &c[3], &c[4],
                          &c[5], &c[6], &failure),
              8)
        << line;
    cells.push_back(c);
  }
  ASSERT_EQ(cells.size(), 8u);
  double area = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const auto& c = cells[k];
    EXPECT_EQ(c[0], leg.values[k / 4]);
    EXPECT_EQ(c[1], mu.values[k % 4]);
    EXPECT_EQ(c[2], leg.values[k / 4]) << "a cell's colour is its own point's value";
    EXPECT_TRUE(c[3] < c[0] && c[0] < c[4] && c[5] < c[1] && c[1] < c[6]) << "the point lies in its cell";
    area += (c[4] - c[3]) * (c[6] - c[5]);
    for (std::size_t j = 0; j < k; ++j) {
      const auto& d = cells[j];
      const bool apart = c[4] <= d[3] || d[4] <= c[3] || c[6] <= d[5] || d[6] <= c[5];
      EXPECT_TRUE(apart) << "cells " << j << " and " << k << " overlap";
    }
  }
  // Together the cells fill the box from the outer cell edges: x in [2, 10],
  // mu in [0.15, 0.7].
  EXPECT_NEAR(area, 8.0 * 0.55, 1e-12);
  std::ifstream in(dir / "sweep_plots.gp");
  std::stringstream script;
  script << in.rdbuf();
  EXPECT_NE(script.str().find("using 1:2:4:5:6:7:3 with boxxy fc palette"), std::string::npos)
      << script.str();
  EXPECT_NE(script.str().find("set xrange [2:10]"), std::string::npos) << script.str();
  EXPECT_EQ(script.str().find("pm3d"), std::string::npos);
  EXPECT_NE(script.str().find("set xlabel '<leg> mass [kg]'"), std::string::npos) << "the reader's label";
}

TEST(SweepOutput, LinePlotForOneAxisAndNoPlotsForThree) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = fs::temp_directory_path() / "vppsim-sweep-line-test";
  fs::remove_all(dir);
  SweepResult r;
  r.axes = {{"control/hip_torque/vppc@gamma", {-0.2, -0.1, 0.0, 0.1, 0.2}, {}, true, ""}};
  r.metrics = {"settling_time.trunk_angle", "hops"};
  for (double g : r.axes[0].values) {
    SweepPoint p{{g}, "ok", "", {{"settling_time.trunk_angle", 2 + 10 * g * g}, {"hops", std::nan("")}}, ""};
    if (g == 0.1) p = SweepPoint{{g}, "fell", "fell", {}, ""};
    r.points.push_back(p);
  }
  // hops is undefined everywhere: gnuplot cannot plot it, and says so.
  EXPECT_EQ(writeSweepPlots(dir.string(), r), "no plot for hops: no point has a value");
  EXPECT_TRUE(havePng(dir / "sweep_settling_time_trunk_angle.png"));
  EXPECT_FALSE(fs::exists(dir / "sweep_hops.png"));
  const std::vector<std::string> data = lines(dir / "sweep_line_settling_time_trunk_angle.dat");
  ASSERT_EQ(data.size(), 5u);
  EXPECT_EQ(data[3], "5.729577951308233 NaN");  // 0.1 rad in deg, failed point
  double x, y;
  ASSERT_EQ(std::sscanf(data[0].c_str(), "%lf %lf", &x, &y), 2);
  EXPECT_NEAR(x, -0.2 * 180 / kPi, 1e-13);  // one rounding apart at most
  EXPECT_EQ(y, 2 + 10 * -0.2 * -0.2);       // the shortest text reads back exactly

  SweepResult three;
  three.axes = {{"a@x", {1}, {}, false, ""}, {"b@y", {2}, {}, false, ""}, {"c@z", {3}, {}, false, ""}};
  three.points = {{{1, 2, 3}, "ok", "", {}, ""}};
  const fs::path none = fs::temp_directory_path() / "vppsim-sweep-three-test";
  fs::remove_all(none);
  EXPECT_EQ(writeSweepPlots(none.string(), three),
            "no plots for a sweep over 3 axes: plots are drawn for 1 or 2 axes; sweep.csv has every "
            "point");
  EXPECT_FALSE(fs::exists(none));
}

}  // namespace
}  // namespace vppsim
