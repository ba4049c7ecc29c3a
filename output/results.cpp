#include "output/results.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "output/output_folder.h"
#include "scenario/text_rules.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

std::string num(double v) { return formatNumber(v); }

// JSON has no NaN: an unavailable number is null.
nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// TSLIP: hop,t,y,phi,vx,phidot,gamma,rest_length; XTSLIP adds the leg's
// apex angle and rate, and the energy the touchdown impact removed.
std::string apexCsv(const RunResult& r, ModelType type) {
  const bool leg = type == ModelType::Xtslip;
  std::ostringstream os;
  os << "hop,t,y,phi,vx,phidot," << (leg ? "phi_leg,phi_leg_rate," : "") << "gamma,rest_length"
     << (leg ? ",impact_loss" : "") << "\n";
  for (const auto& a : r.apexes) {
    os << a.hop << ',' << num(a.t) << ',' << num(a.state.y) << ',' << num(a.state.phi) << ','
       << num(a.state.vx) << ',' << num(a.state.phidot) << ',';
    if (leg) os << num(a.state.phi_leg) << ',' << num(a.state.phi_leg_rate) << ',';
    os << num(a.gamma) << ',' << num(a.rest_length);
    if (leg) os << ',' << num(a.impact_loss);
    os << '\n';
  }
  return os.str();
}

std::string eventsCsv(const RunResult& r) {
  std::ostringstream os;
  os << "t,event,hop\n";
  for (const auto& e : r.events) os << num(e.t) << ',' << e.event << ',' << e.hop << '\n';
  return os.str();
}

const char* const kTrajectoryHeader =
    "t,phase,x,y,phi,vx,vy,phidot,leg_length,leg_angle,leg_force,hip_torque,grf_x,grf_y,"
    "foot_x,rest_length,vpp_angle,energy\n";

void trajectoryRow(std::ostream& os, const TrajectorySample& s) {
  os << num(s.t) << ',' << phaseName(s.phase) << ',' << num(s.x) << ',' << num(s.y) << ',' << num(s.phi)
     << ',' << num(s.vx) << ',' << num(s.vy) << ',' << num(s.phidot) << ',' << num(s.leg_length) << ','
     << num(s.leg_angle) << ',' << num(s.leg_force) << ',' << num(s.hip_torque) << ',' << num(s.grf_x) << ','
     << num(s.grf_y) << ',' << num(s.foot_x) << ',' << num(s.rest_length) << ',' << num(s.vpp_angle) << ','
     << num(s.energy) << '\n';
}

std::string trajectoryCsv(const RunResult& r) {
  std::ostringstream os;
  os << kTrajectoryHeader;
  for (const auto& s : r.trajectory) trajectoryRow(os, s);
  return os.str();
}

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
                   {"integrator", integratorName(sc.simulate.integrator)}};
  return j;
}

// One run's part of summary.json: outcome, configuration, metrics, analyses.
nlohmann::json runJson(const StudyRun& run) {
  nlohmann::json j = configJson(run.scenario);
  j["outcome"] = run.outcome();
  j["reason"] = run.reason();
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [name, value] : run.metrics) m[name] = jsonNumber(value);
  j["metrics"] = m;
  if (run.simulated)
    j["integration"] = {{"steps", run.run.stats.steps},
                        {"rejected_steps", run.run.stats.rejected},
                        {"realizations", run.run.stats.realizations}};
  if (run.lqr) j["lqr"] = lqrJson(*run.lqr);
  if (run.stability) j["stability"] = stabilityJson(*run.stability);
  if (run.robustness) j["robustness"] = robustnessJson(*run.robustness);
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

// The run an expectation checks: its variant's, or the only one.
const StudyRun& runFor(const Expectation& e, const std::vector<StudyRun>& runs) {
  if (!e.variant.empty())
    for (const StudyRun& r : runs)
      if (r.name == e.variant) return r;
  return runs.front();
}

