// The animation of a run (output/animation.h): the frame geometry against
// hand-computed poses, the resampling of the trajectory, the frame plan,
// how DIR is resolved, and the `vppsim animate` command end to end (a GIF,
// exit status 2 naming the missing file, 4 without gnuplot).
#include <gtest/gtest.h>

#include "cli_support.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "output/animation.h"
#include "output/output_folder.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;
constexpr double kTight = 1e-12;

std::string invalidArgumentMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

const char* const kTrajectoryHeader =
    "t,phase,x,y,phi,vx,vy,phidot,leg_length,leg_angle,leg_force,hip_torque,grf_x,grf_y,foot_x,"
    "rest_length,vpp_angle,energy\n";

// The TSLIP defaults with VPPC's r_VPP 0.08 m.
AnimationBody tslipBody() {
  AnimationBody b;
  b.r_vpp = 0.08;
  return b;
}

TEST(AnimationGeometry, UprightTrunkAndLegAt60DegreesInFlight) {
  AnimationSample s;
  s.x = 0.3;
  s.y = 1.0;
  s.phi = kPi / 2;
  s.leg_angle = kPi / 3;
  s.leg_length = 0.9;
  const AnimationFrame f = frameGeometry(s, tslipBody(), 0.5);
  // Hip r_CoM = 0.075 m below the CoM; foot 0.9 m from the hip along -(cos 60, sin 60).
  EXPECT_NEAR(f.hip.x, 0.3, kTight);
  EXPECT_NEAR(f.hip.y, 0.925, kTight);
  EXPECT_NEAR(f.trunk_com.y, 1.0, kTight);
  EXPECT_NEAR(f.foot.x, 0.3 - 0.45, kTight);
  EXPECT_NEAR(f.foot.y, 0.925 - 0.9 * std::sqrt(3.0) / 2, kTight);
  EXPECT_NEAR(f.vpp.x, 0.3, kTight);
  EXPECT_NEAR(f.vpp.y, 1.08, kTight);
  // The rod with J = 10.5 kg m^2, m = 80 kg: L = sqrt(12 * 10.5 / 80) = 1.25499... m.
  EXPECT_NEAR(tslipBody().trunkLength(), 1.2549900398011133, kTight);
  EXPECT_NEAR(f.trunk_head.y, 1.0 + 1.2549900398011133 / 2, kTight);
  EXPECT_NEAR(f.trunk_tail.y, 1.0 - 1.2549900398011133 / 2, kTight);
  EXPECT_NEAR(f.trunk_head.x, 0.3, kTight);
  EXPECT_TRUE(std::isnan(f.grf_tip.x) && std::isnan(f.grf_tip.y)) << "no GRF in flight";
}

TEST(AnimationGeometry, VppIsRotatedFromTheTrunkAxisByTheVppAngle) {
  AnimationSample s;
  s.y = 1.0;
  s.phi = 80 * kPi / 180;
  s.vpp_angle = 40 * kPi / 180;  // the CoM -> VPP direction is at 120 deg
  const AnimationFrame f = frameGeometry(s, tslipBody(), 0.5);
  EXPECT_NEAR(f.vpp.x - f.com.x, 0.08 * -0.5, kTight);
  EXPECT_NEAR(f.vpp.y - f.com.y, 0.08 * std::sqrt(3.0) / 2, kTight);

  AnimationBody no_vpp = tslipBody();
  no_vpp.r_vpp = std::nan("");
  EXPECT_TRUE(std::isnan(frameGeometry(s, no_vpp, 0.5).vpp.x));
}

TEST(AnimationGeometry, StanceFootOnTheGroundAndGrfArrowAlongTheGrf) {
  AnimationSample s;
  s.stance = true;
  s.x = 0.1;
  s.y = 0.9;
  s.phi = kPi / 2;
  s.leg_angle = 1.4;
  s.leg_length = 0.85;
  s.foot_x = -0.05;
  s.grf_x = 300;
  s.grf_y = 1569.6;  // two body weights, m g = 784.8 N
  const AnimationFrame f = frameGeometry(s, tslipBody(), 0.5);
  EXPECT_EQ(f.foot.x, -0.05);
  EXPECT_EQ(f.foot.y, 0.0);
  // 0.5 m per body weight: (300, 1569.6) N -> (0.19113..., 1.0) m.
  EXPECT_NEAR(f.grf_tip.x - f.foot.x, 0.5 * 300 / 784.8, kTight);
  EXPECT_NEAR(f.grf_tip.y - f.foot.y, 1.0, kTight);
  const double cross = (f.grf_tip.x - f.foot.x) * s.grf_y - (f.grf_tip.y - f.foot.y) * s.grf_x;
  EXPECT_NEAR(cross, 0.0, 1e-9) << "the arrow is parallel to the GRF";
}

