// The files of a run (output/results.h): summary.json, apex.csv,
// events.csv, trajectory.csv (streamed through TrajectoryCsvWriter while the
// run goes), and for a comparison compare.csv and the variant folders. The
// CSV columns are the tables of output/columns.h, the file names those of
// output/output_files.h.
#include "output/results.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "controllers/plugins.h"
#include "output/columns.h"
#include "output/output_files.h"
#include "output/output_folder.h"

namespace vppsim {
namespace {

std::string num(double v) { return formatNumber(v); }

// JSON has no NaN: an unavailable number is null.
nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The whole of one table: its header and a row per record.
template <class Row>
std::string csvTable(const std::vector<Column<Row>>& columns, const std::vector<Row>& rows) {
  std::string text = csvHeader(columns);
  for (const Row& row : rows) text += csvRow(columns, row);
  return text;
}

std::string apexCsv(const RunResult& r, ModelType type) { return csvTable(apexColumns(type), r.apexes); }
std::string eventsCsv(const RunResult& r) { return csvTable(eventColumns(), r.events); }
std::string trajectoryCsv(const RunResult& r) { return csvTable(trajectoryColumns(), r.trajectory); }

nlohmann::json lawJson(const LawSelection& law) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : law.params) params[name] = jsonNumber(value);
  for (const auto& [name, values] : law.params.lists) {
    nlohmann::json list = nlohmann::json::array();
    for (double v : values) list.push_back(jsonNumber(v));
    params[name] = list;
  }
  return {{"law", law.name}, {"params", params}};
}

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(jsonNumber(v[i]));
  return j;
}

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) j.push_back(vectorJson(m.row(i).transpose()));
  return j;
}

// Eigenvalues as [re, im] pairs, largest magnitude first.
nlohmann::json eigenJson(const EigenSummary& e) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& z : e.values) j.push_back({jsonNumber(z.real()), jsonNumber(z.imag())});
  return j;
}

nlohmann::json lqrJson(const LqrDesign& d) {
  nlohmann::json j;
  j["ok"] = d.ok;
  if (!d.ok) j["failure"] = d.failure;
  j["fixed_point"] = vectorJson(d.fixed_point);
  j["fixed_point_residual"] = jsonNumber(d.residual);
  nlohmann::json states = nlohmann::json::array();
  for (const auto& name : d.state_names) states.push_back(name);
  j["states"] = states;
  j["A"] = matrixJson(d.A);
  j["B"] = matrixJson(d.B);
  j["Q"] = matrixJson(d.Q);
  j["R"] = matrixJson(d.R);
  j["K"] = matrixJson(d.lqr.K);
  j["P"] = matrixJson(d.lqr.P);
  j["riccati_iterations"] = d.lqr.iterations;
  j["riccati_residual"] = jsonNumber(d.lqr.residual);
  j["open_loop_eigenvalues"] = eigenJson(d.open_loop);
  j["closed_loop_eigenvalues"] = eigenJson(d.lqr.closed_loop);
  j["closed_loop_lambda_max"] = jsonNumber(d.lqr.closed_loop.lambda_max);
  j["dropped_height_coupling"] = jsonNumber(d.dropped_coupling);
  j["A_full"] = matrixJson(d.A_full);
  j["B_full"] = vectorJson(d.B_full);
  j["units"] = "states [rad, m/s, rad/s], gamma in rad";
  return j;
}

nlohmann::json stabilityJson(const StabilityResult& r) {
  nlohmann::json j;
  j["ok"] = r.ok;
  if (!r.ok) j["failure"] = r.failure;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& n : r.components) names.push_back(n);
  j["components"] = names;
  j["start"] = vectorJson(r.start);
  j["fixed_point"] = vectorJson(r.fixed_point);
  j["fixed_point_residual"] = jsonNumber(r.residual);
  if (!std::isnan(r.noise_floor)) j["fixed_point_noise_floor"] = jsonNumber(r.noise_floor);
  j["newton_iterations"] = r.newton_iterations;
  j["refined"] = r.refined;
  j["steps"] = vectorJson(r.steps);
  j["jacobian"] = matrixJson(r.jacobian);
  j["eigenvalues"] = eigenJson(r.eigen);
  j["lambda_max"] = jsonNumber(r.eigen.lambda_max);
  if (r.neutral_excluded)
    j["neutral_eigenvalue"] = {jsonNumber(r.neutral.real()), jsonNumber(r.neutral.imag())};
  return j;
}

