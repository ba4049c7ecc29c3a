// The plots of a run or a comparison (output/results.h writePlots): one
// gnuplot script, plots.gp, with a page per PNG, and the runner that draws
// it. Columns are named, not numbered: their numbers come from the tables of
// output/columns.h. Every curve has its variant's line style (output/plots.h).
// When a variant failed (fell, ...), its curves end where it failed, its key
// entry says so, and the y ranges of the time plots are set from the variants
// that did not fail, read back from their trajectory.csv.
#include "output/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "controllers/registry.h"
#include "output/columns.h"
#include "output/output_files.h"
#include "output/plots.h"
#include "bodies/geometry.h"
#include "scenario/text_rules.h"

namespace vppsim {

const std::vector<LineStyle>& plotPalette() {
  static const std::vector<LineStyle> palette = {
      {"#0072B2", "blue", "1", 7},
      {"#D55E00", "vermillion", "(12,6)", 5},
      {"#009E73", "bluish green", "(3,4)", 9},
      {"#CC79A7", "reddish purple", "(12,4,3,4)", 13},
      {"#E69F00", "orange", "(20,6)", 11},
      {"#56B4E9", "sky blue", "(6,6)", 15},
      {"#000000", "black", "(12,4,3,4,3,4)", 4},
      {"#F0E442", "yellow", "(3,8)", 6},
  };
  return palette;
}

std::string paletteCommands() {
  std::string s;
  const std::vector<LineStyle>& p = plotPalette();
  for (std::size_t k = 0; k < p.size(); ++k)
    s += "set linetype " + std::to_string(k + 1) + " lc rgb '" + p[k].colour + "' lw 1.5 dt " + p[k].dash +
         " pt " + std::to_string(p[k].point) + "  # " + p[k].name + "\n";
  return s + "set linetype cycle " + std::to_string(p.size()) + "\n";
}

int plotLineType(std::size_t k) { return static_cast<int>(k % plotPalette().size()) + 1; }

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) { return formatNumber(v); }

// A title made of scenario and variant names, which may hold any printable
// character: drawn as written, not as enhanced-text markup (k_hip would
// print a subscript, a lone { a warning).
std::string gpTitle(const std::string& text) { return gpString(text) + " noenhanced"; }

// A trajectory.csv column as gnuplot numbers it ("5" for phi).
std::string tc(const char* name) { return std::to_string(trajectoryColumnNumber(name)); }

// The numbers of a trajectory.csv, as read back for the axis ranges; the
// phase column is kept as "in stance".
struct TrajectoryTable {
  std::vector<std::vector<double>> rows;
  std::vector<bool> stance;
  double at(std::size_t row, const char* column) const {
    return rows[row][static_cast<std::size_t>(trajectoryColumnNumber(column) - 1)];
  }
};

TrajectoryTable readTrajectoryTable(const std::string& path) {
  TrajectoryTable table;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header: the columns of trajectoryColumns()
  const std::size_t phase = static_cast<std::size_t>(trajectoryColumnNumber("phase") - 1);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) {
      if (i == phase) table.stance.push_back(cell.rfind("stance", 0) == 0);
      row.push_back(i == phase ? 0.0 : std::strtod(cell.c_str(), nullptr));
    }
    if (row.size() == trajectoryColumns().size())
      table.rows.push_back(std::move(row));
    else if (table.stance.size() > table.rows.size())
      table.stance.pop_back();
  }
  return table;
}

// The smallest and largest of the values seen, drawn with a 5 % margin.
struct Span {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  std::string range() const {
    const double margin = hi > lo ? 0.05 * (hi - lo) : std::max(0.05 * std::fabs(hi), 1e-3);
    return "[" + num(lo - margin) + ":" + num(hi + margin) + "]";
  }
};

// "fell at 3.2 s" for a run that did not end at its limit, "" otherwise.
std::string failureNote(const StudyRun& r) {
  if (!r.simulated || r.endedNormally()) return "";
  std::string outcome = r.outcome();
  std::replace(outcome.begin(), outcome.end(), '_', ' ');
  char at[32];
  std::snprintf(at, sizeof at, "%.3g", r.run.t_end);
  return outcome + " at " + at + " s";
}