// near / less / greater against a value; false for an undefined value.
bool compare(const Expectation& e, double v, std::ostringstream& d) {
  if (e.kind == "near") {
    d << e.metric << " = " << num(v) << ", expected " << num(e.value) << " +- " << num(e.tolerance);
    return std::fabs(v - e.value) <= e.tolerance;
  }
  if (e.kind == "less") {
    d << e.metric << " = " << num(v) << ", expected < " << num(e.value);
    return v < e.value;
  }
  d << e.metric << " = " << num(v) << ", expected > " << num(e.value);
  return v > e.value;
}

std::string apexPlotScript(const Scenario& sc, const std::vector<StudyRun>& runs, bool compare_runs,
                           std::vector<std::string>& outputs) {
  std::ostringstream g;
  const auto output = [&](const std::string& file) {
    outputs.push_back(file);
    return "set output " + gpString(plotTemporary(file)) + "\n";
  };
  g << "set datafile separator ','\n"
       "set terminal pngcairo size 1200,800 font ',10'\n"
       "set grid\nset key top right\n"
       "d = 180.0 / pi\n";
  // (file, title) per curve
  std::vector<std::pair<std::string, std::string>> sources;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string folder = compare_runs ? variantFolder(k, runs[k].name) + "/" : "";
    sources.push_back({folder, compare_runs ? runs[k].name : sc.name});
  }
  const auto panel = [&](const std::string& file, const std::string& using_, const char* style,
                         const std::string& ylabel) {
    g << "set ylabel " << gpString(ylabel) << "\nplot ";
    for (std::size_t k = 0; k < sources.size(); ++k)
      g << (k ? ", " : "") << gpString(sources[k].first + file) << " using " << using_ << " with " << style
        << " title " << gpString(sources[k].second);
    g << "\n";
  };
  const std::string& title = sc.name;
  // The apex height settles at the top of its panel: its key goes below.
  const auto height_panel = [&](const std::string& using_, const char* style) {
    g << "set key bottom right\n";
    panel("apex.csv", using_, style, "apex height y (m)");
    g << "set key top right\n";
  };
  bool have_trajectory = true;
  for (const StudyRun& r : runs) have_trajectory = have_trajectory && r.run.trajectory_samples > 0;
  // XTSLIP's leg is a body with its own angle: its panels are added (apex.csv
  // has phi_leg and phi_leg_rate in columns 7 and 8 only for XTSLIP).
  bool xtslip = true;
  for (const StudyRun& r : runs) xtslip = xtslip && r.scenario.model.type == ModelType::Xtslip;
  const char* const layout = xtslip ? "3,2" : "2,2";
  // Three rows of panels get the height of two rows at 800 px.
  if (xtslip) g << "set terminal pngcairo size 1200,1150 font ',10'\n";
  if (have_trajectory) {
    g << output("time_response.png") << "set multiplot layout " << layout << " title "
      << gpString(title + " — time response") << "\nset xlabel 't (s)'\n";
    panel("trajectory.csv", "1:($5*d)", "lines", "trunk angle {/Symbol f} (deg)");
    panel("trajectory.csv", "1:($8*d)", "lines", "trunk rate d{/Symbol f}/dt (deg/s)");
    panel("trajectory.csv", "1:6", "lines", "forward speed v_x (m/s)");
    height_panel("2:3", "linespoints pt 7 ps 0.3");
    if (xtslip) {
      panel("trajectory.csv", "1:($10*d)", "lines", "leg angle {/Symbol f}_l (deg)");
      panel("trajectory.csv", "1:(($10-$5)*d)", "lines",
            "hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)");
    }
    g << "unset multiplot\n";
  }
  g << output("apex_sequence.png") << "set multiplot layout " << layout << " title "
    << gpString(title + " — apex states per hop") << "\nset xlabel 'hop'\n";
  height_panel("1:3", "linespoints pt 7 ps 0.4");
  panel("apex.csv", "1:($4*d)", "linespoints pt 7 ps 0.4", "trunk angle {/Symbol f} (deg)");
  panel("apex.csv", "1:5", "linespoints pt 7 ps 0.4", "forward speed v_x (m/s)");
  panel("apex.csv", "1:($6*d)", "linespoints pt 7 ps 0.4", "trunk rate d{/Symbol f}/dt (deg/s)");
  if (xtslip) {
    panel("apex.csv", "1:($7*d)", "linespoints pt 7 ps 0.4", "leg angle {/Symbol f}_l (deg)");
    panel("apex.csv", "1:($8*d)", "linespoints pt 7 ps 0.4", "leg rate d{/Symbol f}_l/dt (deg/s)");
  }
  g << "unset multiplot\n";
  if (xtslip) g << "set terminal pngcairo size 1200,800 font ',10'\n";
  if (have_trajectory) {
    // [P2] Fig. 4: hip torque against the hip angle psi = phi_l - phi, stance only.
    g << "stance(c) = strcol(2)[1:6] eq 'stance' ? c : NaN\n"
      << output("hip_torque_angle.png")
      << "unset multiplot\nset key top left\n"
         "set title "
      << gpString(title + " — hip torque against hip angle, stance")
      << "\n"
         "set xlabel 'hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)'\n";
    g << "set ylabel 'hip torque (N m)'\nplot ";
    for (std::size_t k = 0; k < sources.size(); ++k)
      g << (k ? ", " : "") << gpString(sources[k].first + "trajectory.csv") << " using "
        << "(stance(($10-$5)*d)):(stance($12)) with lines title " << gpString(sources[k].second);
    g << "\n";
    // [P2] Fig. 3: trunk angle and hip torque over the last whole gait cycle
    // (apex to apex), its time normalised to 1.
    g << output("gait_cycle.png") << "unset title\nset multiplot layout 2,1 title "
      << gpString(title + " — last gait cycle, apex to apex")
      << "\nset key top right\nset xlabel 'gait cycle (normalised time)'\n";
    const auto cycle = [&](const char* column, const char* ylabel) {
      g << "set ylabel " << gpString(ylabel) << "\nplot ";
      bool first = true;
      for (std::size_t k = 0; k < sources.size(); ++k) {
        const std::vector<ApexRecord>& apexes = runs[k].run.apexes;
        if (apexes.size() < 2) continue;
        const double t0 = apexes[apexes.size() - 2].t, t1 = apexes.back().t;
        g << (first ? "" : ", ") << gpString(sources[k].first + "trajectory.csv") << " using "
          << "(($1 >= " << num(t0) << " && $1 <= " << num(t1) << ") ? ($1 - " << num(t0) << ") / "
          << num(t1 - t0) << " : NaN):" << column << " with lines title " << gpString(sources[k].second);
        first = false;
      }
      if (first) g << "NaN notitle";
      g << "\n";
    };
    cycle("($5*d)", "trunk angle {/Symbol f} (deg)");
    cycle("12", "hip torque (N m)");
    g << "unset multiplot\n";
    // [P2] Fig. 5: GRF vectors from the centre of pressure in the CoM-centred
    // trunk frame (forward = -across, up = along), 1 kN drawn as 0.4 m, and
    // the estimated VPP.
    g << output("grf_vpp.png")
      << "set size ratio -1\nset key top right\n"
         "set title "
      << gpString(title + " — GRF in the CoM-centred trunk frame (1 kN = 0.4 m)")
      << "\n"
         "set xlabel 'forward (m)'\nset ylabel 'along the trunk (m)'\nsc = 0.4 / 1000\n"
         // centre of pressure relative to the CoM, and the trunk angle's sine and cosine
         "cx(u) = column(15) - column(3)\ncy(u) = -column(4)\n"
         "sn(u) = sin(column(5))\ncs(u) = cos(column(5))\n";
    g << "plot ";
    for (std::size_t k = 0; k < sources.size(); ++k) {
      g << (k ? ", " : "") << gpString(sources[k].first + "trajectory.csv") << " every 10 using "
        << "(stance(cx(0)*sn(0) - cy(0)*cs(0))):(stance(cx(0)*cs(0) + cy(0)*sn(0))):"
        << "(stance(sc*($13*sn(0) - $14*cs(0)))):(stance(sc*($13*cs(0) + $14*sn(0)))) "
        << "with vectors nohead lw 0.5 title " << gpString(sources[k].second);
      const auto& v = runs[k].vpp_estimate;
      if (v && v->ok)
        g << ", '+' using (" << -v->across << "):(" << v->along
          << ") every ::0::0 with points pt 7 ps 1.5 title " << gpString("VPP " + sources[k].second);
    }
    g << "\nset size noratio\n";
  }
  return g.str();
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
  writeFileAtomically((d / "apex.csv").string(), apexCsv(r, type));
  writeFileAtomically((d / "events.csv").string(), eventsCsv(r));
  if (!r.trajectory.empty()) writeFileAtomically((d / "trajectory.csv").string(), trajectoryCsv(r));
}
}  // namespace

