// The animated GIF of a run: reading DIR, the frame geometry and the gnuplot
// script. What is drawn and the equations are in animation.h.
#include "output/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "output/columns.h"
#include "output/output_files.h"
#include "output/output_folder.h"
#include "output/results.h"
#include "bodies/geometry.h"
#include "controllers/registry.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Margin around the drawing (m) and the view's width against its height,
// about the plot area of a 640 x 480 GIF.
constexpr double kViewMargin = 0.15;
constexpr double kViewAspect = 1.45;

Point2 plus(Point2 a, double s, Point2 d) { return {a.x + s * d.x, a.y + s * d.y}; }

double lerp(double a, double b, double w) { return a + w * (b - a); }

std::string text(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json readJson(const fs::path& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readWholeFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument(path.string() + ": not a JSON object");
  return j;
}

// The member `key` of an object, or an empty object when there is none.
const nlohmann::json& member(const nlohmann::json& j, const char* key) {
  static const nlohmann::json empty = nlohmann::json::object();
  return j.is_object() && j.contains(key) ? j[key] : empty;
}

// The number at a path of keys ("model", "trunk", "mass") of a run's entry.
double jsonNumber(const nlohmann::json& run, std::initializer_list<const char*> keys, const fs::path& file) {
  const nlohmann::json* j = &run;
  std::string where;
  for (const char* key : keys) {
    where += (where.empty() ? "" : "/") + std::string(key);
    if (!j->is_object() || !j->contains(key))
      throw std::invalid_argument(file.string() + ": no entry " + where);
    j = &(*j)[key];
  }
  if (!j->is_number() || !std::isfinite(j->get<double>()))
    throw std::invalid_argument(file.string() + ": " + where + " is not a finite number");
  return j->get<double>();
}

// The distance from the trunk CoM to the VPP that the run's hip-torque law
// draws (LawEntry::draws), from the law's name and parameters in
// summary.json; nullopt for a law without one or a name not registered.
std::optional<double> vppDistanceOf(const nlohmann::json& run, const fs::path& file) {
  const nlohmann::json& law = member(member(run, "control"), "hip_torque");
  const nlohmann::json& name = member(law, "law");
  if (!name.is_string()) return std::nullopt;
  const LawEntry* entry = findLaw(Slot::HipTorque, name.get<std::string>());
  if (!entry || !entry->draws) return std::nullopt;
  ParamValues params;
  for (const auto& [key, value] : member(law, "params").items())
    if (value.is_number()) params[key] = value.get<double>();
  for (const ParamSpec& spec : entry->params)
    if (!spec.list && !spec.optional && params.count(spec.name) == 0)
      throw std::invalid_argument(file.string() + ": control.hip_torque.params has no number " + spec.name);
  const std::optional<double> distance = entry->draws(params).vpp_distance;
  if (distance && !std::isfinite(*distance))
    throw std::invalid_argument(file.string() + ": control.hip_torque's VPP distance is not a finite number");
  return distance;
}

AnimationBody bodyOf(const nlohmann::json& run, const fs::path& file) {
  AnimationBody b;
  b.trunk_mass = jsonNumber(run, {"model", "trunk", "mass"}, file);
  b.trunk_inertia = jsonNumber(run, {"model", "trunk", "inertia"}, file);
  b.trunk_hip_to_com = jsonNumber(run, {"model", "trunk", "hip_to_com"}, file);
  b.leg_mass = jsonNumber(run, {"model", "leg", "mass"}, file);
  b.leg_hip_to_com = jsonNumber(run, {"model", "leg", "hip_to_com"}, file);
  b.gravity = jsonNumber(run, {"model", "gravity"}, file);
  b.r_vpp = vppDistanceOf(run, file).value_or(std::numeric_limits<double>::quiet_NaN());
  if (!(b.trunk_mass > 0 && b.trunk_inertia > 0 && b.gravity > 0 && b.leg_mass >= 0))
    throw std::invalid_argument(file.string() + ": model masses, inertia and gravity must be positive");
  return b;
}

// A name read back from summary.json titles the animation: it must be one
// the scenario reader would accept (scenario/text_rules.h), since the file may
// have been edited since vppsim wrote it.
std::string checkedName(const nlohmann::json& name, const std::string& where, const fs::path& file) {
  if (!name.is_string()) throw std::invalid_argument(file.string() + ": " + where + " is not a string");
  const std::string problem = nameProblem(name.get<std::string>());
  if (!problem.empty()) throw std::invalid_argument(file.string() + ": " + where + ": " + problem);
  return name.get<std::string>();
}

std::string scenarioName(const nlohmann::json& summary, const fs::path& file) {
  const nlohmann::json& name = member(member(summary, "scenario"), "name");
  if (name.is_null() || name.empty()) return "vppsim run";
  return checkedName(name, "scenario/name", file);
}

// A variant's folder as variantFolder() writes it, "variants/<k>-<slug>":
// one folder below variants/, lowercase letters, digits and '-' only, and
// both real folders, not symlinks, so that the GIF stays inside dir.
fs::path checkedVariantFolder(const fs::path& dir, const nlohmann::json& folder, const fs::path& file) {
  const std::string f = folder.is_string() ? folder.get<std::string>() : std::string();
  const std::string prefix = std::string(files::kVariants) + "/";
  const std::string rest = f.rfind(prefix, 0) == 0 ? f.substr(prefix.size()) : std::string();
  const bool well_formed =
      !rest.empty() && rest.size() <= 120 && std::all_of(rest.begin(), rest.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
      });
  if (!well_formed)
    throw std::invalid_argument(file.string() + ": variant folder \"" + quotedForMessage(f) +
                                "\" is not variants/<k>-<name>");
  for (const fs::path& p : {dir / files::kVariants, dir / f})
    if (!fs::is_directory(fs::symlink_status(p)))
      throw std::invalid_argument(p.string() + ": not a folder (a symlink is not followed)");
  return dir / f;
}

