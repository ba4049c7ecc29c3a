// vppsim: the command line, cliMain (app/cli.h); app/main.cpp only calls it.
//
//   vppsim                      run the bundled default scenario, print its summary
//   vppsim run FILE [--out DIR] [--set path@attr=value ...] [--no-plots] [--threads N] [--quiet]
//                   [--plot-from T] [--plot-to T]
//   vppsim sweep FILE ...       the same, for a scenario with a <sweep>; resumes from
//                               DIR/sweep.journal, and spreads over processes under mpirun
//   vppsim run FILE --base      only the base point of a <sweep> scenario (and its variants)
//   vppsim check FILE...        run scenarios and evaluate their <expect> elements
//   vppsim validate FILE...     read and validate only
//   vppsim list [--markdown]    every registered control law with its parameters, the model
//                               attributes; --markdown: docs/scenario-reference.md
//   vppsim animate DIR [--speed S] [--fps F] [--from T] [--to T]   DIR/animation.gif of a run
//                  [--variant NAME] [--frames K,K,...]   a comparison's variant; PNG frames instead
//   vppsim bench                milliseconds per hop at several accuracies
//   --plugin LIB (repeatable, with any subcommand) and the folders of VPPSIM_PLUGIN_PATH: plugin
//                               laws, loaded before anything else (controllers/plugins.h)
//
// Exit status: 0 success (outcome "completed" or "time_limit": the run
// ended at its hop or time limit, both set by the user); 1 an expectation
// failed; 2 bad input, a plugin that cannot be loaded included (nothing is written); 4 an internal error or a
// missing tool; a failed simulation, reported with its reason, has one
// status per outcome: 3 fell, 5 no_touchdown, 6 no_takeoff,
// 7 integrator_failure, 8 non_finite, 10 law_failure, and 9 when the study could not be set
// up (the LQR design failed), of a comparison: its first failed variant's.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli.h"
#include "controllers/plugins.h"
#include "sim/hop_benchmark.h"
#include "sim/hopper.h"
#include "analysis/metrics.h"
#include "scenario/catalogue.h"
#include "scenario/scenario.h"
#include "study/outcomes.h"
#include "study/study.h"
#include "study/sweep_journal.h"
#include "study/sweep_mpi.h"
#include "study/sweep_run.h"
#include "output/animation.h"
#include "output/output_files.h"
#include "output/output_folder.h"
#include "output/results.h"
#include "output/sweep_output.h"

namespace {
using namespace vppsim;

constexpr int kExitExpectationFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitSetupFailed = 9;
// The main job: [P1] Fig. 6, VPPC-FP against VPPC-LQR after the perturbation.
const char* const kDefaultScenario = "tslip-fig6-compare.xml";
// The benchmark's hops: VPPC-FP with height control from the [P1] Fig. 6
// apex (TSLIP) and from the Fig. 11 apex (XTSLIP, the compare's base).
const char* const kBenchScenario = "tslip-fig6-vppc-fp.xml";
const char* const kBenchXtslipScenario = "xtslip-fig11-compare.xml";

// A bundled scenario, found from the executable rather than from a path
// compiled in: an installed P/bin/vppsim reads P/share/vppsim/scenarios, and
// the build tree holds share/vppsim/scenarios as a link to the source tree's
// scenarios/ (app/CMakeLists.txt), so both are found the same way. The
// folder is canonical, so a build-tree run names the source file.
std::string bundledScenario(const std::string& file) {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find this executable through /proc/self/exe: " + error.message());
  const std::filesystem::path dir = exe.parent_path().parent_path() / "share" / "vppsim" / "scenarios";
  if (!std::filesystem::is_directory(dir, error))
    throw std::runtime_error("the bundled scenarios are not in " + dir.string() +
                             ", where an installed vppsim keeps them (cmake --install)");
  return (std::filesystem::canonical(dir) / file).string();
}

std::vector<Override> parseOverrides(const std::vector<std::string>& texts) {
  std::vector<Override> out;
  for (const auto& t : texts) out.push_back(parseOverride(t));
  return out;
}

// Prints the expectation lines, a failed one with the file and line of its
// <expect> first; true when there were some and all passed.
bool reportExpectations(const Scenario& sc, const std::vector<ExpectationResult>& results) {
  bool ok = !results.empty();
  for (const auto& e : results) ok = ok && e.passed;
  if (results.empty()) std::printf("  FAIL no <expect> elements: nothing to check\n");
  // One result per <expect>, in order (output/results.h).
  const bool located = results.size() == sc.expects.size();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ExpectationResult& e = results[i];
    const std::string where =
        !e.passed && located ? sc.file + ":" + std::to_string(sc.expects[i].line) + ": " : std::string();
    std::printf("  %s %s%s\n", e.passed ? "ok  " : "FAIL", where.c_str(), e.description.c_str());
  }
  return ok;
}

