// The plots of a run or a comparison (output/plots.cpp), checked in the
// script gnuplot reads and the data it draws ([16] 6): the time axis of
// <output plot_from/plot_to> and --plot-from/--plot-to, the Okabe-Ito
// palette, the ranges of a comparison in which one variant fell, grf_vpp.png
// from the last gait cycle with the law's VPP, and the XTSLIP apex table.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "output/results.h"
#include "study/study.h"

namespace vppsim {
namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

// In-place hopping with VPPC, r_VPP 0.1 m and gamma 5 deg, from a trunk
// tilted to 100 deg; the second variant has no hip torque and falls.
const char* const kFallCompare = R"(<scenario name="fall-compare">
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.1" gamma="5deg"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0" trunk_angle="100deg" trunk_rate="0"/></initial>
  <simulate hops="8" max_time="30" accuracy="1e-8"/>
  <compare>
    <variant name="VPPC"/>
    <variant name="no torque"><control><hip_torque><none/></hip_torque></control></variant>
  </compare>
</scenario>
)";

fs::path writeScenario(const fs::path& dir, const std::string& xml) {
  const fs::path file = dir / "scenario.xml";
  std::ofstream(file) << xml;
  return file;
}

// A CSV file as its header names and rows of cells.
struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows[row].at(column.at(name)));
  }
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  return cells;
}