// The variant entry of a comparison's summary whose folder is `folder`.
const nlohmann::json* findVariant(const nlohmann::json& summary, const std::string& folder) {
  for (const auto& v : member(summary, "variants"))
    if (member(v, "folder").is_string() && v["folder"].get<std::string>() == folder) return &v;
  return nullptr;
}

AnimationSource sourceOfRun(const nlohmann::json& run, const fs::path& summary_file, const fs::path& run_dir,
                            const std::string& title) {
  AnimationSource s;
  s.trajectory_path = (run_dir / files::kTrajectory).string();
  s.gif_path = (run_dir / files::kAnimation).string();
  s.title = title;
  s.body = bodyOf(run, summary_file);
  return s;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
}  // namespace

double AnimationBody::trunkLength() const { return std::sqrt(12.0 * trunk_inertia / trunk_mass); }

AnimationFrame frameGeometry(const AnimationSample& s, const AnimationBody& body, double grf_scale) {
  const Point2 trunk_axis{std::cos(s.phi), std::sin(s.phi)};
  const Point2 leg_axis{std::cos(s.leg_angle), std::sin(s.leg_angle)};
  const double m = body.totalMass();
  AnimationFrame f;
  f.t = s.t;
  f.stance = s.stance;
  f.com = {s.x, s.y};
  f.hip =
      hipFromCom(f.com, body.leg_mass / m, body.trunk_hip_to_com, trunk_axis, body.leg_hip_to_com, leg_axis);
  f.trunk_com = plus(f.hip, body.trunk_hip_to_com, trunk_axis);
  f.trunk_tail = plus(f.trunk_com, -0.5 * body.trunkLength(), trunk_axis);
  f.trunk_head = plus(f.trunk_com, 0.5 * body.trunkLength(), trunk_axis);
  f.foot = s.stance ? Point2{s.foot_x, 0.0} : plus(f.hip, -s.leg_length, leg_axis);
  const double vpp_direction = s.phi + s.vpp_angle;
  f.vpp = std::isnan(body.r_vpp)
              ? Point2{kNaN, kNaN}
              : plus(f.trunk_com, body.r_vpp, {std::cos(vpp_direction), std::sin(vpp_direction)});
  const double per_newton = grf_scale / (m * body.gravity);
  f.grf_tip = s.stance ? plus(f.foot, per_newton, {s.grf_x, s.grf_y}) : Point2{kNaN, kNaN};
  return f;
}