// A map, checkpointed in out_dir/sweep.journal and resumed from it
// (docs/distributed-sweeps.md); under mpirun only rank 0 claims the folder
// and writes the outputs. The journal is written in the folder itself (it
// must survive a kill); the other files go through the staging folder.
int sweepRun(const Scenario& sc, const std::string& out_dir, bool plots, bool force,
             const SweepRunOptions& opt) {
  std::optional<OutputFolder> folder;
  if (mpiLaunch().rank == 0) folder.emplace(OutputFolder::claim(out_dir, force, OutputFolder::Kind::Sweep));
  SweepRunOptions journaled = opt;
  journaled.journal_dir = out_dir;
  const std::optional<SweepResult> job = runSweepJob(sc, journaled);
  if (!job) return 0;
  const SweepResult& sweep = *job;
  const auto expectations = evaluateSweepExpectations(sc, sweep);
  writeSweepCsv(folder->staging(), sweep);
  writeSweepSummary(folder->staging(), sc, sweep, expectations);
  std::size_t failed = 0;
  for (const SweepPoint& p : sweep.points) failed += isOkOutcome(p.outcome) ? 0 : 1;
  std::printf("scenario  %s%s\n", sc.name.c_str(),
              sc.description.empty() ? "" : (" — " + sc.description).c_str());
  std::printf("sweep     %zu grid points (%zu failed) on %u %s in %.1f s\n", sweep.points.size(), failed,
              sweep.threads, mpiLaunch().size > 1 ? "MPI processes" : "threads", sweep.seconds);
  if (plots && sc.output.plots) {
    const std::string problem = writeSweepPlots(folder->staging(), sweep, out_dir);
    if (!problem.empty()) std::cerr << "vppsim: " << problem << "\n";
  }
  folder->commit();
  std::printf("results   %s/ (%s, %s, %s%s)\n", out_dir.c_str(), files::kSummary, files::kSweep,
              SweepJournal::kFileName, plots && sc.output.plots ? ", plots" : "");
  return 0;
}

// --plot-from T and --plot-to T as overrides of <output plot_from/plot_to>: the
// reader checks them as it checks the file, and its messages name the option.
std::vector<Override> plotRangeOverrides(const std::string& from, const std::string& to) {
  std::vector<Override> list;
  for (const auto& [option, attribute, value] :
       {std::tuple{"--plot-from", "plot_from", &from}, std::tuple{"--plot-to", "plot_to", &to}})
    if (!value->empty())
      list.push_back({"output", attribute, *value, "", std::string(option) + " " + quotedForMessage(*value)});
  return list;
}

// The base point of a sweep scenario (`run --base`): the file without its
// <sweep>, and without the <expect>s, which name grid points; its variants
// (a <compare>, or the laws of a law axis) stay, as a comparison.
Scenario basePoint(Scenario sc) {
  if (sc.sweep.parameters.empty())
    throw ScenarioError(sc.file + ": has no <sweep>; --base runs the base point of a sweep scenario");
  sc.sweep = SweepOptions{};
  sc.expects.clear();
  return sc;
}

