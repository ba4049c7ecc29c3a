#include "io/results.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace vppsim {
namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// JSON has no NaN: an unavailable number is null.
nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string apexCsv(const RunResult& r) {
  std::ostringstream os;
  os << "hop,t,y,phi,vx,phidot,gamma,rest_length\n";
  for (const auto& a : r.apexes)
    os << a.hop << ',' << num(a.t) << ',' << num(a.state.y) << ',' << num(a.state.phi) << ','
       << num(a.state.vx) << ',' << num(a.state.phidot) << ',' << num(a.gamma) << ','
       << num(a.rest_length) << '\n';
  return os.str();
}

std::string eventsCsv(const RunResult& r) {
  std::ostringstream os;
  os << "t,event,hop\n";
  for (const auto& e : r.events) os << num(e.t) << ',' << e.event << ',' << e.hop << '\n';
  return os.str();
}

std::string trajectoryCsv(const RunResult& r) {
  std::ostringstream os;
  os << "t,phase,x,y,phi,vx,vy,phidot,leg_length,leg_angle,leg_force,hip_torque,grf_x,grf_y,"
        "foot_x,rest_length,vpp_angle,energy\n";
  for (const auto& s : r.trajectory)
    os << num(s.t) << ',' << phaseName(s.phase) << ',' << num(s.x) << ',' << num(s.y) << ','
       << num(s.phi) << ',' << num(s.vx) << ',' << num(s.vy) << ',' << num(s.phidot) << ','
       << num(s.leg_length) << ',' << num(s.leg_angle) << ',' << num(s.leg_force) << ','
       << num(s.hip_torque) << ',' << num(s.grf_x) << ',' << num(s.grf_y) << ','
       << num(s.foot_x) << ',' << num(s.rest_length) << ',' << num(s.vpp_angle) << ','
       << num(s.energy) << '\n';
  return os.str();
}

nlohmann::json lawJson(const LawChoice& law) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : law.params) params[name] = jsonNumber(value);
  return {{"law", law.name}, {"params", params}};
}

nlohmann::json summaryJson(const Scenario& sc, const RunResult& r, const Metrics& metrics,
                           const std::vector<ExpectationResult>& expectations) {
  nlohmann::json j;
  j["scenario"] = {{"name", sc.name}, {"file", sc.file}, {"description", sc.description}};
  j["outcome"] = outcomeName(r.outcome);
  j["reason"] = r.reason;
  const ModelParams& p = sc.model;
  j["model"] = {{"type", "tslip"},
                {"trunk", {{"mass", p.trunk.mass}, {"inertia", p.trunk.inertia},
                           {"hip_to_com", p.trunk.hip_to_com}}},
                {"leg", {{"rest_length", p.leg.rest_length}, {"stiffness", p.leg.stiffness},
                         {"relative_stiffness", p.relativeStiffness()},
                         {"damping_ratio", p.leg.damping_ratio}}},
                {"gravity", p.gravity}};
  nlohmann::json control = nlohmann::json::object();
  for (const auto& [slot, law] : sc.control) control[slotName(slot)] = lawJson(law);
  j["control"] = control;
  j["initial_apex"] = {{"y", sc.initial.y}, {"phi", sc.initial.phi}, {"vx", sc.initial.vx},
                       {"phidot", sc.initial.phidot}};
  j["simulate"] = {{"hops", sc.simulate.hops}, {"max_time", sc.simulate.max_time},
                   {"accuracy", sc.simulate.accuracy},
                   {"integrator", integratorName(sc.simulate.integrator)}};
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [name, value] : metrics) m[name] = jsonNumber(value);
  j["metrics"] = m;
  j["integration"] = {{"steps", r.stats.steps}, {"rejected_steps", r.stats.rejected},
                      {"realizations", r.stats.realizations}};
  nlohmann::json ex = nlohmann::json::array();
  for (const auto& e : expectations) ex.push_back({{"passed", e.passed}, {"check", e.description}});
  j["expectations"] = ex;
  j["units"] = "SI, angles in radians";
  return j;
}