Csv readCsv(const fs::path& file) {
  Csv csv;
  std::istringstream in(readFile(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line, ',');
  for (std::size_t i = 0; i < names.size(); ++i) csv.column[names[i]] = i;
  while (std::getline(in, line)) csv.rows.push_back(split(line, ','));
  return csv;
}

// The part of plots.gp that draws one PNG: from its `set output` to the next.
std::string page(const std::string& script, const std::string& png) {
  const std::size_t start = script.find("set output '" + png + ".tmp'");
  if (start == std::string::npos) return "";
  const std::size_t end = script.find("set output", start + 1);
  return script.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// The numbers of the first "set <what> [lo:hi]" in text.
std::pair<double, double> rangeOf(const std::string& text, const std::string& what) {
  const std::size_t at = text.find("set " + what + " [");
  if (at == std::string::npos) return {NAN, NAN};
  const std::size_t open = text.find('[', at), colon = text.find(':', open), close = text.find(']', colon);
  return {std::stod(text.substr(open + 1, colon - open - 1)),
          std::stod(text.substr(colon + 1, close - colon - 1))};
}

// The comparison with one falling variant, run into a folder of each test's
// own (ctest runs the tests in parallel processes).
fs::path fallRun(const std::string& name) {
  const fs::path dir = scratchDir("plots-fall-" + name);
  const CommandResult r = runVppsim("run " + writeScenario(dir, kFallCompare).string() + " --quiet --out " +
                                    (dir / "out").string());
  EXPECT_EQ(r.status, 3) << r.output;  // the second variant fell
  return dir / "out";
}

TEST(PlotRange, TheTimeAxisSpansTheRangeAndTheDataStayComplete) {
  const fs::path dir = scratchDir("plots-range");
  std::string xml = kFallCompare;
  xml.replace(xml.find("<compare>"), xml.find("</compare>") + 10 - xml.find("<compare>"),
              "<output plot_from=\"0.5\" plot_to=\"2\"/>");
  const fs::path file = writeScenario(dir, xml);
  CommandResult r = runVppsim("run " + file.string() + " --quiet --out " + (dir / "a").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string time_page = page(readFile(dir / "a/plots.gp"), "time_response.png");
  EXPECT_NE(time_page.find("set xrange [0.5:2]\n"), std::string::npos) << time_page;
  // Only the time plots: the apex sequence is drawn over every hop.
  EXPECT_EQ(page(readFile(dir / "a/plots.gp"), "apex_sequence.png").find("xrange"), std::string::npos);
  // The trajectory is the whole run: 8 hops of about 0.51 s, far past 2 s.
  const Csv trajectory = readCsv(dir / "a/trajectory.csv");
  EXPECT_EQ(trajectory.number(0, "t"), 0);
  EXPECT_GT(trajectory.number(trajectory.rows.size() - 1, "t"), 4);

  // The command line overrides the file.
  r = runVppsim("run " + file.string() + " --quiet --plot-from 1 --plot-to 3.5 --out " +
                (dir / "b").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(page(readFile(dir / "b/plots.gp"), "time_response.png").find("set xrange [1:3.5]\n"),
            std::string::npos);
}

TEST(PlotRange, ABadRangeExitsTwoNamingTheOptionAndWritesNothing) {
  const fs::path dir = scratchDir("plots-range-bad");
  const fs::path file = writeScenario(dir, kFallCompare);
  const fs::path out = dir / "out";
  CommandResult r = runVppsim("run " + file.string() + " --plot-from 3 --plot-to 2 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--plot-to 2: <output> plot_to: must be after plot_from (3 s), got 2 s"),
            std::string::npos)
      << r.output;
  r = runVppsim("run " + file.string() + " --plot-from 30 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(
                "--plot-from 30: <output> plot_from: must be before <simulate> max_time (30 s), got 30 s"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  std::string xml = kFallCompare;
  xml.replace(xml.find("  <compare>"), 0, "  <output plot_from=\"5\" plot_to=\"5\"/>\n");
  try {
    readScenarioText(xml, "range.xml");
    ADD_FAILURE() << "plot_to = plot_from was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "range.xml:13: <output> plot_to: must be after plot_from (5 s), got 5 s");
  }
}

TEST(PlotPalette, EveryCurveHasAnOkabeItoStyleOfItsOwn) {
  const std::string script = readFile(fallRun("palette") / "plots.gp");
  // Okabe and Ito (2008), the eight colours.
  const std::set<std::string> okabe_ito = {"#000000", "#E69F00", "#56B4E9", "#009E73",
                                           "#F0E442", "#0072B2", "#D55E00", "#CC79A7"};
  std::set<std::string> colours, dashes, points;
  std::istringstream in(script);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("set linetype ", 0) != 0 || line.find(" lc rgb '") == std::string::npos) continue;
    const std::size_t c = line.find(" lc rgb '") + 9;
    colours.insert(line.substr(c, 7));
    const std::size_t d = line.find(" dt ") + 4, p = line.find(" pt ");
    dashes.insert(line.substr(d, p - d));
    points.insert(split(line.substr(p + 4), ' ').front());
  }
  EXPECT_EQ(colours, okabe_ito);
  EXPECT_EQ(dashes.size(), 8u) << "a dash pattern of its own for each colour, for grey prints";
  EXPECT_EQ(points.size(), 8u);
  // Each variant's curves: its own line type, the first variant's 1, the second's 2.
  const std::string time_page = page(script, "time_response.png");
  EXPECT_NE(time_page.find("with lines lt 1 title 'VPPC' noenhanced"), std::string::npos) << time_page;
  EXPECT_NE(time_page.find("with lines lt 2 title 'no torque"), std::string::npos) << time_page;
  for (const char* style : {"with lines title", "with linespoints title", "lc rgb '#1f"})
    EXPECT_EQ(script.find(style), std::string::npos) << style << " has no line type of the palette";
  // Names are drawn as written, not as enhanced-text markup (k_hip, {).
  std::istringstream titles(script);
  for (std::string line; std::getline(titles, line);) {
    if (line.find(" title '") == std::string::npos || line.find("VPPC") == std::string::npos) continue;
    EXPECT_NE(line.find("' noenhanced"), std::string::npos) << line;
  }
}

TEST(PlotFailedVariant, IsLabelledAndTheOthersSetTheRanges) {
  const fs::path out = fallRun("ranges");
  const std::string script = readFile(out / "plots.gp");
  const std::string time_page = page(script, "time_response.png");
  EXPECT_NE(time_page.find("title 'no torque (fell at 1.3 s)'"), std::string::npos) << time_page;
  // It is drawn until it fell: its trajectory ends there.
  const Csv fell = readCsv(out / "variants/2-no-torque/trajectory.csv");
  EXPECT_NEAR(fell.number(fell.rows.size() - 1, "t"), 1.3, 0.01);
  // The trunk-angle panel's range: VPPC's trunk angle in degrees, 5 % margin.
  const Csv vppc = readCsv(out / "variants/1-vppc/trajectory.csv");
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < vppc.rows.size(); ++i) {
    lo = std::min(lo, vppc.number(i, "phi") * 180 / M_PI);
    hi = std::max(hi, vppc.number(i, "phi") * 180 / M_PI);
  }
  const auto [y0, y1] = rangeOf(time_page, "yrange");
  EXPECT_NEAR(y0, lo - 0.05 * (hi - lo), 1e-9);
  EXPECT_NEAR(y1, hi + 0.05 * (hi - lo), 1e-9);
  EXPECT_GT(fell.number(fell.rows.size() - 1, "phi") * 180 / M_PI, y1) << "the fall leaves the range";
  // hip_torque_angle.png too: the torque range from VPPC's stances.
  double t_lo = INFINITY, t_hi = -INFINITY;
  for (std::size_t i = 0; i < vppc.rows.size(); ++i)
    if (vppc.rows[i][vppc.column.at("phase")].rfind("stance", 0) == 0)
      t_lo = std::min(t_lo, vppc.number(i, "hip_torque")),
      t_hi = std::max(t_hi, vppc.number(i, "hip_torque"));
  const auto [h0, h1] = rangeOf(page(script, "hip_torque_angle.png"), "yrange");
  EXPECT_NEAR(h0, t_lo - 0.05 * (t_hi - t_lo), 1e-9);
  EXPECT_NEAR(h1, t_hi + 0.05 * (t_hi - t_lo), 1e-9);
}

TEST(PlotRanges, WithoutAFailedVariantGnuplotScalesThem) {
  const fs::path dir = scratchDir("plots-no-fall");
  std::string xml = kFallCompare;
  xml.replace(xml.find("<hip_torque><none/></hip_torque>"), 32,
              "<hip_torque><vppc r_vpp=\"0.2\" gamma=\"0\"/></hip_torque>");
  const CommandResult r =
      runVppsim("run " + writeScenario(dir, xml).string() + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string script = readFile(dir / "out/plots.gp");
  for (const char* png : {"time_response.png", "hip_torque_angle.png"})
    EXPECT_EQ(page(script, png).find("yrange"), std::string::npos) << png;
  EXPECT_EQ(script.find("fell at"), std::string::npos);
}

// The rows of the data block $name in script, as cells.
std::vector<std::vector<std::string>> dataBlock(const std::string& script, const std::string& name) {
  std::vector<std::vector<std::string>> rows;
  const std::size_t start = script.find(name + " << EOD\n");
  if (start == std::string::npos) return rows;
  std::istringstream in(script.substr(script.find('\n', start) + 1));
  std::string line;
  while (std::getline(in, line) && line != "EOD") rows.push_back(split(line, ','));
  return rows;
}

TEST(PlotGrfVpp, DrawsTheLastGaitCyclesStancesAndTheLawsVpp) {
  const fs::path out = fallRun("grf");
  const std::string script = readFile(out / "plots.gp");
  const Csv apex = readCsv(out / "variants/1-vppc/apex.csv");
  const Csv trajectory = readCsv(out / "variants/1-vppc/trajectory.csv");
  const double t0 = apex.number(apex.rows.size() - 2, "t"), t1 = apex.number(apex.rows.size() - 1, "t");
  std::vector<std::size_t> stance;  // the rows of the last stance
  for (std::size_t i = 0; i < trajectory.rows.size(); ++i)
    if (trajectory.rows[i][trajectory.column.at("phase")].rfind("stance", 0) == 0 &&
        trajectory.number(i, "t") >= t0 && trajectory.number(i, "t") <= t1)
      stance.push_back(i);
  const auto rows = dataBlock(script, "$grf1");
  ASSERT_FALSE(stance.empty());
  ASSERT_EQ(rows.size(), stance.size()) << "only the last cycle's stance samples";
  for (std::size_t j = 0; j < rows.size(); ++j) ASSERT_EQ(rows[j][0], trajectory.rows[stance[j]][0]);
  // The middle row by hand: TSLIP's CoM is the trunk's; the centre of
  // pressure (foot_x - x, -y) and the GRF turned into (forward, along).
  const std::size_t mid = stance[stance.size() / 2];
  const double phi = trajectory.number(mid, "phi");
  const double cx = trajectory.number(mid, "foot_x") - trajectory.number(mid, "x"),
               cy = -trajectory.number(mid, "y");
  const double fx = trajectory.number(mid, "grf_x"), fy = trajectory.number(mid, "grf_y");
  const std::vector<std::string>& row = rows[stance.size() / 2];
  EXPECT_NEAR(std::stod(row[1]), cx * std::sin(phi) - cy * std::cos(phi), 1e-12);
  EXPECT_NEAR(std::stod(row[2]), cx * std::cos(phi) + cy * std::sin(phi), 1e-12);
  EXPECT_NEAR(std::stod(row[3]), 0.0004 * (fx * std::sin(phi) - fy * std::cos(phi)), 1e-12);
  EXPECT_NEAR(std::stod(row[4]), 0.0004 * (fx * std::cos(phi) + fy * std::sin(phi)), 1e-12);
  // The VPP of vppc r_vpp 0.1 m, gamma 5 deg: 0.1 (-sin 5 deg, cos 5 deg) from the CoM.
  EXPECT_NE(script.find("vpp_forward1 = -0.0087155742747658"), std::string::npos);
  EXPECT_NE(script.find("vpp_along1 = 0.099619469809174"), std::string::npos);
  EXPECT_NE(page(script, "grf_vpp.png").find("'+' using (vpp_forward1):(vpp_along1)"), std::string::npos);
  // No hip torque, no VPP.
  EXPECT_EQ(script.find("vpp_forward2"), std::string::npos);
}

TEST(PlotGrfVpp, GrfHopsChoosesHowManyLastCycles) {
  const fs::path dir = scratchDir("plots-grf-hops");
  std::string xml = kFallCompare;
  xml.replace(xml.find("  <compare>"), xml.find("</compare>") + 10 - xml.find("  <compare>"),
              "  <output grf_hops=\"3\"/>");
  const CommandResult r =
      runVppsim("run " + writeScenario(dir, xml).string() + " --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string script = readFile(dir / "out/plots.gp");
  const Csv apex = readCsv(dir / "out/apex.csv");
  const Csv trajectory = readCsv(dir / "out/trajectory.csv");
  const double t0 = apex.number(apex.rows.size() - 4, "t");
  std::size_t stance = 0;
  for (std::size_t i = 0; i < trajectory.rows.size(); ++i)
    stance += trajectory.rows[i][trajectory.column.at("phase")].rfind("stance", 0) == 0 &&
              trajectory.number(i, "t") >= t0;
  EXPECT_EQ(dataBlock(script, "$grf1").size(), stance);
  EXPECT_NE(script.find("GRF of the last 3 gait cycles"), std::string::npos);
}

// Hopping in place the forces are vertical: the picture keeps a width of at
// least 0.6 times its height instead of shrinking to a line.
TEST(PlotGrfVpp, VerticalForcesKeepAWidth) {
  const fs::path out = scratchDir("plots-grf-width") / "out";
  const CommandResult r =
      runVppsim(std::string("run ") + VPPSIM_SCENARIO_DIR +
                "/tslip-hop-in-place.xml --quiet --set simulate@hops=2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string grf = page(readFile(out / "plots.gp"), "grf_vpp.png");
  const auto [x0, x1] = rangeOf(grf, "xrange");
  const auto [y0, y1] = rangeOf(grf, "yrange");
  EXPECT_NEAR(x1 - x0, 0.6 * (y1 - y0), 1e-9) << grf.substr(0, 300);
  EXPECT_NEAR(x0 + x1, 0, 1e-6) << "centred on the vertical forces under the CoM";
  EXPECT_GT(y1, 0.08) << "the VPP 0.08 m above the CoM is inside";
}

TEST(SummaryText, XtslipApexTableHasTheLegAngleAndRate) {
  const Scenario sc =
      readScenarioFile(std::string(VPPSIM_SCENARIO_DIR) + "/xtslip-fig11-compare.xml",
                       {parseOverride("simulate@hops=1"), parseOverride("initial/apex@leg_angle=80deg"),
                        parseOverride("initial/apex@leg_rate=10deg/s")});
  const std::string text = summaryText(sc, runScenario(sc, studyOptionsOf(sc)));
  EXPECT_NE(
      text.find("apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]  phi_leg [deg]  "
                "phi_leg_rate [deg/s]\n"
                "  first   1.12500    120.0000    3.00000     50.0000         80.0000        10.0000\n"),
      std::string::npos)
      << text;
  // TSLIP's table stays as it was.
  const Scenario tslip = readScenarioText(kFallCompare, "t.xml", {parseOverride("simulate@hops=1")});
  EXPECT_NE(summaryText(tslip, runScenario(tslip, studyOptionsOf(tslip)))
                .find("apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]\n"
                      "  first   1.12500    100.0000    0.00000     0.0000     \n"),
            std::string::npos);
}

}  // namespace
}  // namespace vppsim