int runCommand(const std::string& file, const std::string& out_dir, const std::vector<std::string>& sets,
               bool plots, bool force, const SweepRunOptions& opt, const std::vector<Override>& extra = {},
               bool base = false) {
  std::vector<Override> overrides = parseOverrides(sets);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  Scenario sc = readScenarioFile(file, overrides);
  if (base) sc = basePoint(std::move(sc));
  if (!sc.sweep.parameters.empty()) return sweepRun(sc, out_dir, plots, force, opt);
  // A comparison writes variants/, which replaces the old one whole.
  const std::vector<std::string> folders_written =
      sc.variants.empty() ? std::vector<std::string>{} : std::vector<std::string>{files::kVariants};
  OutputFolder folder = OutputFolder::claim(out_dir, force, OutputFolder::Kind::Run, folders_written);
  StudyOptions options = studyOptionsOf(sc, opt.progress);
  options.trajectory_sinks = trajectoryCsvSinks(folder.staging());  // streamed there while the run goes
  const std::vector<StudyRun> runs = runScenario(sc, options);
  const auto expectations = evaluateExpectations(sc, runs);
  writeStudyOutputs(folder.staging(), sc, runs, expectations);
  std::cout << summaryText(sc, runs);
  if (plots && sc.output.plots) {
    const std::string problem = writePlots(folder.staging(), sc, runs, out_dir);
    if (!problem.empty()) std::cerr << "vppsim: " << problem << "\n";
  }
  folder.commit();
  std::cout << "results   " << out_dir << "/ (" << files::kSummary;
  if (sc.variants.empty())
    std::cout << ", " << files::kApex << ", " << files::kEvents << ", " << files::kTrajectory;
  else
    std::cout << ", " << files::kCompare << ", " << files::kVariants << "/";
  std::cout << (plots && sc.output.plots ? ", plots" : "") << ")\n";
  for (const StudyRun& r : runs)
    if (!r.endedNormally()) return r.simulated ? outcomeExitStatus(r.run.outcome) : kExitSetupFailed;
  return 0;
}

int sweepCommand(const std::string& file, const std::string& out_dir, const std::vector<std::string>& sets,
                 bool plots, bool force, const SweepRunOptions& opt) {
  const Scenario sc = readScenarioFile(file, parseOverrides(sets));
  if (sc.sweep.parameters.empty()) throw ScenarioError(file + ": has no <sweep>; `vppsim run` runs it");
  return sweepRun(sc, out_dir, plots, force, opt);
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
      StudyOptions options = studyOptionsOf(sc, opt.progress);
      options.trajectory = options.vpp_estimate;  // the estimate reads the stance samples
      const std::vector<StudyRun> runs = runScenario(sc, options);
      results = evaluateExpectations(sc, runs);
      what = sc.variants.empty() ? std::to_string(static_cast<int>(runs.front().metrics.at("hops"))) + " hops"
                                 : std::to_string(runs.size()) + " variants";
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%s %s (%s, %.2f s)\n",
        [&] {
          bool ok = !results.empty();
          for (const auto& e : results) ok = ok && e.passed;
          return ok ? "PASS" : "FAIL";
        }(),
        sc.file.c_str(), what.c_str(), s);
    failed += reportExpectations(sc, results) ? 0 : 1;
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

int listCommand(bool markdown) {
  std::cout << (markdown ? catalogueMarkdown() : catalogueText());
  return 0;
}

// Bad input (no such folder, file or column; options out of range) throws
// std::invalid_argument, exit status 2; a missing or failing gnuplot throws
// std::runtime_error, exit status 4. Either way no animation.gif is written.
int animateCommand(const std::string& dir, const AnimationOptions& options) {
  const AnimationReport report = writeAnimation(dir, options);
  if (!report.note.empty()) std::cerr << "vppsim: " << report.note << "\n";
  if (report.gif_path.empty()) {
    for (const std::string& f : report.frame_paths) std::printf("frame     %s\n", f.c_str());
    return 0;
  }
  std::printf("animation %s (%zu frames, t = %.3f to %.3f s)\n", report.gif_path.c_str(), report.frames,
              report.from, report.to);
  return 0;
}

