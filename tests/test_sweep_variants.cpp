// Sweeps crossed with variants ([16] 5): a <compare> or a law axis times the
// grid, one job per (variant, point); the eigenvalue magnitudes eig_abs_k;
// per-variant plots and the difference map; `run --base`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/metric_names.h"
#include "analysis/stability.h"
#include "cli_support.h"
#include "output/output_folder.h"
#include "output/plots.h"
#include "output/sweep_output.h"
#include "reader_support.h"
#include "scenario/scenario.h"
#include "study/study.h"
#include "study/sweep_journal.h"
#include "study/sweep_run.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;
using test_support::errorOf;
using test_support::readFile;
using test_support::runVppsim;
using test_support::scratchDir;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// TSLIP hopping in place, two variants (the second with another r_vpp)
// crossed with three values of mu.
const char* const kCompareSweep = R"(<scenario name="compare-sweep">
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate hops="3" max_time="5"/>
  <analysis><stability/></analysis>
  <compare>
    <variant name="a"/>
    <variant name="b"><set path="control/hip_torque/vppc@r_vpp" value="0.1"/></variant>
  </compare>
  <sweep metrics="lambda_max eig_abs">
    <parameter path="control/leg_placement/vbla@mu" values="0.3 0.36 0.4"/>
  </sweep>
  <expect>
    <less variant="b" metric="lambda_max" at="control/leg_placement/vbla@mu=0.36" than="1"/>
    <less variant="a" metric="lambda_max" at="all" than="1"/>
  </expect>
</scenario>
)";

// XTSLIP with a law axis over the hip torque and a path into whichever law.
std::string lawAxisSweep(const std::string& laws, const std::string& path) {
  return R"(<scenario name="law-axis">
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="5deg"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter slot="hip_torque" laws=")" +
         laws + R"("/>
    <parameter path=")" +
         path + R"(" values="0.04 0.06"/>
  </sweep>
</scenario>
)";
}