TrajectoryCsvWriter::TrajectoryCsvWriter(std::string path) : path_(std::move(path)) {}
TrajectoryCsvWriter::~TrajectoryCsvWriter() = default;

void TrajectoryCsvWriter::add(const TrajectorySample& sample) {
  if (!out_) {
    out_ = std::make_unique<NewFileWriter>(path_);
    out_->write(kTrajectoryHeader);
  }
  std::ostringstream row;
  trajectoryRow(row, sample);
  out_->write(row.str());
}

void TrajectoryCsvWriter::close() {
  if (out_) out_->close();
}

TrajectorySinks trajectoryCsvSinks(const std::string& folder) {
  return [folder](std::optional<std::size_t> variant, const std::string& variant_name) {
    const std::filesystem::path dir =
        variant ? std::filesystem::path(folder) / variantFolder(*variant, variant_name) : std::filesystem::path(folder);
    createFolder(dir.string());
    return std::make_unique<TrajectoryCsvWriter>((dir / "trajectory.csv").string());
  };
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  writeNewFile(tmp, text);
  std::filesystem::rename(tmp, path);
}

std::vector<ExpectationResult> evaluateExpectations(const Scenario& sc, const std::vector<StudyRun>& runs) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : sc.expects) {
    const StudyRun& run = runFor(e, runs);
    ExpectationResult out;
    std::ostringstream d;
    if (!e.variant.empty()) d << "[" << e.variant << "] ";
    if (e.kind == "outcome") {
      // <expect outcome="..."> of a comparison holds for every variant.
      out.passed = true;
      for (const StudyRun& r : runs) {
        const bool ok = e.outcome == r.outcome();
        out.passed = out.passed && ok;
        d << (&r == &runs.front() ? "" : "; ") << (runs.size() > 1 ? "[" + r.name + "] " : "")
          << "outcome = " << r.outcome() << ", expected " << e.outcome;
        if (!ok && !r.reason().empty()) d << " (" << r.reason() << ")";
      }
    } else if (e.kind == "settling_time") {
      const double t = settlingTime(run.run.apexes, settlingSignalFromName(e.signal), e.fraction);
      out.passed = std::isfinite(t) && t <= e.below && t >= e.above;
      d << "settling_time(" << e.signal << ", " << e.fraction
        << ") = " << (std::isfinite(t) ? num(t) + " s" : std::string("not settled by the end of the run"))
        << ", expected in [" << e.above << ", " << e.below << "] s";
    } else {
      // The reader admits only names from allMetricNames(); a metric of an
      // analysis the scenario did not ask for is NaN and fails.
      out.passed = compare(e, run.metrics.at(e.metric), d);
    }
    out.description = d.str();
    results.push_back(out);
  }
  return results;
}

