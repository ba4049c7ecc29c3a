// The library's interface for embedding vppsim in another program: what the
// Python module (python/) calls. It is a few exported functions and classes
// over plain C++ types, so that libvppsim exports this and not the
// scenario, study and output types behind it (those stay hidden and may
// change). Every call does what the command line does for the same job
// (app/cli.cpp): the same reader, study, sweep and output functions, so the
// numbers are the same; tables are built from the column tables the CSV
// writers use (output/columns.h), each cell parsed back from its text.
//
// Bad input (a scenario error, a bad override, an output folder in use)
// throws InputError, with the file and line the message starts with.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/export.h"

namespace vppsim {
struct Scenario;
}

namespace vppsim::embed {

class VPPSIM_API InputError : public std::runtime_error {
 public:
  InputError(const std::string& message, std::string file, int line);
  const std::string& file() const { return file_; }  // "" when the message names none
  int line() const { return line_; }                 // 0 when the message names none

 private:
  std::string file_;
  int line_;
};

// One column of a table: numbers, or texts for a column that holds words
// (trajectory phase, event names, outcomes).
struct Column {
  std::string name;
  bool text = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};
using Table = std::vector<Column>;

// A scenario read and validated; copies share it.
class VPPSIM_API ScenarioRef {
 public:
  explicit ScenarioRef(std::shared_ptr<const Scenario> scenario);
  const Scenario& scenario() const { return *scenario_; }
  std::string name() const;
  std::string description() const;
  std::string file() const;
  std::string model() const;                   // "tslip" or "xtslip"
  std::vector<std::string> apexNames() const;  // the apex vector's components
  std::vector<std::string> variants() const;   // of a <compare>; empty without one
  bool hasSweep() const;

 private:
  std::shared_ptr<const Scenario> scenario_;
};

// `vppsim validate FILE --set ...`: sets are "path@attr=value" texts.
VPPSIM_API ScenarioRef readScenario(const std::string& path, const std::vector<std::string>& sets);

// One simulated configuration: the scenario, or one variant of its <compare>.
struct RunTables {
  std::string name;
  std::string outcome;
  std::string reason;
  Table apex, events, trajectory;
};
struct RunOutput {
  std::vector<RunTables> runs;  // one, or one per variant
  std::string summary_json;     // the text of summary.json
  int exit_status = 0;          // what `vppsim run` would exit with
};
// `vppsim run` of a scenario without a <sweep>. out_dir empty: nothing is
// written; else the CLI's files (plots as the scenario's <output plots>
// says), through its output folder, which must be empty unless force.
VPPSIM_API RunOutput run(const ScenarioRef& scenario, const std::string& out_dir, bool force);

// The apex return map of the scenario's hopper, built once (study's
// stability analysis builds it the same way: the laws after their design
// step, <analysis accuracy>, the <simulate> engine; a failed design throws
// std::runtime_error). Calls are serialised: the hopper is not shared.
class VPPSIM_API ReturnMap {
 public:
  explicit ReturnMap(const ScenarioRef& scenario);
  ~ReturnMap();
  ReturnMap(const ReturnMap&) = delete;
  ReturnMap& operator=(const ReturnMap&) = delete;

  struct Step {
    bool ok = false;
    std::vector<double> next;
    double hop_time = 0;
    std::string outcome;  // "ok", or the failure's outcome name
    std::string reason;
  };
  Step operator()(const std::vector<double>& apex) const;
  // dF/dS by central differences with the stability analysis's steps;
  // row-major n x n. Throws std::runtime_error when a hop fails.
  std::vector<double> jacobian(const std::vector<double>& apex) const;

  struct FixedPoint {
    bool ok = false;
    std::string failure;
    std::vector<double> point, jacobian;  // jacobian row-major n x n
    std::vector<double> eigen_real, eigen_imag;
    double lambda_max = 0;
    double residual = 0;
  };
  // The scenario's stability analysis: Newton from <analysis fixed_point>
  // (or the hop in place), the Jacobian and its eigenvalues.
  FixedPoint fixedPoint() const;
  std::vector<double> start() const;  // where fixedPoint() starts
  std::size_t size() const;
  long hops() const;  // hops run so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `vppsim sweep` without a journal or files: the table of sweep.csv, with
// NaN for the metrics of a failed point. threads 0: the scenario's, else
// every core.
struct SweepOutput {
  Table table;
  unsigned threads = 0;
  double seconds = 0;
};
VPPSIM_API SweepOutput sweep(const ScenarioRef& scenario, unsigned threads);

// --plugin paths and VPPSIM_PLUGIN_PATH's folders, loaded as the CLI loads
// them before anything reads the registry (controllers/plugins.h); returns
// the lines the CLI prints on stderr. A library that cannot be loaded
// throws InputError.
VPPSIM_API std::string loadPlugins(const std::vector<std::string>& paths, const std::string& search_path);

// The catalogue `vppsim list` prints, as JSON text: per slot its laws, each
// with its parameters (unit, default, range, meaning).
VPPSIM_API std::string catalogueJson();

}  // namespace vppsim::embed
