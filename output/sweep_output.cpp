#include "output/sweep_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "output/output_files.h"
#include "output/output_folder.h"
#include "output/plots.h"
#include "output/results.h"
#include "analysis/metric_names.h"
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
  const std::size_t blocks = std::max<std::size_t>(1, r.variants.size());
  if (r.points.size() != count * blocks)
    throw std::invalid_argument("sweep result: " + std::to_string(r.points.size()) +
                                " points for a grid of " + std::to_string(count) +
                                (r.variants.empty() ? "" : " x " + std::to_string(blocks) + " variants"));
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const SweepPoint& p = r.points[i];
    const std::string where = "sweep result: point " + std::to_string(i);
    const std::string variant = r.variants.empty() ? "" : r.variants[i / count];
    if (p.variant != variant)
      throw std::invalid_argument(where + " is of variant '" + p.variant + "', grid order needs '" + variant +
                                  "'");
    if (p.values.size() != r.axes.size())
      throw std::invalid_argument(where + " has " + std::to_string(p.values.size()) + " values for " +
                                  std::to_string(r.axes.size()) + " axes");
    // Grid order, first axis slowest: the last axis is the fastest digit.
    std::size_t rest = i % count;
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
  if (m == "lambda_max" || m == "hops" || m == "steps_per_hop" || eigenvalueMetricIndex(m) > 0)
    return m + " (-)";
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
// How a heat map is titled and coloured: a metric's own map, one variant's,
// or the difference of two variants (a diverging palette, symmetric about 0).
struct HeatStyle {
  std::string title;
  std::string cblabel;
  bool diverging = false;
  double range = 0;  // diverging: the colour bar spans [-range, range]
};

HeatStyle metricStyle(const std::string& m, const std::string& variant = "") {
  return {metricTitle(m) + (variant.empty() ? "" : " of " + variant) + ", one cell per grid point",
          metricTitle(m), false, 0};
}

std::string heatMapScript(const SweepResult& r, const std::string& m, const std::string& data,
                          const std::string& png, const HeatStyle& style) {
  const std::vector<std::string> failures = failureOutcomes(r);
  const bool contour = m == "lambda_max" && !style.diverging;
  std::ostringstream g;
  g << "reset\n"
       "set terminal pngcairo size 900,700 noenhanced font ',10'\n"
       "set output "
    << gpString(png) << "\nset xrange " << rangeOf(cellsOf(r.axes[0])) << "\nset yrange "
    << rangeOf(cellsOf(r.axes[1])) << "\nset xlabel " << gpString(axisLabel(r.axes[0])) << "\nset ylabel "
    << gpString(axisLabel(r.axes[1])) << "\nset cblabel " << gpString(style.cblabel) << "\nset title "
    << gpString(style.title) << "\n"
    << "set style fill solid 1.0 noborder\nset tics out\n";
  if (style.diverging)
    g << "set palette defined (0 '#2166ac', 0.5 '#f7f7f7', 1 '#b2182b')\nset cbrange [" << num(-style.range)
      << ":" << num(style.range) << "]\n";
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

// A 1-axis sweep with variants: one line per variant, from the blocks of
// its data file (gnuplot's index k), named in the key.
std::string variantLineData(const SweepResult& r, const std::string& m) {
  const SweepParameter& ax = r.axes[0];
  std::ostringstream os;
  for (std::size_t k = 0; k < r.variants.size(); ++k) {
    if (k > 0) os << "\n\n";
    for (std::size_t i = 0; i < ax.values.size(); ++i)
      os << plotNum(axisShown(ax, ax.values[i])) << ' '
         << plotNum(shown(r.points[k * ax.values.size() + i], m)) << '\n';
  }
  return os.str();
}

// The page of a one-axis plot of metric m: terminal, key, axis labels, title.
std::string lineScriptPage(const SweepResult& r, const std::string& m, const std::string& png,
                           const std::string& key, const std::string& title) {
  return "reset\nset terminal pngcairo size 900,600 noenhanced font ',10'\nset output " + gpString(png) +
         "\nset grid\n" + key + "\nset xlabel " + gpString(axisLabel(r.axes[0])) + "\nset ylabel " +
         gpString(metricTitle(m)) + "\nset title " + gpString(title) + "\n";
}

std::string variantLineScript(const SweepResult& r, const std::string& m, const std::string& data,
                              const std::string& png) {
  std::ostringstream g;
  g << lineScriptPage(r, m, png, "set key outside right top", metricTitle(m) + " per variant")
    << paletteCommands() << "plot ";
  const std::size_t n = r.axes[0].values.size();
  for (std::size_t k = 0; k < r.variants.size(); ++k) {
    // A line broken at failed points says so in the key.
    std::size_t failed = 0;
    for (std::size_t i = 0; i < n; ++i) failed += isOkOutcome(r.points[k * n + i].outcome) ? 0 : 1;
    const std::string title =
        r.variants[k] +
        (failed ? " (" + std::to_string(failed) + " of " + std::to_string(n) + " failed)" : "");
    g << (k ? ", \\\n     " : "") << gpString(data) << " index " << k << " using 1:2 with linespoints lt "
      << plotLineType(k) << " lw 2 title " << gpString(title);
  }
  g << "\n";
  return g.str();
}

std::string lineScript(const SweepResult& r, const std::string& m, const std::string& data,
                       const std::string& png) {
  return lineScriptPage(r, m, png, "unset key", metricTitle(m)) + "plot " + gpString(data) +
         " using 1:2 with linespoints pt 7\n";
}
}  // namespace