// A trajectory value drawn in a time panel, as gnuplot computes it (using)
// and as the axis range is computed here (value).
struct Series {
  std::string using_;
  std::function<double(const TrajectoryTable&, std::size_t)> value;
};

// The script of writePlots, page by page; each page draws one PNG.
class PlotScript {
 public:
  PlotScript(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs, bool compare_runs,
             std::vector<std::string>& outputs)
      : dir_(dir), sc_(sc), runs_(runs), outputs_(outputs), title_(sc.name) {
    bool any_failed = false, any_whole = false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string folder = compare_runs ? variantFolder(k, runs[k].name) + "/" : "";
      const std::string note = failureNote(runs[k]);
      const std::string name = compare_runs ? runs[k].name : sc.name;
      sources_.push_back({folder, note.empty() ? name : name + " (" + note + ")", !note.empty()});
      (note.empty() ? any_whole : any_failed) = true;
    }
    // Only then do the other variants set the ranges: a failed run alone
    // is drawn whole.
    ranges_from_whole_ = any_failed && any_whole;
    // XTSLIP's leg is a body with its own angle: its panels are added (apex.csv
    // has phi_leg and phi_leg_rate only for XTSLIP).
    for (const StudyRun& r : runs) xtslip_ = xtslip_ && r.scenario.model.type == ModelType::Xtslip;
    apex_type_ = xtslip_ ? ModelType::Xtslip : ModelType::Tslip;
    from_ = std::isnan(sc.output.plot_from) ? -kInf : sc.output.plot_from;
    to_ = std::isnan(sc.output.plot_to) ? kInf : sc.output.plot_to;
  }

  std::string text() {
    g_ << "set datafile separator ','\n"
          "set terminal pngcairo size 1200,800 font ',10'\n"
          "set grid\nset key top right\n"
          "d = 180.0 / pi\n"
       << paletteCommands();
    bool have_trajectory = true;
    for (const StudyRun& r : runs_) have_trajectory = have_trajectory && r.run.trajectory_samples > 0;
    // Three rows of panels get the height of two rows at 800 px.
    if (xtslip_) g_ << "set terminal pngcairo size 1200,1150 font ',10'\n";
    if (have_trajectory) timeResponse();
    apexSequence();
    if (xtslip_) g_ << "set terminal pngcairo size 1200,800 font ',10'\n";
    if (have_trajectory) {
      hipTorqueAngle();
      gaitCycle();
      grfVpp();
    }
    return g_.str();
  }

 private:
  struct Source {
    std::string folder, title;
    bool failed = false;
  };

  // An apex.csv column as gnuplot numbers it.
  std::string ac(const char* name) const { return std::to_string(apexColumnNumber(apex_type_, name)); }
  const char* layout() const { return xtslip_ ? "3,2" : "2,2"; }

  std::string output(const std::string& file) {
    outputs_.push_back(file);
    return "set output " + gpString(plotTemporary(file)) + "\n";
  }

  const TrajectoryTable& table(std::size_t k) {
    auto it = tables_.find(k);
    if (it == tables_.end())
      it =
          tables_.emplace(k, readTrajectoryTable(dir_ + "/" + sources_[k].folder + files::kTrajectory)).first;
    return it->second;
  }

  // One curve of source k: its file, columns and style, in its line type.
  std::string curve(std::size_t k, const std::string& file, const std::string& using_,
                    const char* style) const {
    return gpString(sources_[k].folder + file) + " using " + using_ + " with " + style + " lt " +
           std::to_string(plotLineType(k)) + " title " + gpTitle(sources_[k].title);
  }

  // One panel of a multiplot: the same columns of every source; yrange, if
  // not empty, is set for this panel only.
  void panel(const std::string& file, const std::string& using_, const char* style, const std::string& ylabel,
             const std::string& yrange = "") {
    if (!yrange.empty()) g_ << "set yrange " << yrange << "\n";
    g_ << "set ylabel " << gpString(ylabel) << "\nplot ";
    for (std::size_t k = 0; k < sources_.size(); ++k) g_ << (k ? ", " : "") << curve(k, file, using_, style);
    g_ << "\n";
    if (!yrange.empty()) g_ << "set autoscale y\n";
  }

  // The y range of a time panel from the runs that did not fail, within the
  // plotted time; "" (autoscale) when no run failed.
  std::string rangeOf(const Series& s) {
    if (!ranges_from_whole_) return "";
    Span span;
    for (std::size_t k = 0; k < sources_.size(); ++k) {
      if (sources_[k].failed) continue;
      const TrajectoryTable& t = table(k);
      for (std::size_t i = 0; i < t.rows.size(); ++i)
        if (t.at(i, "t") >= from_ && t.at(i, "t") <= to_) span.add(s.value(t, i));
    }
    return span.empty() ? "" : span.range();
  }

  void trajectoryPanel(const Series& s, const std::string& ylabel) {
    panel(files::kTrajectory, tc("t") + ":" + s.using_, "lines", ylabel, rangeOf(s));
  }

  // The apex height settles at the top of its panel: its key goes below.
  void heightPanel(const std::string& using_, const char* style, const std::string& yrange) {
    g_ << "set key bottom right\n";
    panel(files::kApex, using_, style, "apex height y (m)", yrange);
    g_ << "set key top right\n";
  }

  // The apex heights' range in the plotted time, of the runs that did not fail.
  std::string apexHeightRange() const {
    if (!ranges_from_whole_) return "";
    Span span;
    for (std::size_t k = 0; k < sources_.size(); ++k)
      for (const ApexRecord& a : runs_[k].run.apexes)
        if (!sources_[k].failed && a.t >= from_ && a.t <= to_) span.add(a.state.y);
    return span.empty() ? "" : span.range();
  }

  void timeResponse();
  void apexSequence();
  void hipTorqueAngle();
  void gaitCycle();
  void cyclePanel(const std::string& column, const char* ylabel);
  void grfVpp();
  std::string grfRanges() const;
  bool grfData(std::size_t k);

  std::string dir_;
  const Scenario& sc_;
  const std::vector<StudyRun>& runs_;
  std::vector<std::string>& outputs_;
  std::string title_;
  std::vector<Source> sources_;
  bool ranges_from_whole_ = false;
  double from_ = -kInf, to_ = kInf;  // the plotted time
  std::map<std::size_t, TrajectoryTable> tables_;
  Span grf_x_, grf_y_;  // what grf_vpp.png draws: the GRF vectors and the VPPs
  bool xtslip_ = true;
  ModelType apex_type_ = ModelType::Tslip;
  std::ostringstream g_;
};