nlohmann::json searchJson(const SearchResult& s) {
  nlohmann::json probes = nlohmann::json::array();
  for (const ProbeResult& p : s.probes) {
    nlohmann::json q = {{"perturbation", jsonNumber(p.perturbation)},
                        {"verdict", probeVerdictName(p.verdict)},
                        {"outcome", probeOutcomeName(p)},
                        {"hops", p.hops},
                        {"entered_at", p.entered_at}};
    if (!p.reason.empty()) q["reason"] = p.reason;
    probes.push_back(q);
  }
  return {{"limit", jsonNumber(s.limit)}, {"capped", s.capped}, {"hops", s.hops}, {"probes", probes}};
}

nlohmann::json robustnessJson(const RobustnessResult& r) {
  nlohmann::json j;
  j["dvx_max"] = jsonNumber(r.dvx.limit);
  j["dphi_max"] = jsonNumber(r.dphi.limit);
  j["dphidot_max"] = jsonNumber(r.dphidot.limit);
  j["units"] = "dvx_max m/s, dphi_max rad, dphidot_max rad/s";
  j["searches"] = {{"vx", searchJson(r.dvx)}, {"phi", searchJson(r.dphi)}, {"phidot", searchJson(r.dphidot)}};
  return j;
}

nlohmann::json configJson(const Scenario& sc) {
  nlohmann::json j;
  const ModelParams& p = sc.model;
  j["model"] = {
      {"type", modelTypeName(p.type)},
      {"trunk", {{"mass", p.trunk.mass}, {"inertia", p.trunk.inertia}, {"hip_to_com", p.trunk.hip_to_com}}},
      {"leg",
       {{"rest_length", p.leg.rest_length},
        {"stiffness", p.leg.stiffness},
        {"relative_stiffness", p.relativeStiffness()},
        {"damping_ratio", p.leg.damping_ratio},
        {"mass", p.leg.mass},
        {"inertia", p.leg.inertia},
        {"hip_to_com", p.leg.hip_to_com}}},
      {"leg_mass_ratio", p.leg_mass_ratio},
      {"gravity", p.gravity}};
  nlohmann::json control = nlohmann::json::object();
  for (const auto& [slot, law] : sc.control) control[slotName(slot)] = lawJson(law);
  j["control"] = control;
  j["initial_apex"] = {
      {"y", sc.initial.y}, {"phi", sc.initial.phi}, {"vx", sc.initial.vx}, {"phidot", sc.initial.phidot}};
  if (p.type == ModelType::Xtslip) {
    j["initial_apex"]["phi_leg"] = sc.initial.phi_leg;
    j["initial_apex"]["phi_leg_rate"] = sc.initial.phi_leg_rate;
  }
  j["simulate"] = {{"hops", sc.simulate.hops},
                   {"max_time", sc.simulate.max_time},
                   {"accuracy", sc.simulate.accuracy},
                   {"integrator", integratorName(sc.simulate.integrator)},
                   {"engine", engineName(sc.simulate.engine)}};
  return j;
}

// "settling_time": the reference and each signal's {"t": seconds} or
// {"reason": why there is none} (docs/conventions.md, "Settling time").
nlohmann::json settlingJson(const Settling& settling) {
  const SettlingReference& ref = settling.reference;
  nlohmann::json j = {{"fraction", kSettlingFraction},
                      {"against", ref.own_fixed_point ? "own_fixed_point" : "hop_in_place"}};
  if (ref.failure.empty())
    j["reference_point"] = {{"phi", ref.point.phi}, {"vx", ref.point.vx}, {"phidot", ref.point.phidot}};
  for (const auto& [signal, time] : settling.times)
    j[settlingSignalName(signal)] =
        time.defined() ? nlohmann::json{{"t", time.t}} : nlohmann::json{{"reason", time.reason}};
  return j;
}

