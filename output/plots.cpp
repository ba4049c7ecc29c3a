// The plots of a run or a comparison (output/results.h writePlots): one
// gnuplot script, plots.gp, with a page per PNG, and the runner that draws
// it. Columns are named, not numbered: their numbers come from the tables of
// output/columns.h.
#include "output/results.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "output/columns.h"
#include "output/output_files.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {

std::string num(double v) { return formatNumber(v); }

// A trajectory.csv column as gnuplot numbers it ("5" for phi).
std::string tc(const char* name) { return std::to_string(trajectoryColumnNumber(name)); }

// The script of writePlots, page by page; each page draws one PNG.
class PlotScript {
 public:
  PlotScript(const Scenario& sc, const std::vector<StudyRun>& runs, bool compare_runs,
             std::vector<std::string>& outputs)
      : runs_(runs), outputs_(outputs), title_(sc.name) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string folder = compare_runs ? variantFolder(k, runs[k].name) + "/" : "";
      sources_.push_back({folder, compare_runs ? runs[k].name : sc.name});
    }
    // XTSLIP's leg is a body with its own angle: its panels are added (apex.csv
    // has phi_leg and phi_leg_rate only for XTSLIP).
    for (const StudyRun& r : runs) xtslip_ = xtslip_ && r.scenario.model.type == ModelType::Xtslip;
    apex_type_ = xtslip_ ? ModelType::Xtslip : ModelType::Tslip;
  }

  std::string text() {
    g_ << "set datafile separator ','\n"
          "set terminal pngcairo size 1200,800 font ',10'\n"
          "set grid\nset key top right\n"
          "d = 180.0 / pi\n";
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
  // An apex.csv column as gnuplot numbers it.
  std::string ac(const char* name) const { return std::to_string(apexColumnNumber(apex_type_, name)); }
  const char* layout() const { return xtslip_ ? "3,2" : "2,2"; }

  std::string output(const std::string& file) {
    outputs_.push_back(file);
    return "set output " + gpString(plotTemporary(file)) + "\n";
  }

  // One panel of a multiplot: the same columns of every source.
  void panel(const std::string& file, const std::string& using_, const char* style,
             const std::string& ylabel) {
    g_ << "set ylabel " << gpString(ylabel) << "\nplot ";
    for (std::size_t k = 0; k < sources_.size(); ++k)
      g_ << (k ? ", " : "") << gpString(sources_[k].first + file) << " using " << using_ << " with " << style
         << " title " << gpString(sources_[k].second);
    g_ << "\n";
  }

  // The apex height settles at the top of its panel: its key goes below.
  void heightPanel(const std::string& using_, const char* style) {
    g_ << "set key bottom right\n";
    panel(files::kApex, using_, style, "apex height y (m)");
    g_ << "set key top right\n";
  }

  void timeResponse() {
    g_ << output(files::kTimeResponsePlot) << "set multiplot layout " << layout() << " title "
       << gpString(title_ + " — time response") << "\nset xlabel 't (s)'\n";
    const std::string t = tc("t") + ":";
    panel(files::kTrajectory, t + "($" + tc("phi") + "*d)", "lines", "trunk angle {/Symbol f} (deg)");
    panel(files::kTrajectory, t + "($" + tc("phidot") + "*d)", "lines", "trunk rate d{/Symbol f}/dt (deg/s)");
    panel(files::kTrajectory, t + tc("vx"), "lines", "forward speed v_x (m/s)");
    heightPanel(ac("t") + ":" + ac("y"), "linespoints pt 7 ps 0.3");
    if (xtslip_) {
      panel(files::kTrajectory, t + "($" + tc("leg_angle") + "*d)", "lines", "leg angle {/Symbol f}_l (deg)");
      panel(files::kTrajectory, t + "(($" + tc("leg_angle") + "-$" + tc("phi") + ")*d)", "lines",
            "hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)");
    }
    g_ << "unset multiplot\n";
  }

  void apexSequence() {
    g_ << output(files::kApexSequencePlot) << "set multiplot layout " << layout() << " title "
       << gpString(title_ + " — apex states per hop") << "\nset xlabel 'hop'\n";
    const std::string hop = ac("hop") + ":";
    const char* const points = "linespoints pt 7 ps 0.4";
    heightPanel(hop + ac("y"), points);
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

  // [P2] Fig. 4: hip torque against the hip angle psi = phi_l - phi, stance only.
  void hipTorqueAngle() {
    g_ << "stance(c) = strcol(" << tc("phase") << ")[1:6] eq 'stance' ? c : NaN\n"
       << output(files::kHipTorqueAnglePlot)
       << "unset multiplot\nset key top left\n"
          "set title "
       << gpString(title_ + " — hip torque against hip angle, stance")
       << "\n"
          "set xlabel 'hip angle {/Symbol y} = {/Symbol f}_l - {/Symbol f} (deg)'\n";
    g_ << "set ylabel 'hip torque (N m)'\nplot ";
    for (std::size_t k = 0; k < sources_.size(); ++k)
      g_ << (k ? ", " : "") << gpString(sources_[k].first + files::kTrajectory) << " using "
         << "(stance(($" << tc("leg_angle") << "-$" << tc("phi") << ")*d)):(stance($" << tc("hip_torque")
         << ")) with lines title " << gpString(sources_[k].second);
    g_ << "\n";
  }

  // [P2] Fig. 3: trunk angle and hip torque over the last whole gait cycle
  // (apex to apex), its time normalised to 1.
  void gaitCycle() {
    g_ << output(files::kGaitCyclePlot) << "unset title\nset multiplot layout 2,1 title "
       << gpString(title_ + " — last gait cycle, apex to apex")
       << "\nset key top right\nset xlabel 'gait cycle (normalised time)'\n";
    cyclePanel("($" + tc("phi") + "*d)", "trunk angle {/Symbol f} (deg)");
    cyclePanel(tc("hip_torque"), "hip torque (N m)");
    g_ << "unset multiplot\n";
  }

  void cyclePanel(const std::string& column, const char* ylabel) {
    const std::string t = "$" + tc("t");
    g_ << "set ylabel " << gpString(ylabel) << "\nplot ";
    bool first = true;
    for (std::size_t k = 0; k < sources_.size(); ++k) {
      const std::vector<ApexRecord>& apexes = runs_[k].run.apexes;
      if (apexes.size() < 2) continue;
      const double t0 = apexes[apexes.size() - 2].t, t1 = apexes.back().t;
      g_ << (first ? "" : ", ") << gpString(sources_[k].first + files::kTrajectory) << " using "
         << "((" << t << " >= " << num(t0) << " && " << t << " <= " << num(t1) << ") ? (" << t << " - "
         << num(t0) << ") / " << num(t1 - t0) << " : NaN):" << column << " with lines title "
         << gpString(sources_[k].second);
      first = false;
    }
    if (first) g_ << "NaN notitle";
    g_ << "\n";
  }

  // [P2] Fig. 5: GRF vectors from the centre of pressure in the CoM-centred
  // trunk frame (forward = -across, up = along), 1 kN drawn as 0.4 m, and
  // the estimated VPP.
  void grfVpp() {
    g_ << output(files::kGrfVppPlot)
       << "set size ratio -1\nset key top right\n"
          "set title "
       << gpString(title_ + " — GRF in the CoM-centred trunk frame (1 kN = 0.4 m)")
       << "\n"
          "set xlabel 'forward (m)'\nset ylabel 'along the trunk (m)'\nsc = 0.4 / 1000\n"
          // centre of pressure relative to the CoM, and the trunk angle's sine and cosine
          "cx(u) = column("
       << tc("foot_x") << ") - column(" << tc("x") << ")\ncy(u) = -column(" << tc("y")
       << ")\n"
          "sn(u) = sin(column("
       << tc("phi") << "))\ncs(u) = cos(column(" << tc("phi") << "))\n";
    const std::string fx = "$" + tc("grf_x"), fy = "$" + tc("grf_y");
    g_ << "plot ";
    for (std::size_t k = 0; k < sources_.size(); ++k) {
      g_ << (k ? ", " : "") << gpString(sources_[k].first + files::kTrajectory) << " every 10 using "
         << "(stance(cx(0)*sn(0) - cy(0)*cs(0))):(stance(cx(0)*cs(0) + cy(0)*sn(0))):"
         << "(stance(sc*(" << fx << "*sn(0) - " << fy << "*cs(0)))):(stance(sc*(" << fx << "*cs(0) + " << fy
         << "*sn(0)))) "
         << "with vectors nohead lw 0.5 title " << gpString(sources_[k].second);
      const auto& v = runs_[k].vpp_estimate;
      if (v && v->ok)
        g_ << ", '+' using (" << -v->across << "):(" << v->along
           << ") every ::0::0 with points pt 7 ps 1.5 title " << gpString("VPP " + sources_[k].second);
    }
    g_ << "\nset size noratio\n";
  }

  const std::vector<StudyRun>& runs_;
  std::vector<std::string>& outputs_;
  std::string title_;
  // (folder, title) per curve
  std::vector<std::pair<std::string, std::string>> sources_;
  bool xtslip_ = true;
  ModelType apex_type_ = ModelType::Tslip;
  std::ostringstream g_;
};

std::string apexPlotScript(const Scenario& sc, const std::vector<StudyRun>& runs, bool compare_runs,
                           std::vector<std::string>& outputs) {
  return PlotScript(sc, runs, compare_runs, outputs).text();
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
  const std::string script = apexPlotScript(sc, runs, !sc.variants.empty(), outputs);
  return runGnuplot(dir, files::kPlotScript, script, outputs, shown_dir);
}

}  // namespace vppsim
