#include "output/sweep_output.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "output/output_files.h"
#include "output/output_folder.h"
#include "output/results.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kDegPerRad = 180.0 / kPi;

std::string num(double v) { return formatNumber(v); }

// gnuplot data: a value that cannot be placed on an axis or a colour scale
// (failed point, undefined, infinite) is NaN, which gnuplot leaves out.
std::string plotNum(double v) { return std::isfinite(v) ? num(v) : "NaN"; }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

void validate(const SweepResult& r) {
  if (r.axes.empty()) throw std::invalid_argument("sweep result: no axis");
  std::size_t count = 1;
  for (const SweepParameter& a : r.axes) {
    if (a.values.empty()) throw std::invalid_argument("sweep result: axis '" + a.path + "' has no values");
    count *= a.values.size();
  }
  if (r.points.size() != count)
    throw std::invalid_argument("sweep result: " + std::to_string(r.points.size()) +
                                " points for a grid of " + std::to_string(count));
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const SweepPoint& p = r.points[i];
    const std::string where = "sweep result: point " + std::to_string(i);
    if (p.values.size() != r.axes.size())
      throw std::invalid_argument(where + " has " + std::to_string(p.values.size()) + " values for " +
                                  std::to_string(r.axes.size()) + " axes");
    // Grid order, first axis slowest: the last axis is the fastest digit.
    std::size_t rest = i;
    for (std::size_t a = r.axes.size(); a-- > 0;) {
      const std::vector<double>& values = r.axes[a].values;
      const double expected = values[rest % values.size()];
      rest /= values.size();
      if (!(p.values[a] == expected))
        throw std::invalid_argument(where + ": " + r.axes[a].path + " = " + num(p.values[a]) +
                                    ", grid order needs " + num(expected));
    }
    if (p.outcome.empty()) throw std::invalid_argument(where + " has no outcome");
    if (!isOkOutcome(p.outcome)) continue;
    for (const std::string& m : r.metrics)
      if (p.metrics.count(m) == 0)
        throw std::invalid_argument(where + " is ok but has no metric '" + m + "'");
  }
}

bool isAngleMetric(const std::string& m) {
  return m == "dphi_max" || m == "final_apex.phi" || m == "max_trunk_deviation";
}
bool isAngleRateMetric(const std::string& m) { return m == "dphidot_max" || m == "final_apex.phidot"; }

double metricScale(const std::string& m) {
  return isAngleMetric(m) || isAngleRateMetric(m) ? kDegPerRad : 1.0;
}

std::string metricTitle(const std::string& m) {
  if (m == "lambda_max" || m == "hops" || m == "steps_per_hop") return m + " (-)";
  if (m == "dvx_max" || m == "final_apex.vx") return m + " (m/s)";
  if (m == "final_apex.y") return m + " (m)";
  if (isAngleMetric(m)) return m + " (deg)";
  if (isAngleRateMetric(m)) return m + " (deg/s)";
  if (m.rfind("settling_time.", 0) == 0 || m == "t_end" || m == "mean_hop_period") return m + " (s)";
  return m;
}

std::string fileStem(const std::string& m) {
  if (m.empty()) throw std::invalid_argument("sweep result: empty metric name");
  std::string s;
  for (char c : m) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    if (!ok)
      throw std::invalid_argument("sweep result: metric name '" + m +
                                  "' is not made of letters, digits, '_' and '.'");
    s += c == '.' ? '_' : c;
  }
  return s;
}

double axisShown(const SweepParameter& a, double v) { return a.angle ? v * kDegPerRad : v; }
std::string axisLabel(const SweepParameter& a) { return a.path + (a.angle ? " (deg)" : ""); }

// The value plotted for metric m at point p: NaN for a failed point.
double shown(const SweepPoint& p, const std::string& m) {
  if (!isOkOutcome(p.outcome)) return std::nan("");
  return p.metrics.at(m) * metricScale(m);
}

std::string gridData(const SweepResult& r, const std::string& m) {
  const SweepParameter& ax = r.axes[0];
  const SweepParameter& ay = r.axes[1];
  std::ostringstream os;
  for (std::size_t i = 0; i < ax.values.size(); ++i) {
    for (std::size_t j = 0; j < ay.values.size(); ++j)
      os << plotNum(axisShown(ax, ax.values[i])) << ' ' << plotNum(axisShown(ay, ay.values[j])) << ' '
         << plotNum(shown(r.points[i * ay.values.size() + j], m)) << '\n';
    os << '\n';
  }
  return os.str();
}

std::string lineData(const SweepResult& r, const std::string& m) {
  const SweepParameter& ax = r.axes[0];
  std::ostringstream os;
  for (std::size_t i = 0; i < ax.values.size(); ++i)
    os << plotNum(axisShown(ax, ax.values[i])) << ' ' << plotNum(shown(r.points[i], m)) << '\n';
  return os.str();
}