AnimationSample sampleAt(const std::vector<AnimationSample>& samples, double t) {
  if (samples.empty()) throw std::invalid_argument("sampleAt: no samples");
  const auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                      [](double time, const AnimationSample& s) { return time < s.t; });
  if (after == samples.begin()) return samples.front();
  if (after == samples.end()) return samples.back();
  const AnimationSample& a = *(after - 1);
  const AnimationSample& b = *after;
  const double w = (t - a.t) / (b.t - a.t);
  AnimationSample out = a;
  out.t = t;
  out.x = lerp(a.x, b.x, w);
  out.y = lerp(a.y, b.y, w);
  out.phi = lerp(a.phi, b.phi, w);
  out.leg_length = lerp(a.leg_length, b.leg_length, w);
  out.leg_angle = lerp(a.leg_angle, b.leg_angle, w);
  out.grf_x = lerp(a.grf_x, b.grf_x, w);
  out.grf_y = lerp(a.grf_y, b.grf_y, w);
  out.foot_x = lerp(a.foot_x, b.foot_x, w);
  out.vpp_angle = lerp(a.vpp_angle, b.vpp_angle, w);
  return out;
}

namespace {
// The phase a trajectory.csv row names, by the phase names of bodies/signals.h.
Phase phaseOf(const std::string& name, const std::string& where) {
  for (Phase phase :
       {Phase::FlightAscent, Phase::FlightDescent, Phase::StanceCompression, Phase::StanceDecompression})
    if (name == phaseName(phase)) return phase;
  throw std::invalid_argument(where + "phase: unknown phase '" + quotedForMessage(name) + "'");
}
}  // namespace

std::vector<AnimationSample> readTrajectoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": not found (the output folder of `vppsim run` has it)");
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(path + ": empty file");
  const std::vector<std::string> header = splitCsv(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  // The names are those the writer's table declares (output/columns.h).
  const auto index = [&](const char* name) {
    trajectoryColumnNumber(name);
    const auto it = column.find(name);
    if (it == column.end()) throw std::invalid_argument(path + ":1: no column '" + std::string(name) + "'");
    return it->second;
  };
  const std::size_t t = index("t"), phase = index("phase"), x = index("x"), y = index("y"),
                    phi = index("phi"), leg_length = index("leg_length"), leg_angle = index("leg_angle"),
                    grf_x = index("grf_x"), grf_y = index("grf_y"), foot_x = index("foot_x"),
                    vpp_angle = index("vpp_angle");
  std::vector<AnimationSample> samples;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (cells.size() < header.size())
      throw std::invalid_argument(where + "has " + std::to_string(cells.size()) + " of " +
                                  std::to_string(header.size()) + " columns");
    const auto number = [&](std::size_t i) {
      const std::string& c = cells[i];
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0')
        throw std::invalid_argument(where + header[i] + ": not a number: '" + quotedForMessage(c) + "'");
      if (!std::isfinite(v))  // the geometry and the view need finite values
        throw std::invalid_argument(where + header[i] + ": not a finite number: '" + c + "'");
      return v;
    };
    AnimationSample s;
    s.stance = inStance(phaseOf(cells[phase], where));
    s.t = number(t);
    s.x = number(x);
    s.y = number(y);
    s.phi = number(phi);
    s.leg_length = number(leg_length);
    s.leg_angle = number(leg_angle);
    s.grf_x = number(grf_x);
    s.grf_y = number(grf_y);
    s.foot_x = number(foot_x);
    s.vpp_angle = number(vpp_angle);
    if (!samples.empty() && !(s.t >= samples.back().t))
      throw std::invalid_argument(where + "t: time goes back, " + text(s.t) + " after " +
                                  text(samples.back().t));
    samples.push_back(s);
  }
  if (samples.empty()) throw std::invalid_argument(path + ": no rows");
  return samples;
}

