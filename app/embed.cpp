// The embedding interface (app/embed.h): the CLI's jobs (app/cli.cpp) with
// their results returned as tables and JSON text instead of only files.
#include "app/embed.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/lqr_design.h"
#include "analysis/stability.h"
#include "controllers/plugins.h"
#include "controllers/registry.h"
#include "events/outcome.h"
#include "output/columns.h"
#include "output/output_files.h"
#include "output/output_folder.h"
#include "output/results.h"
#include "scenario/scenario.h"
#include "study/outcomes.h"
#include "study/study.h"
#include "study/sweep_run.h"

namespace vppsim::embed {
namespace {

// The file and line a reader message starts with ("f.xml:12: <vbla> ...");
// a message that names a file without a line ("f.xml: has no <sweep>")
// gives the file alone.
InputError inputError(const std::string& message) {
  static const std::regex with_line(R"(^([^:\n]+):([0-9]+): )");
  static const std::regex file_only(R"(^([^:\n ]+\.xml): )");
  std::smatch m;
  if (std::regex_search(message, m, with_line)) return InputError(message, m[1], std::stoi(m[2]));
  if (std::regex_search(message, m, file_only)) return InputError(message, m[1], 0);
  return InputError(message, "", 0);
}

// Runs f, turning the scenario and plugin errors the CLI reports as bad
// input (exit status 2) into InputError with the same text. Its other bad
// input, std::invalid_argument, reaches Python as a ValueError (pybind11).
template <class F>
auto asInput(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ScenarioError& e) {
    throw inputError(e.what());
  } catch (const PluginError& e) {
    throw inputError(e.what());
  }
}

// A table from the CSV writers' columns: each cell's text, parsed back. A
// column is numbers when every cell parses whole (an empty table's columns
// are numbers), else texts.
template <class Row>
Table tableOf(const std::vector<vppsim::Column<Row>>& columns, const std::vector<Row>& rows) {
  Table table;
  for (const vppsim::Column<Row>& c : columns) {
    Column out;
    out.name = c.name;
    for (const Row& row : rows) out.texts.push_back(c.cell(row));
    out.text = false;
    for (const std::string& cell : out.texts) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') {
        out.text = true;
        break;
      }
      out.numbers.push_back(v);
    }
    if (out.text)
      out.numbers.clear();
    else
      out.texts.clear();
    table.push_back(std::move(out));
  }
  return table;
}

// The study streams the trajectory and never keeps it (study/study.h): this
// sink keeps the samples for the table and, when files are written, passes
// them on to trajectory.csv as the CLI writes it.
class KeepingSink : public TrajectorySink {
 public:
  KeepingSink(std::unique_ptr<TrajectorySink> file, std::vector<TrajectorySample>& kept)
      : file_(std::move(file)), kept_(kept) {}
  void add(const TrajectorySample& sample) override {
    if (file_) file_->add(sample);
    kept_.push_back(sample);
  }
  void close() override {
    if (file_) file_->close();
  }

 private:
  std::unique_ptr<TrajectorySink> file_;
  std::vector<TrajectorySample>& kept_;
};

Eigen::VectorXd vectorOf(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<double> valuesOf(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
std::vector<double> rowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(m(i, j));
  return out;
}
}  // namespace

InputError::InputError(const std::string& message, std::string file, int line)
    : std::runtime_error(message), file_(std::move(file)), line_(line) {}

ScenarioRef::ScenarioRef(std::shared_ptr<const Scenario> scenario) : scenario_(std::move(scenario)) {}
std::string ScenarioRef::name() const { return scenario_->name; }
std::string ScenarioRef::description() const { return scenario_->description; }
std::string ScenarioRef::file() const { return scenario_->file; }
std::string ScenarioRef::model() const { return modelTypeName(scenario_->model.type); }
std::vector<std::string> ScenarioRef::apexNames() const { return apexLayoutOf(scenario_->model.type).names; }
std::vector<std::string> ScenarioRef::variants() const {
  std::vector<std::string> names;
  for (const Variant& v : scenario_->variants) names.push_back(v.name);
  return names;
}
bool ScenarioRef::hasSweep() const { return !scenario_->sweep.parameters.empty(); }

ScenarioRef readScenario(const std::string& path, const std::vector<std::string>& sets) {
  return asInput([&] {
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parseOverride(s));
    return ScenarioRef(std::make_shared<const Scenario>(readScenarioFile(path, overrides)));
  });
}