// Milliseconds per hop on both engines, with steps and derivative
// evaluations per hop, the apex error after 10 hops against a 1e-12
// reference, and the Simbody engine's time over the native one's.
int benchCommand(int hops) {
  HopBenchmarkSettings settings;
  settings.hops = hops;
  std::printf(
      "ms per hop (fastest of %d repetitions of %d hops), integration steps, derivative\n"
      "evaluations (a realize() on Simbody) and witness evaluations (event location) per\n"
      "hop, the largest apex-state error after %d hops against accuracy %.0e, and the\n"
      "Simbody engine's time per hop over the native engine's\n",
      settings.repetitions, hops, settings.error_hops, settings.reference_accuracy);
  std::printf("%-8s %-8s %-10s %-9s %-10s %-13s %-12s %-12s %-10s %s\n", "model", "engine", "accuracy",
              "ms/hop", "steps/hop", "rejected/hop", "derivs/hop", "witness/hop", "apex error", "ratio");
  for (const char* name : {kBenchScenario, kBenchXtslipScenario}) {
    const Scenario sc = readScenarioFile(bundledScenario(name));
    HopBenchmarkCase c{sc.name, sc.model, ControlSelection(sc.control.begin(), sc.control.end()), sc.initial};
    const std::vector<HopBenchmarkRow> simbody = benchmarkHops(c, settings);
    c.engine = Engine::Native;
    const std::vector<HopBenchmarkRow> native = benchmarkHops(c, settings);
    for (std::size_t i = 0; i < simbody.size(); ++i)
      for (const HopBenchmarkRow* row : {&simbody[i], &native[i]}) {
        const bool is_native = row == &native[i];
        std::printf("%-8s %-8s %-10.0e %-9.4f %-10.1f %-13.2f %-12.1f %-12.1f %-10.2e ",
                    sc.model.type == ModelType::Xtslip ? "XTSLIP" : "TSLIP", is_native ? "native" : "simbody",
                    row->accuracy, row->ms_per_hop, row->steps_per_hop, row->rejected_per_hop,
                    row->realizations_per_hop, row->witness_evaluations_per_hop, row->apex_error);
        if (is_native)
          std::printf("%.1f\n", simbody[i].ms_per_hop / native[i].ms_per_hop);
        else
          std::printf("\n");
      }
  }
  std::printf("TSLIP: %s; XTSLIP: %s (the base scenarios, VPPC-FP with height control)\n", kBenchScenario,
              kBenchXtslipScenario);
  return 0;
}
// Every option of every subcommand, and the subcommands given.
struct Cli {
  std::string out_dir = "vppsim-out";
  std::vector<std::string> sets;
  bool no_plots = false;
  bool force = false;
  std::string run_file;
  unsigned threads = 0;
  bool quiet = false;
  bool animate_run = false;
  std::string plot_from, plot_to;  // as written; "" when not given
  bool base = false;
  std::vector<std::string> files;
  bool markdown = false;
  std::string animate_dir;
  AnimationOptions animation;
  std::string still_frames;  // --frames as written
  int bench_hops = 200;
  // --plugin before the subcommand (the app's, first) and after it (the
  // subcommand's): one list per option, so that neither replaces the other.
  std::deque<std::vector<std::string>> plugin_lists;

  CLI::App* run = nullptr;
  CLI::App* sweep = nullptr;
  CLI::App* check = nullptr;
  CLI::App* validate = nullptr;
  CLI::App* list = nullptr;
  CLI::App* animate = nullptr;
  CLI::App* bench = nullptr;
};

