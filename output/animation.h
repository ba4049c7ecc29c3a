// Animation of a run (`vppsim animate DIR`, `vppsim run --animate`): an
// animated GIF drawn by gnuplot from the run's trajectory.csv and the model
// and control parameters in summary.json, so that a finished run can be
// watched without simulating it again.
//
// Each frame draws, in the sagittal plane with equal scales on x and y:
//   - the ground line y = 0;
//   - the trunk: the uniform rod with the trunk's mass and inertia, of length
//     L = sqrt(12 J_t / m_t), centred on the trunk CoM along the trunk axis
//     (1.25 m for the TSLIP defaults; the model has no other trunk length);
//   - the leg from the hip to the foot, the foot, the hip and the whole-body CoM;
//   - the VPP, when the hip-torque law has one (`vppc`, `evppc`);
//   - in stance, the GRF as an arrow from the foot, `grf_scale` metres per
//     body weight m g;
//   - the simulated time, and in the title the scenario and the playback speed.
// The view follows the CoM in x; y is fixed over the whole animation.
//
// Geometry of a frame, from one (interpolated) trajectory row, with
// t = (cos φ, sin φ) the trunk axis, e = (cos φ_l, sin φ_l) the leg axis
// (foot → hip), c = (x, y) the whole-body CoM, r_t the trunk's hip_to_com,
// r_l the leg's (XTSLIP; 0 for the massless TSLIP leg), m = m_t + m_l
// (docs/conventions.md, "Frame and angles" and "XTSLIP"):
//   hip        h   = c − (m_t r_t t − m_l r_l e) / m    (TSLIP: c − r_t t)
//   trunk CoM  c_t = h + r_t t
//   trunk rod  c_t ± (L/2) t
//   foot       stance: (foot_x, 0);  flight: h − l e, l = leg_length (the rest length)
//   VPP        c_t + r_VPP (cos(φ + γ), sin(φ + γ)),  γ = vpp_angle
//              (aVPPC and eVPPC on XTSLIP put the VPP relative to the trunk CoM)
//   GRF tip    foot + grf_scale (grf_x, grf_y) / (m g)
//
// Frames are at t_k = from + k Δ, Δ = speed · delay, where delay is the GIF
// frame delay 1/fps rounded to whole hundredths of a second (the GIF
// format's unit), so that a speed of 1 plays in real time. The trajectory
// is interpolated linearly at t_k; the phase is the one of the sample at or
// before t_k. At most max_frames frames are drawn: a longer animation stops
// there, and the report says how far it got.
//
// What is animated: DIR is the output folder of a run (trajectory.csv,
// summary.json), of a comparison (its first variant is animated, or the one
// named by `--variant NAME`), or a variant folder DIR/variants/<k>-<name>/ of
// a comparison (its parameters are in ../../summary.json). The GIF goes next
// to the trajectory it shows, as animation.gif; the gnuplot script
// animation.gp is kept beside it for restyling. The GIF is written to a
// temporary name and renamed when gnuplot has finished, so a reader never
// sees half an animation.
//
// Still frames (`--frames 0,25,45`): instead of the GIF, the frames with
// those indices of the same frame plan (frame k is at t = from + k Δ, the
// k-th picture of the GIF the same options would draw, counted from 0) as
// 640 x 480 PNGs frame_<k>.png beside the trajectory, and their script
// frames.gp; written through the output folder's staging folder like the GIF.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "bodies/legged_model.h"  // Point2

namespace vppsim {

// What the drawing needs to know of the model and the hip-torque law.
struct AnimationBody {
  double trunk_mass = 80, trunk_inertia = 10.5, trunk_hip_to_com = 0.075;
  double leg_mass = 0, leg_hip_to_com = 0;  // 0 for the massless TSLIP leg
  double gravity = 9.81;
  double r_vpp = std::numeric_limits<double>::quiet_NaN();  // NaN: the hip-torque law has no VPP