FramePlan planFrames(double t_first, double t_last, const AnimationOptions& o) {
  if (!(o.speed > 0 && o.speed <= 100))
    throw std::invalid_argument("--speed must be in (0, 100], got " + text(o.speed));
  if (!(o.fps >= 1 && o.fps <= 50))
    throw std::invalid_argument("--fps must be in [1, 50], got " + text(o.fps));
  if (!(o.grf_scale >= 0 && o.grf_scale <= 10))
    throw std::invalid_argument("--grf-scale must be in [0, 10] m per body weight, got " + text(o.grf_scale));
  if (o.max_frames < 1) throw std::invalid_argument("the frame limit must be at least 1");
  const std::string span = "the trajectory spans [" + text(t_first) + ", " + text(t_last) + "] s";
  const double from = std::isnan(o.from) ? t_first : o.from;
  const double to = std::isnan(o.to) ? t_last : o.to;
  if (!(from >= t_first && from <= t_last))
    throw std::invalid_argument("--from " + text(from) + " s is outside the run: " + span);
  if (!(to >= t_first && to <= t_last))
    throw std::invalid_argument("--to " + text(to) + " s is outside the run: " + span);
  if (!(to >= from))
    throw std::invalid_argument("--to " + text(to) + " s is before --from " + text(from) + " s");
  FramePlan plan;
  plan.delay_centiseconds = static_cast<int>(std::lround(100.0 / o.fps));
  const double step = o.speed * plan.delay_centiseconds / 100.0;
  // The tolerance keeps a frame at `to` when (to - from) / step is whole.
  const double wanted = std::floor((to - from) / step + 1e-9) + 1.0;
  const std::size_t n =
      wanted > static_cast<double>(o.max_frames) ? o.max_frames : static_cast<std::size_t>(wanted);
  plan.capped = wanted > static_cast<double>(o.max_frames);
  for (std::size_t k = 0; k < n; ++k) plan.times.push_back(from + static_cast<double>(k) * step);
  return plan;
}

std::vector<std::size_t> parseFrameList(const std::string& text) {
  std::vector<std::size_t> frames;
  const std::string quoted = "--frames \"" + quotedForMessage(text) + "\"";
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    // At most 9 digits: a frame number, not a count of anything larger.
    if (item.empty() || item.size() > 9 ||
        !std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw std::invalid_argument(quoted +
                                  ": expected frame numbers such as 0,25,45 (whole numbers from 0, "
                                  "separated by commas)");
    const std::size_t k = std::stoul(item);
    if (std::find(frames.begin(), frames.end(), k) != frames.end())
      throw std::invalid_argument(quoted + ": frame " + item + " is given twice");
    frames.push_back(k);
    if (frames.size() > kMaxStillFrames)
      throw std::invalid_argument(quoted + ": at most " + std::to_string(kMaxStillFrames) + " frames");
    if (comma == text.size()) return frames;
    start = comma + 1;
  }
}

std::string stillFrameName(std::size_t k) { return "frame_" + std::to_string(k) + ".png"; }