void addRunCommand(CLI::App& app, Cli& cli) {
  auto* run = app.add_subcommand("run", "run a scenario (a single run, a <compare> or a <sweep>)");
  run->add_option("FILE", cli.run_file, "scenario XML file")->required();
  run->add_option("--out", cli.out_dir, "output folder")->capture_default_str();
  run->add_option("--set", cli.sets, "override a value: path@attr=value");
  run->add_flag("--no-plots", cli.no_plots, "do not render PNG plots");
  run->add_flag("--force", cli.force, "replace the results already in the output folder");
  run->add_option("--threads", cli.threads, "worker threads of a sweep; 0: every core");
  run->add_flag("--quiet", cli.quiet, "no progress output");
  run->add_option("--plot-from", cli.plot_from,
                  "start of the time plots' time axis (s), overriding <output plot_from>");
  run->add_option("--plot-to", cli.plot_to,
                  "end of the time plots' time axis (s), overriding <output plot_to>");
  run->add_flag("--base", cli.base,
                "of a scenario with a <sweep>: run only its base point (and its variants)");
  run->add_flag("--animate", cli.animate_run,
                "also draw animation.gif, as `vppsim animate DIR` (a run or a comparison)");
  cli.run = run;
}

void addSweepCommand(CLI::App& app, Cli& cli) {
  auto* sweep = app.add_subcommand("sweep", "run the parameter map of a scenario with a <sweep>");
  sweep->add_option("FILE", cli.run_file, "scenario XML file")->required();
  sweep->add_option("--out", cli.out_dir, "output folder, with the sweep.journal checkpoint")
      ->capture_default_str();
  sweep->add_option("--set", cli.sets, "override a value: path@attr=value");
  sweep->add_flag("--no-plots", cli.no_plots, "do not render PNG plots");
  sweep->add_flag("--force", cli.force,
                  "write into an output folder that holds other files (a journal is kept)");
  sweep->add_option("--threads", cli.threads, "worker threads; 0: every core");
  sweep->add_flag("--quiet", cli.quiet, "no progress output");
  cli.sweep = sweep;
}

void addCheckCommand(CLI::App& app, Cli& cli) {
  auto* check = app.add_subcommand("check", "run scenarios and evaluate their <expect> elements");
  check->add_option("FILE", cli.files, "scenario XML files")->required();
  check->add_option("--set", cli.sets, "override a value in every file: path@attr=value");
  check->add_option("--threads", cli.threads, "worker threads of sweeps; 0: every core");
  check->add_flag("--quiet", cli.quiet, "no progress output");
  cli.check = check;
}

void addValidateCommand(CLI::App& app, Cli& cli) {
  auto* validate = app.add_subcommand("validate", "read and validate scenarios without running");
  validate->add_option("FILE", cli.files, "scenario XML files")->required();
  validate->add_option("--set", cli.sets, "override a value: path@attr=value");
  cli.validate = validate;
}

void addListCommand(CLI::App& app, Cli& cli) {
  auto* list = app.add_subcommand("list", "print every registered control law and the model attributes");
  list->add_flag("--markdown", cli.markdown, "as Markdown, the text of docs/scenario-reference.md");
  cli.list = list;
}

void addAnimateCommand(CLI::App& app, Cli& cli) {
  auto* animate = app.add_subcommand("animate", "draw a run's output folder as an animated GIF");
  animate
      ->add_option("DIR", cli.animate_dir,
                   "output folder of `vppsim run` (of a comparison: its first variant, or --variant), "
                   "or a variant's folder; animation.gif goes next to the trajectory.csv drawn")
      ->required();
  AnimationOptions& animation = cli.animation;
  animate->add_option("--speed", animation.speed, "playback speed: 1 real time, 0.25 four times slower")
      ->capture_default_str();
  animate->add_option("--fps", animation.fps, "frames per second, 1 to 50")->capture_default_str();
  animate->add_option("--from", animation.from, "start time (s); default: the start of the run");
  animate->add_option("--to", animation.to, "end time (s); default: the end of the run");
  animate->add_option("--grf-scale", animation.grf_scale, "GRF arrow length per body weight (m)")
      ->capture_default_str();
  animate->add_option("--variant", animation.variant,
                      "the variant of a comparison to animate; default: the first");
  animate->add_option("--frames", cli.still_frames,
                      "instead of the GIF, PNG frames frame_<k>.png of these frame numbers (k from 0, "
                      "at t = from + k * speed / fps), e.g. 0,25,45");
  cli.animate = animate;
}