TEST(SweepVariants, CompareIsCrossedWithTheGridVariantSlowest) {
  const Scenario sc = readScenarioText(kCompareSweep, "t.xml");
  ASSERT_EQ(sc.sweep.variants, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(sc.sweep.points.size(), 6u);
  EXPECT_EQ(sc.sweep.gridSize(), 3u);
  const std::vector<double> mu = {0.3, 0.36, 0.4};
  for (std::size_t i = 0; i < 6; ++i) {
    const SweepGridPoint& p = sc.sweep.points[i];
    EXPECT_EQ(p.variant, i < 3 ? "a" : "b") << i;
    EXPECT_DOUBLE_EQ(p.values[0], mu[i % 3]) << i;
    EXPECT_DOUBLE_EQ(p.scenario.control.at(Slot::LegPlacement).params.at("mu"), p.values[0]) << i;
    EXPECT_DOUBLE_EQ(p.scenario.control.at(Slot::HipTorque).params.at("r_vpp"), i < 3 ? 0.08 : 0.1) << i;
  }
  // The variants stay a comparison at the base point (run --base).
  ASSERT_EQ(sc.variants.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.variants[1].scenario.control.at(Slot::HipTorque).params.at("r_vpp"), 0.1);
  // variant b, mu 0.36: the second point of b's block.
  ASSERT_EQ(sc.expects.size(), 2u);
  EXPECT_EQ(sc.expects[0].at_point, 4);
  EXPECT_TRUE(sc.expects[1].at_all);
}

TEST(SweepVariants, ExpectationsNeedTheirVariant) {
  std::string xml = kCompareSweep;
  xml.replace(xml.find("variant=\"b\" "), 12, "");
  EXPECT_EQ(errorOf(xml), "t.xml:18: <less> variant: required in a comparison; variants: a, b");
}

TEST(SweepVariants, LawAxisCarriesTheAttributesTheNewLawDeclares) {
  const Scenario sc = readScenarioText(lawAxisSweep("vppc evppc", "control/hip_torque/*@r_vpp"), "t.xml");
  ASSERT_EQ(sc.sweep.variants, (std::vector<std::string>{"vppc", "evppc"}));
  ASSERT_TRUE(sc.sweep.law_slot.has_value());
  EXPECT_EQ(*sc.sweep.law_slot, Slot::HipTorque);
  ASSERT_EQ(sc.sweep.points.size(), 4u);
  const LawSelection& e = sc.sweep.points[2].scenario.control.at(Slot::HipTorque);
  EXPECT_EQ(sc.sweep.points[2].variant, "evppc");
  EXPECT_EQ(e.name, "evppc");
  EXPECT_DOUBLE_EQ(e.params.at("r_vpp"), 0.04);        // the swept value, into whichever law
  EXPECT_NEAR(e.params.at("gamma"), 5 * kDeg, 1e-15);  // carried over from the base's law
  EXPECT_EQ(sc.sweep.points[1].scenario.control.at(Slot::HipTorque).name, "vppc");
  EXPECT_DOUBLE_EQ(sc.sweep.points[1].scenario.control.at(Slot::HipTorque).params.at("r_vpp"), 0.06);
  EXPECT_EQ(sc.sweep.parameters[0].label, "<hip_torque/*> r_vpp [m]");
  // Each law at the base point, as a comparison.
  ASSERT_EQ(sc.variants.size(), 2u);
  EXPECT_EQ(sc.variants[1].scenario.control.at(Slot::HipTorque).name, "evppc");
  EXPECT_DOUBLE_EQ(sc.variants[1].scenario.control.at(Slot::HipTorque).params.at("r_vpp"), 0.05);
}

TEST(SweepVariants, LawAxisDropsWhatTheNewLawDoesNotDeclare) {
  const Scenario sc = readScenarioText(lawAxisSweep("vppc none", "model/leg@damping_ratio"), "t.xml");
  const LawSelection& none = sc.sweep.points[3].scenario.control.at(Slot::HipTorque);
  EXPECT_EQ(none.name, "none");
  EXPECT_TRUE(none.params.empty());
}

TEST(SweepVariants, LawAxisErrorsNameTheParameter) {
  EXPECT_EQ(errorOf(lawAxisSweep("vppc evppc", "control/hip_torque/vppc@r_vpp")),
            "t.xml:12: <parameter> path: the law axis sets this slot's law; write "
            "control/hip_torque/*@attribute for a parameter of whichever law a point has");
  EXPECT_EQ(errorOf(lawAxisSweep("vppc none", "control/hip_torque/*@r_vpp")),
            "t.xml:12: <parameter> path: <none> of the law axis has no attribute \"r_vpp\"");
  EXPECT_EQ(errorOf(lawAxisSweep("vppc vppc", "model/leg@damping_ratio")),
            "t.xml:11: <parameter> laws: \"vppc\" is named twice");
  const std::string unknown = errorOf(lawAxisSweep("vppc nope", "model/leg@damping_ratio"));
  EXPECT_EQ(unknown.rfind("t.xml:11: <parameter> laws: unknown hip_torque law \"nope\"; registered: ", 0), 0u)
      << unknown;
  std::string no_axis = lawAxisSweep("vppc evppc", "control/hip_torque/*@r_vpp");
  const std::string axis = "<parameter slot=\"hip_torque\" laws=\"vppc evppc\"/>";
  no_axis.replace(no_axis.find(axis), axis.size(), "");
  EXPECT_EQ(errorOf(no_axis),
            "t.xml:12: <parameter> path: \"*\" stands for the law of a law axis; it needs <parameter "
            "slot=\"...\" laws=\"...\"/> for that slot in this <sweep>");
  std::string with_compare = lawAxisSweep("vppc evppc", "model/leg@damping_ratio");
  with_compare.replace(with_compare.find("<sweep"), 0, "<compare><variant name=\"x\"/></compare>\n  ");
  EXPECT_EQ(errorOf(with_compare),
            "t.xml:10: <sweep> has a law axis, and the scenario a <compare>: a sweep crosses its grid with "
            "one of them");
}

// The <parameter> attributes of the two kinds of axis do not mix, and a law
// axis names a slot the model has.
TEST(SweepVariants, LawAxisAttributesBelongToALawAxis) {
  std::string laws_on_a_path = lawAxisSweep("vppc evppc", "control/hip_torque/*@r_vpp");
  laws_on_a_path.replace(laws_on_a_path.find("values=\"0.04"), 0, "laws=\"vppc\" ");
  EXPECT_EQ(errorOf(laws_on_a_path),
            "t.xml:12: <parameter> laws: belongs to a law axis, which names its slot=\"...\" and no path");
  std::string path_on_a_law_axis = lawAxisSweep("vppc evppc", "model/leg@damping_ratio");
  path_on_a_law_axis.replace(path_on_a_law_axis.find("slot="), 0, "path=\"model/leg@damping_ratio\" ");
  EXPECT_EQ(errorOf(path_on_a_law_axis),
            "t.xml:11: <parameter> path: unknown attribute; allowed: slot, laws");
  std::string tslip = lawAxisSweep("pd", "model/leg@damping_ratio");
  tslip.replace(tslip.find("xtslip"), 6, "tslip");
  tslip.replace(tslip.find("slot=\"hip_torque\""), 17, "slot=\"flight_hip\"");
  EXPECT_EQ(errorOf(tslip), "t.xml:11: <parameter> slot: flight_hip has no law on <model type=\"tslip\">");
}

// A hand-built Jacobian: eigenvalues 0.9, 0.5 +- 0.5i and -0.2.
TEST(SweepEigenvalues, MagnitudesAreSortedAndTheFirstIsLambdaMax) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(4, 4);
  j(0, 0) = -0.2;
  j(1, 1) = 0.5;
  j(1, 2) = -0.5;
  j(2, 1) = 0.5;
  j(2, 2) = 0.5;
  j(3, 3) = 0.9;
  StabilityResult r;
  r.ok = true;
  r.jacobian = j;
  r.eigen = eigenvaluesOf(j);
  const std::vector<double> m = sortedEigenvalueMagnitudes(r);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_NEAR(m[0], 0.9, 1e-14);
  EXPECT_NEAR(m[1], std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(m[2], std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(m[3], 0.2, 1e-14);
  EXPECT_EQ(m[0], r.eigen.lambda_max);
  // The neutral one (here 0.9, as if it were the family's) is left out once.
  r.neutral_excluded = true;
  r.neutral = r.eigen.values[0];
  EXPECT_EQ(sortedEigenvalueMagnitudes(r).size(), 3u);
  EXPECT_NEAR(sortedEigenvalueMagnitudes(r)[0], std::sqrt(0.5), 1e-14);
  r.ok = false;
  EXPECT_TRUE(sortedEigenvalueMagnitudes(r).empty());
}

TEST(SweepEigenvalues, NamesAndTheReadersExpansion) {
  EXPECT_EQ(eigenvalueMetricNames(3), (std::vector<std::string>{"eig_abs_1", "eig_abs_2", "eig_abs_3"}));
  EXPECT_EQ(eigenvalueMetricIndex("eig_abs_12"), 12u);
  for (const char* other : {"eig_abs_0", "eig_abs_", "eig_abs", "eig_abs_1x", "lambda_max", "eig_abs_01"})
    EXPECT_EQ(eigenvalueMetricIndex(other), 0u) << other;
  // TSLIP's apex map has 4 components, XTSLIP's 6; one fewer without the neutral one.
  EXPECT_EQ(readScenarioText(kCompareSweep, "t.xml").sweep.metrics,
            (std::vector<std::string>{"lambda_max", "eig_abs_1", "eig_abs_2", "eig_abs_3", "eig_abs_4"}));
  std::string x = lawAxisSweep("vppc evppc", "model/leg@damping_ratio");
  x.replace(x.find("metrics=\"lambda_max\""), 20, "metrics=\"eig_abs\"");
  EXPECT_EQ(readScenarioText(x, "t.xml").sweep.metrics.size(), 6u);
  x.replace(x.find("<stability/>"), 12, "<stability exclude_neutral=\"true\"/>");
  EXPECT_EQ(readScenarioText(x, "t.xml").sweep.metrics.back(), "eig_abs_5");
  x.replace(x.find("metrics=\"eig_abs\""), 17, "metrics=\"eig_abs eig_abs_1\"");
  EXPECT_EQ(errorOf(x), "t.xml:10: <sweep> metrics: \"eig_abs_1\" is named twice");
  x.replace(x.find("metrics=\"eig_abs eig_abs_1\""), 27, "metrics=\"eig_abs_6\"");
  EXPECT_EQ(errorOf(x),
            "t.xml:10: <sweep> metrics: \"eig_abs_6\": the apex map has 5 eigenvalues here, "
            "eig_abs_1..eig_abs_5");
}

// The sweep's eig_abs_k against the eigenvalues of the Jacobian the study
// computes at the same point, taken here with Eigen's solver directly.
TEST(SweepEigenvalues, SweepColumnsAreTheJacobiansEigenvalueMagnitudes) {
  const Scenario sc = readScenarioText(kCompareSweep, "t.xml");
  SweepRunOptions options;
  options.progress = Progress::Mode::Quiet;
  options.threads = 2;
  const SweepResult result = runSweep(sc, options);
  for (std::size_t i : {std::size_t{1}, std::size_t{4}}) {
    const SweepPoint& p = result.points[i];
    ASSERT_EQ(p.outcome, "ok") << p.reason;
    StudyOptions so;
    so.simulate = false;
    so.stability = true;
    const StudyRun run = runStudy(sc.sweep.points[i].scenario, so);
    ASSERT_TRUE(run.stability && run.stability->ok);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(run.stability->jacobian, false);
    std::vector<double> expected;
    for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k)
      expected.push_back(std::abs(solver.eigenvalues()[k]));
    std::sort(expected.rbegin(), expected.rend());
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_NEAR(p.metrics.at("eig_abs_" + std::to_string(k + 1)), expected[k], 1e-12) << i << " " << k;
    EXPECT_EQ(p.metrics.at("eig_abs_1"), p.metrics.at("lambda_max"));
  }
}

SweepResult twoVariantResult(std::size_t axes) {
  SweepResult r;
  r.axes = {{"a@x", {1, 2}, {}, false, "x"}};
  if (axes == 2) r.axes.push_back({"a@y", {10, 20}, {}, false, "y"});
  r.metrics = {"lambda_max"};
  r.variants = {"p", "q r"};
  const std::size_t n = axes == 2 ? 4 : 2;
  for (std::size_t v = 0; v < 2; ++v)
    for (std::size_t i = 0; i < n; ++i) {
      SweepPoint p;
      p.variant = r.variants[v];
      p.values = axes == 2 ? std::vector<double>{i < 2 ? 1.0 : 2.0, i % 2 ? 20.0 : 10.0}
                           : std::vector<double>{i ? 2.0 : 1.0};
      p.outcome = v == 1 && i == 0 ? "fell" : "ok";
      if (p.outcome == "ok")
        p.metrics["lambda_max"] = 0.25 * static_cast<double>(i + 1) + static_cast<double>(v);
      r.points.push_back(p);
    }
  return r;
}

TEST(SweepVariantOutput, CsvHasTheVariantColumnFirst) {
  EXPECT_EQ(sweepCsv(twoVariantResult(1)),
            "variant,a@x,outcome,lambda_max,reason\n"
            "p,1,ok,0.25,\n"
            "p,2,ok,0.5,\n"
            "q r,1,fell,,\n"
            "q r,2,ok,1.5,\n");
  SweepResult swapped = twoVariantResult(1);
  std::swap(swapped.points[1], swapped.points[2]);
  try {
    sweepCsv(swapped);
    ADD_FAILURE() << "variant blocks out of order were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "sweep result: point 1 is of variant 'q r', grid order needs 'p'");
  }
}

TEST(SweepVariantOutput, OneLinePerVariantForOneAxis) {
  const fs::path dir = scratchDir("variant-lines");
  writeSweepPlots(dir.string(), twoVariantResult(1));
  EXPECT_EQ(readFile(dir / "sweep_line_lambda_max.dat"), "1 0.25\n2 0.5\n\n\n1 NaN\n2 1.5\n");
  const std::string script = readFile(dir / "sweep_plots.gp");
  EXPECT_NE(script.find("index 0 using 1:2 with linespoints"), std::string::npos) << script;
  EXPECT_NE(script.find("index 1 using 1:2 with linespoints"), std::string::npos) << script;
  EXPECT_NE(script.find("title 'p', "), std::string::npos) << script;
  EXPECT_NE(script.find("title 'q r (1 of 2 failed)'"), std::string::npos) << script;
  // The variants take the run plots' Okabe-Ito line types, in their order.
  EXPECT_NE(script.find("set linetype 1 lc rgb '" + std::string(plotPalette()[0].colour) + "'"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("index 0 using 1:2 with linespoints lt 1 "), std::string::npos) << script;
  EXPECT_NE(script.find("index 1 using 1:2 with linespoints lt 2 "), std::string::npos) << script;
}

// The value column (third) of a grid data file, row by row.
std::vector<std::string> gridValues(const fs::path& file) {
  std::istringstream in(readFile(file));
  std::vector<std::string> values;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::istringstream row(line);
    std::string x, y, v;
    row >> x >> y >> v;
    values.push_back(v);
  }
  return values;
}

TEST(SweepVariantOutput, HeatMapPerVariantAndTheirDifference) {
  const fs::path dir = scratchDir("variant-maps");
  writeSweepPlots(dir.string(), twoVariantResult(2));
  EXPECT_EQ(gridValues(dir / "sweep_grid_lambda_max_p.dat"),
            (std::vector<std::string>{"0.25", "0.5", "0.75", "1"}));
  // "q r" as a file name: q_r. Its first point failed.
  EXPECT_EQ(gridValues(dir / "sweep_grid_lambda_max_q_r.dat"),
            (std::vector<std::string>{"NaN", "1.5", "1.75", "2"}));
  // q r minus p: 1 where both have values, the failure where one failed.
  EXPECT_EQ(gridValues(dir / "sweep_grid_lambda_max_diff.dat"),
            (std::vector<std::string>{"NaN", "1", "1", "1"}));
  const std::string script = readFile(dir / "sweep_plots.gp");
  EXPECT_NE(script.find("set title 'lambda_max (-): q r minus p, one cell per grid point'"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("set cbrange [-1:1]"), std::string::npos) << script;
  EXPECT_NE(script.find("set palette defined (0 '#2166ac', 0.5 '#f7f7f7', 1 '#b2182b')"), std::string::npos);
}

// Variant names become file names an output folder keeps: a '-' (not
// accepted there) is written '_', and a variant called "diff" (the
// difference map's name) numbers the variants' files instead.
TEST(SweepVariantOutput, EveryFileNameIsOneTheOutputFolderKeeps) {
  SweepResult r = twoVariantResult(2);
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"vpp-above", "vpp-below"}, {"vpp_above", "vpp_below"}}, {{"diff", "p"}, {"v1", "v2"}}};
  for (const auto& [names, stems] : cases) {
    r.variants = names;
    for (std::size_t k = 0; k < r.points.size(); ++k) r.points[k].variant = names[k / 4];
    const fs::path dir = scratchDir("variant-file-names");
    writeSweepPlots(dir.string(), r);
    for (const std::string& stem : stems)
      EXPECT_TRUE(fs::exists(dir / ("sweep_grid_lambda_max_" + stem + ".dat"))) << stem;
    EXPECT_EQ(gridValues(dir / "sweep_grid_lambda_max_diff.dat"),
              (std::vector<std::string>{"NaN", "1", "1", "1"}));
    for (const auto& entry : fs::directory_iterator(dir))
      EXPECT_TRUE(isResultEntryName(entry.path().filename().string())) << entry.path();
  }
}