double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

void PlotScript::timeResponse() {
  g_ << output(files::kTimeResponsePlot) << "set multiplot layout " << layout() << " title "
     << gpTitle(title_ + " — time response") << "\nset xlabel 't (s)'\n";
  const bool ranged = std::isfinite(from_) || std::isfinite(to_);
  if (ranged)
    g_ << "set xrange [" << (std::isfinite(from_) ? num(from_) : "*") << ":"
       << (std::isfinite(to_) ? num(to_) : "*") << "]\n";
  using T = TrajectoryTable;
  trajectoryPanel(
      {"($" + tc("phi") + "*d)", [](const T& t, std::size_t i) { return degrees(t.at(i, "phi")); }},
      "trunk angle {/Symbol f} (deg)");
  trajectoryPanel(
      {"($" + tc("phidot") + "*d)", [](const T& t, std::size_t i) { return degrees(t.at(i, "phidot")); }},
      "trunk rate d{/Symbol f}/dt (deg/s)");
  trajectoryPanel({tc("vx"), [](const T& t, std::size_t i) { return t.at(i, "vx"); }},
                  "forward speed v_x (m/s)");
  heightPanel(ac("t") + ":" + ac("y"), "linespoints ps 0.3", apexHeightRange());
  if (xtslip_) {
    trajectoryPanel({"($" + tc("leg_angle") + "*d)",
                     [](const T& t, std::size_t i) { return degrees(t.at(i, "leg_angle")); }},
                    "leg angle {/Symbol f}_l (deg)");
    trajectoryPanel(
        {"(($" + tc("leg_angle") + "-$" + tc("phi") + ")*d)",
         [](const T& t, std::size_t i) { return degrees(t.at(i, "leg_angle") - t.at(i, "phi")); }},
        "hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)");
  }
  g_ << "unset multiplot\n";
  if (ranged) g_ << "set autoscale x\n";
}

