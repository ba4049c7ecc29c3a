// vppsim: the command line.
//
//   vppsim                      run the bundled default scenario, print its summary
//   vppsim run FILE [--out DIR] [--set path@attr=value ...] [--no-plots] [--threads N] [--quiet]
//   vppsim sweep FILE ...       the same, for a scenario with a <sweep>
//   vppsim check FILE...        run scenarios and evaluate their <expect> elements
//   vppsim validate FILE...     read and validate only
//   vppsim list                 every registered control law with its parameters
//   vppsim bench                milliseconds per hop at several accuracies
//
// Exit status: 0 success (outcome "completed" or "time_limit": the run
// ended at its hop or time limit); 1 an expectation failed; 2 bad input
// (nothing is written); 3 the simulation failed (fell, no touchdown,
// integrator failure, non-finite state), reported with its reason.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "analysis/hopper.h"
#include "analysis/metrics.h"
#include "io/results.h"
#include "io/scenario.h"
#include "io/study.h"
#include "io/sweep_output.h"
#include "io/sweep_run.h"

namespace {
using namespace vppsim;

constexpr int kExitExpectationFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitOutcome = 3;
// The main job: [P1] Fig. 6, VPPC-FP against VPPC-LQR after the perturbation.
const char* const kDefaultScenario = VPPSIM_SCENARIO_DIR "/tslip-fig6-compare.xml";
// The benchmark's hop: VPPC-FP with height control from the Fig. 6 apex.
const char* const kBenchScenario = VPPSIM_SCENARIO_DIR "/tslip-fig6-vppc-fp.xml";

std::vector<Override> parseOverrides(const std::vector<std::string>& texts) {
  std::vector<Override> out;
  for (const auto& t : texts) out.push_back(parseOverride(t));
  return out;
}

// Prints the expectation lines; true when there were some and all passed.
bool reportExpectations(const std::vector<ExpectationResult>& results) {
  bool ok = !results.empty();
  for (const auto& e : results) ok = ok && e.passed;
  if (results.empty()) std::printf("  FAIL no <expect> elements: nothing to check\n");
  for (const auto& e : results)
    std::printf("  %s %s\n", e.passed ? "ok  " : "FAIL", e.description.c_str());
  return ok;
}

int sweepRun(const Scenario& sc, const std::string& out_dir, bool plots, const SweepRunOptions& opt) {
  const SweepResult sweep = runSweep(sc, opt);
  const auto expectations = evaluateSweepExpectations(sc, sweep);
  writeSweepCsv(out_dir, sweep);
  writeSweepSummary(out_dir, sc, sweep, expectations);
  std::size_t failed = 0;
  for (const SweepPoint& p : sweep.points) failed += p.outcome == "ok" ? 0 : 1;
  std::printf("scenario  %s%s\n", sc.name.c_str(), sc.description.empty() ? "" : (" — " + sc.description).c_str());
  std::printf("sweep     %zu grid points (%zu failed) on %u threads in %.1f s\n", sweep.points.size(),
              failed, sweep.threads, sweep.seconds);
  if (plots && sc.output.plots) {
    const std::string problem = writeSweepPlots(out_dir, sweep);
    if (!problem.empty()) std::cerr << "vppsim: " << problem << "\n";
  }
  std::printf("results   %s/ (summary.json, sweep.csv%s)\n", out_dir.c_str(),
              plots && sc.output.plots ? ", plots" : "");
  return 0;
}

int runCommand(const std::string& file, const std::string& out_dir,
               const std::vector<std::string>& sets, bool plots, const SweepRunOptions& opt) {
  const Scenario sc = readScenarioFile(file, parseOverrides(sets));
  if (!sc.sweep.parameters.empty()) return sweepRun(sc, out_dir, plots, opt);
  const std::vector<StudyRun> runs = runScenario(sc, studyOptionsOf(sc));
  const auto expectations = evaluateExpectations(sc, runs);
  writeStudyOutputs(out_dir, sc, runs, expectations);
  std::cout << summaryText(sc, runs);
  if (plots && sc.output.plots) {
    const std::string problem = writePlots(out_dir, sc, runs);
    if (!problem.empty()) std::cerr << "vppsim: " << problem << "\n";
  }
  std::cout << "results   " << out_dir << "/ (summary.json"
            << (sc.variants.empty() ? ", apex.csv, events.csv, trajectory.csv" : ", compare.csv, variants/")
            << (plots && sc.output.plots ? ", plots" : "") << ")\n";
  bool ended_normally = true;
  for (const StudyRun& r : runs) ended_normally = ended_normally && r.endedNormally();
  return ended_normally ? 0 : kExitOutcome;
}

int sweepCommand(const std::string& file, const std::string& out_dir,
                 const std::vector<std::string>& sets, bool plots, const SweepRunOptions& opt) {
  const Scenario sc = readScenarioFile(file, parseOverrides(sets));
  if (sc.sweep.parameters.empty())
    throw ScenarioError(file + ": has no <sweep>; `vppsim run` runs it");
  return sweepRun(sc, out_dir, plots, opt);
}

int checkCommand(const std::vector<std::string>& files, const std::vector<std::string>& sets,
                 const SweepRunOptions& opt) {
  const auto overrides = parseOverrides(sets);
  // Validate every file before running any, so bad input fails fast.
  std::vector<Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(readScenarioFile(f, overrides));
  int failed = 0;
  for (const auto& sc : scenarios) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<ExpectationResult> results;
    std::string what;
    if (!sc.sweep.parameters.empty()) {
      const SweepResult sweep = runSweep(sc, opt);
      results = evaluateSweepExpectations(sc, sweep);
      what = std::to_string(sweep.points.size()) + " grid points";
    } else {
      StudyOptions options = studyOptionsOf(sc);
      options.trajectory = options.vpp_estimate;  // the estimate reads the stance samples
      const std::vector<StudyRun> runs = runScenario(sc, options);
      results = evaluateExpectations(sc, runs);
      what = sc.variants.empty() ? std::to_string(static_cast<int>(runs.front().metrics.at("hops"))) + " hops"
                                 : std::to_string(runs.size()) + " variants";
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s %s (%s, %.2f s)\n", [&] {
      bool ok = !results.empty();
      for (const auto& e : results) ok = ok && e.passed;
      return ok ? "PASS" : "FAIL";
    }(), sc.file.c_str(), what.c_str(), s);
    failed += reportExpectations(results) ? 0 : 1;
  }
  std::printf("%zu passed, %d failed\n", scenarios.size() - failed, failed);
  return failed ? kExitExpectationFailed : 0;
}