TEST(SweepVariantJournal, TheVariantIsPartOfTheKey) {
  JournalRecord r;
  r.index = 4;
  r.point.variant = "b";
  r.point.values = {0.36};
  r.point.outcome = "ok";
  r.point.metrics = {{"lambda_max", 0.5}};
  const std::string line = journalLine(r);
  EXPECT_EQ(line.rfind("4\tb\t0.36\tok\tlambda_max=0.5\t\t", 0), 0u) << line;
  JournalRecord back;
  ASSERT_TRUE(parseJournalLine(line, back));
  EXPECT_EQ(back.index, 4u);
  EXPECT_EQ(back.point.variant, "b");
  EXPECT_EQ(back.point.values, r.point.values);
  // Without a variant the line keeps its five fields.
  r.point.variant.clear();
  EXPECT_EQ(journalLine(r).rfind("4\t0.36\tok\t", 0), 0u);
}

// A resumed sweep with variants writes the same sweep.csv as a whole one,
// and a record of the wrong variant is refused.
TEST(SweepVariantJournal, ResumeGivesTheSameMap) {
  const fs::path dir = scratchDir("variant-resume");
  const fs::path file = dir / "map.xml";
  std::ofstream(file) << kCompareSweep;
  const std::string out = (dir / "out").string();
  const std::string command = "sweep " + file.string() + " --quiet --no-plots --threads 2 --out " + out;
  ASSERT_EQ(runVppsim(command).status, 0);
  const std::string whole = readFile(fs::path(out) / "sweep.csv");
  EXPECT_EQ(whole.rfind("variant,control/leg_placement/vbla@mu,outcome,lambda_max,eig_abs_1,", 0), 0u);
  // Keep the header and the first three records.
  std::istringstream journal(readFile(fs::path(out) / "sweep.journal"));
  std::string kept, line;
  for (int k = 0; k < 4 && std::getline(journal, line); ++k) kept += line + "\n";
  std::ofstream(fs::path(out) / "sweep.journal", std::ios::trunc) << kept;
  const auto resumed = runVppsim(command + " --force");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("3 of 6 points done"), std::string::npos) << resumed.output;
  EXPECT_EQ(readFile(fs::path(out) / "sweep.csv"), whole);
  const std::string summary = readFile(fs::path(out) / "summary.json");
  EXPECT_NE(summary.find("\"variants\": [\n      \"a\",\n      \"b\"\n    ]"), std::string::npos) << summary;
}