void PlotScript::apexSequence() {
  g_ << output(files::kApexSequencePlot) << "set multiplot layout " << layout() << " title "
     << gpTitle(title_ + " — apex states per hop") << "\nset xlabel 'hop'\n";
  const std::string hop = ac("hop") + ":";
  const char* const points = "linespoints ps 0.4";
  heightPanel(hop + ac("y"), points, "");
  panel(files::kApex, hop + "($" + ac("phi") + "*d)", points, "trunk angle {/Symbol f} (deg)");
  panel(files::kApex, hop + ac("vx"), points, "forward speed v_x (m/s)");
  panel(files::kApex, hop + "($" + ac("phidot") + "*d)", points, "trunk rate d{/Symbol f}/dt (deg/s)");
  if (xtslip_) {
    panel(files::kApex, hop + "($" + ac("phi_leg") + "*d)", points, "leg angle {/Symbol f}_l (deg)");
    panel(files::kApex, hop + "($" + ac("phi_leg_rate") + "*d)", points,
          "leg rate d{/Symbol f}_l/dt (deg/s)");
  }
  g_ << "unset multiplot\n";
}

// [P2] Fig. 4: hip torque against the hip angle psi = phi_l - phi, stance
// only; with a failed variant both ranges come from the others' stances.
void PlotScript::hipTorqueAngle() {
  g_ << "stance(c) = strcol(" << tc("phase") << ")[1:6] eq 'stance' ? c : NaN\n"
     << output(files::kHipTorqueAnglePlot) << "unset multiplot\nset key top left\nset title "
     << gpTitle(title_ + " — hip torque against hip angle, stance")
     << "\nset xlabel 'hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)'\n";
  Span angle, torque;
  for (std::size_t k = 0; ranges_from_whole_ && k < sources_.size(); ++k) {
    if (sources_[k].failed) continue;
    const TrajectoryTable& t = table(k);
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (t.stance[i])
        angle.add(degrees(t.at(i, "leg_angle") - t.at(i, "phi"))), torque.add(t.at(i, "hip_torque"));
  }
  const bool ranged = !angle.empty() && !torque.empty();
  if (ranged) g_ << "set xrange " << angle.range() << "\nset yrange " << torque.range() << "\n";
  g_ << "set ylabel 'hip torque (N m)'\nplot ";
  const std::string using_ =
      "(stance(($" + tc("leg_angle") + "-$" + tc("phi") + ")*d)):(stance($" + tc("hip_torque") + "))";
  for (std::size_t k = 0; k < sources_.size(); ++k)
    g_ << (k ? ", " : "") << curve(k, files::kTrajectory, using_, "lines");
  g_ << "\n";
  if (ranged) g_ << "set autoscale xy\n";
}

// [P2] Fig. 3: trunk angle and hip torque over the last whole gait cycle
// (apex to apex), its time normalised to 1.
void PlotScript::gaitCycle() {
  g_ << output(files::kGaitCyclePlot) << "unset title\nset multiplot layout 2,1 title "
     << gpTitle(title_ + " — last gait cycle, apex to apex")
     << "\nset key top right\nset xlabel 'gait cycle (normalised time)'\n";
  cyclePanel("($" + tc("phi") + "*d)", "trunk angle {/Symbol f} (deg)");
  cyclePanel(tc("hip_torque"), "hip torque (N m)");
  g_ << "unset multiplot\n";
}

void PlotScript::cyclePanel(const std::string& column, const char* ylabel) {
  const std::string t = "$" + tc("t");
  g_ << "set ylabel " << gpString(ylabel) << "\nplot ";
  bool first = true;
  for (std::size_t k = 0; k < sources_.size(); ++k) {
    const std::vector<ApexRecord>& apexes = runs_[k].run.apexes;
    if (apexes.size() < 2) continue;
    const double t0 = apexes[apexes.size() - 2].t, t1 = apexes.back().t;
    const std::string using_ = "((" + t + " >= " + num(t0) + " && " + t + " <= " + num(t1) + ") ? (" + t +
                               " - " + num(t0) + ") / " + num(t1 - t0) + " : NaN):" + column;
    g_ << (first ? "" : ", ") << curve(k, files::kTrajectory, using_, "lines");
    first = false;
  }
  if (first) g_ << "NaN notitle";
  g_ << "\n";
}