// Each claim with its conditions (the value, the test, whether it holds)
// and the probes' values it was computed from (study/claims.h).
nlohmann::json claimsJson(const std::vector<Claim>& claims, const std::vector<ClaimResult>& results) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < results.size(); ++k) {
    const ClaimResult& r = results[k];
    nlohmann::json conditions = nlohmann::json::array();
    for (std::size_t c = 0; c < r.conditions.size(); ++c) {
      const ClaimCondition& spec = claims[k].conditions[c];
      nlohmann::json j = {{"name", r.conditions[c].name},
                          {"probe", spec.probe},
                          {"value", jsonNumber(r.conditions[c].value)},
                          {"tested", spec.tested()},
                          {"holds", r.conditions[c].holds}};
      if (spec.tested()) {
        j["at_least"] = jsonNumber(spec.at_least);
        j["at_most"] = jsonNumber(spec.at_most);
      }
      if (!std::isnan(spec.below)) j["below"] = jsonNumber(spec.below);
      conditions.push_back(j);
    }
    nlohmann::json probes = nlohmann::json::array();
    for (std::size_t p = 0; p < r.probes.size(); ++p) {
      const ClaimProbeResult& probe = r.probes[p];
      nlohmann::json values = nlohmann::json::array();
      for (double v : probe.values) values.push_back(jsonNumber(v));
      nlohmann::json j = {
          {"name", probe.name}, {"metrics", probe.metrics}, {"values", values}, {"failures", probe.failures}};
      if (const auto& axis = claims[k].probes[p].axis)
        j["axis"] = {{"path", axis->path}, {"values", axis->values}};
      probes.push_back(j);
    }
    list.push_back({{"name", r.name},
                    {"text", r.text},
                    {"holds", r.holds},
                    {"conditions", conditions},
                    {"probes", probes}});
  }
  return list;
}

// One run's part of summary.json: outcome, configuration, metrics, analyses.
// A settling time that does not exist is left out of "metrics"; its reason
// is under "settling_time".
nlohmann::json runJson(const StudyRun& run) {
  nlohmann::json j = configJson(run.scenario);
  j["outcome"] = run.outcome();
  j["reason"] = run.reason();
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [name, value] : run.metrics) m[name] = jsonNumber(value);
  for (const auto& [signal, time] : run.settling.times)
    if (!time.defined()) m.erase(std::string("settling_time.") + settlingSignalName(signal));
  j["metrics"] = m;
  if (run.simulated) j["settling_time"] = settlingJson(run.settling);
  if (run.simulated)
    j["integration"] = {{"steps", run.run.stats.steps},
                        {"rejected_steps", run.run.stats.rejected},
                        {"realizations", run.run.stats.realizations}};
  if (run.lqr) j[run.lqr->summary_key] = lqrJson(*run.lqr);
  if (run.stability) j["stability"] = stabilityJson(*run.stability);
  if (run.robustness) j["robustness"] = robustnessJson(*run.robustness);
  if (!run.claims.empty()) j["claims"] = claimsJson(run.scenario.claims, run.claims);
  if (run.vpp_estimate) {
    const VppEstimate& v = *run.vpp_estimate;
    j["vpp_estimate"] = {{"ok", v.ok},
                         {"r_vpp", jsonNumber(v.r_vpp)},
                         {"along", jsonNumber(v.along)},
                         {"across", jsonNumber(v.across)},
                         {"gamma", jsonNumber(v.gamma)},
                         {"rms_miss", jsonNumber(v.rms_miss)},
                         {"max_miss", jsonNumber(v.max_miss)},
                         {"samples", v.samples},
                         {"frame",
                          "CoM-centred trunk frame: along the trunk axis (hip -> CoM), "
                          "across it counter-clockwise; m, rad"}};
    if (!v.ok) j["vpp_estimate"]["failure"] = v.failure;
  }
  return j;
}

nlohmann::json expectationsJson(const std::vector<ExpectationResult>& expectations) {
  nlohmann::json ex = nlohmann::json::array();
  for (const auto& e : expectations) ex.push_back({{"passed", e.passed}, {"check", e.description}});
  return ex;
}

nlohmann::json scenarioJson(const Scenario& sc) {
  return {{"name", sc.name}, {"file", sc.file}, {"description", sc.description}};
}

std::string compareCsv(const std::vector<StudyRun>& runs) {
  std::ostringstream os;
  os << "variant,outcome";
  for (const auto& m : allMetricNames()) os << ',' << m;
  os << '\n';
  for (const StudyRun& r : runs) {
    os << '"';
    for (char c : r.name) os << (c == '"' ? "\"\"" : std::string(1, c));
    os << "\"," << r.outcome();
    for (const auto& m : allMetricNames()) os << ',' << num(r.metrics.at(m));
    os << '\n';
  }
  return os.str();
}

void writeRunFiles(const std::filesystem::path& d, const RunResult& r, ModelType type) {
  createFolder(d.string());
  writeFileAtomically((d / files::kApex).string(), apexCsv(r, type));
  writeFileAtomically((d / files::kEvents).string(), eventsCsv(r));
  if (!r.trajectory.empty()) writeFileAtomically((d / files::kTrajectory).string(), trajectoryCsv(r));
}
}  // namespace

TrajectoryCsvWriter::TrajectoryCsvWriter(std::string path) : path_(std::move(path)) {}
TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;