TEST(SweepVariantCli, RunBaseRunsTheVariantsAtTheBasePointOnly) {
  const fs::path dir = scratchDir("run-base");
  const fs::path file = dir / "map.xml";
  std::ofstream(file) << kCompareSweep;
  const fs::path out = dir / "base";
  const auto r = runVppsim("run " + file.string() + " --base --quiet --no-plots --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  const std::string compare = readFile(out / "compare.csv");
  EXPECT_EQ(std::count(compare.begin(), compare.end(), '\n'), 3) << compare;  // header, a, b
  EXPECT_NE(r.output.find("[a]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[b]"), std::string::npos) << r.output;
  // Without --base the same file is its sweep.
  const fs::path map = dir / "map";
  ASSERT_EQ(runVppsim("run " + file.string() + " --quiet --no-plots --out " + map.string()).status, 0);
  EXPECT_TRUE(fs::exists(map / "sweep.csv"));
  // A file without a <sweep> has no base point to pick.
  const auto plain = runVppsim("run " + std::string(VPPSIM_SCENARIO_DIR) +
                               "/tslip-hop-in-place.xml --base --quiet --out " + (dir / "plain").string());
  EXPECT_EQ(plain.status, 2);
  EXPECT_NE(plain.output.find("tslip-hop-in-place.xml: has no <sweep>; --base runs the base point of a sweep "
                              "scenario"),
            std::string::npos)
      << plain.output;
}

}  // namespace
}  // namespace vppsim