// The distance of the hip-torque law's VPP from the trunk CoM, from its
// registry entry (LawEntry::draws); NaN for a law without a VPP.
double lawVppDistance(const Scenario& sc) {
  const auto it = sc.control.find(Slot::HipTorque);
  if (it == sc.control.end()) return std::nan("");
  const LawEntry* law = findLaw(Slot::HipTorque, it->second.name);
  if (!law || !law->draws) return std::nan("");
  return law->draws(it->second.params).vpp_distance.value_or(std::nan(""));
}

// The stances drawn in grf_vpp.png: those of the last grf_hops gait cycles,
// as the data block $grf<k> of CSV rows t, forward, along (the centre of
// pressure) and the GRF's forward and along components (1 kN = 0.4 m), in
// the trunk frame centred at the trunk CoM. The trunk CoM is the CoM moved
// by (m_l / m)(r_t t + r_l e) (output/animation.h), the CoM itself on TSLIP.
// Also the law's VPP (vpp_forward<k>, vpp_along<k>) at the VPP angle of the
// last stance drawn; false when there is none.
bool PlotScript::grfData(std::size_t k) {
  const std::vector<ApexRecord>& apexes = runs_[k].run.apexes;
  const std::size_t hops = static_cast<std::size_t>(sc_.output.grf_hops);
  const double t0 =
      apexes.size() >= 2 ? apexes[apexes.size() - 1 - std::min(hops, apexes.size() - 1)].t : -kInf;
  const double t1 = apexes.size() >= 2 ? apexes.back().t : kInf;
  const ModelParams& m = runs_[k].scenario.model;
  const double share = m.leg.mass / (m.trunk.mass + m.leg.mass);  // the trunk CoM's shift
  const TrajectoryTable& t = table(k);
  double gamma = std::nan("");
  g_ << "$grf" << k + 1 << " << EOD\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (!t.stance[i] || t.at(i, "t") < t0 || t.at(i, "t") > t1) continue;
    const double phi = t.at(i, "phi"), leg = t.at(i, "leg_angle"), sn = std::sin(phi), cs = std::cos(phi);
    const Point2 shift =
        trunkComOffset(share, m.trunk.hip_to_com, {cs, sn}, m.leg.hip_to_com, {std::cos(leg), std::sin(leg)});
    const double com_x = t.at(i, "x") + shift.x, com_y = t.at(i, "y") + shift.y;
    const double cx = t.at(i, "foot_x") - com_x, cy = -com_y, fx = t.at(i, "grf_x"), fy = t.at(i, "grf_y");
    constexpr double kScale = 0.4 / 1000;
    const double forward = cx * sn - cy * cs, along = cx * cs + cy * sn;
    const double f_forward = kScale * (fx * sn - fy * cs), f_along = kScale * (fx * cs + fy * sn);
    g_ << num(t.at(i, "t")) << "," << num(forward) << "," << num(along) << "," << num(f_forward) << ","
       << num(f_along) << "\n";
    for (double x : {forward, forward + f_forward}) grf_x_.add(x);
    for (double y : {along, along + f_along}) grf_y_.add(y);
    gamma = t.at(i, "vpp_angle");
  }
  g_ << "EOD\n";
  const double r = lawVppDistance(runs_[k].scenario);
  if (!std::isfinite(r) || !std::isfinite(gamma)) return false;
  grf_x_.add(-r * std::sin(gamma));
  grf_y_.add(r * std::cos(gamma));
  g_ << "vpp_forward" << k + 1 << " = " << num(-r * std::sin(gamma)) << "\nvpp_along" << k + 1 << " = "
     << num(r * std::cos(gamma)) << "\n";
  return true;
}

// The ranges of grf_vpp.png: what it draws, with a margin, and at least 0.6
// times as wide as high, so that the nearly vertical forces of hopping in
// place do not squeeze the picture to a line (the axes have equal scales).
std::string PlotScript::grfRanges() const {
  if (grf_x_.empty() || grf_y_.empty()) return "";
  const double width = std::max(grf_x_.hi - grf_x_.lo, 0.6 * (grf_y_.hi - grf_y_.lo));
  const double centre = 0.5 * (grf_x_.lo + grf_x_.hi);
  Span x;
  x.add(centre - width / 2);
  x.add(centre + width / 2);
  return "set xrange " + x.range() + "\nset yrange " + grf_y_.range() + "\n";
}