std::vector<ExpectationResult> evaluateSweepExpectations(const Scenario& sc, const SweepResult& sweep) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : sc.expects) {
    ExpectationResult out;
    std::ostringstream d;
    if (e.at_all) {
      out.passed = true;
      std::size_t bad = 0;
      std::ostringstream first;
      for (const SweepPoint& p : sweep.points) {
        std::ostringstream one;
        const bool ok = compare(e, p.metrics.count(e.metric) ? p.metrics.at(e.metric) : std::nan(""), one);
        if (!ok && bad++ == 0) {
          first << one.str() << " at";
          for (std::size_t a = 0; a < sweep.axes.size(); ++a)
            first << ' ' << sweep.axes[a].path << '=' << num(p.values[a]);
        }
        out.passed = out.passed && ok;
      }
      d << e.metric << " at all " << sweep.points.size() << " grid points: "
        << (bad ? std::to_string(bad) + " fail, first: " + first.str() : std::string("all pass"));
    } else if (e.at_point < 0) {
      out.passed = false;
      d << e.metric << " at " << e.at << ": the grid has no such point";
    } else {
      const SweepPoint& p = sweep.points.at(static_cast<std::size_t>(e.at_point));
      out.passed = compare(e, p.metrics.count(e.metric) ? p.metrics.at(e.metric) : std::nan(""), d);
      d << " at " << e.at;
      if (p.outcome != "ok") d << " (point " << p.outcome << ": " << p.reason << ")";
    }
    out.description = d.str();
    results.push_back(out);
  }
  return results;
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
  return "variants/" + std::to_string(k + 1) + (slug.empty() ? "" : "-" + slug);
}