RunOutput run(const ScenarioRef& ref, const std::string& out_dir, bool force) {
  return asInput([&] {
    const Scenario& sc = ref.scenario();
    if (ref.hasSweep()) throw ScenarioError(sc.file + ": has a <sweep>; vppsim.sweep() runs it");
    StudyOptions options = studyOptionsOf(sc);
    // The samples of each run (one list per variant).
    std::vector<std::vector<TrajectorySample>> kept(std::max<std::size_t>(1, sc.variants.size()));
    std::optional<OutputFolder> folder;
    TrajectorySinks files;
    if (!out_dir.empty()) {
      const std::vector<std::string> folders_written =
          sc.variants.empty() ? std::vector<std::string>{} : std::vector<std::string>{files::kVariants};
      folder.emplace(OutputFolder::claim(out_dir, force, OutputFolder::Kind::Run, folders_written));
      files = trajectoryCsvSinks(folder->staging());
    }
    options.trajectory_sinks = [files, &kept](std::optional<std::size_t> k, const std::string& name) {
      return std::unique_ptr<TrajectorySink>(
          new KeepingSink(files ? files(k, name) : nullptr, kept[k.value_or(0)]));
    };
    const std::vector<StudyRun> runs = runScenario(sc, options);
    const auto expectations = evaluateExpectations(sc, runs);
    RunOutput out;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const StudyRun& r = runs[k];
      const ModelType type = r.scenario.model.type;
      out.runs.push_back({r.name, r.outcome(), r.reason(), tableOf(apexColumns(type), r.run.apexes),
                          tableOf(eventColumns(), r.run.events), tableOf(trajectoryColumns(), kept[k])});
      if (!r.endedNormally() && out.exit_status == 0)
        out.exit_status = r.simulated ? outcomeExitStatus(r.run.outcome) : 9;
    }
    out.summary_json = studySummaryJson(sc, runs, expectations);
    if (folder) {
      writeStudyOutputs(folder->staging(), sc, runs, expectations);
      if (sc.output.plots) writePlots(folder->staging(), sc, runs, out_dir);
      folder->commit();
    }
    return out;
  });
}

// The scenario's laws as runStudy builds its hopper from them: a law with a
// design step (VPPC-LQR without a gain) gets its designed gain, from the
// same start and settings (study/study.cpp, applyDesignStep).
ControlSelection designedControl(const Scenario& sc) {
  ControlSelection control(sc.control.begin(), sc.control.end());
  const std::optional<Slot> slot = designStepSlot(control);
  if (!slot) return control;
  LqrDesignSettings settings = lqrDesignSettings(control.at(*slot));
  settings.engine = sc.simulate.engine;
  const LqrDesign design = designLqr(sc.model, control, nominalFixedPoint(sc), settings);
  if (!design.ok) throw std::runtime_error("the design step failed: " + design.failure);
  return withDesignedGain(control, design);
}

struct ReturnMap::Impl {
  ScenarioRef ref;  // keeps the scenario the hopper was built from
  const Scenario& sc;
  Hopper hopper;
  ApexMap map;
  std::mutex busy;
  static ApexMapSettings settingsOf(const Scenario& sc) {
    ApexMapSettings ms;
    ms.accuracy = sc.analysis.accuracy;
    ms.engine = sc.simulate.engine;
    return ms;
  }
  explicit Impl(const ScenarioRef& scenario)
      : ref(scenario),
        sc(ref.scenario()),
        hopper(sc.model, designedControl(sc)),
        map(hopper, settingsOf(sc)) {}
};

ReturnMap::ReturnMap(const ScenarioRef& ref) {
  asInput([&] {
    if (!ref.variants().empty() || ref.hasSweep())
      throw ScenarioError(ref.file() + ": has a <compare> or a <sweep>; ApexMap takes one configuration");
    impl_ = std::make_unique<Impl>(ref);
    return 0;
  });
}
ReturnMap::~ReturnMap() = default;

ReturnMap::Step ReturnMap::operator()(const std::vector<double>& apex) const {
  if (apex.size() != size())
    throw std::invalid_argument("the apex vector has " + std::to_string(apex.size()) + " components, not " +
                                std::to_string(size()));
  std::lock_guard<std::mutex> lock(impl_->busy);
  const ApexStep s = impl_->map(vectorOf(apex));
  Step out;
  out.ok = s.ok;
  if (s.ok) out.next = valuesOf(s.next);
  out.hop_time = s.hop_time;
  out.outcome = s.ok ? "ok" : outcomeName(s.outcome);
  out.reason = s.reason;
  return out;
}