TEST(AnimationGeometry, XtslipHipFromTheWholeBodyCom) {
  AnimationBody b;
  b.trunk_mass = 54;
  b.trunk_inertia = 10.6;
  b.trunk_hip_to_com = 0.33;
  b.leg_mass = 26;
  b.leg_hip_to_com = 0.45;
  const double phi = 100 * kPi / 180, phi_leg = 70 * kPi / 180;
  const Point2 hip{0.1, 0.95};
  // Trunk CoM 0.33 m up the trunk axis, leg CoM 0.45 m down the leg axis.
  const Point2 trunk{hip.x + 0.33 * std::cos(phi), hip.y + 0.33 * std::sin(phi)};
  const Point2 leg{hip.x - 0.45 * std::cos(phi_leg), hip.y - 0.45 * std::sin(phi_leg)};
  AnimationSample s;
  s.x = (54 * trunk.x + 26 * leg.x) / 80;
  s.y = (54 * trunk.y + 26 * leg.y) / 80;
  s.phi = phi;
  s.leg_angle = phi_leg;
  s.leg_length = 1.0;
  const AnimationFrame f = frameGeometry(s, b, 0.5);
  EXPECT_NEAR(f.hip.x, hip.x, kTight);
  EXPECT_NEAR(f.hip.y, hip.y, kTight);
  EXPECT_NEAR(f.trunk_com.x, trunk.x, kTight);
  EXPECT_NEAR(f.trunk_com.y, trunk.y, kTight);
  EXPECT_NEAR(f.foot.y, hip.y - std::sin(phi_leg), kTight);
}

std::vector<AnimationSample> threeSamples() {
  std::vector<AnimationSample> v(3);
  for (int k = 0; k < 3; ++k) {
    AnimationSample& s = v[static_cast<std::size_t>(k)];
    s.t = 0.005 * k;
    s.stance = k == 2;
    s.x = 0.1 + k;
    s.y = 1.0 - 0.01 * k * k;
    s.phi = 1.5 + 0.1 * k;
    s.leg_length = 1.0 - 0.05 * k;
    s.leg_angle = 1.2 + 0.02 * k;
    s.grf_x = 10.0 * k;
    s.grf_y = 100.0 * k;
    s.foot_x = 0.3 * k;
    s.vpp_angle = 0.01 * k;
  }
  return v;
}

TEST(AnimationResampling, HitsSamplesExactlyAndInterpolatesBetween) {
  const auto v = threeSamples();
  for (const AnimationSample& want : v) {
    const AnimationSample got = sampleAt(v, want.t);
    EXPECT_EQ(got.t, want.t);
    EXPECT_EQ(got.stance, want.stance);
    EXPECT_EQ(got.x, want.x);
    EXPECT_EQ(got.y, want.y);
    EXPECT_EQ(got.phi, want.phi);
    EXPECT_EQ(got.leg_length, want.leg_length);
    EXPECT_EQ(got.leg_angle, want.leg_angle);
    EXPECT_EQ(got.grf_x, want.grf_x);
    EXPECT_EQ(got.grf_y, want.grf_y);
    EXPECT_EQ(got.foot_x, want.foot_x);
    EXPECT_EQ(got.vpp_angle, want.vpp_angle);
  }
  // A quarter of the way from sample 1 to sample 2: the phase stays sample 1's.
  const AnimationSample q = sampleAt(v, 0.00625);
  EXPECT_FALSE(q.stance);
  EXPECT_NEAR(q.x, 1.1 + 0.25, kTight);
  EXPECT_NEAR(q.y, 0.99 + 0.25 * (0.96 - 0.99), kTight);
  EXPECT_NEAR(q.grf_y, 125.0, 1e-9);
  EXPECT_NEAR(q.foot_x, 0.375, kTight);
  // Outside the samples: the first and the last.
  EXPECT_EQ(sampleAt(v, -1.0).x, v.front().x);
  EXPECT_EQ(sampleAt(v, 1.0).x, v.back().x);
}