std::string sweepCsv(const SweepResult& r) {
  validate(r);
  std::ostringstream os;
  const bool variants = !r.variants.empty();
  if (variants) os << "variant,";
  for (const SweepParameter& a : r.axes) os << csvField(a.path) << ',';
  os << "outcome";
  for (const std::string& m : r.metrics) os << ',' << csvField(m);
  os << ",reason\n";
  for (const SweepPoint& p : r.points) {
    if (variants) os << csvField(p.variant) << ',';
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

// Variant k's points as a sweep of their own.
SweepResult variantSlice(const SweepResult& r, std::size_t k) {
  SweepResult slice = r;
  slice.variants.clear();
  const std::size_t n = r.points.size() / r.variants.size();
  slice.points.assign(r.points.begin() + static_cast<std::ptrdiff_t>(k * n),
                      r.points.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
  for (SweepPoint& p : slice.points) p.variant.clear();
  return slice;
}

// Metric m of the second variant minus the first, point by point; a point
// failed in either keeps that failure.
SweepResult differenceSlice(const SweepResult& r, const std::string& m) {
  const SweepResult a = variantSlice(r, 0), b = variantSlice(r, 1);
  SweepResult d = a;
  d.metrics = {m};
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    SweepPoint& p = d.points[i];
    if (isOkOutcome(p.outcome)) p.outcome = b.points[i].outcome;
    p.metrics.clear();
    if (isOkOutcome(p.outcome)) p.metrics[m] = b.points[i].metrics.at(m) - a.points[i].metrics.at(m);
  }
  return d;
}

// The file-name part of each variant: its name with characters other than
// letters, digits, '-' and '_' as '_', or v1, v2, ... when two would be equal.
std::vector<std::string> variantStems(const std::vector<std::string>& variants) {
  // The characters an output folder accepts in a map's file name
  // (isResultEntryName: letters, digits, '_'), short enough for the longest
  // metric's sweep_grid_<metric>_<variant>.dat; "diff" is the difference map's.
  constexpr std::size_t kLongestStem = 40;
  std::vector<std::string> stems;
  bool usable = true;
  for (const std::string& v : variants) {
    std::string s;
    for (char c : v) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    usable = usable && s.size() <= kLongestStem && s != "diff";
    stems.push_back(s);
  }
  std::vector<std::string> sorted = stems;
  std::sort(sorted.begin(), sorted.end());
  if (!usable || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    for (std::size_t k = 0; k < stems.size(); ++k) stems[k] = "v" + std::to_string(k + 1);
  return stems;
}

bool anyValue(const SweepResult& r, const std::string& m) {
  for (const SweepPoint& p : r.points)
    if (std::isfinite(shown(p, m))) return true;
  return false;
}

// The plots of one metric, into script and outputs: one line per variant
// (1 axis), or a heat map per variant and the difference of the first two
// (2 axes). Returns what could not be drawn.
std::string variantPlots(const std::filesystem::path& d, const SweepResult& r, const std::string& m,
                         const std::string& stem, std::string& script, std::vector<std::string>& outputs) {
  if (r.axes.size() == 1) {
    const std::string data = "sweep_line_" + stem + ".dat", png = "sweep_" + stem + ".png";
    writeFileAtomically((d / data).string(), variantLineData(r, m));
    outputs.push_back(png);
    script += variantLineScript(r, m, data, plotTemporary(png));
    return "";
  }
  std::vector<std::pair<SweepResult, std::string>> maps;
  std::vector<HeatStyle> styles;
  const std::vector<std::string> stems = variantStems(r.variants);
  for (std::size_t k = 0; k < r.variants.size(); ++k) {
    maps.push_back({variantSlice(r, k), stems[k]});
    styles.push_back(metricStyle(m, r.variants[k]));
  }
  if (r.variants.size() >= 2) {
    maps.push_back({differenceSlice(r, m), "diff"});
    const std::string which = r.variants[1] + " minus " + r.variants[0];
    HeatStyle diff{metricTitle(m) + ": " + which + ", one cell per grid point",
                   m + "(" + r.variants[1] + ") - " + m + "(" + r.variants[0] + ")", true, 0};
    for (const SweepPoint& p : maps.back().first.points)
      if (isOkOutcome(p.outcome)) diff.range = std::max(diff.range, std::fabs(shown(p, m)));
    if (!(diff.range > 0)) diff.range = 1;
    styles.push_back(diff);
  }
  std::string skipped;
  for (std::size_t k = 0; k < maps.size(); ++k) {
    if (!anyValue(maps[k].first, m)) {
      skipped += (skipped.empty() ? "" : ", ") + m + " of " + maps[k].second;
      continue;
    }
    const std::string data = "sweep_grid_" + stem + "_" + maps[k].second + ".dat";
    const std::string png = "sweep_" + stem + "_" + maps[k].second + ".png";
    writeFileAtomically((d / data).string(), gridData(maps[k].first, m));
    outputs.push_back(png);
    script += heatMapScript(maps[k].first, m, data, plotTemporary(png), styles[k]);
  }
  return skipped;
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
    // gnuplot stops the whole script at a plot with no defined point.
    if (!anyValue(r, m)) {
      skipped += (skipped.empty() ? "" : ", ") + m;
      continue;
    }
    if (!r.variants.empty()) {
      const std::string missing = variantPlots(d, r, m, stems[k], script, outputs);
      if (!missing.empty()) skipped += (skipped.empty() ? "" : ", ") + missing;
      continue;
    }
    const std::string data = (heat ? "sweep_grid_" : "sweep_line_") + stems[k] + ".dat";
    const std::string png = "sweep_" + stems[k] + ".png";
    writeFileAtomically((d / data).string(), heat ? gridData(r, m) : lineData(r, m));
    outputs.push_back(png);
    script += heat ? heatMapScript(r, m, data, plotTemporary(png), metricStyle(m))
                   : lineScript(r, m, data, plotTemporary(png));
  }
  const std::string note = skipped.empty() ? "" : "no plot for " + skipped + ": no point has a value";
  if (script.empty()) return note;
  const std::string problem = runGnuplot(dir, files::kSweepPlotScript, script, outputs, shown_dir);
  return problem.empty() ? note : problem;
}

}  // namespace vppsim
