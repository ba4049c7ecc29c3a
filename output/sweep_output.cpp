#include "output/sweep_output.h"

#include <algorithm>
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
std::string axisLabel(const SweepParameter& a) {
  if (!a.label.empty()) return a.label;
  return a.path + (a.angle ? " (deg)" : "");
}

// The cell each value of an axis fills on a heat map: from the midpoint to
// the next smaller value to the midpoint to the next larger one; an end cell
// reaches as far out as it reaches in. One cell per grid point, so that a
// colour is a point's value, never an average of neighbours.
std::vector<std::pair<double, double>> cellsOf(const SweepParameter& a) {
  std::vector<double> shown;
  for (double v : a.values) shown.push_back(axisShown(a, v));
  std::vector<double> sorted = shown;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<std::pair<double, double>> cells;
  for (double v : shown) {
    const std::size_t k =
        static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin());
    if (sorted.size() == 1) {
      cells.push_back({v - 0.5, v + 0.5});
      continue;
    }
    const double below = k > 0 ? 0.5 * (v - sorted[k - 1]) : 0.5 * (sorted[k + 1] - v);
    const double above = k + 1 < sorted.size() ? 0.5 * (sorted[k + 1] - v) : 0.5 * (v - sorted[k - 1]);
    cells.push_back({v - below, v + above});
  }
  return cells;
}

// The failure outcomes of a sweep's points in order of first appearance;
// each is drawn with its own hatching and named in the key.
std::vector<std::string> failureOutcomes(const SweepResult& r) {
  std::vector<std::string> outcomes;
  for (const SweepPoint& p : r.points)
    if (!isOkOutcome(p.outcome) && std::find(outcomes.begin(), outcomes.end(), p.outcome) == outcomes.end())
      outcomes.push_back(p.outcome);
  return outcomes;
}

// The value plotted for metric m at point p: NaN for a failed point.
double shown(const SweepPoint& p, const std::string& m) {
  if (!isOkOutcome(p.outcome)) return std::nan("");
  return p.metrics.at(m) * metricScale(m);
}

// The heat map's data, a row per grid point, in blocks of the first axis
// (as splot reads a grid, for the |lambda_max| = 1 contour): x, y, the
// value, the cell (x from, x to, y from, y to) and the failure: 0 for a
// point that has values, k for the k-th of failureOutcomes.
std::string gridData(const SweepResult& r, const std::string& m) {
  const SweepParameter& ax = r.axes[0];
  const SweepParameter& ay = r.axes[1];
  const std::vector<std::pair<double, double>> xs = cellsOf(ax), ys = cellsOf(ay);
  const std::vector<std::string> failures = failureOutcomes(r);
  std::ostringstream os;
  for (std::size_t i = 0; i < ax.values.size(); ++i) {
    for (std::size_t j = 0; j < ay.values.size(); ++j) {
      const SweepPoint& p = r.points[i * ay.values.size() + j];
      const std::size_t failure =
          isOkOutcome(p.outcome)
              ? 0
              : std::find(failures.begin(), failures.end(), p.outcome) - failures.begin() + 1;
      os << plotNum(axisShown(ax, ax.values[i])) << ' ' << plotNum(axisShown(ay, ay.values[j])) << ' '
         << plotNum(shown(p, m)) << ' ' << plotNum(xs[i].first) << ' ' << plotNum(xs[i].second) << ' '
         << plotNum(ys[j].first) << ' ' << plotNum(ys[j].second) << ' ' << failure << '\n';
    }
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

// The extent of an axis's cells: "[from:to]".
std::string rangeOf(const std::vector<std::pair<double, double>>& cells) {
  double from = cells.front().first, to = cells.front().second;
  for (const auto& [a, b] : cells) {
    from = std::min(from, a);
    to = std::max(to, b);
  }
  return "[" + plotNum(from) + ":" + plotNum(to) + "]";
}

// A heat map of metric m: one filled cell per grid point in the colour of its
// value (colour bar labelled with the metric and its unit), each failed
// point's cell hatched and its outcome named in the key, and for lambda_max
// the |lambda_max| = 1 contour, the unit-circle boundary whatever the sign
// of the dominant eigenvalue.
std::string heatMapScript(const SweepResult& r, const std::string& m, const std::string& data,
                          const std::string& png) {
  const std::vector<std::string> failures = failureOutcomes(r);
  const bool contour = m == "lambda_max";
  std::ostringstream g;
  g << "reset\n"
       "set terminal pngcairo size 900,700 noenhanced font ',10'\n"
       "set output "
    << gpString(png) << "\nset xrange " << rangeOf(cellsOf(r.axes[0])) << "\nset yrange "
    << rangeOf(cellsOf(r.axes[1])) << "\nset xlabel " << gpString(axisLabel(r.axes[0])) << "\nset ylabel "
    << gpString(axisLabel(r.axes[1])) << "\nset cblabel " << gpString(metricTitle(m)) << "\nset title "
    << gpString(metricTitle(m) + ", one cell per grid point") << "\n"
    << "set style fill solid 1.0 noborder\nset tics out\n";
  if (failures.empty() && !contour)
    g << "unset key\n";
  else
    g << "set key outside bottom center horizontal\nset bmargin 6\n";
  if (contour)
    g << "set contour base\nset cntrparam levels discrete 1\nunset surface\nset view map\n"
      << "set table $unit_circle\nsplot " << gpString(data) << " using 1:2:(abs($3))\nunset table\n"
      << "unset contour\n";
  g << "plot " << gpString(data) << " using 1:2:4:5:6:7:3 with boxxy fc palette notitle";
  for (std::size_t k = 0; k < failures.size(); ++k)
    g << ", \\\n     " << gpString(data) << " using ($8 == " << k + 1
      << " ? $1 : NaN):2:4:5:6:7 with boxxy fs pattern " << k % 7 + 1 << " lc rgb 'gray30' title "
      << gpString("failed: " + failures[k]);
  if (contour)
    g << ", \\\n     $unit_circle using 1:2 with lines lw 2 lc rgb 'black' title "
      << gpString("|lambda_max| = 1");
  g << "\n";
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