TEST(AnimationFrames, RealTimeSlowedAndCapped) {
  AnimationOptions o;
  FramePlan p = planFrames(0.0, 1.0, o);
  EXPECT_EQ(p.delay_centiseconds, 4);
  ASSERT_EQ(p.times.size(), 26u);  // 0, 0.04, ..., 1.0
  EXPECT_NEAR(p.times.back(), 1.0, kTight);
  EXPECT_FALSE(p.capped);

  o.speed = 0.25;
  p = planFrames(0.0, 1.0, o);
  EXPECT_EQ(p.times.size(), 101u);  // every 0.01 s of simulated time
  EXPECT_NEAR(p.times[1], 0.01, kTight);

  o.speed = 1;
  o.fps = 30;  // the GIF delay is 3/100 s, so frames are 0.03 s apart
  o.from = 0.2;
  o.to = 0.5;
  p = planFrames(0.0, 1.0, o);
  EXPECT_EQ(p.delay_centiseconds, 3);
  ASSERT_EQ(p.times.size(), 11u);
  EXPECT_NEAR(p.times.front(), 0.2, kTight);
  EXPECT_NEAR(p.times.back(), 0.5, kTight);

  o = AnimationOptions();
  o.max_frames = 10;
  p = planFrames(0.0, 1.0, o);
  EXPECT_EQ(p.times.size(), 10u);
  EXPECT_TRUE(p.capped);
}

TEST(AnimationFrames, OptionsOutOfRangeAreRejected) {
  const auto message = [](AnimationOptions o) {
    return invalidArgumentMessage([&] { planFrames(0.0, 2.0, o); });
  };
  AnimationOptions o;
  o.speed = 0;
  EXPECT_NE(message(o).find("--speed"), std::string::npos) << message(o);
  o = AnimationOptions();
  o.fps = 60;
  EXPECT_NE(message(o).find("--fps"), std::string::npos) << message(o);
  o = AnimationOptions();
  o.to = 3;
  EXPECT_NE(message(o).find("--to 3 s is outside the run"), std::string::npos) << message(o);
  o = AnimationOptions();
  o.from = 1.5;
  o.to = 1;
  EXPECT_NE(message(o).find("before --from"), std::string::npos) << message(o);
}