std::string plotScript(const Scenario& sc, bool have_trajectory) {
  std::ostringstream g;
  g << "set datafile separator ','\n"
       "set terminal pngcairo size 1000,700 font ',10'\n"
       "set key autotitle columnhead\nset grid\n"
       "d = 180.0 / pi\n";
  const std::string title = sc.name;
  if (have_trajectory) {
    g << "set output 'time_response.png'\n"
         "set multiplot layout 2,2 title '"
      << title
      << " — time response'\n"
         "set xlabel 't (s)'\n"
         "set ylabel 'trunk angle {/Symbol f} (deg)'\n"
         "plot 'trajectory.csv' using 1:($5*d) with lines title 'trunk angle'\n"
         "set ylabel 'trunk rate (deg/s)'\n"
         "plot 'trajectory.csv' using 1:($8*d) with lines title 'trunk rate'\n"
         "set ylabel 'forward speed v_x (m/s)'\n"
         "plot 'trajectory.csv' using 1:6 with lines title 'v_x'\n"
         "set ylabel 'CoM height y (m)'\n"
         "plot 'trajectory.csv' using 1:4 with lines title 'y'\n"
         "unset multiplot\n";
  }
  g << "set output 'apex_sequence.png'\n"
       "set multiplot layout 2,2 title '"
    << title
    << " — apex states per hop'\n"
       "set xlabel 'hop'\n"
       "set ylabel 'apex height y (m)'\n"
       "plot 'apex.csv' using 1:3 with linespoints title 'y'\n"
       "set ylabel 'trunk angle {/Symbol f} (deg)'\n"
       "plot 'apex.csv' using 1:($4*d) with linespoints title '{/Symbol f}'\n"
       "set ylabel 'forward speed v_x (m/s)'\n"
       "plot 'apex.csv' using 1:5 with linespoints title 'v_x'\n"
       "set ylabel 'trunk rate (deg/s)'\n"
       "plot 'apex.csv' using 1:($6*d) with linespoints title 'trunk rate'\n"
       "unset multiplot\n";
  return g.str();
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::vector<ExpectationResult> evaluateExpectations(const Scenario& sc, const RunResult& r,
                                                    const Metrics& metrics) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : sc.expects) {
    ExpectationResult out;
    std::ostringstream d;
    if (e.kind == "outcome") {
      out.passed = e.outcome == outcomeName(r.outcome);
      d << "outcome = " << outcomeName(r.outcome) << ", expected " << e.outcome;
      if (!out.passed && !r.reason.empty()) d << " (" << r.reason << ")";
    } else if (e.kind == "settling_time") {
      const double t = settlingTime(r.apexes, settlingSignalFromName(e.signal), e.fraction);
      out.passed = std::isfinite(t) && t <= e.below && t >= e.above;
      d << "settling_time(" << e.signal << ", " << e.fraction << ") = "
        << (std::isfinite(t) ? num(t) + " s" : std::string("not settled by the end of the run"))
        << ", expected in [" << e.above << ", " << e.below << "] s";
    } else {
      // The reader admits only names from metricNames().
      const double v = metrics.at(e.metric);
      if (e.kind == "near") {
        out.passed = std::fabs(v - e.value) <= e.tolerance;
        d << e.metric << " = " << num(v) << ", expected " << num(e.value) << " +- " << num(e.tolerance);
      } else if (e.kind == "less") {
        out.passed = v < e.value;
        d << e.metric << " = " << num(v) << ", expected < " << num(e.value);
      } else {
        out.passed = v > e.value;
        d << e.metric << " = " << num(v) << ", expected > " << num(e.value);
      }
    }
    out.description = d.str();
    results.push_back(out);
  }
  return results;
}

void writeRunOutputs(const std::string& dir, const Scenario& sc, const RunResult& r,
                     const Metrics& metrics, const std::vector<ExpectationResult>& expectations) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path d(dir);
  writeFileAtomically((d / "apex.csv").string(), apexCsv(r));
  writeFileAtomically((d / "events.csv").string(), eventsCsv(r));
  if (!r.trajectory.empty()) writeFileAtomically((d / "trajectory.csv").string(), trajectoryCsv(r));
  writeFileAtomically((d / "summary.json").string(),
                      summaryJson(sc, r, metrics, expectations).dump(2) + "\n");
}

std::string writePlots(const std::string& dir, const Scenario& sc) {
  const std::filesystem::path d(dir);
  const bool have_trajectory = std::filesystem::exists(d / "trajectory.csv");
  writeFileAtomically((d / "plots.gp").string(), plotScript(sc, have_trajectory));
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "gnuplot not found: no plots (tools/install-deps.sh installs it)";
  const std::string cmd = "cd '" + dir + "' && gnuplot plots.gp 2>gnuplot.log";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed; see " + (d / "gnuplot.log").string();
  std::filesystem::remove(d / "gnuplot.log");
  return "";
}

std::string summaryText(const Scenario& sc, const RunResult& r, const Metrics& m) {
  std::ostringstream os;
  os.precision(6);
  const int hops = static_cast<int>(m.at("hops"));
  os << "scenario  " << sc.name << (sc.description.empty() ? "" : " — " + sc.description) << "\n";
  os << "outcome   " << outcomeName(r.outcome) << (r.reason.empty() ? "" : " (" + r.reason + ")")
     << "\n";
  os << "hops      " << hops << " in " << r.t_end << " s, " << m.at("steps_per_hop")
     << " integration steps per hop\n";
  if (!r.apexes.empty()) {
    const ApexState& a = r.apexes.front().state;
    const ApexState& f = r.apexes.back().state;
    os << "apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]\n";
    char line[160];
    std::snprintf(line, sizeof line, "  first   %-10.5f %-11.4f %-11.5f %-11.4f\n", a.y,
                  a.phi * 180 / kPi, a.vx, a.phidot * 180 / kPi);
    os << line;
    std::snprintf(line, sizeof line, "  last    %-10.5f %-11.4f %-11.5f %-11.4f\n", f.y,
                  f.phi * 180 / kPi, f.vx, f.phidot * 180 / kPi);
    os << line;
  }
  auto settle = [&](const char* name) {
    const double t = m.at(std::string("settling_time.") + name);
    return std::isfinite(t) ? num(std::round(t * 1000) / 1000) + " s" : std::string("not settled");
  };
  os << "settling  (5 % of the initial deviation, at apexes) trunk angle " << settle("trunk_angle")
     << ", vx " << settle("vx") << ", trunk rate " << settle("trunk_rate") << "\n";
  return os.str();
}

}  // namespace vppsim