void TrajectoryCsvWriter::add(const TrajectorySample& sample) {
  if (!out_) {
    out_ = std::make_unique<NewFileWriter>(path_);
    out_->write(csvHeader(trajectoryColumns()));
  }
  out_->write(csvRow(trajectoryColumns(), sample));
}

void TrajectoryCsvWriter::close() {
  if (out_) out_->close();
}

TrajectorySinks trajectoryCsvSinks(const std::string& folder) {
  return [folder](std::optional<std::size_t> variant, const std::string& variant_name) {
    const std::filesystem::path dir =
        variant ? std::filesystem::path(folder) / variantFolder(*variant, variant_name)
                : std::filesystem::path(folder);
    createFolder(dir.string());
    return std::make_unique<TrajectoryCsvWriter>((dir / files::kTrajectory).string());
  };
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  writeNewFile(tmp, text);
  std::filesystem::rename(tmp, path);
}

std::string variantFolder(std::size_t k, const std::string& name) {
  std::string slug;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      slug += static_cast<char>(std::tolower(u));
    else if (!slug.empty() && slug.back() != '-')
      slug += '-';
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return std::string(files::kVariants) + "/" + std::to_string(k + 1) + (slug.empty() ? "" : "-" + slug);
}

namespace {
// The plugin libraries loaded (controllers/plugins.h): what a reader of
// the results needs to run them again with the same laws. Written only when
// there are some, so the summary of a run without plugins is as it was.
void addPlugins(nlohmann::json& j) {
  if (loadedPlugins().empty()) return;
  nlohmann::json plugins = nlohmann::json::array();
  for (const LoadedPlugin& p : loadedPlugins())
    plugins.push_back(
        {{"path", p.path}, {"name", p.name}, {"version", p.version}, {"sha256", p.sha256}, {"laws", p.laws}});
  j["plugins"] = plugins;
}
}  // namespace

std::string studySummaryJson(const Scenario& sc, const std::vector<StudyRun>& runs,
                             const std::vector<ExpectationResult>& expectations) {
  nlohmann::json j;
  j["scenario"] = scenarioJson(sc);
  addPlugins(j);
  if (sc.variants.empty()) {
    const nlohmann::json one = runJson(runs.front());
    for (const auto& [key, value] : one.items()) j[key] = value;
  } else {
    nlohmann::json variants = nlohmann::json::array();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      nlohmann::json v = runJson(runs[k]);
      v["name"] = runs[k].name;
      v["folder"] = variantFolder(k, runs[k].name);
      variants.push_back(v);
    }
    j["variants"] = variants;
  }
  j["expectations"] = expectationsJson(expectations);
  j["units"] = "SI, angles in radians";
  return j.dump(2) + "\n";
}

void writeStudyOutputs(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs,
                       const std::vector<ExpectationResult>& expectations) {
  const std::filesystem::path d(dir);
  createFolder(d.string());
  if (sc.variants.empty()) {
    const StudyRun& run = runs.front();
    if (run.simulated) writeRunFiles(d, run.run, run.scenario.model.type);
  } else {
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (runs[k].simulated)
        writeRunFiles(d / variantFolder(k, runs[k].name), runs[k].run, runs[k].scenario.model.type);
    writeFileAtomically((d / files::kCompare).string(), compareCsv(runs));
  }
  writeFileAtomically((d / files::kSummary).string(), studySummaryJson(sc, runs, expectations));
}

void writeSweepSummary(const std::string& dir, const Scenario& sc, const SweepResult& sweep,
                       const std::vector<ExpectationResult>& expectations) {
  nlohmann::json j;
  j["scenario"] = scenarioJson(sc);
  addPlugins(j);
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepParameter& a : sweep.axes) axes.push_back({{"path", a.path}, {"values", a.values}});
  std::size_t failed = 0;
  for (const SweepPoint& p : sweep.points) failed += isOkOutcome(p.outcome) ? 0 : 1;
  j["sweep"] = {{"axes", axes},
                {"metrics", sweep.metrics},
                {"points", sweep.points.size()},
                {"failed_points", failed},
                {"threads", sweep.threads},
                {"seconds", sweep.seconds},
                {"file", files::kSweep}};
  if (!sweep.variants.empty()) j["sweep"]["variants"] = sweep.variants;
  j["base"] = configJson(sc);
  j["expectations"] = expectationsJson(expectations);
  j["units"] = "SI, angles in radians";
  writeFileAtomically((std::filesystem::path(dir) / files::kSummary).string(), j.dump(2) + "\n");
}

}  // namespace vppsim