TEST(AnimationInput, TrajectoryErrorsNameFileLineAndColumn) {
  const fs::path dir = scratchDir("animation-csv");
  const fs::path missing_column = dir / "missing_column.csv";
  std::ofstream(missing_column) << "t,phase,x,y,phi,leg_length,leg_angle,grf_x,grf_y,foot_x\n";
  EXPECT_NE(invalidArgumentMessage([&] {
              readTrajectoryCsv(missing_column.string());
            }).find("missing_column.csv:1: no column 'vpp_angle'"),
            std::string::npos);
  const fs::path bad_number = dir / "bad_number.csv";
  std::ofstream(bad_number) << kTrajectoryHeader
                            << "0,flight_descent,0,1.1,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n"
                            << "0.005,flight_descent,0,1.1x,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n";
  EXPECT_NE(invalidArgumentMessage([&] {
              readTrajectoryCsv(bad_number.string());
            }).find("bad_number.csv:3: y: not a number: '1.1x'"),
            std::string::npos);
  // strtod reads "nan" and "inf": a results folder read back may hold them, the drawing cannot.
  const fs::path not_finite = dir / "not_finite.csv";
  std::ofstream(not_finite) << kTrajectoryHeader
                            << "0,flight_descent,0,1.1,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n"
                            << "0.005,flight_descent,inf,1.1,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n";
  EXPECT_NE(invalidArgumentMessage([&] {
              readTrajectoryCsv(not_finite.string());
            }).find("not_finite.csv:3: x: not a finite number: 'inf'"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([&] {
              readTrajectoryCsv((dir / "none.csv").string());
            }).find("none.csv: not found"),
            std::string::npos);
}

// A summary.json with the parts the animation reads: the model, and the
// hip-torque law, whose registry entry says what VPP it draws.
std::string runJson(double trunk_mass, const std::string& hip_law, const std::string& hip_law_params) {
  std::ostringstream j;
  j << "{\"model\": {\"gravity\": 9.81, \"leg\": {\"mass\": 0, \"hip_to_com\": 0}, "
    << "\"trunk\": {\"mass\": " << trunk_mass << ", \"inertia\": 10.5, \"hip_to_com\": 0.075}}, "
    << "\"control\": {\"hip_torque\": {\"law\": \"" << hip_law << "\", \"params\": " << hip_law_params
    << "}}}";
  return j.str();
}

TEST(AnimationInput, ComparisonAnimatesTheFirstVariantOrTheVariantGiven) {
  const fs::path dir = scratchDir("animation-compare");
  std::ofstream(dir / "summary.json")
      << "{\"scenario\": {\"name\": \"cmp\"}, \"variants\": ["
      << "{\"name\": \"A\", \"folder\": \"variants/1-a\", "
      << runJson(70, "vppc", "{\"r_vpp\": 0.1, \"gamma\": 0}").substr(1)
      << ", {\"name\": \"B\", \"folder\": \"variants/2-b\", " << runJson(60, "none", "{}").substr(1) << "]}";
  fs::create_directories(dir / "variants/1-a");
  fs::create_directories(dir / "variants/2-b");
  const AnimationSource first = findAnimationSource(dir.string());
  EXPECT_EQ(first.trajectory_path, (dir / "variants/1-a/trajectory.csv").string());
  EXPECT_EQ(first.gif_path, (dir / "variants/1-a/animation.gif").string());
  EXPECT_EQ(first.body.trunk_mass, 70);
  EXPECT_EQ(first.body.r_vpp, 0.1);
  EXPECT_EQ(first.title, "cmp — A");
  const AnimationSource second = findAnimationSource((dir / "variants/2-b/").string());
  EXPECT_EQ(second.gif_path, (dir / "variants/2-b/animation.gif").string());
  EXPECT_EQ(second.body.trunk_mass, 60);
  EXPECT_TRUE(std::isnan(second.body.r_vpp)) << "a law without a VPP draws none";
}

// The VPP drawn is the one the law's registry entry names (LawEntry::draws),
// read from its parameters; a law that is not registered draws none, and a
// registered one whose parameters were cut from summary.json is refused.
TEST(AnimationInput, TheVppDrawnComesFromTheLawsRegistryEntry) {
  const fs::path dir = scratchDir("animation-draws");
  std::ofstream(dir / "summary.json") << runJson(70, "evppc", "{\"r_vpp\": 0.2, \"gamma\": 0.1}");
  EXPECT_EQ(findAnimationSource(dir.string()).body.r_vpp, 0.2);
  std::ofstream(dir / "summary.json") << runJson(70, "unknown_law", "{\"r_vpp\": 0.2}");
  EXPECT_TRUE(std::isnan(findAnimationSource(dir.string()).body.r_vpp));
  std::ofstream(dir / "summary.json") << runJson(70, "vppc", "{\"r_vpp\": 0.2}");
  try {
    findAnimationSource(dir.string());
    ADD_FAILURE() << "a vppc without gamma was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.hip_torque.params has no number gamma"), std::string::npos)
        << e.what();
  }
}

TEST(AnimationInput, SweepAndMissingEntriesAreRejected) {
  const fs::path dir = scratchDir("animation-sweep");
  std::ofstream(dir / "summary.json") << "{\"scenario\": {\"name\": \"s\"}, \"sweep\": {}}";
  EXPECT_NE(
      invalidArgumentMessage([&] { findAnimationSource(dir.string()); }).find("a sweep has no trajectory"),
      std::string::npos);
  std::ofstream(dir / "summary.json") << "{\"model\": {\"gravity\": 9.81}}";
  EXPECT_NE(invalidArgumentMessage([&] { findAnimationSource(dir.string()); }).find("no entry model/trunk"),
            std::string::npos);
}