void writeStudyOutputs(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs,
                       const std::vector<ExpectationResult>& expectations) {
  const std::filesystem::path d(dir);
  createFolder(d.string());
  nlohmann::json j;
  j["scenario"] = scenarioJson(sc);
  if (sc.variants.empty()) {
    const StudyRun& run = runs.front();
    if (run.simulated) writeRunFiles(d, run.run, run.scenario.model.type);
    const nlohmann::json one = runJson(run);
    for (const auto& [key, value] : one.items()) j[key] = value;
  } else {
    nlohmann::json variants = nlohmann::json::array();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string folder = variantFolder(k, runs[k].name);
      if (runs[k].simulated) writeRunFiles(d / folder, runs[k].run, runs[k].scenario.model.type);
      nlohmann::json v = runJson(runs[k]);
      v["name"] = runs[k].name;
      v["folder"] = folder;
      variants.push_back(v);
    }
    j["variants"] = variants;
    writeFileAtomically((d / "compare.csv").string(), compareCsv(runs));
  }
  j["expectations"] = expectationsJson(expectations);
  j["units"] = "SI, angles in radians";
  writeFileAtomically((d / "summary.json").string(), j.dump(2) + "\n");
}

void writeSweepSummary(const std::string& dir, const Scenario& sc, const SweepResult& sweep,
                       const std::vector<ExpectationResult>& expectations) {
  nlohmann::json j;
  j["scenario"] = scenarioJson(sc);
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepParameter& a : sweep.axes) axes.push_back({{"path", a.path}, {"values", a.values}});
  std::size_t failed = 0;
  for (const SweepPoint& p : sweep.points) failed += p.outcome == "ok" ? 0 : 1;
  j["sweep"] = {{"axes", axes},
                {"metrics", sweep.metrics},
                {"points", sweep.points.size()},
                {"failed_points", failed},
                {"threads", sweep.threads},
                {"seconds", sweep.seconds},
                {"file", "sweep.csv"}};
  j["base"] = configJson(sc);
  j["expectations"] = expectationsJson(expectations);
  j["units"] = "SI, angles in radians";
  writeFileAtomically((std::filesystem::path(dir) / "summary.json").string(), j.dump(2) + "\n");
}

std::string gpString(const std::string& s) {
  // Inside '...' gnuplot expands nothing (no backquotes, no escapes); only a
  // line break ends the string, and with it the command: text from a file
  // could then run system(). So every control character, and every byte of
  // text that is not UTF-8, becomes '?'.
  const bool utf8 = isValidUtf8(s);
  std::string q = "'";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const bool c1 = c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7F || (c >= 0x80 && !utf8)) {
      q += '?';
    } else if (c1) {
      q += '?';
      ++i;
    } else {
      if (c == '\'') q += '\'';
      q += static_cast<char>(c);
    }
  }
  return q + "'";
}

std::string plotTemporary(const std::string& file) { return file + ".tmp"; }