  double totalMass() const { return trunk_mass + leg_mass; }
  // L = sqrt(12 J_t / m_t): the uniform rod with the trunk's mass and inertia.
  double trunkLength() const;
};

// The trajectory.csv columns the animation reads (SI, radians).
struct AnimationSample {
  double t = 0;
  bool stance = false;
  double x = 0, y = 0, phi = 0;
  double leg_length = 0, leg_angle = 0;
  double grf_x = 0, grf_y = 0, foot_x = 0, vpp_angle = 0;
};

// The drawn points of one frame; the VPP is NaN without a VPP, the GRF tip
// NaN in flight.
struct AnimationFrame {
  double t = 0;
  bool stance = false;
  Point2 com, trunk_com, hip, foot, trunk_tail, trunk_head, vpp, grf_tip;
};

// The geometry above for one row; grf_scale in metres per body weight.
AnimationFrame frameGeometry(const AnimationSample& sample, const AnimationBody& body, double grf_scale);

// The trajectory at time t by linear interpolation between the samples
// around it (exactly the sample at a sample's time); the phase is the one
// of the sample at or before t. samples must be sorted by time and not
// empty; t is clamped to their time span.
AnimationSample sampleAt(const std::vector<AnimationSample>& samples, double t);

// Reads trajectory.csv (header with the columns of docs/conventions.md, in
// any order). Throws std::invalid_argument naming the file, and the line or
// the column, on a missing file, a missing column, a short row or a
// malformed number, and for a file without rows or with times going back.
std::vector<AnimationSample> readTrajectoryCsv(const std::string& path);

struct AnimationOptions {
  double speed = 1;                                        // 1 real time, 0.25 four times slower; (0, 100]
  double fps = 25;                                         // frames per second of playback; [1, 50]
  double from = std::numeric_limits<double>::quiet_NaN();  // start (s); NaN: the first sample
  double to = std::numeric_limits<double>::quiet_NaN();    // end (s); NaN: the last sample
  double grf_scale = 0.5;                                  // arrow length per body weight (m); [0, 10]
  std::size_t max_frames = 3000;
  std::string variant;              // the variant of a comparison to animate; "": the first
  std::vector<std::size_t> frames;  // PNG frames to draw instead of the GIF (indices); empty: the GIF
};

// The frame indices of `--frames`: decimal whole numbers separated by ',',
// at most kMaxStillFrames of them, none twice. Throws std::invalid_argument
// quoting the text.
inline constexpr std::size_t kMaxStillFrames = 100;
std::vector<std::size_t> parseFrameList(const std::string& text);
// The file of still frame k: frame_<k>.png.
std::string stillFrameName(std::size_t k);

struct FramePlan {
  std::vector<double> times;   // simulated time of each frame (s)
  int delay_centiseconds = 4;  // GIF delay between frames
  bool capped = false;         // max_frames reached before `to`
};

// Frame times over [from, to] of a trajectory spanning [t_first, t_last].
// Throws std::invalid_argument for options out of range or an empty interval.
FramePlan planFrames(double t_first, double t_last, const AnimationOptions& options);

// Where the trajectory and the parameters of DIR are, and where the GIF goes.
struct AnimationSource {
  std::string trajectory_path;
  std::string gif_path;
  std::string title;  // the scenario name, and the variant's in a comparison
  AnimationBody body;
};

// Resolves DIR as described above; variant names the variant of a
// comparison ("": the first). Throws std::invalid_argument naming the
// missing file or summary.json entry (a sweep folder has no trajectory), or
// an unknown variant with the list of those there are.
AnimationSource findAnimationSource(const std::string& dir, const std::string& variant = "");

// The gnuplot script: a data block with one row per frame, then one plot per
// frame, written to output_name (relative to the script's folder). With
// still_frames (indices into frames), only those are drawn, each to the
// temporary name of its stillFrameName (plotTemporary), and output_name is unused.
std::string animationScript(const std::vector<AnimationFrame>& frames, const AnimationSource& source,
                            const AnimationOptions& options, const FramePlan& plan,
                            const std::string& output_name,
                            const std::vector<std::size_t>& still_frames = {});

struct AnimationReport {
  std::string gif_path;                  // "" when still frames were drawn
  std::vector<std::string> frame_paths;  // the still frames drawn
  std::size_t frames = 0;
  double from = 0, to = 0;  // simulated time of the first and last frame (s)
  std::string note;         // set when the frame limit cut the animation short
};

// Reads DIR, renders the GIF (or the still frames) and renames it into place. Throws
// std::invalid_argument for bad input (nothing written) and
// std::runtime_error when gnuplot is missing (nothing written) or fails.
AnimationReport writeAnimation(const std::string& dir, const AnimationOptions& options);

}  // namespace vppsim