namespace {
// The variant of a comparison's summary to animate: the one named, or the
// first; an unknown name is refused with the names there are.
const nlohmann::json& chosenVariant(const nlohmann::json& summary, const std::string& variant,
                                    const fs::path& file) {
  const auto& variants = summary["variants"];
  if (!variants.is_array() || variants.empty())
    throw std::invalid_argument(file.string() + ": no entry variants/0/folder");
  if (variant.empty()) return variants[0];
  std::string names;
  for (const auto& v : variants) {
    const nlohmann::json& name = member(v, "name");
    if (name.is_string() && name.get<std::string>() == variant) return v;
    if (name.is_string())
      names += (names.empty() ? "\"" : ", \"") + quotedForMessage(name.get<std::string>()) + "\"";
  }
  throw std::invalid_argument("--variant \"" + quotedForMessage(variant) + "\": " + file.string() +
                              " has no such variant; its variants: " + names);
}
}  // namespace

AnimationSource findAnimationSource(const std::string& dir, const std::string& variant) {
  fs::path d = fs::path(dir).lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  if (!fs::is_directory(d)) throw std::invalid_argument(dir + ": no such folder");
  const fs::path summary_file = d / files::kSummary;
  if (fs::exists(summary_file)) {
    const nlohmann::json summary = readJson(summary_file);
    const std::string name = scenarioName(summary, summary_file);
    if (summary.contains("sweep"))
      throw std::invalid_argument(
          summary_file.string() +
          ": a sweep has no trajectory to animate; animate a run of one of its points");
    if (summary.contains("variants")) {
      const nlohmann::json& chosen = chosenVariant(summary, variant, summary_file);
      if (!chosen.is_object() || !chosen.contains("folder") || !chosen["folder"].is_string())
        throw std::invalid_argument(summary_file.string() + ": a variant has no folder");
      const std::string title =
          chosen.contains("name") ? checkedName(chosen["name"], "variant name", summary_file) : "variant 1";
      return sourceOfRun(chosen, summary_file, checkedVariantFolder(d, chosen["folder"], summary_file),
                         name + " — " + title);
    }
    if (!variant.empty())
      throw std::invalid_argument("--variant \"" + quotedForMessage(variant) +
                                  "\": " + summary_file.string() + " is a single run, not a comparison");
    return sourceOfRun(summary, summary_file, d, name);
  }
  if (!variant.empty())
    throw std::invalid_argument("--variant \"" + quotedForMessage(variant) + "\": " + dir +
                                " is not a comparison's output folder (it has no " + files::kSummary + ")");
  // A variant folder: its parameters are in the comparison's summary.json.
  const fs::path compare_dir = d.parent_path().parent_path();
  const fs::path compare_summary = (compare_dir.empty() ? fs::path(".") : compare_dir) / files::kSummary;
  if (d.parent_path().filename() == files::kVariants && fs::exists(compare_summary)) {
    const nlohmann::json summary = readJson(compare_summary);
    const std::string folder = std::string(files::kVariants) + "/" + d.filename().string();
    const nlohmann::json* variant = summary.contains("variants") ? findVariant(summary, folder) : nullptr;
    if (!variant)
      throw std::invalid_argument(compare_summary.string() + ": no variant with folder " + folder);
    const std::string variant_name =
        variant->contains("name") ? checkedName((*variant)["name"], "variant name", compare_summary) : folder;
    checkedVariantFolder(compare_dir.empty() ? fs::path(".") : compare_dir, folder, compare_summary);
    return sourceOfRun(*variant, compare_summary, d,
                       scenarioName(summary, compare_summary) + " — " + variant_name);
  }
  throw std::invalid_argument(summary_file.string() +
                              ": not found (DIR must be an output folder of `vppsim run`)");
}