int validateCommand(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  const auto overrides = parseOverrides(sets);
  for (const auto& f : files) {
    readScenarioFile(f, overrides);
    std::printf("valid %s\n", f.c_str());
  }
  return 0;
}

int listCommand() {
  for (Slot slot : allSlots()) {
    std::printf("<%s>\n", slotName(slot));
    for (const LawEntry& law : lawsOf(slot)) {
      std::printf("  <%s>  %s\n", law.name.c_str(), law.summary.c_str());
      std::string sensors;
      for (const auto& s : sensorNames(law.sensors)) sensors += (sensors.empty() ? "" : ", ") + s;
      std::printf("      senses: %s\n", sensors.empty() ? "nothing" : sensors.c_str());
      for (const ParamSpec& p : law.params)
        std::printf("      %-12s %-8s default %-10s range %-22s %s\n", p.name.c_str(),
                    unitSymbol(p.unit), p.list ? "(a list)" : p.optional ? "(none)" : formatValue(p, p.default_value).c_str(),
                    p.rangeText().c_str(), p.meaning.c_str());
    }
  }
  return 0;
}

// Milliseconds per TSLIP hop, with steps and realisations per hop, and the
// apex error after 10 hops against a 1e-12 reference ([P1] Fig. 6 start).
int benchCommand(int hops) {
  const Scenario sc = readScenarioFile(kBenchScenario);
  Hopper hopper(sc.model, sc.control);
  auto runAt = [&](double accuracy, int n) {
    RunSettings rs = runSettingsOf(sc, false);
    rs.hops = n;
    rs.accuracy = accuracy;
    rs.max_time = 1e4;
    return hopper.run(sc.initial, rs);
  };
  const ApexState ref = runAt(1e-12, 10).apexes.back().state;
  std::printf("TSLIP VPPC-FP hop from the [P1] Fig. 6 perturbation, %d hops per accuracy\n", hops);
  std::printf("%-10s %-10s %-12s %-16s %s\n", "accuracy", "ms/hop", "steps/hop", "realize/hop",
              "apex error after 10 hops");
  for (double acc : {1e-6, 1e-8, 1e-10}) {
    const ApexState a = runAt(acc, 10).apexes.back().state;
    const double err = std::max({std::fabs(a.y - ref.y), std::fabs(a.phi - ref.phi),
                                 std::fabs(a.vx - ref.vx), std::fabs(a.phidot - ref.phidot)});
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = runAt(acc, hops);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double n = static_cast<double>(r.apexes.size() - 1);
    std::printf("%-10.0e %-10.3f %-12.1f %-16.1f %.2e\n", acc, ms / n, r.stats.steps / n,
                r.stats.realizations / n, err);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vppsim: planar hopping with virtual pivot point posture control"};
  app.require_subcommand(0, 1);
  std::string out_dir = "vppsim-out";
  std::vector<std::string> sets;
  bool no_plots = false;

  std::string run_file;
  unsigned threads = 0;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a scenario (a single run, a <compare> or a <sweep>)");
  run->add_option("FILE", run_file, "scenario XML file")->required();
  run->add_option("--out", out_dir, "output folder")->capture_default_str();
  run->add_option("--set", sets, "override a value: path@attr=value");
  run->add_flag("--no-plots", no_plots, "do not render PNG plots");
  run->add_option("--threads", threads, "worker threads of a sweep; 0: every core");
  run->add_flag("--quiet", quiet, "no progress output");

  auto* sweep = app.add_subcommand("sweep", "run the parameter map of a scenario with a <sweep>");
  sweep->add_option("FILE", run_file, "scenario XML file")->required();
  sweep->add_option("--out", out_dir, "output folder")->capture_default_str();
  sweep->add_option("--set", sets, "override a value: path@attr=value");
  sweep->add_flag("--no-plots", no_plots, "do not render PNG plots");
  sweep->add_option("--threads", threads, "worker threads; 0: every core");
  sweep->add_flag("--quiet", quiet, "no progress output");

  std::vector<std::string> files;
  auto* check = app.add_subcommand("check", "run scenarios and evaluate their <expect> elements");
  check->add_option("FILE", files, "scenario XML files")->required();
  check->add_option("--set", sets, "override a value in every file: path@attr=value");
  check->add_option("--threads", threads, "worker threads of sweeps; 0: every core");
  check->add_flag("--quiet", quiet, "no progress output");

  auto* validate = app.add_subcommand("validate", "read and validate scenarios without running");
  validate->add_option("FILE", files, "scenario XML files")->required();
  validate->add_option("--set", sets, "override a value: path@attr=value");

  auto* list = app.add_subcommand("list", "print every registered control law");
  int bench_hops = 200;
  auto* bench = app.add_subcommand("bench", "milliseconds per hop at several accuracies");
  bench->add_option("--hops", bench_hops, "hops per measurement")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    SweepRunOptions sweep_options;
    sweep_options.threads = threads;
    sweep_options.progress = quiet ? Progress::Mode::Quiet : Progress::Mode::Auto;
    if (*run) return runCommand(run_file, out_dir, sets, !no_plots, sweep_options);
    if (*sweep) return sweepCommand(run_file, out_dir, sets, !no_plots, sweep_options);
    if (*check) return checkCommand(files, sets, sweep_options);
    if (*validate) return validateCommand(files, sets);
    if (*list) return listCommand();
    if (*bench) return benchCommand(bench_hops);
    return runCommand(kDefaultScenario, out_dir, {}, true, sweep_options);
  } catch (const ScenarioError& e) {
    std::cerr << "vppsim: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "vppsim: invalid input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "vppsim: error: " << e.what() << "\n";
    return 4;
  }
}