TEST(AnimationInput, TheVariantIsChosenByNameOrRefusedWithTheList) {
  const fs::path dir = scratchDir("animation-variant");
  std::ofstream(dir / "summary.json") << "{\"scenario\": {\"name\": \"cmp\"}, \"variants\": ["
                                      << "{\"name\": \"A\", \"folder\": \"variants/1-a\", "
                                      << runJson(70, "vppc", "{\"r_vpp\": 0.1, \"gamma\": 0}").substr(1)
                                      << ", {\"name\": \"B b\", \"folder\": \"variants/2-b-b\", "
                                      << runJson(60, "none", "{}").substr(1) << "]}";
  fs::create_directories(dir / "variants/1-a");
  fs::create_directories(dir / "variants/2-b-b");
  const AnimationSource b = findAnimationSource(dir.string(), "B b");
  EXPECT_EQ(b.gif_path, (dir / "variants/2-b-b/animation.gif").string());
  EXPECT_EQ(b.body.trunk_mass, 60);
  EXPECT_EQ(b.title, "cmp — B b");
  EXPECT_EQ(invalidArgumentMessage([&] { findAnimationSource(dir.string(), "C\n"); }),
            "--variant \"C\\x0A\": " + (dir / "summary.json").string() +
                " has no such variant; its variants: \"A\", \"B b\"");
  const fs::path single = scratchDir("animation-variant-single");
  std::ofstream(single / "summary.json") << runJson(80, "none", "{}");
  EXPECT_EQ(invalidArgumentMessage([&] { findAnimationSource(single.string(), "A"); }),
            "--variant \"A\": " + (single / "summary.json").string() + " is a single run, not a comparison");
}

TEST(AnimationFrames, FrameListsAreWholeNumbersOnceEach) {
  EXPECT_EQ(parseFrameList("0,25,45"), (std::vector<std::size_t>{0, 25, 45}));
  EXPECT_EQ(parseFrameList("7"), (std::vector<std::size_t>{7}));
  for (const char* bad :
       {"", ",", "1,,2", "1,", "-1", "+1", "1.5", "2e3", "a", " 1", "1;touch x", "1234567890"})
    EXPECT_EQ(invalidArgumentMessage([&] { parseFrameList(bad); }),
              "--frames \"" + std::string(bad) +
                  "\": expected frame numbers such as 0,25,45 (whole numbers from 0, separated by commas)")
        << bad;
  EXPECT_EQ(invalidArgumentMessage([] { parseFrameList("3,4,3"); }),
            "--frames \"3,4,3\": frame 3 is given twice");
  std::string many = "0";
  for (int k = 1; k <= 100; ++k) many += "," + std::to_string(k);
  const std::string too_many = invalidArgumentMessage([&] { parseFrameList(many); });
  EXPECT_EQ(too_many.substr(too_many.size() - 20), ": at most 100 frames");
  EXPECT_EQ(stillFrameName(25), "frame_25.png");
  // Still frames are results an output folder may hold and --force remove; nothing else like them.
  EXPECT_TRUE(isResultEntryName("frame_0.png"));
  EXPECT_TRUE(isResultEntryName("frame_123456789.png"));
  EXPECT_TRUE(isResultEntryName("frames.gp"));
  for (const char* other : {"frame_.png", "frame_1a.png", "frame_-1.png", "frame_1.png.tmp",
                            "frame_1234567890.png", "myframe_1.png", "frame_1.gif"})
    EXPECT_FALSE(isResultEntryName(other)) << other;
}

TEST(AnimationCli, RunAndAnimateWriteGifs) {
  const fs::path out = scratchDir("animation-cli") / "out";
  const CommandResult run =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR +
                "/tslip-hop-in-place.xml --no-plots --animate --set simulate@hops=1 --out " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path gif = out / "animation.gif";
  ASSERT_TRUE(fs::exists(gif)) << run.output;
  fs::remove(gif);

  const CommandResult r = runVppsim("animate " + out.string() + " --speed 0.5 --fps 20 --to 0.4");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("17 frames"), std::string::npos) << r.output;  // 0 to 0.4 s every 0.025 s
  std::ifstream in(gif, std::ios::binary);
  char header[6] = {};
  in.read(header, sizeof header);
  EXPECT_EQ(std::string(header, sizeof header), "GIF89a");
  EXPECT_GT(fs::file_size(gif), 1000u);
  EXPECT_FALSE(fs::exists(out / "animation.gif.tmp"));
}