std::string heatMapScript(const SweepResult& r, const std::string& m, const std::string& data,
                          const std::string& png) {
  std::ostringstream g;
  g << "reset\n"
       "set terminal pngcairo size 900,700 noenhanced font ',10'\n"
       "set output "
    << gpString(png) << "\nset view map\nset pm3d at b\nunset surface\nunset key\n"
    << "set autoscale xfix\nset autoscale yfix\n"
    << "set xlabel " << gpString(axisLabel(r.axes[0])) << "\nset ylabel " << gpString(axisLabel(r.axes[1]))
    << "\n";
  if (m == "lambda_max") {
    // The contour is drawn on |lambda_max| so that it is the unit-circle
    // boundary whatever the sign of the dominant eigenvalue.
    g << "set title " << gpString(metricTitle(m) + ", black line: |lambda_max| = 1") << "\n"
      << "set contour base\nset cntrparam levels discrete 1\nset cntrlabel onecolor\n"
      << "splot " << gpString(data) << " using 1:2:3 with pm3d nocontour, \\\n      " << gpString(data)
      << " using 1:2:(abs($3)) with lines lw 2 lc rgb 'black' nosurface\n";
  } else {
    g << "set title " << gpString(metricTitle(m)) << "\n"
      << "splot " << gpString(data) << " using 1:2:3 with pm3d\n";
  }
  return g.str();
}

std::string lineScript(const SweepResult& r, const std::string& m, const std::string& data,
                       const std::string& png) {
  std::ostringstream g;
  g << "reset\n"
       "set terminal pngcairo size 900,600 noenhanced font ',10'\n"
       "set output "
    << gpString(png) << "\nset grid\nunset key\n"
    << "set xlabel " << gpString(axisLabel(r.axes[0])) << "\nset ylabel " << gpString(metricTitle(m))
    << "\nset title " << gpString(metricTitle(m)) << "\n"
    << "plot " << gpString(data) << " using 1:2 with linespoints pt 7\n";
  return g.str();
}
}  // namespace

std::string sweepCsv(const SweepResult& r) {
  validate(r);
  std::ostringstream os;
  for (const SweepParameter& a : r.axes) os << csvField(a.path) << ',';
  os << "outcome";
  for (const std::string& m : r.metrics) os << ',' << csvField(m);
  os << ",reason\n";
  for (const SweepPoint& p : r.points) {
    for (double v : p.values) os << num(v) << ',';
    os << csvField(p.outcome);
    const bool ok = isOkOutcome(p.outcome);
    for (const std::string& m : r.metrics) os << ',' << (ok ? num(p.metrics.at(m)) : "");
    os << ',' << csvField(p.reason) << '\n';
  }
  return os.str();
}

void writeSweepCsv(const std::string& dir, const SweepResult& r) {
  const std::string text = sweepCsv(r);
  createFolder(dir);
  writeFileAtomically((std::filesystem::path(dir) / files::kSweep).string(), text);
}

std::string writeSweepPlots(const std::string& dir, const SweepResult& r, const std::string& shown_dir) {
  validate(r);
  std::vector<std::string> stems;
  for (const std::string& m : r.metrics) stems.push_back(fileStem(m));
  if (r.axes.size() > 2)
    return "no plots for a sweep over " + std::to_string(r.axes.size()) +
           " axes: plots are drawn for 1 or 2 axes; sweep.csv has every point";
  const bool heat = r.axes.size() == 2;
  if (heat && (r.axes[0].values.size() < 2 || r.axes[1].values.size() < 2))
    return "no plots: a heat map needs at least 2 values on each axis";

  createFolder(dir);
  const std::filesystem::path d(dir);
  std::string script;
  std::vector<std::string> outputs;
  std::string skipped;
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {
    const std::string& m = r.metrics[k];
    bool any = false;
    for (const SweepPoint& p : r.points) any = any || std::isfinite(shown(p, m));
    // gnuplot stops the whole script at a plot with no defined point.
    if (!any) {
      skipped += (skipped.empty() ? "" : ", ") + m;
      continue;
    }
    const std::string data = (heat ? "sweep_grid_" : "sweep_line_") + stems[k] + ".dat";
    const std::string png = "sweep_" + stems[k] + ".png";
    writeFileAtomically((d / data).string(), heat ? gridData(r, m) : lineData(r, m));
    outputs.push_back(png);
    script +=
        heat ? heatMapScript(r, m, data, plotTemporary(png)) : lineScript(r, m, data, plotTemporary(png));
  }
  const std::string note = skipped.empty() ? "" : "no plot for " + skipped + ": no point has a value";
  if (script.empty()) return note;
  const std::string problem = runGnuplot(dir, files::kSweepPlotScript, script, outputs, shown_dir);
  return problem.empty() ? note : problem;
}

}  // namespace vppsim