bool gnuplotAvailable() {
  // As posix_spawnp searches: each PATH folder in turn (an empty entry is
  // the current folder).
  const char* path = std::getenv("PATH");
  const std::string folders = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= folders.size();) {
    std::size_t end = folders.find(':', start);
    if (end == std::string::npos) end = folders.size();
    const std::string folder = end == start ? "." : folders.substr(start, end - start);
    if (::access((folder + "/gnuplot").c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

namespace {
// Runs `gnuplot script` with dir as its working directory and its stderr in
// dir/gnuplot.log; true when it exits with status 0. No shell is involved,
// and gnuplot gets the default signal mask and actions (vppsim blocks SIGINT
// and SIGTERM in its own threads: output/output_folder.h).
bool gnuplotSucceeds(const std::string& dir, const std::string& script) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, 2, "gnuplot.log", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW,
                                   0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, reset;
  sigemptyset(&none);
  sigemptyset(&reset);
  for (int sig : {SIGINT, SIGTERM, SIGXFSZ}) sigaddset(&reset, sig);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &reset);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::string program = "gnuplot", argument = script;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}  // namespace

std::string runGnuplot(const std::string& dir, const std::string& name, const std::string& script,
                       const std::vector<std::string>& outputs, const std::string& shown_dir) {
  namespace fs = std::filesystem;
  const fs::path d(dir), shown(shown_dir.empty() ? dir : shown_dir);
  writeFileAtomically((d / name).string(), script);
  if (!gnuplotAvailable()) return "gnuplot not found: no plots (tools/install-deps.sh installs it)";
  const auto removeTemporaries = [&] {
    for (const std::string& f : outputs) fs::remove(d / plotTemporary(f));
  };
  if (!gnuplotSucceeds(dir, name)) {
    removeTemporaries();
    return "gnuplot failed; see " + (shown / "gnuplot.log").string();
  }
  for (const std::string& f : outputs) {
    const fs::path drawn = d / plotTemporary(f);
    if (!fs::exists(drawn) || fs::file_size(drawn) == 0) {
      removeTemporaries();
      return "gnuplot drew no " + (shown / f).string();
    }
  }
  for (const std::string& f : outputs) fs::rename(d / plotTemporary(f), d / f);
  fs::remove(d / "gnuplot.log");
  return "";
}

std::string writePlots(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs,
                       const std::string& shown_dir) {
  bool simulated = true;
  for (const StudyRun& r : runs) simulated = simulated && r.simulated;
  if (!simulated) return "";
  std::vector<std::string> outputs;
  const std::string script = apexPlotScript(sc, runs, !sc.variants.empty(), outputs);
  return runGnuplot(dir, "plots.gp", script, outputs, shown_dir);
}

namespace {
// An apex vector with its component names and units, angles in degrees.
std::string apexText(const std::vector<std::string>& names, const Eigen::VectorXd& x) {
  std::ostringstream os;
  for (std::size_t i = 0; i < names.size() && static_cast<Eigen::Index>(i) < x.size(); ++i) {
    const std::string& n = names[i];
    const bool angle = n == "phi" || n == "phi_leg", rate = n == "phidot" || n == "phi_leg_rate";
    const double v = x[static_cast<Eigen::Index>(i)] * (angle || rate ? 180 / kPi : 1.0);
    char part[80];
    std::snprintf(part, sizeof part, "%s%s %.6g %s", i ? ", " : "", n.c_str(), v,
                  angle      ? "deg"
                  : rate     ? "deg/s"
                  : n == "y" ? "m"
                             : "m/s");
    os << part;
  }
  return os.str();
}

std::string settleText(const Metrics& m, const char* name) {
  const double t = m.at(std::string("settling_time.") + name);
  return std::isfinite(t) ? num(std::round(t * 1000) / 1000) + " s" : std::string("not settled");
}

void runText(std::ostringstream& os, const StudyRun& run) {
  const Metrics& m = run.metrics;
  os << "outcome   " << run.outcome() << (run.reason().empty() ? "" : " (" + run.reason() + ")") << "\n";
  if (run.lqr && run.lqr->ok) {
    const Eigen::MatrixXd& K = run.lqr->lqr.K;
    os << "lqr       K = [";
    for (Eigen::Index i = 0; i < K.cols(); ++i) {
      char value[32];
      std::snprintf(value, sizeof value, "%.6g", K(0, i));
      os << (i ? ", " : "") << value;
    }
    std::string states;
    for (const auto& n : run.lqr->state_names) states += (states.empty() ? "" : ", ") + n;
    char tail[120];
    std::snprintf(tail, sizeof tail, "] on [%s], closed-loop lambda_max %.4f\n", states.c_str(),
                  run.lqr->lqr.closed_loop.lambda_max);
    os << tail;
  }
  if (run.simulated) {
    const RunResult& r = run.run;
    os << "hops      " << static_cast<int>(m.at("hops")) << " in " << r.t_end << " s, "
       << m.at("steps_per_hop") << " integration steps per hop\n";
    if (!r.apexes.empty()) {
      const ApexState& a = r.apexes.front().state;
      const ApexState& f = r.apexes.back().state;
      os << "apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]\n";
      char line[160];
      std::snprintf(line, sizeof line, "  first   %-10.5f %-11.4f %-11.5f %-11.4f\n", a.y, a.phi * 180 / kPi,
                    a.vx, a.phidot * 180 / kPi);
      os << line;
      std::snprintf(line, sizeof line, "  last    %-10.5f %-11.4f %-11.5f %-11.4f\n", f.y, f.phi * 180 / kPi,
                    f.vx, f.phidot * 180 / kPi);
      os << line;
    }
    os << "settling  (5 % of the initial deviation, at apexes) trunk angle " << settleText(m, "trunk_angle")
       << ", vx " << settleText(m, "vx") << ", trunk rate " << settleText(m, "trunk_rate") << "\n";
  }
  if (run.stability) {
    if (run.stability->ok)
      os << "stability lambda_max " << num(run.stability->eigen.lambda_max) << " ("
         << (run.stability->eigen.lambda_max < 1 ? "asymptotically stable" : "not asymptotically stable")
         << "), fixed point residual " << num(run.stability->residual) << "\n"
         << "          at S* = " << apexText(run.stability->components, run.stability->fixed_point) << "\n";
    else
      os << "stability failed: " << run.stability->failure << "\n";
  }
  if (run.vpp_estimate) {
    const VppEstimate& v = *run.vpp_estimate;
    char line[220];
    if (v.ok)
      std::snprintf(line, sizeof line,
                    "vpp       r_VPP %.4f m (along the trunk %.4f m, across %.4f m), GRF lines miss it "
                    "by %.2g m RMS, %.2g m at most, %zu samples\n",
                    v.r_vpp, v.along, v.across, v.rms_miss, v.max_miss, v.samples);
    else
      std::snprintf(line, sizeof line, "vpp       no estimate: %s\n", v.failure.c_str());
    os << line;
  }
  if (run.robustness) {
    const RobustnessResult& r = *run.robustness;
    char line[200];
    std::snprintf(
        line, sizeof line, "robust    dvx_max %.3g m/s%s, dphi_max %.3g deg%s, dphidot_max %.3g deg/s%s\n",
        r.dvx.limit, r.dvx.capped ? " (cap)" : "", r.dphi.limit * 180 / kPi, r.dphi.capped ? " (cap)" : "",
        r.dphidot.limit * 180 / kPi, r.dphidot.capped ? " (cap)" : "");
    os << line;
  }
}
}  // namespace

std::string summaryText(const Scenario& sc, const std::vector<StudyRun>& runs) {
  std::ostringstream os;
  os.precision(6);
  os << "scenario  " << sc.name << (sc.description.empty() ? "" : " — " + sc.description) << "\n";
  if (sc.variants.empty()) {
    runText(os, runs.front());
    return os.str();
  }
  for (const StudyRun& run : runs) {
    os << "\n[" << run.name << "]\n";
    runText(os, run);
  }
  return os.str();
}

}  // namespace vppsim
