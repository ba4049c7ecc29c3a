// Result files of a run (docs/architecture.md, "Outputs"; columns in
// docs/conventions.md and output/columns.h, file names in
// output/output_files.h): summary.json, apex.csv, events.csv, trajectory.csv
// and PNG plots, and the console summary. Implemented by role:
// output/run_files.cpp (the files and the trajectory sinks), output/plots.cpp
// (the gnuplot script and runner), output/summary_text.cpp (the summary). vppsim writes them into the staging
// folder of the output folder (output/output_folder.h), each created new and never through a symlink; the
// trajectory is streamed to its file while the run goes. Numbers are written with 17 significant digits: the
// same run gives the same bytes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "output/output_folder.h"
#include "scenario/scenario.h"
#include "scenario/text_rules.h"  // formatNumber
#include "study/expectations.h"
#include "study/study.h"
#include "study/sweep_types.h"

namespace vppsim {

// summary.json, apex.csv, events.csv, trajectory.csv for a plain scenario;
// for a comparison, summary.json and compare.csv in dir and each variant's
// CSV files in dir/variants/<k>-<name>/ (see docs/conventions.md).
void writeStudyOutputs(const std::string& dir, const Scenario& scenario, const std::vector<StudyRun>& runs,
                       const std::vector<ExpectationResult>& expectations);
// The text of that summary.json (the Python module's run() returns it
// without writing a file).
std::string studySummaryJson(const Scenario& scenario, const std::vector<StudyRun>& runs,
                             const std::vector<ExpectationResult>& expectations);
// summary.json of a sweep (sweep.csv is written by output/sweep_output.h).
void writeSweepSummary(const std::string& dir, const Scenario& scenario, const SweepResult& sweep,
                       const std::vector<ExpectationResult>& expectations);

// The folder of variant k (0-based) below a comparison's output folder.
std::string variantFolder(std::size_t k, const std::string& name);

// Renders the PNG plots with gnuplot from the CSV files in dir, overlaid
// over the variants of a comparison (the key names them): time response and
// apex sequence (XTSLIP adds the leg angle, and the hip angle or leg rate),
// hip torque against hip angle, the last gait cycle, the GRF vectors of the
// last <output grf_hops> cycles with the law's VPP. Angles in degrees; the
// time axis over <output plot_from/plot_to>; line styles from output/plots.h.
// Reads back the trajectory.csv files in dir (axis ranges when a variant
// failed, the GRF data). Returns an explanation when plotting was not
// possible.
// shown_dir is the folder named in messages (the output folder, when dir is
// its staging folder: output/output_folder.h); "" for dir.
std::string writePlots(const std::string& dir, const Scenario& scenario, const std::vector<StudyRun>& runs,
                       const std::string& shown_dir = "");

// A few lines for a person: outcome, hops, final apex, settling times and
// the analyses; a table for a comparison.
std::string summaryText(const Scenario& scenario, const std::vector<StudyRun>& runs);

// trajectory.csv written row by row while the run goes, through a bounded
// buffer (NewFileWriter, output/output_folder.h): the file is created new at the
// first sample, and none without samples. Destroyed without close(), it
// removes the partial file. Throws std::runtime_error when a write fails.
class TrajectoryCsvWriter : public TrajectorySink {
 public:
  explicit TrajectoryCsvWriter(std::string path);
  ~TrajectoryCsvWriter() override;
  void add(const TrajectorySample& sample) override;
  void close() override;

 private:
  std::string path_;
  std::unique_ptr<NewFileWriter> out_;
};

// The trajectory sinks of a study writing into folder: trajectory.csv there,
// or in variantFolder(k, name) below it for variant k of a comparison (the
// folder is created as the run starts).
TrajectorySinks trajectoryCsvSinks(const std::string& folder);

// Writes text to path atomically: to path.tmp, created new and never through
// a symlink (writeNewFile, output/output_folder.h), then renamed.
void writeFileAtomically(const std::string& path, const std::string& text);

// Whether a gnuplot executable is on PATH (looked up directly, no shell).
bool gnuplotAvailable();
// The name a plot file is drawn to until gnuplot has succeeded (FILE.tmp).
std::string plotTemporary(const std::string& file);
// Runs gnuplot on script (written to dir/name) inside dir. The script draws
// each of `outputs` (file names in dir) to its plotTemporary name; only when
// gnuplot succeeds and has drawn every one are they renamed into place, so
// a failed or interrupted run leaves no half-drawn file under a final name.
// "" on success, else why not, naming shown_dir (default: dir) as the folder.
std::string runGnuplot(const std::string& dir, const std::string& name, const std::string& script,
                       const std::vector<std::string>& outputs, const std::string& shown_dir = "");
// A gnuplot single-quoted string literal of s (a quote is written twice):
// the one way text enters a gnuplot script. Control characters and bytes
// that are not UTF-8 become '?', since a line break would end the string and
// start a command of the text's choosing (system("...")).
std::string gpString(const std::string& s);

}  // namespace vppsim