std::string pngMagic(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[8] = {};
  in.read(header, sizeof header);
  return std::string(header, sizeof header);
}

// --frames: the frames of the plan (0.05 s apart at 20 fps) as PNGs, and no GIF.
TEST(AnimationCli, StillFramesArePngsOfTheFramesNamed) {
  const fs::path out = scratchDir("animation-stills") / "out";
  const CommandResult run =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR +
                "/tslip-hop-in-place.xml --no-plots --set simulate@hops=1 --out " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  CommandResult r = runVppsim("animate " + out.string() + " --fps 20 --frames 0,9");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frame     " + (out / "frame_0.png").string() + "\n"), std::string::npos)
      << r.output;
  for (const char* name : {"frame_0.png", "frame_9.png"}) {
    EXPECT_EQ(pngMagic(out / name), "\x89PNG\r\n\x1a\n") << name;
    EXPECT_GT(fs::file_size(out / name), 1000u);
  }
  EXPECT_FALSE(fs::exists(out / "animation.gif"));
  const std::string script = readFile(out / "frames.gp");
  EXPECT_NE(script.find("still_frame[2] = 9; still_file[2] = 'frame_9.png.tmp'"), std::string::npos);
  // Frame 9 is at t = 9 * 0.05 s.
  EXPECT_NE(script.find("frame_time[10] = 0.45;"), std::string::npos);

  // The run's 1 hop lasts about 0.5 s: frame 999 would be at 49.95 s.
  r = runVppsim("animate " + out.string() + " --fps 20 --frames 1,999");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--frames: frame 999 is beyond the last frame, "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "frame_1.png"));
  r = runVppsim("animate " + out.string() + " --frames '1;touch x'");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(AnimationCli, AVariantOfAComparisonByName) {
  const fs::path dir = scratchDir("animation-cli-variant");
  const CommandResult run =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR +
                "/tslip-fig6-compare.xml --no-plots --set simulate@hops=1 --out " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.output;
  CommandResult r = runVppsim("animate " + (dir / "out").string() + " --variant 'VPPC-LQR mu 0.25' --to 0.2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/variants/3-vppc-lqr-mu-0-25/animation.gif")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/variants/1-vppc-fp-mu-0-36/animation.gif"));
  r = runVppsim("animate " + (dir / "out").string() + " --variant 'LQR'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("has no such variant; its variants: \"VPPC-FP mu 0.36\", \"VPPC-LQR mu 0.36\", "
                          "\"VPPC-LQR mu 0.25\""),
            std::string::npos)
      << r.output;
}

TEST(AnimationCli, BadFolderExitsTwoNamingTheMissingFile) {
  const fs::path dir = scratchDir("animation-bad-dir");
  CommandResult r = runVppsim("animate " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "summary.json").string() + ": not found"), std::string::npos) << r.output;

  std::ofstream(dir / "summary.json") << runJson(80, "none", "{}");
  r = runVppsim("animate " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "trajectory.csv").string() + ": not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "animation.gif"));
}

TEST(AnimationCli, WithoutGnuplotExitsFourAndWritesNothing) {
  const fs::path dir = scratchDir("animation-no-gnuplot");
  std::ofstream(dir / "summary.json") << runJson(80, "vppc", "{\"r_vpp\": 0.08, \"gamma\": 0}");
  std::ofstream(dir / "trajectory.csv")
      << kTrajectoryHeader << "0,flight_descent,0,1.1,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n"
      << "0.1,flight_descent,0,1.05,1.57,0,0,0,1,1.57,0,0,0,0,0,1,0,880\n";
  const CommandResult r = runVppsim("animate " + dir.string(), "PATH=/nonexistent");
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "animation.gif"));
  EXPECT_FALSE(fs::exists(dir / "animation.gp"));
}

}  // namespace
}  // namespace vppsim