// [P2] Fig. 5: the GRF vectors of the last gait cycle (<output grf_hops>)
// drawn from the centre of pressure in the trunk frame, forward = -n_t and
// up = the trunk axis, and the law's VPP, where they should intersect; the
// VPP estimate of the analysis too where its frame is this one (TSLIP).
void PlotScript::grfVpp() {
  std::vector<bool> marked;
  for (std::size_t k = 0; k < sources_.size(); ++k) marked.push_back(grfData(k));
  const int hops = sc_.output.grf_hops;
  const std::string cycles = hops == 1 ? "last gait cycle" : "last " + std::to_string(hops) + " gait cycles";
  for (const StudyRun& r : runs_)
    if (r.vpp_estimate && r.vpp_estimate->ok && r.scenario.model.leg.mass == 0)
      grf_x_.add(-r.vpp_estimate->across), grf_y_.add(r.vpp_estimate->along);
  g_ << output(files::kGrfVppPlot) << grfRanges()
     << "set size ratio -1\nset key outside top right\nset title "
     << gpTitle(title_ + " — GRF of the " + cycles + " in the trunk frame at the trunk CoM (1 kN = 0.4 m)")
     << "\nset xlabel 'forward (m)'\nset ylabel 'along the trunk (m)'\nplot ";
  bool first = true;
  const auto add = [&](const std::string& item) {
    g_ << (first ? "" : ", ") << item;
    first = false;
  };
  for (std::size_t k = 0; k < sources_.size(); ++k) {
    const std::string n = std::to_string(k + 1), lt = " lt " + std::to_string(plotLineType(k));
    add("$grf" + n + " using 2:3:4:5 with vectors nohead dt 1 lw 0.8" + lt + " title " +
        gpString(sources_[k].title));
    if (marked[k])
      add("'+' using (vpp_forward" + n + "):(vpp_along" + n + ") every ::0::0 with points" + lt +
          " pt 7 ps 2 title " + gpTitle("VPP of the law, " + sources_[k].title));
    const auto& v = runs_[k].vpp_estimate;
    if (v && v->ok && runs_[k].scenario.model.leg.mass == 0)
      add("'+' using (" + num(-v->across) + "):(" + num(v->along) + ") every ::0::0 with points" + lt +
          " pt 6 ps 2.5 lw 2 title " + gpTitle("VPP estimate, " + sources_[k].title));
  }
  if (first) g_ << "NaN notitle";
  g_ << "\nset size noratio\nset key inside top right\nset autoscale xy\n";
}

std::string apexPlotScript(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs,
                           bool compare_runs, std::vector<std::string>& outputs) {
  return PlotScript(dir, sc, runs, compare_runs, outputs).text();
}
}  // namespace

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
  posix_spawn_file_actions_addopen(&actions, 2, files::kGnuplotLog, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW,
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
    return "gnuplot failed; see " + (shown / files::kGnuplotLog).string();
  }
  for (const std::string& f : outputs) {
    const fs::path drawn = d / plotTemporary(f);
    if (!fs::exists(drawn) || fs::file_size(drawn) == 0) {
      removeTemporaries();
      return "gnuplot drew no " + (shown / f).string();
    }
  }
  for (const std::string& f : outputs) fs::rename(d / plotTemporary(f), d / f);
  fs::remove(d / files::kGnuplotLog);
  return "";
}

std::string writePlots(const std::string& dir, const Scenario& sc, const std::vector<StudyRun>& runs,
                       const std::string& shown_dir) {
  bool simulated = true;
  for (const StudyRun& r : runs) simulated = simulated && r.simulated;
  if (!simulated) return "";
  std::vector<std::string> outputs;
  const std::string script = apexPlotScript(dir, sc, runs, !sc.variants.empty(), outputs);
  return runGnuplot(dir, files::kPlotScript, script, outputs, shown_dir);
}

}  // namespace vppsim