namespace {
// The frames as a data block, each frame's time and view centre, and the
// still frames' indices (from 0) and files, drawn to their temporary names.
std::string frameData(const std::vector<AnimationFrame>& frames,
                      const std::vector<std::size_t>& still_frames) {
  std::ostringstream g;
  g << "# t, trunk tail x y, trunk head x y, hip x y, foot x y, CoM x y, VPP x y, GRF tip x y (m)\n"
    << "$frames << EOD\n";
  for (const AnimationFrame& f : frames) {
    g << text(f.t);
    for (const Point2& p : {f.trunk_tail, f.trunk_head, f.hip, f.foot, f.com, f.vpp, f.grf_tip})
      g << ' ' << text(p.x) << ' ' << text(p.y);
    g << "\n";
  }
  g << "EOD\n";
  // The time stamp and the view's centre (the CoM's x) of each frame.
  g << "array frame_time[" << frames.size() << "]\narray view_centre[" << frames.size() << "]\n";
  for (std::size_t k = 0; k < frames.size(); ++k)
    g << "frame_time[" << k + 1 << "] = " << text(frames[k].t) << "; view_centre[" << k + 1
      << "] = " << text(frames[k].com.x) << "\n";
  if (!still_frames.empty())
    g << "array still_frame[" << still_frames.size() << "]\narray still_file[" << still_frames.size()
      << "]\n";
  for (std::size_t j = 0; j < still_frames.size(); ++j)
    g << "still_frame[" << j + 1 << "] = " << still_frames[j] << "; still_file[" << j + 1
      << "] = " << gpString(plotTemporary(stillFrameName(still_frames[j]))) << "\n";
  return g.str();
}

}  // namespace

std::string animationScript(const std::vector<AnimationFrame>& frames, const AnimationSource& source,
                            const AnimationOptions& options, const FramePlan& plan,
                            const std::string& output_name, const std::vector<std::size_t>& still_frames) {
  double y_top = 0;
  for (const AnimationFrame& f : frames)
    for (const Point2& p : {f.trunk_head, f.trunk_tail, f.hip, f.vpp})
      if (std::isfinite(p.y)) y_top = std::max(y_top, p.y);
  const double y_bottom = -kViewMargin;
  y_top += kViewMargin;
  const double width = kViewAspect * (y_top - y_bottom);
  const bool has_vpp = !std::isnan(source.body.r_vpp);
  std::ostringstream g;
  const bool stills = !still_frames.empty();
  g << "# vppsim animate: " << frames.size() << " frames of " << gpString(source.trajectory_path) << "\n";
  if (stills)
    g << "set terminal pngcairo size 640,480 noenhanced font ',10'\n";
  else
    g << "set terminal gif animate delay " << plan.delay_centiseconds
      << " size 640,480 noenhanced font ',10'\n"
      << "set output " << gpString(output_name) << "\n";
  g << frameData(frames, still_frames);
  const std::string speed =
      options.speed == 1 ? std::string("real time") : text(options.speed) + " x real time";
  g << "set title " << gpString(source.title + " (" + speed + ")") << "\n"
    << "set size ratio -1\n"
    << "set yrange [" << text(y_bottom) << ":" << text(y_top) << "]\n"
    << "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
    << "set key top right opaque\n"
    << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 2 lc rgb 'black' back\n"
    << (stills ? "do for [j=1:" + std::to_string(still_frames.size()) +
                     "] {\n  i = still_frame[j]\n  set output still_file[j]\n"
               : "do for [i=0:" + std::to_string(frames.size() - 1) + "] {\n")
    << "  set xrange [view_centre[i+1] - " << text(width / 2) << ":view_centre[i+1] + " << text(width / 2)
    << "]\n"
    << "  set label 1 sprintf('t = %.3f s', frame_time[i+1]) at graph 0.03, graph 0.93 front\n"
    << "  plot $frames every ::i::i using 2:3:($4-$2):($5-$3) with vectors nohead lw 8 lc rgb '#606060' "
       "title 'trunk', \\\n"
    << "       $frames every ::i::i using 6:7:($8-$6):($9-$7) with vectors nohead lw 3 lc rgb '#1f5fbf' "
       "title 'leg', \\\n"
    << "       $frames every ::i::i using 6:7 with points pt 7 ps 0.8 lc rgb '#1f5fbf' notitle, \\\n"
    << "       $frames every ::i::i using 8:9 with points pt 7 ps 1.2 lc rgb 'black' title 'foot', \\\n"
    << "       $frames every ::i::i using 10:11 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'CoM', \\\n";
  if (has_vpp)
    g << "       $frames every ::i::i using 12:13 with points pt 7 ps 1.5 lc rgb '#d62728' title 'VPP', \\\n";
  g << "       $frames every ::i::i using 8:9:($14-$8):($15-$9) with vectors head filled lw 2 lc rgb "
       "'#2ca02c' title "
    << gpString("GRF (" + text(options.grf_scale) + " m per body weight)") << "\n"
    << "}\n"
    << "set output\n";
  return g.str();
}

