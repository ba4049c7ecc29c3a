// Output files of a parameter map (docs/architecture.md, "Scenario files", <sweep>):
// sweep.csv and gnuplot PNG plots of each chosen metric over the grid. No
// equations; angles are radians in sweep.csv (docs/conventions.md, Units)
// and degrees in the plots.
#pragma once

#include <string>

#include "study/sweep_types.h"

namespace vppsim {

// sweep.csv: one column per axis headed by its path, then `outcome`, then one
// column per metric, then `reason`; one row per point in grid order (first
// axis slowest). With variants (SweepResult::variants) a first column
// `variant` and one block of rows per variant, in their order; without, no
// such column. Numbers are %.17g (SI, radians; an undefined metric of a
// point that ran is "nan"); a failed point (outcome other than "ok") has its
// outcome name and empty metric cells. A cell with a comma, a double quote or
// a line break is quoted CSV-style ("" for a quote).
// Throws std::invalid_argument unless the result is a full grid: at least
// one axis, every axis with values, one point per combination (and
// variant) with exactly the axis values and variant in grid order, a
// non-empty outcome, and every metric on each "ok" point.
std::string sweepCsv(const SweepResult& result);
// Writes dir/sweep.csv atomically, creating dir.
void writeSweepCsv(const std::string& dir, const SweepResult& result);

// PNG plots with gnuplot (pngcairo), in dir: sweep_<metric>.png, with '.' in
// the metric name replaced by '_'.
//   2 axes: a heat map per metric (x: first axis, y: second axis), drawn as
//     pm3d quadrangles with the grid points at their corners, each coloured
//     by the mean of its corners; a failed point or an undefined value blanks
//     the quadrangles around it. lambda_max also gets the |lambda_max| = 1
//     contour line (the stability boundary of the apex map).
//   1 axis: a line plot per metric against the axis, broken at failed points.
//   3+ axes: no plots; the returned text says so.
//   With variants: for 1 axis one line per variant in sweep_<metric>.png
//     (its data in blocks, gnuplot's index k); for 2 axes a heat map per
//     variant, sweep_<metric>_<variant>.png, and sweep_<metric>_diff.png,
//     the second variant's value minus the first's in a diverging palette
//     symmetric about 0 (no |lambda_max| = 1 contour there).
// Angle axes and the angle metrics (dphi_max, dphidot_max, final_apex.phi,
// final_apex.phidot, max_trunk_deviation) are shown in deg and deg/s; the
// title is the metric name with its unit where known. The plot data files
// (sweep_grid_<metric>.dat for 2 axes, in gnuplot's grid format with a blank
// line after each value of the first axis; sweep_line_<metric>.dat for 1
// axis; NaN for a failed point) and the script sweep_plots.gp are kept, so a
// plot can be restyled by editing the script and rerunning gnuplot.
// Returns "" when every metric was plotted, otherwise an explanation
// (gnuplot missing or failing, too many axes, a metric with no value).
// Throws std::invalid_argument as sweepCsv does, and for a metric name that
// is not made of letters, digits, '_' and '.' (it becomes a file name).
// Messages name shown_dir (default: dir) as the folder.
std::string writeSweepPlots(const std::string& dir, const SweepResult& result,
                            const std::string& shown_dir = "");

}  // namespace vppsim
