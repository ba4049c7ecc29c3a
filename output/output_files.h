// The names of the files and folders vppsim writes at the top of an output
// folder, declared once: each writer names its file with these constants,
// and `--force` may remove exactly the entries of resultEntries() (and a
// map's sweep_* files, output/output_folder.h isResultEntryName).
#pragma once

#include <string>
#include <vector>

namespace vppsim {
namespace files {

inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kApex = "apex.csv";
inline constexpr const char* kEvents = "events.csv";
inline constexpr const char* kTrajectory = "trajectory.csv";
inline constexpr const char* kCompare = "compare.csv";
inline constexpr const char* kSweep = "sweep.csv";
inline constexpr const char* kVariants = "variants";  // a comparison's folder of variant folders
inline constexpr const char* kPlotScript = "plots.gp";
inline constexpr const char* kAnimation = "animation.gif";
inline constexpr const char* kAnimationScript = "animation.gp";
inline constexpr const char* kFramesScript = "frames.gp";  // still frames frame_<k>.png (output/animation.h)
inline constexpr const char* kTimeResponsePlot = "time_response.png";
inline constexpr const char* kApexSequencePlot = "apex_sequence.png";
inline constexpr const char* kHipTorqueAnglePlot = "hip_torque_angle.png";
inline constexpr const char* kGaitCyclePlot = "gait_cycle.png";
inline constexpr const char* kGrfVppPlot = "grf_vpp.png";
inline constexpr const char* kGnuplotLog = "gnuplot.log";  // kept when gnuplot fails
inline constexpr const char* kSweepPlotScript = "sweep_plots.gp";

}  // namespace files

// Every fixed name above that a run may leave at the top of an output
// folder, in the order the list was always written.
inline const std::vector<std::string>& resultEntries() {
  static const std::vector<std::string> entries = {files::kSummary,
                                                   files::kApex,
                                                   files::kEvents,
                                                   files::kTrajectory,
                                                   files::kCompare,
                                                   files::kSweep,
                                                   files::kVariants,
                                                   files::kPlotScript,
                                                   files::kAnimation,
                                                   files::kAnimationScript,
                                                   files::kTimeResponsePlot,
                                                   files::kApexSequencePlot,
                                                   files::kHipTorqueAnglePlot,
                                                   files::kGaitCyclePlot,
                                                   files::kGrfVppPlot,
                                                   files::kGnuplotLog};
  return entries;
}

}  // namespace vppsim