namespace {
// Each still frame asked for must be a frame of the plan.
void checkStillFrames(const std::vector<std::size_t>& stills, const FramePlan& plan) {
  for (std::size_t k : stills)
    if (k >= plan.times.size())
      throw std::invalid_argument("--frames: frame " + std::to_string(k) + " is beyond the last frame, " +
                                  std::to_string(plan.times.size() - 1) + " (t = " + text(plan.times.back()) +
                                  " s; frame k is at t = " + text(plan.times.front()) + " + k * " +
                                  text(plan.times.size() > 1 ? plan.times[1] - plan.times[0] : 0.0) + " s)");
}
}  // namespace

AnimationReport writeAnimation(const std::string& dir, const AnimationOptions& options) {
  const AnimationSource source = findAnimationSource(dir, options.variant);
  const std::vector<AnimationSample> samples = readTrajectoryCsv(source.trajectory_path);
  const FramePlan plan = planFrames(samples.front().t, samples.back().t, options);
  checkStillFrames(options.frames, plan);
  std::vector<AnimationFrame> frames;
  frames.reserve(plan.times.size());
  for (double t : plan.times)
    frames.push_back(frameGeometry(sampleAt(samples, t), source.body, options.grf_scale));

  // Checked before anything is written, so a missing gnuplot leaves DIR as it was.
  if (!gnuplotAvailable())
    throw std::runtime_error("gnuplot not found: cannot render " + source.gif_path +
                             " (tools/install-deps.sh installs it)");
  // Drawn in the staging folder of the run's folder and added to its results.
  const fs::path gif(source.gif_path);
  const fs::path folder = gif.parent_path().empty() ? fs::path(".") : gif.parent_path();
  const bool stills = !options.frames.empty();
  std::vector<std::string> drawn;
  for (std::size_t k : options.frames) drawn.push_back(stillFrameName(k));
  if (!stills) drawn.push_back(gif.filename().string());
  OutputFolder output = OutputFolder::claim(folder.string(), false, OutputFolder::Kind::Addition);
  const std::string script =
      animationScript(frames, source, options, plan, plotTemporary(gif.filename().string()), options.frames);
  const std::string problem =
      runGnuplot(output.staging(), stills ? files::kFramesScript : files::kAnimationScript, script, drawn,
                 folder.string());
  if (!problem.empty()) throw std::runtime_error(problem);
  output.commit();

  AnimationReport report;
  if (stills)
    for (const std::string& f : drawn) report.frame_paths.push_back((folder / f).string());
  else
    report.gif_path = source.gif_path;
  report.frames = stills ? drawn.size() : frames.size();
  report.from = plan.times.front();
  report.to = plan.times.back();
  if (plan.capped)
    report.note = "stopped at the limit of " + std::to_string(options.max_frames) +
                  " frames, t = " + text(report.to) + " s of " +
                  text(std::isnan(options.to) ? samples.back().t : options.to) +
                  " s; choose a part with --from/--to, or a higher --speed or lower --fps";
  return report;
}

}  // namespace vppsim