std::vector<double> ReturnMap::jacobian(const std::vector<double>& apex) const {
  if (apex.size() != size())
    throw std::invalid_argument("the apex vector has " + std::to_string(apex.size()) + " components, not " +
                                std::to_string(size()));
  std::lock_guard<std::mutex> lock(impl_->busy);
  const StabilitySettings settings = stabilitySettingsOf(impl_->sc, impl_->map.layout());
  const Eigen::VectorXd steps = settings.steps.size() ? settings.steps : defaultJacobianSteps(size());
  const JacobianResult j = centralDifferenceJacobian(vectorMapOf(impl_->map), vectorOf(apex), steps);
  if (!j.ok) throw std::runtime_error("the Jacobian failed: " + j.failure);
  return rowMajor(j.jacobian);
}

ReturnMap::FixedPoint ReturnMap::fixedPoint() const {
  std::lock_guard<std::mutex> lock(impl_->busy);
  const StabilityResult r = analyseStability(impl_->map, nominalFixedPoint(impl_->sc),
                                             stabilitySettingsOf(impl_->sc, impl_->map.layout()));
  FixedPoint out;
  out.ok = r.ok;
  out.failure = r.failure;
  if (!r.ok) return out;
  out.point = valuesOf(r.fixed_point);
  out.jacobian = rowMajor(r.jacobian);
  for (const std::complex<double>& z : r.eigen.values) {
    out.eigen_real.push_back(z.real());
    out.eigen_imag.push_back(z.imag());
  }
  out.lambda_max = r.eigen.lambda_max;
  out.residual = r.residual;
  return out;
}

std::vector<double> ReturnMap::start() const { return valuesOf(nominalFixedPoint(impl_->sc)); }
std::size_t ReturnMap::size() const { return impl_->map.layout().size(); }
long ReturnMap::hops() const { return impl_->map.hops(); }

SweepOutput sweep(const ScenarioRef& ref, unsigned threads) {
  return asInput([&] {
    const Scenario& sc = ref.scenario();
    if (!ref.hasSweep()) throw ScenarioError(sc.file + ": has no <sweep>; vppsim.run() runs it");
    SweepRunOptions options;
    options.threads = threads;
    options.progress = Progress::Mode::Quiet;
    const SweepResult result = runSweep(sc, options);
    // The columns of sweep.csv, in its order (output/sweep_output.h).
    Table table;
    if (!result.variants.empty()) {
      Column c{"variant", true, {}, {}};
      for (const SweepPoint& p : result.points) c.texts.push_back(p.variant);
      table.push_back(std::move(c));
    }
    for (std::size_t a = 0; a < result.axes.size(); ++a) {
      Column c{result.axes[a].path, false, {}, {}};
      for (const SweepPoint& p : result.points) c.numbers.push_back(p.values[a]);
      table.push_back(std::move(c));
    }
    Column outcome{"outcome", true, {}, {}};
    for (const SweepPoint& p : result.points) outcome.texts.push_back(p.outcome);
    table.push_back(std::move(outcome));
    for (const std::string& m : result.metrics) {
      Column c{m, false, {}, {}};
      for (const SweepPoint& p : result.points)
        c.numbers.push_back(isOkOutcome(p.outcome) ? p.metrics.at(m)
                                                   : std::numeric_limits<double>::quiet_NaN());
      table.push_back(std::move(c));
    }
    Column reason{"reason", true, {}, {}};
    for (const SweepPoint& p : result.points) reason.texts.push_back(p.reason);
    table.push_back(std::move(reason));
    return SweepOutput{std::move(table), result.threads, result.seconds};
  });
}

std::string loadPlugins(const std::vector<std::string>& paths, const std::string& search_path) {
  return asInput([&] {
    std::ostringstream log;
    vppsim::loadPlugins(paths, search_path, log);
    return log.str();
  });
}

std::string catalogueJson() {
  nlohmann::json slots = nlohmann::json::array();
  for (Slot slot : allSlots()) {
    nlohmann::json laws = nlohmann::json::array();
    for (const LawEntry& law : lawsOf(slot)) {
      nlohmann::json params = nlohmann::json::array();
      for (const ParamSpec& p : law.params)
        params.push_back(
            {{"name", p.name},
             {"unit", unitSymbol(p.unit)},
             {"default", std::isfinite(p.default_value) ? nlohmann::json(p.default_value) : nlohmann::json()},
             {"range", p.rangeText()},
             {"min", p.range.min},
             {"max", p.range.max},
             {"list", p.list},
             {"optional", p.optional},
             {"required", p.required()},
             {"meaning", p.meaning}});
      nlohmann::json models = nlohmann::json::array();
      for (ModelType t : law.models) models.push_back(modelTypeName(t));
      laws.push_back({{"name", law.name}, {"summary", law.summary}, {"models", models}, {"params", params}});
    }
    slots.push_back({{"slot", slotName(slot)},
                     {"default", defaultLawName(slot)},
                     {"required", slotRequired(slot)},
                     {"laws", laws}});
  }
  return slots.dump();
}

}  // namespace vppsim::embed