void addBenchCommand(CLI::App& app, Cli& cli) {
  auto* bench = app.add_subcommand("bench", "milliseconds per hop at several accuracies");
  bench->add_option("--hops", cli.bench_hops, "hops per measurement")->capture_default_str();
  cli.bench = bench;
}

// Plugin libraries are the user's choice, never a scenario's
// (docs/plugins.md): --plugin on the app and on every subcommand, so that it
// may be given before or after the subcommand.
void addPluginOption(CLI::App& app, Cli& cli) {
  app.add_option("--plugin", cli.plugin_lists.emplace_back(),
                 "load the plugin laws of this library (repeatable); VPPSIM_PLUGIN_PATH: folders to scan");
}

// Runs the subcommand given (none: the default job).
int dispatch(const Cli& cli) {
  SweepRunOptions sweep_options;
  sweep_options.threads = cli.threads;
  sweep_options.progress = cli.quiet ? Progress::Mode::Quiet : Progress::Mode::Auto;
  sweep_options.overrides = cli.sets;
  // Several copies of any other command would write the same files.
  if (mpiLaunch().size > 1 && !*cli.sweep)
    throw ScenarioError("only `vppsim sweep` runs on several MPI processes (this is one of " +
                        std::to_string(mpiLaunch().size) + ")");
  if (*cli.run) {
    const int status = runCommand(cli.run_file, cli.out_dir, cli.sets, !cli.no_plots, cli.force,
                                  sweep_options, plotRangeOverrides(cli.plot_from, cli.plot_to), cli.base);
    return cli.animate_run ? std::max(status, animateCommand(cli.out_dir, cli.animation)) : status;
  }
  if (*cli.sweep)
    return sweepCommand(cli.run_file, cli.out_dir, cli.sets, !cli.no_plots, cli.force, sweep_options);
  if (*cli.check) return checkCommand(cli.files, cli.sets, sweep_options);
  if (*cli.validate) return validateCommand(cli.files, cli.sets);
  if (*cli.list) return listCommand(cli.markdown);
  if (*cli.animate) {
    AnimationOptions options = cli.animation;
    if (!cli.still_frames.empty()) options.frames = parseFrameList(cli.still_frames);
    return animateCommand(cli.animate_dir, options);
  }
  if (*cli.bench) return benchCommand(cli.bench_hops);
  return runCommand(bundledScenario(kDefaultScenario), cli.out_dir, {}, true, cli.force, sweep_options);
}

// The exit status of the exception being handled, after its message on
// stderr: bad input 2, anything else 4. Call it only inside a catch block.
int exitStatusForException() {
  try {
    throw;
  } catch (const ScenarioError& e) {
    std::cerr << "vppsim: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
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
}  // namespace

int vppsim::cliMain(int argc, char** argv) {
  // Before any thread starts: an interrupted run removes its staging folder.
  removeStagingOnTermination();
  CLI::App app{"vppsim: planar hopping with virtual pivot point posture control"};
  app.require_subcommand(0, 1);
  Cli cli;
  app.add_flag("--force", cli.force, "the default job: replace the results in vppsim-out/");
  addPluginOption(app, cli);
  addRunCommand(app, cli);
  addSweepCommand(app, cli);
  addCheckCommand(app, cli);
  addValidateCommand(app, cli);
  addListCommand(app, cli);
  addAnimateCommand(app, cli);
  addBenchCommand(app, cli);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) addPluginOption(*sub, cli);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    const char* search_path = std::getenv("VPPSIM_PLUGIN_PATH");
    std::vector<std::string> plugins;
    for (const std::vector<std::string>& list : cli.plugin_lists) plugins.insert(plugins.end(), list.begin(), list.end());
    loadPlugins(plugins, search_path ? search_path : "", std::cerr);
    return dispatch(cli);
  } catch (const std::exception&) {
    return exitStatusForException();
  }
}
