// Scenario XML reader (docs/architecture.md, "Scenario files"). tinyxml2 parses the file,
// the --set overrides are applied to the document, and only then is every
// element and attribute checked against its declaration: the ParamSpec lists
// of the model and the registered laws, and the tables below for the rest.
// Each error names where it came from: "file:line" for text from the file,
// "--set path@attr=value" for text an override put into the document.
#include "scenario/scenario.h"

#include "analysis/metric_names.h"
#include "analysis/robustness.h"
#include "bodies/apex_layout.h"
#include "bodies/units.h"
#include "controllers/plugins.h"
#include "events/outcome.h"
#include "scenario/text_rules.h"

#include <tinyxml2.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

namespace vppsim {
namespace {
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();

// The finest integration accuracy the event stepper can honour. Steps and
// event times are doubles near t <= max_time (1e5 s): their spacing is
// about t * 2.2e-16, and DOP853's error estimate and the event bracket
// (accuracy * 1e-3) need headroom above it, or the stepper cannot resolve a
// step and never ends. 1e-12 is about 4500 machine epsilons.
constexpr double kFinestAccuracy = 1e-12;
// The smallest central-difference step of the stability analysis: x +- h
// must differ from x by many units in the last place for apex states up to
// 100 (spacing 1.4e-14), or the difference quotient is 0/0.
constexpr double kFinestJacobianStep = 1e-10;
// Robustness searches: a bisection stops once its interval is below the
// tolerance, which must stay far above the spacing of doubles at the caps
// (<= 100) or the interval never shrinks; a coarse scan makes cap / step
// probes, so the step bounds the work to at most 1e5 probes per limit.
constexpr double kFinestRobustnessTolerance = 1e-6;
constexpr double kFinestRobustnessStep = 1e-3;

// A true/false attribute whose default is the settings struct's.
TextSpec flagSpec(const char* name, bool default_value, const char* meaning) {
  return {name, false, default_value ? "true" : "false", {"true", "false"}, meaning};
}

// The <apex> attributes: TSLIP [y, phi, xdot, phidot], XTSLIP adds the leg
// angle and rate ([P1] eq. 1).
const std::vector<ParamSpec>& apexSpecs(ModelType type) {
  static const std::vector<ParamSpec> tslip = {
      {"height", Unit::Meter, 1.125, Range::openClosed(0.0, 100.0), "CoM height y at apex"},
      {"vx", Unit::MeterPerSecond, 0.0, Range::closed(-50.0, 50.0), "forward CoM speed at apex"},
      {"trunk_angle", Unit::Radian, kPi / 2, Range::open(0.0, kPi), "trunk angle phi from +x, 90deg upright"},
      {"trunk_rate", Unit::RadianPerSecond, 0.0, Range::closed(-50.0, 50.0), "trunk angular rate at apex"},
  };
  static const std::vector<ParamSpec> xtslip = [] {
    std::vector<ParamSpec> specs = tslip;
    specs.push_back({"leg_angle", Unit::Radian, kPi / 2, Range::open(0.0, kPi),
                     "leg angle phi_l (foot to hip) from +x, 90deg vertical"});
    specs.push_back(
        {"leg_rate", Unit::RadianPerSecond, 0.0, Range::closed(-50.0, 50.0), "leg angular rate at apex"});
    return specs;
  }();
  return type == ModelType::Xtslip ? xtslip : tslip;
}

const std::vector<ParamSpec>& simulateSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"hops", Unit::Count, static_cast<double>(RunLimits{}.hops), Range::closed(1, 1e6),
       "apex-to-apex hops to simulate"},
      {"max_time", Unit::Second, RunLimits{}.max_time, Range::openClosed(0.0, 1e5), "simulated time limit"},
      {"accuracy", Unit::None, RunLimits{}.accuracy, Range::closed(kFinestAccuracy, 1e-2),
       "relative integration accuracy"},
  };
  return specs;
}

const TextSpec& integratorSpec() {
  static const TextSpec spec{"integrator", false, integratorName(RunLimits{}.integrator), integratorNames(),
                             "integration method of the event stepper"};
  return spec;
}

const TextSpec& engineSpec() {
  static const TextSpec spec{"engine", false, engineName(RunLimits{}.engine), engineNames(),
                             "where the equations of motion come from: simbody (the reference) or native "
                             "(written out, about 50 times faster; docs/engines.md)"};
  return spec;
}

const std::vector<ParamSpec>& outputSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"trajectory_interval", Unit::Second, OutputOptions{}.trajectory_interval, Range::closed(0.0, 10.0),
       "time between trajectory.csv rows; 0: no trajectory"},
      {"plot_from", Unit::Second, kNoDefault, Range::closed(0.0, 1e5),
       "start of the time plots' time axis; default: the start of the run", false, true},
      {"plot_to", Unit::Second, kNoDefault, Range::openClosed(0.0, 1e5),
       "end of the time plots' time axis; default: the end of the run", false, true},
      {"grf_hops", Unit::Count, static_cast<double>(OutputOptions{}.grf_hops), Range::closed(1, 1000),
       "grf_vpp.png draws the stances of this many last gait cycles"},
  };
  return specs;
}

const std::vector<ParamSpec>& analysisSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"accuracy", Unit::None, AnalysisOptions{}.accuracy, Range::closed(kFinestAccuracy, 1e-4),
       "integration accuracy of the apex map in the analyses"},
  };
  return specs;
}

// The apex-state components of <analysis fixed_point>, in the model's
// vector order ([P1] eq. 1; bodies/legged_model.h).
std::vector<ParamSpec> makeApexComponentSpecs(ModelType type) {
  const ApexLayout& layout = apexLayoutOf(type);
  std::vector<ParamSpec> specs(layout.size());
  const auto put = [&](int index, Unit unit, Range range) {
    if (index >= 0)
      specs[static_cast<std::size_t>(index)] = {"fixed_point", unit, kNoDefault, range,
                                                layout.names[static_cast<std::size_t>(index)]};
  };
  put(layout.y, Unit::Meter, Range::closed(0.0, 100.0));
  put(layout.phi, Unit::Radian, Range::open(0.0, kPi));
  put(layout.vx, Unit::MeterPerSecond, Range::closed(-50.0, 50.0));
  put(layout.phidot, Unit::RadianPerSecond, Range::closed(-50.0, 50.0));
  put(layout.phi_leg, Unit::Radian, Range::open(0.0, kPi));
  put(layout.phi_leg_rate, Unit::RadianPerSecond, Range::closed(-50.0, 50.0));
  return specs;
}

const std::vector<ParamSpec>& apexComponentSpecs(ModelType type) {
  static const std::vector<ParamSpec> tslip = makeApexComponentSpecs(ModelType::Tslip);
  static const std::vector<ParamSpec> xtslip = makeApexComponentSpecs(ModelType::Xtslip);
  return type == ModelType::Xtslip ? xtslip : tslip;
}

const std::vector<ParamSpec>& stabilitySpecs() {
  static const std::vector<ParamSpec> specs = {
      {"steps", Unit::None, kNoDefault, Range::closed(kFinestJacobianStep, 1.0),
       "central-difference steps, one per apex component (SI, rad); default 1e-4 each", true},
  };
  return specs;
}

const std::vector<ParamSpec>& sweepSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"threads", Unit::Count, static_cast<double>(SweepOptions{}.threads), Range::closed(0, 1024),
       "worker threads; 0: every core"},
  };
  return specs;
}

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

// What the user loaded, for a message about a plugin law that is missing:
// how to load one, the libraries loaded and those skipped, with why.
std::string pluginsText() {
  std::string loaded, skipped;
  for (const LoadedPlugin& p : loadedPlugins()) loaded += (loaded.empty() ? "" : ", ") + p.path;
  for (const SkippedPlugin& p : skippedPlugins())
    skipped += (skipped.empty() ? "" : "; ") + p.path + " (" + p.reason + ")";
  return "load the library that provides it with --plugin PATH, or put its folder on VPPSIM_PLUGIN_PATH "
         "(loaded: " +
         (loaded.empty() ? "none" : loaded) + (skipped.empty() ? "" : "; skipped: " + skipped) + ")";
}

// The <expect> children: their numeric and text attributes.
const std::vector<SettingsTable>& expectSchemas() {
  static const TextSpec metric{"metric", true, "", allMetricNames(), "the metric checked"};
  static const ParamSpec than{"than", Unit::None, kNoDefault, Range::open(-kInf, kInf),
                              "bound on the metric"};
  static const TextSpec variant{
      "variant", false, "", {}, "the <compare> variant checked; required in a comparison"};
  static const TextSpec at{"at",
                           false,
                           "",
                           {},
                           "the <sweep> grid point checked: \"all\", or path@attr=value for every swept "
                           "parameter, separated by blanks; required in a sweep"};
  static const std::vector<SettingsTable> schemas = {
      {"near",
       {{"value", Unit::None, kNoDefault, Range::open(-kInf, kInf), "expected value"},
        {"tolerance", Unit::None, kNoDefault, Range::closedOpen(0.0, kInf), "allowed |error|"}},
       {metric, variant, at},
       "the metric is within tolerance of value"},
      {"less", {than}, {metric, variant, at}, "the metric is below than"},
      {"greater", {than}, {metric, variant, at}, "the metric is above than"},
      {"settling_time",
       {{"fraction", Unit::None, Expectation{}.fraction, Range::open(0.0, 1.0),
         "settled: within this fraction of the initial deviation"},
        {"below", Unit::Second, kNoDefault, Range::open(0.0, kInf), "upper bound"},
        {"above", Unit::Second, Expectation{}.above, Range::closedOpen(0.0, kInf), "lower bound, 0: none"}},
       {{"signal", true, "", settlingSignalNames(), "the signal whose settling time is checked"}, variant},
       "the signal settles within [above, below)"},
  };
  return schemas;
}

// The measures of a <condition>, in ClaimMeasure order.
inline constexpr std::pair<ClaimMeasure, const char*> kClaimMeasureNames[] = {
    {ClaimMeasure::Min, "min"},
    {ClaimMeasure::Max, "max"},
    {ClaimMeasure::ArgMin, "argmin"},
    {ClaimMeasure::ArgMax, "argmax"},
    {ClaimMeasure::Count, "count"},
    {ClaimMeasure::Span, "span"},
    {ClaimMeasure::Change, "change"},
    {ClaimMeasure::Undefined, "undefined"},
    {ClaimMeasure::MaxRelativeDifference, "max_relative_difference"},
};

std::vector<std::string> claimMeasureNames() {
  std::vector<std::string> names;
  for (const auto& [measure, name] : kClaimMeasureNames) names.emplace_back(name);
  return names;
}

// <claims> and its parts (docs/claims.md).
const std::vector<SettingsTable>& claimSchemas() {
  static const ParamSpec bound_below = [] {
    ParamSpec spec{"below", Unit::None, kNoDefault, Range::open(-kInf, kInf),
                   "count and span: only the values below this; default: every defined value"};
    spec.optional = true;
    return spec;
  }();
  static const std::vector<SettingsTable> schemas = {
      {"claims", {}, {}, "holds one <claim> per statement tested at each configuration (docs/claims.md)"},
      {"claim",
       {},
       {{"name", true, "", {}, "the column claim.<name>: letters, digits and '_', unique"},
        {"text", true, "", {}, "the paper's statement, and how the conditions read it"}},
       "a statement: holds (1) when every tested <condition> holds, else 0; holds <probe>s and "
       "<condition>s"},
      {"probe",
       {},
       {{"name", true, "", {}, "unique in the claim; conditions name it"},
        {"metrics", true, "", allMetricNames(), "the metrics measured at each of the probe's points", true}},
       "the configuration changed by its <control> slots and <set>s (as a <variant>), at each value of "
       "its <parameter> if it has one"},
      {"condition",
       {bound_below,
        {"at_least", Unit::None, -kInf, Range::closed(-kInf, kInf), "the test: the measure is at least this"},
        {"at_most", Unit::None, kInf, Range::closed(-kInf, kInf), "the test: the measure is at most this"}},
       {{"name", false, "", {}, "the column claim.<claim>.<name>; default <probe>_<measure>"},
        {"probe", true, "", {}, "the probe whose values are reduced"},
        {"measure", true, "", claimMeasureNames(),
         "min, max, argmin, argmax (the axis value at the min or max), count (values below 'below'), span "
         "(the axis extent of those values), change (last minus first), undefined (values that are not "
         "numbers), max_relative_difference (against probe 'other', point by point)"},
        {"other", false, "", {}, "max_relative_difference: the second probe, with the same points"}},
       "one measure of a probe; tested with at_least and/or at_most, reported only without them"},
  };
  return schemas;
}

const std::vector<ParamSpec>& vppEstimateSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"min_force", Unit::Newton, AnalysisOptions{}.vpp_min_force, Range::closed(0.0, 1e6),
       "GRFs weaker than this are left out"},
      {"skip_hops", Unit::Count, static_cast<double>(AnalysisOptions{}.vpp_skip_hops), Range::closed(0, 1e6),
       "stances of the first hops left out"},
  };
  return specs;
}

// A declared text attribute that this use of its element needs: a sweep
// <parameter>'s path for a numeric axis, its slot and laws for a law axis.
TextSpec required(TextSpec spec) {
  spec.required = true;
  return spec;
}

// The names metrics="..." of a <sweep> accepts: every metric, and the
// eigenvalue group (eig_abs: eig_abs_1..n).
std::vector<std::string> sweepMetricChoices() {
  std::vector<std::string> names = allMetricNames();
  names.emplace_back(kEigenvalueMetricGroup);
  names.emplace_back(kClaimsMetricGroup);
  return names;
}

// The elements of a scenario in file order, each with every attribute it
// accepts (scenarioSettingsTables).
std::vector<SettingsTable> makeSettingsTables(ModelType type) {
  std::vector<std::string> holdable = {""};
  for (const auto& name : apexLayoutOf(ModelType::Xtslip).names) holdable.push_back(name);
  std::vector<SettingsTable> tables = {
      {"scenario",
       {},
       {{"name", true, "", {}, "titles the summary and the plots; no control characters, at most 100 bytes"}},
       "the root element"},
      {"description", {}, {}, "free text, kept in the summary; no attributes and no child elements"},
      {"plugins",
       {},
       {},
       "the plugin laws the scenario needs (docs/plugins.md), one <require> each: it names laws, never a "
       "library; the user loads libraries with --plugin PATH or VPPSIM_PLUGIN_PATH"},
      {"require",
       {},
       {{"name", true, "", {}, "a plugin law's namespaced name, e.g. lab.trunk_pd"}},
       "a law that a loaded plugin library must provide; none does: exit status 2 before anything runs"},
      {"model",
       {legMassRatioSpec()},
       {{"type", false, modelTypeName(ModelType::Tslip), modelTypeNames(),
         "tslip: massless leg ([P1] 2.1.1); xtslip: a leg with mass and inertia ([P1] 2.1.2)"}},
       "holds <trunk>, <leg> and <gravity> (Model below)"},
      {"control", {}, {}, "one element per slot (Control laws above), each holding one law element"},
      {"initial", {}, {}, "holds <apex>"},
      {"apex", apexSpecs(type), {}, "the initial apex state ([P1] eq. 1)"},
      {"simulate", simulateSpecs(), {integratorSpec(), engineSpec()}, "how long and how accurately to run"},
      {"output",
       outputSpecs(),
       {flagSpec("plots", OutputOptions{}.plots, "draw the plots with gnuplot")},
       "what the results folder holds"},
      {"analysis",
       analysisSpecs(),
       {{"fixed_point",
         false,
         "",
         {},
         "S* (refine false) or the start of the search: one number per apex component [" +
             join(apexLayoutOf(type).names) +
             "] in m, rad, m/s, rad/s (angles and rates with their unit); default: in-place hopping"},
        flagSpec("refine", AnalysisOptions{}.refine,
                 "refine fixed_point by a Newton search on the apex map")},
       "studies of the apex return map ([P1] 2.2.2, 2.5); holds <stability>, <robustness>, <vpp_estimate>"},
      {"stability",
       stabilitySpecs(),
       {{"hold", false, "", holdable, "apex component held fixed in the fixed-point search; empty: none"},
        flagSpec("exclude_neutral", AnalysisOptions{}.exclude_neutral,
                 "leave the eigenvalue nearest 1 (the gait family's) out of lambda_max")},
       "eigenvalues of the apex map's Jacobian at the fixed point"},
      {"vpp_estimate",
       vppEstimateSpecs(),
       {},
       "the VPP measured from the ground reaction forces ([P2] App. B)"},
      {"compare", {}, {}, "holds one <variant> per compared run"},
      {"variant",
       {},
       {{"name", true, "", {}, "unique in the <compare>; titles its plots and columns"}},
       "the base scenario with its own <control> slots and <set>s"},
      {"set",
       {},
       {{"path",
         true,
         "",
         {},
         "path@attribute relative to <scenario>, as for --set, e.g. " + exampleParameterPath()},
        {"value", true, "", {}, "the value, written as in the file (angles with their unit)"}},
       "one attribute of the variant; into a law the slot holds"},
      {"sweep",
       sweepSpecs(),
       {{"metrics", true, "", sweepMetricChoices(),
         "the metrics of sweep.csv; eig_abs: eig_abs_1..n, the eigenvalue magnitudes of the apex map, sorted "
         "descending; claims: every column of the scenario's <claims> (docs/claims.md)",
         true}},
       "a grid of scenarios, one axis per <parameter>"},
      {"parameter",
       {{"steps", Unit::Count, kNoDefault, Range::closed(1, 10000),
         "grid points from from to to, evenly spaced"}},
       {{"path",
         false,
         "",
         {},
         "the swept attribute, path@attribute as for --set, e.g. " + exampleParameterPath() +
             "; required but on a law axis"},
        {"values",
         false,
         "",
         {},
         "the values separated by blanks, each written as the attribute is; or from/to/steps"},
        {"from", false, "", {}, "first value, written as the attribute is; with to and steps"},
        {"to", false, "", {}, "last value, in the unit of from"},
        {"slot",
         false,
         "",
         {},
         "a law axis: the control slot whose law each variant sets (with laws, no path)"},
        {"laws", false, "", {}, "a law axis: the laws of the slot, one variant each, separated by blanks"}},
       "one axis of the <sweep>: a path swept over numbers, or a law axis (slot and laws)"},
      {"expect",
       {},
       {{"outcome", false, "", finalOutcomeNames(), "the final outcome of the run (not for a sweep)"}},
       "checks of the result; holds <near>, <less>, <greater>, <settling_time>"},
  };
  for (const SettingsTable& t : expectSchemas()) tables.push_back(t);
  for (const SettingsTable& t : claimSchemas()) tables.push_back(t);
  return tables;
}

// The table of an element of a model of this type.
const SettingsTable& tableOf(const std::string& element, ModelType type = ModelType::Xtslip) {
  for (const SettingsTable& t : scenarioSettingsTables(type))
    if (t.element == element) return t;
  throw std::logic_error("no table for <" + element + ">");
}

const TextSpec& textOf(const SettingsTable& table, const std::string& name) {
  for (const TextSpec& t : table.texts)
    if (t.name == name) return t;
  throw std::logic_error("<" + table.element + "> declares no text " + name);
}

// <stability>'s text attributes on a model of this type: hold names one of
// its apex components.
const std::vector<TextSpec>& stabilityTexts(ModelType type) {
  const auto make = [](ModelType t) {
    const SettingsTable& table = tableOf("stability");
    TextSpec hold = textOf(table, "hold");
    hold.choices = {""};
    for (const auto& name : apexLayoutOf(t).names) hold.choices.push_back(name);
    return std::vector<TextSpec>{hold, textOf(table, "exclude_neutral")};
  };
  static const std::vector<TextSpec> tslip = make(ModelType::Tslip);
  static const std::vector<TextSpec> xtslip = make(ModelType::Xtslip);
  return type == ModelType::Xtslip ? xtslip : tslip;
}

const ParamSpec& numberOf(const SettingsTable& table, const std::string& name) {
  for (const ParamSpec& p : table.attributes)
    if (p.name == name) return p;
  throw std::logic_error("<" + table.element + "> declares no number " + name);
}

// Input text for a message, in double quotes: at most kMaxQuotedLength
// bytes, control characters and bytes that are not UTF-8 escaped.
std::string inQuotes(const std::string& text) { return "\"" + quotedForMessage(text) + "\""; }

std::string componentList(ModelType type) { return "[" + join(apexLayoutOf(type).names) + "]"; }

// A string_view suffix: no string is built for a literal.
bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A plain decimal number and nothing else: strtod alone would also accept
// leading blanks, hex, "nan" and "inf". With `problem`, why a well-formed
// number cannot be read as a double, or "": strtod turns 1e-400 into 0 and
// 1e400 into infinity, and a value below the smallest normal double has
// lost digits; each would be a silently different number.
std::optional<double> parsePlain(const std::string& text, std::string* problem = nullptr) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;  // malformed: said by the caller
  if (problem && std::isinf(v)) *problem = "too large for a double (at most 1.8e308)";
  if (problem && errno == ERANGE && std::fabs(v) < std::numeric_limits<double>::min())
    *problem = std::string("too small for a double: it would be read as ") + (v == 0 ? "0" : "a denormal") +
               " (the smallest normal magnitude is 2.2e-308; write 0 for zero)";
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

bool isXmlName(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  if (path.empty()) return parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t slash = path.find('/', begin);
    parts.push_back(path.substr(begin, slash - begin));
    if (slash == std::string::npos) return parts;
    begin = slash + 1;
  }
}

std::string overrideText(const Override& o) {
  if (!o.origin.empty()) return o.origin;
  return "--set " + quotedForMessage(o.text.empty() ? o.path + "@" + o.attribute + "=" + o.value : o.text);
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> list;
  std::size_t begin = text.find_first_not_of(" \t\r\n");
  while (begin != std::string::npos) {
    const std::size_t end = text.find_first_of(" \t\r\n", begin);
    list.push_back(text.substr(begin, end - begin));
    begin = end == std::string::npos ? end : text.find_first_not_of(" \t\r\n", end);
  }
  return list;
}

// A number as written: the text before its unit suffix, and the suffix.
// Angles carry rad or deg, angular rates rad/s or deg/s; zero may be bare
// (docs/conventions.md, "Units").
struct WrittenNumber {
  std::string number;
  std::string suffix;  // "", "rad", "deg", "rad/s" or "deg/s"
};

WrittenNumber splitUnit(const std::string& text) {
  for (std::string_view suffix : {"rad/s", "deg/s", "rad", "deg"})
    if (endsWith(text, suffix)) return {text.substr(0, text.size() - suffix.size()), std::string(suffix)};
  return {text, ""};
}

// rad per unit of the suffix: kDeg for deg and deg/s, 1 otherwise.
double suffixScale(const std::string& suffix) { return suffix.rfind("deg", 0) == 0 ? kDeg : 1.0; }

bool isAngular(Unit unit) { return unit == Unit::Radian || unit == Unit::RadianPerSecond; }

// A value in a message, to 4 significant digits (2865, 57.3, 0.0573).
std::string significant(double v) {
  char text[64];
  std::snprintf(text, sizeof text, std::fabs(v) >= 1e4 && std::fabs(v) < 1e15 ? "%.0f" : "%.4g", v);
  return text;
}

// Why a bare non-zero angle or rate is refused, with both readings:
// "50 has no unit: 50rad/s is 2865deg/s; write 50deg/s or 50rad/s".
std::string bareAngleProblem(Unit unit, const std::string& written, double value) {
  const bool rate = unit == Unit::RadianPerSecond;
  const std::string rad = rate ? "rad/s" : "rad", deg = rate ? "deg/s" : "deg";
  const std::string w = quotedForMessage(written);
  return w + " has no unit: " + w + rad + " is " + significant(value * kRadToDeg) + deg + "; write " + w +
         deg + " or " + w + rad;
}

// A swept value: a number with the suffix its attribute needs (the scenario
// read at each grid point checks it against the attribute it sets), in SI.
std::optional<double> sweepValue(const std::string& text) {
  const WrittenNumber w = splitUnit(text);
  const std::optional<double> v = parsePlain(w.number);
  if (!v) return std::nullopt;
  return *v * suffixScale(w.suffix);
}

// The SI suffix of a value written like `written`: a grid point computed
// in SI from a from="10deg" is written "0.2rad", so that it carries a unit.
std::string siSuffixLike(const std::string& written) {
  const std::string suffix = splitUnit(written).suffix;
  if (suffix.empty()) return "";
  return endsWith(suffix, "/s") ? "rad/s" : "rad";
}

// A sweep path with "*" for the law of a law axis ("control/hip_torque/*@r_vpp")
// as the path into `law`; any other path as it is.
std::string withLaw(const std::string& path, const std::string& law) {
  const std::size_t star = path.find("/*@");
  if (star == std::string::npos) return path;
  return path.substr(0, star + 1) + law + path.substr(star + 2);
}

struct Values {
  ParamValues numbers;
  std::map<std::string, std::string> texts;
};

// An element's children with their names, at most one of each of the few
// names it allows (Reader::children): a list is cheaper than a map for so few.
using Children = std::vector<std::pair<const char*, const XMLElement*>>;

const XMLElement* find(const Children& c, const char* name) {
  for (const auto& [child_name, child] : c)
    if (std::strcmp(child_name, name) == 0) return child;
  return nullptr;
}

// Validates one document. Remembers which nodes and attributes the overrides
// created, so that an error in them names the override, not a file line.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void applyOverrides(XMLElement* root, const std::vector<Override>& overrides) {
    for (const Override& o : overrides) {
      XMLElement* e = root;
      for (const std::string& name : splitPath(o.path)) e = childFor(e, name, o);
      e->SetAttribute(o.attribute.c_str(), o.value.c_str());
      set_by_[{e, o.attribute}] = overrideText(o);
    }
  }

  Scenario read(const XMLElement* root) const {
    Scenario s;
    const SettingsTable& table = tableOf("scenario");
    checkAttributes(root, table);
    s.name = text(root, textOf(table, "name"));
    if (const std::string problem = nameProblem(s.name); !problem.empty()) failAttr(root, "name", problem);
    static const std::vector<std::string> allowed = {"description", "plugins",  "model",  "control",
                                                     "initial",     "simulate", "output", "analysis",
                                                     "compare",     "sweep",    "claims", "expect"};
    const Children c = children(root, allowed);
    s.description = description(find(c, "description"));
    checkPluginLaws(find(c, "plugins"));
    s.model = model(find(c, "model"));
    s.control = control(root, find(c, "control"), s.model);
    s.initial = initial(find(c, "initial"), s.model.type);
    checkInitialFoot(root, find(c, "initial"), s);
    s.simulate = simulate(find(c, "simulate"));
    s.output = output(find(c, "output"), s.simulate.max_time);
    s.analysis = analysis(find(c, "analysis"), s.model.type);
    std::vector<std::string> variant_names;
    if (const XMLElement* compare = find(c, "compare"))
      for (const XMLElement* v : variants(compare)) variant_names.push_back(v->Attribute("name"));
    s.claims = claims(find(c, "claims"));
    const std::vector<std::string> claim_metrics = claimMetricNames(s.claims);
    if (const XMLElement* sw = find(c, "sweep")) {
      s.sweep = sweep(sw, s.model.type, s.analysis, claim_metrics);
      // One variant dimension: the <compare>'s variants or the law axis.
      if (s.sweep.law_slot && !variant_names.empty())
        failElem(sw,
                 "has a law axis, and the scenario a <compare>: a sweep crosses its grid with one of them",
                 find(c, "compare"));
      if (s.sweep.law_slot)
        variant_names = s.sweep.variants;
      else
        s.sweep.variants = variant_names;
    }
    s.expects = expects(find(c, "expect"), variant_names, s.sweep, s.model.type, claim_metrics);
    return s;
  }

  // <claims>: each claim's probes and conditions, checked; the probes'
  // scenarios are read for each configuration (readClaimProbes).
  std::vector<Claim> claims(const XMLElement* e) const {
    std::vector<Claim> list;
    if (!e) return list;
    checkAttributes(e, tableOf("claims"));
    checkNoText(e);
    std::set<std::string> names;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::strcmp(c->Name(), "claim") != 0)
        failElem(e, "unknown element <" + quotedForMessage(c->Name()) + ">; allowed: claim", c);
      Claim claim = this->claim(c);
      if (!names.insert(claim.name).second)
        failAttr(c, "name", "duplicate claim name " + inQuotes(claim.name) + "; names must be unique");
      list.push_back(std::move(claim));
    }
    if (list.empty()) failElem(e, "needs at least one <claim>");
    return list;
  }

  // A claim's or condition's name becomes a column and a plot's file name.
  void checkColumnName(const XMLElement* e, const char* attr, const std::string& name) const {
    constexpr std::size_t kLongest = 40;
    bool ok = !name.empty() && name.size() <= kLongest;
    for (char ch : name) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
    if (!ok)
      failAttr(e, attr,
               "got " + inQuotes(name) + "; expected 1 to " + std::to_string(kLongest) +
                   " letters, digits and '_' (it names a column and a plot)");
  }

  // A <claim>'s or <probe>'s attributes checked, and its name.
  std::string checkedName(const XMLElement* e, const SettingsTable& table) const {
    checkAttributes(e, table);
    checkNoText(e);
    const std::string name = text(e, textOf(table, "name"));
    checkColumnName(e, "name", name);
    return name;
  }

  Claim claim(const XMLElement* e) const {
    const SettingsTable& table = tableOf("claim");
    Claim claim;
    claim.name = checkedName(e, table);
    claim.text = text(e, textOf(table, "text"));
    if (const std::string problem = freeTextProblem(claim.text); !problem.empty())
      failAttr(e, "text", problem);
    std::vector<const XMLElement*> condition_elements;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::strcmp(c->Name(), "probe") == 0) {
        ClaimProbe probe = this->probe(c);
        for (const ClaimProbe& p : claim.probes)
          if (p.name == probe.name)
            failAttr(c, "name", "duplicate probe name " + inQuotes(probe.name) + " in this claim");
        claim.probes.push_back(std::move(probe));
      } else if (std::strcmp(c->Name(), "condition") == 0) {
        condition_elements.push_back(c);
      } else {
        failElem(e, "unknown element <" + quotedForMessage(c->Name()) + ">; allowed: probe, condition", c);
      }
    }
    if (claim.probes.empty()) failElem(e, "needs at least one <probe>");
    if (condition_elements.empty()) failElem(e, "needs at least one <condition>");
    bool tested = false;
    for (const XMLElement* c : condition_elements) {
      ClaimCondition condition = this->condition(c, claim);
      for (const ClaimCondition& other : claim.conditions)
        if (other.name == condition.name)
          failAttr(c, "name", "duplicate condition name " + inQuotes(condition.name) + " in this claim");
      tested = tested || condition.tested();
      claim.conditions.push_back(condition);
    }
    if (!tested) failElem(e, "has no tested <condition> (one with at_least or at_most): it could not fail");
    return claim;
  }

  // A <probe>: its metrics and axis; its <control> and <set>s are checked
  // here and applied per configuration (applyVariant).
  ClaimProbe probe(const XMLElement* e) const {
    const SettingsTable& table = tableOf("probe");
    ClaimProbe probe;
    probe.name = checkedName(e, table);
    probe.metrics = words(text(e, textOf(table, "metrics")));
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::strcmp(c->Name(), "set") == 0) {
        setOverride(c);
      } else if (std::strcmp(c->Name(), "parameter") == 0) {
        if (probe.axis) failElem(e, "has a second <parameter>; a probe sweeps at most one", c);
        if (c->Attribute("slot")) failAttr(c, "slot", "a probe's <parameter> sweeps a path, not a law axis");
        probe.axis = sweepParameter(c);
      } else if (std::strcmp(c->Name(), "control") != 0) {
        failElem(e, "unknown element <" + quotedForMessage(c->Name()) + ">; allowed: set, control, parameter",
                 c);
      }
    }
    return probe;
  }

  ClaimCondition condition(const XMLElement* e, const Claim& claim) const {
    const SettingsTable& table = tableOf("condition");
    const Values v = read(e, table.attributes, table.texts);
    ClaimCondition c;
    c.probe = v.texts.at("probe");
    c.other = v.texts.at("other");
    for (const auto& [measure, name] : kClaimMeasureNames)
      if (v.texts.at("measure") == name) c.measure = measure;
    c.below = v.numbers.at("below");
    c.at_least = v.numbers.at("at_least");
    c.at_most = v.numbers.at("at_most");
    c.name = v.texts.at("name").empty() ? c.probe + "_" + v.texts.at("measure") : v.texts.at("name");
    checkColumnName(e, v.texts.at("name").empty() ? "probe" : "name", c.name);
    const auto probeNamed = [&](const std::string& name, const char* attr) -> const ClaimProbe& {
      std::vector<std::string> known;
      for (const ClaimProbe& p : claim.probes) {
        if (p.name == name) return p;
        known.push_back(p.name);
      }
      failAttr(e, attr, "no probe " + inQuotes(name) + " in this claim; its probes: " + join(known));
    };
    const ClaimProbe& probe = probeNamed(c.probe, "probe");
    const bool along_axis = c.measure == ClaimMeasure::ArgMin || c.measure == ClaimMeasure::ArgMax ||
                            c.measure == ClaimMeasure::Span || c.measure == ClaimMeasure::Change;
    if (along_axis && !probe.axis)
      failAttr(e, "measure",
               inQuotes(v.texts.at("measure")) + " reads the probe's axis, and probe " +
                   inQuotes(probe.name) + " has no <parameter>");
    if (along_axis && probe.metrics.size() != 1)
      failAttr(e, "measure",
               inQuotes(v.texts.at("measure")) + " needs a probe with one metric; " + inQuotes(probe.name) +
                   " has " + std::to_string(probe.metrics.size()));
    if (!std::isnan(c.below) && c.measure != ClaimMeasure::Count && c.measure != ClaimMeasure::Span)
      failAttr(e, "below", "only count and span take a threshold");
    if (c.measure == ClaimMeasure::MaxRelativeDifference) {
      if (c.other.empty()) failAttr(e, "other", "required by max_relative_difference");
      const ClaimProbe& other = probeNamed(c.other, "other");
      const std::size_t n = probe.axis ? probe.axis->values.size() : 1;
      const std::size_t m = other.axis ? other.axis->values.size() : 1;
      if (n * probe.metrics.size() != m * other.metrics.size())
        failAttr(e, "other",
                 "probe " + inQuotes(other.name) + " has " + std::to_string(m * other.metrics.size()) +
                     " values, " + inQuotes(probe.name) + " " + std::to_string(n * probe.metrics.size()) +
                     "; they are compared point by point");
    } else if (!c.other.empty()) {
      failAttr(e, "other", "only max_relative_difference compares two probes");
    }
    if (c.at_least > c.at_most) failAttr(e, "at_least", "is above at_most: the condition could never hold");
    return c;
  }

  // A <set path="a/b@attr" value="v"/> of a <variant>, as an override that
  // names the <set> element in messages.
  Override setOverride(const XMLElement* e) const {
    const SettingsTable& table = tableOf("set");
    checkAttributes(e, table);
    children(e, {});
    const std::string path = text(e, textOf(table, "path"));
    const std::string value = text(e, textOf(table, "value"));
    Override o;
    try {
      o = parseOverride(path + "=" + value);
    } catch (const ScenarioError&) {
      failAttr(e, "path",
               "got " + inQuotes(path) + "; expected path@attribute, e.g. " + exampleParameterPath());
    }
    o.origin = where(e) + ": <set path=" + inQuotes(path) + " value=" + inQuotes(value) + ">";
    return o;
  }

  // The <variant> elements of a <compare>, checked; their names are unique.
  std::vector<const XMLElement*> variants(const XMLElement* e) const {
    checkAttributes(e, tableOf("compare"));
    checkNoText(e);
    std::vector<const XMLElement*> list;
    std::set<std::string> names;
    for (const XMLElement* v = e->FirstChildElement(); v; v = v->NextSiblingElement()) {
      if (std::strcmp(v->Name(), "variant") != 0)
        failElem(e, "unknown element <" + quotedForMessage(v->Name()) + ">; allowed: variant", v);
      if (list.size() == kMaxVariants)
        failElem(
            e,
            "has more than " + std::to_string(kMaxVariants) + " <variant>s, the most a comparison may have",
            v);
      checkAttributes(v, tableOf("variant"));
      checkNoText(v);
      const std::string name = text(v, textOf(tableOf("variant"), "name"));
      if (const std::string problem = nameProblem(name); !problem.empty()) failAttr(v, "name", problem);
      if (!names.insert(name).second)
        failAttr(v, "name", "duplicate variant name " + inQuotes(name) + "; names must be unique");
      for (const XMLElement* c = v->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::strcmp(c->Name(), "set") == 0)
          setOverride(c);
        else if (std::strcmp(c->Name(), "control") != 0)
          failElem(v, "unknown element <" + quotedForMessage(c->Name()) + ">; allowed: set, control", c);
      }
      list.push_back(v);
    }
    if (list.empty()) failElem(e, "needs at least one <variant>");
    return list;
  }

  // A <sweep>'s attributes and parameters; the grid points are read later.
  SweepOptions sweep(const XMLElement* e, ModelType type, const AnalysisOptions& analysis,
                     const std::vector<std::string>& claim_metrics) const {
    const SettingsTable& table = tableOf("sweep");
    checkAttributes(e, table);
    checkNoText(e);
    SweepOptions o;
    o.threads = static_cast<unsigned>(number(e, numberOf(table, "threads")).value_or(0.0));
    o.metrics = sweepMetrics(e, type, analysis, claim_metrics);
    std::set<std::string> paths;
    std::vector<const XMLElement*> numeric;
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (std::strcmp(p->Name(), "parameter") != 0)
        failElem(e, "unknown element <" + quotedForMessage(p->Name()) + ">; allowed: parameter", p);
      if (p->Attribute("slot")) {
        lawAxis(p, type, o);
        continue;
      }
      o.parameters.push_back(sweepParameter(p));
      numeric.push_back(p);
      if (!paths.insert(o.parameters.back().path).second) failAttr(p, "path", "this path is already swept");
    }
    if (o.parameters.empty())
      failElem(e, std::string("needs at least one <parameter> with a path") +
                      (o.law_slot ? " besides the law axis" : ""));
    for (std::size_t a = 0; a < numeric.size(); ++a) checkLawPath(numeric[a], o.parameters[a].path, o);
    return o;
  }

  // metrics="...": known names, and the group eig_abs as eig_abs_1..n, n the
  // apex map's dimension without the neutral eigenvalue when it is excluded
  // (so that eig_abs_1 is lambda_max).
  std::vector<std::string> sweepMetrics(const XMLElement* e, ModelType type, const AnalysisOptions& analysis,
                                        const std::vector<std::string>& claim_metrics) const {
    std::vector<std::string> list;
    const std::string metrics = text(e, {"metrics", true, "", {}, ""});
    const std::size_t n = apexLayoutOf(type).size() - (analysis.exclude_neutral ? 1 : 0);
    for (const std::string& m : words(metrics)) {
      if (m == kEigenvalueMetricGroup) {
        for (const std::string& name : eigenvalueMetricNames(n)) list.push_back(name);
        continue;
      }
      if (m == kClaimsMetricGroup ||
          std::find(claim_metrics.begin(), claim_metrics.end(), m) != claim_metrics.end()) {
        if (claim_metrics.empty()) failAttr(e, "metrics", inQuotes(m) + ": the scenario has no <claims>");
        if (m == kClaimsMetricGroup)
          list.insert(list.end(), claim_metrics.begin(), claim_metrics.end());
        else
          list.push_back(m);
        continue;
      }
      if (const std::size_t k = eigenvalueMetricIndex(m); k > 0) {
        if (k > n)
          failAttr(e, "metrics",
                   inQuotes(m) + ": the apex map has " + std::to_string(n) +
                       " eigenvalues here, eig_abs_1.." + "eig_abs_" + std::to_string(n));
        list.push_back(m);
        continue;
      }
      bool known = false;
      for (const auto& name : allMetricNames()) known = known || name == m;
      if (!known)
        failAttr(e, "metrics",
                 "unknown metric " + inQuotes(m) + "; known: " + join(allMetricNames()) + ", " +
                     kEigenvalueMetricGroup + " (eig_abs_1..n)" +
                     (claim_metrics.empty()
                          ? std::string()
                          : ", " + std::string(kClaimsMetricGroup) + " (" + join(claim_metrics) + ")"));
      list.push_back(m);
    }
    if (list.empty()) failAttr(e, "metrics", "empty; name at least one metric");
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (list[k] == list[i]) failAttr(e, "metrics", inQuotes(list[i]) + " is named twice");
    return list;
  }

  // <parameter slot="..." laws="..."/>: the laws of a slot as the sweep's
  // variant dimension; each law must be registered for the slot, and the
  // model's checks apply when each variant is read.
  void lawAxis(const XMLElement* p, ModelType type, SweepOptions& o) const {
    checkAttributes(p, std::vector<std::string>{"slot", "laws"});
    children(p, {});
    if (o.law_slot) failElem(p, "a second law axis; a sweep has at most one");
    const SettingsTable& table = tableOf("parameter");
    const std::string name = text(p, required(textOf(table, "slot")));
    const std::optional<Slot> slot = slotFromName(name);
    std::vector<std::string> slots;
    for (Slot s : allSlots()) slots.push_back(slotName(s));
    if (!slot) failAttr(p, "slot", "unknown slot " + inQuotes(name) + "; slots: " + join(slots));
    if (!slotApplies(*slot, type))
      failAttr(p, "slot", name + " has no law on <model type=\"" + modelTypeName(type) + "\">");
    for (const std::string& law : words(text(p, required(textOf(table, "laws"))))) {
      if (!findLaw(*slot, law))
        failAttr(p, "laws", "unknown " + name + " law " + inQuotes(law) + "; registered: " + lawNames(*slot));
      if (std::find(o.variants.begin(), o.variants.end(), law) != o.variants.end())
        failAttr(p, "laws", inQuotes(law) + " is named twice");
      o.variants.push_back(law);
    }
    if (o.variants.empty()) failAttr(p, "laws", "empty; name at least one law");
    o.law_slot = slot;
  }

  // A path into the law axis's slot must be control/<slot>/*@attr, the
  // attribute of whichever law the point has, declared by every law of the
  // axis; "*" needs that law axis.
  void checkLawPath(const XMLElement* p, const std::string& path, const SweepOptions& o) const {
    const bool wildcard = path.find("/*@") != std::string::npos;
    const std::string into = o.law_slot ? "control/" + std::string(slotName(*o.law_slot)) + "/" : "";
    if (!o.law_slot || path.rfind(into, 0) != 0) {
      if (wildcard)
        failAttr(p, "path",
                 "\"*\" stands for the law of a law axis; it needs <parameter slot=\"...\" laws=\"...\"/> "
                 "for that slot in this <sweep>");
      return;
    }
    if (!wildcard || path.find('@') != into.size() + 1)
      failAttr(p, "path",
               "the law axis sets this slot's law; write " + into +
                   "*@attribute for a parameter of whichever law a point has");
    const std::string attribute = path.substr(path.find('@') + 1);
    for (const std::string& law : o.variants) {
      bool declared = false;
      for (const ParamSpec& spec : findLaw(*o.law_slot, law)->params)
        declared = declared || spec.name == attribute;
      if (!declared)
        failAttr(p, "path", "<" + law + "> of the law axis has no attribute " + inQuotes(attribute));
    }
  }

  // The overrides of the swept values, by axis: [a][i] sets axis a to its
  // value i, named after the <parameter> in messages. Made once per variant,
  // not per grid point. law: the variant's law of the law axis, for the
  // paths "control/<slot>/*@attr".
  std::vector<std::vector<Override>> axisOverrides(const XMLElement* sweep_element, const SweepOptions& o,
                                                   const std::string& law) const {
    std::vector<std::vector<Override>> axes;
    const XMLElement* p = sweep_element->FirstChildElement("parameter");
    for (std::size_t a = 0; a < o.parameters.size(); ++a, p = p->NextSiblingElement("parameter")) {
      while (p->Attribute("slot")) p = p->NextSiblingElement("parameter");
      const SweepParameter& axis = o.parameters[a];
      std::vector<Override>& list = axes.emplace_back();
      for (const std::string& value : axis.texts) {
        Override ov = parseOverride(withLaw(axis.path, law) + "=" + value);
        ov.origin =
            where(p) + ": <parameter path=" + inQuotes(axis.path) + "> value " + quotedForMessage(value);
        list.push_back(std::move(ov));
      }
    }
    return axes;
  }

  // The element at the end of the override's path below root, or null when
  // the document lacks one on the way: with the element, applying the
  // override only sets an attribute, which withValues can undo.
  static XMLElement* reached(XMLElement* root, const Override& o) {
    for (const std::string& name : splitPath(o.path))
      if (!(root = root->FirstChildElement(name.c_str()))) return nullptr;
    return root;
  }

  // An override with the element it sets (reached).
  using Target = std::pair<XMLElement*, const Override*>;

  // read_document() with the overrides applied, after which their
  // attributes are set back as they were, so that one copy of a variant's
  // document serves all its grid points. Each override comes with the
  // element it sets: creating elements is not undone here.
  template <typename Read>
  Scenario withValues(const std::vector<Target>& overrides, const Read& read_document) {
    struct Saved {
      XMLElement* element;
      const std::string& attribute;
      std::optional<std::string> value;   // none: the attribute was absent
      std::optional<std::string> set_by;  // none: not set by an override
    };
    std::vector<Saved> saved;
    for (const auto& [e, o] : overrides) {
      Saved s{e, o->attribute, std::nullopt, std::nullopt};
      if (const char* value = e->Attribute(o->attribute.c_str())) s.value = value;
      if (const auto it = set_by_.find({e, o->attribute}); it != set_by_.end()) s.set_by = it->second;
      saved.push_back(std::move(s));
      e->SetAttribute(o->attribute.c_str(), o->value.c_str());
      set_by_[{e, o->attribute}] = overrideText(*o);
    }
    Scenario scenario = read_document();
    for (auto s = saved.rbegin(); s != saved.rend(); ++s) {
      if (s->value)
        s->element->SetAttribute(s->attribute.c_str(), s->value->c_str());
      else
        s->element->DeleteAttribute(s->attribute.c_str());
      if (s->set_by)
        set_by_[{s->element, s->attribute}] = *s->set_by;
      else
        set_by_.erase({s->element, s->attribute});
    }
    return scenario;
  }

  // The override that puts a probe's axis at its k-th value.
  Override probeOverride(const XMLElement* parameter, const SweepParameter& axis, std::size_t k) const {
    Override o = parseOverride(axis.path + "=" + axis.texts[k]);
    o.origin = where(parameter) + ": <parameter path=" + inQuotes(axis.path) + "> value " +
               quotedForMessage(axis.texts[k]);
    return o;
  }

  // Every probe point is a whole scenario, read at each configuration (the
  // scenario, each variant, each grid point) before anything runs: their
  // number is bounded as a sweep's grid is.
  void checkClaimBudget(const XMLElement* claims_element, std::size_t per_configuration,
                        std::size_t configurations) const {
    if (per_configuration <= kMaxSweepPoints / configurations) return;
    failElem(claims_element, "has " + std::to_string(per_configuration) + " probe points at each of " +
                                 std::to_string(configurations) + " configurations: more than " +
                                 std::to_string(kMaxSweepPoints) +
                                 " scenarios in all, the most a file may expand to");
  }

  // A value of at="path@attr=value" in SI, written as the swept attribute
  // is (an angle with its unit), so that it names the grid point meant.
  double atValue(const XMLElement* e, const SweepOptions& o, std::size_t axis, const std::string& text,
                 ModelType type) const {
    const std::string law = o.law_slot ? o.variants.front() : "";
    if (std::optional<ParamSpec> spec = declarationAt(withLaw(o.parameters[axis].path, law), type)) {
      spec->name = "at";
      return convert(e, *spec, text);
    }
    const std::optional<double> v = sweepValue(text);
    if (!v) failAttr(e, "at", "malformed value " + inQuotes(text) + " for " + o.parameters[axis].path);
    return *v;
  }

  // An expectation's at="..." resolved to a grid point, or at="all".
  void resolveAt(const XMLElement* e, Expectation& x, const SweepOptions& o, ModelType type) const {
    if (o.parameters.empty()) {
      if (!x.at.empty()) failAttr(e, "at", "only a scenario with a <sweep> has grid points");
      return;
    }
    if (x.kind == "settling_time")
      failElem(e,
               "a sweep checks metrics at grid points; use <near>, <less> or <greater> with "
               "metric=\"settling_time.*\" and at=\"...\"");
    bool swept = false;
    for (const auto& m : o.metrics) swept = swept || m == x.metric;
    if (!swept)
      failAttr(e, "metric", inQuotes(x.metric) + " is not among the sweep's metrics: " + join(o.metrics));
    if (x.at.empty())
      failAttr(e, "at", "required in a sweep: \"all\" or path@attr=value for every parameter");
    if (x.at == "all") {
      x.at_all = true;
      return;
    }
    std::vector<double> wanted(o.parameters.size(), kNoDefault);
    for (const std::string& word : words(x.at)) {
      const std::size_t eq = word.rfind('=');
      std::size_t a = 0;
      while (a < o.parameters.size() &&
             (eq == std::string::npos || o.parameters[a].path != word.substr(0, eq)))
        ++a;
      if (a == o.parameters.size())
        failAttr(
            e, "at",
            inQuotes(word) + " names no swept parameter; write path@attr=value with a path of the <sweep>");
      wanted[a] = atValue(e, o, a, word.substr(eq + 1), type);
    }
    // A grid changed by --set may no longer hold the point: then the
    // expectation fails when checked (at_point stays -1), it does not stop
    // the map from running.
    std::size_t point = 0;
    for (std::size_t a = 0; a < o.parameters.size(); ++a) {
      const std::vector<double>& values = o.parameters[a].values;
      if (std::isnan(wanted[a])) failAttr(e, "at", "gives no value for " + o.parameters[a].path);
      std::size_t k = 0;
      while (k < values.size() &&
             std::fabs(values[k] - wanted[a]) > 1e-9 * std::max(1.0, std::fabs(values[k])))
        ++k;
      if (k == values.size()) return;
      point = point * values.size() + k;
    }
    x.at_point = static_cast<int>(point);
  }

  // A copy of base's <scenario> root in doc, without the parts a variant or a
  // grid point does not read (<compare>, <sweep>, <expect>, <description>,
  // <claims>, whose probes are read separately: readClaimProbes):
  // copying only what is read keeps the work per variant and per point
  // independent of how many there are.
  XMLElement* adoptBase(const Reader& base, const XMLElement* root, XMLDocument& doc) {
    XMLElement* copy = remember(base, root, root->ShallowClone(&doc))->ToElement();
    for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement())
      if (std::strcmp(c->Name(), "compare") != 0 && std::strcmp(c->Name(), "sweep") != 0 &&
          std::strcmp(c->Name(), "expect") != 0 && std::strcmp(c->Name(), "description") != 0 &&
          std::strcmp(c->Name(), "claims") != 0)
        copy->InsertEndChild(adopt(base, c, doc));
    doc.InsertEndChild(copy);
    return copy;
  }

  // A deep copy of base's node src in doc. tinyxml2's copies have no line
  // numbers, so the copy remembers its original, and what base knew of it
  // (made or set by an override), for messages.
  XMLNode* adopt(const Reader& base, const XMLNode* src, XMLDocument& doc) {
    XMLNode* copy = remember(base, src, src->ShallowClone(&doc));
    for (const XMLNode* c = src->FirstChild(); c; c = c->NextSibling())
      copy->InsertEndChild(adopt(base, c, doc));
    return copy;
  }

  // Puts `law` into the slot of the document `root`: the slot's law element
  // renamed, keeping the attributes the new law declares (so r_vpp and gamma
  // carry over between hip-torque laws), the others dropped; defaults for
  // what it does not give. A new element when the slot has no law.
  void putLaw(XMLElement* root, Slot slot, const std::string& law) {
    XMLElement* control = root->FirstChildElement("control");
    if (!control) control = root->InsertEndChild(root->GetDocument()->NewElement("control"))->ToElement();
    XMLElement* holder = control->FirstChildElement(slotName(slot));
    if (!holder)
      holder = control->InsertEndChild(root->GetDocument()->NewElement(slotName(slot)))->ToElement();
    XMLElement* element = holder->FirstChildElement();
    if (!element) {
      holder->InsertEndChild(root->GetDocument()->NewElement(law.c_str()));
      return;
    }
    element->SetName(law.c_str());
    const std::vector<ParamSpec>& declared = findLaw(slot, law)->params;
    std::vector<std::string> dropped;
    for (const auto* a = element->FirstAttribute(); a; a = a->Next()) {
      bool known = false;
      for (const ParamSpec& spec : declared) known = known || spec.name == a->Name();
      if (!known) dropped.push_back(a->Name());
    }
    for (const std::string& name : dropped) {
      element->DeleteAttribute(name.c_str());
      set_by_.erase({element, name});
    }
  }

  // Deletes a node of this reader's document, and the records of it.
  void remove(XMLNode* n) {
    forgetChildren(n);
    forget(n);
    n->Parent()->DeleteChild(n);
  }

 private:
  XMLNode* remember(const Reader& base, const XMLNode* src, XMLNode* copy) {
    const auto original = base.original_.find(src);
    original_[copy] = original == base.original_.end() ? src : original->second;
    if (const auto it = base.created_by_.find(src); it != base.created_by_.end())
      created_by_.emplace(copy, it->second);
    if (const XMLElement* e = src->ToElement())
      for (const auto* a = e->FirstAttribute(); a; a = a->Next())
        if (const auto it = base.set_by_.find({src, a->Name()}); it != base.set_by_.end())
          set_by_.emplace(std::make_pair(copy, std::string(a->Name())), it->second);
    return copy;
  }

  void forget(const XMLNode* n) {
    created_by_.erase(n);
    original_.erase(n);
    for (auto it = set_by_.begin(); it != set_by_.end();)
      it = it->first.first == n ? set_by_.erase(it) : std::next(it);
  }

  // The named child of an override's path, created if missing. In a law
  // slot the name must be the law the slot holds (checkLawHeld); a sweep's
  // law axis puts its law in the slot first (putLaw), so its paths find it.
  XMLElement* childFor(XMLElement* parent, const std::string& name, const Override& o) {
    if (XMLElement* c = parent->FirstChildElement(name.c_str())) return c;
    if (isLawSlot(parent)) {
      checkLawHeld(parent, name, o);
      forgetChildren(parent);
      parent->DeleteChildren();
    }
    XMLElement* c = parent->GetDocument()->NewElement(name.c_str());
    parent->InsertEndChild(c);
    created_by_.emplace(c, overrideText(o));
    return c;
  }

  // An override into a law slot names the law the slot holds: its law
  // element, or the default law when the slot is left out. Naming another
  // law would silently switch the law (issue 16, item 4). A slot that is
  // required and left out holds none yet: the override names it.
  void checkLawHeld(const XMLElement* slot_element, const std::string& name, const Override& o) const {
    const std::optional<Slot> slot = slotFromName(slot_element->Name());
    if (!findLaw(*slot, name)) return;  // the reader names the unknown law
    std::string held;
    if (const XMLElement* law = slot_element->FirstChildElement())
      held = "<" + quotedForMessage(law->Name()) + ">";
    else if (created_by_.count(slot_element) && !slotRequired(*slot))
      held = std::string("<") + defaultLawName(*slot) + "> (the default)";
    if (held.empty()) return;
    throw ScenarioError(overrideText(o) + ": <" + slotName(*slot) + "> holds " + held + ", not <" +
                        quotedForMessage(name) +
                        ">; a --set or <set> changes a parameter of the law the slot holds. "
                        "To use another law, write it in the file's <" +
                        slotName(*slot) + "> or in a <variant>'s <control>");
  }

  static bool isLawSlot(const XMLElement* e) {
    const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
    if (!parent || std::strcmp(parent->Name(), "control") != 0) return false;
    return slotFromName(e->Name()).has_value();
  }

  // Drops the records of the nodes below n before they are deleted:
  // tinyxml2 reuses their memory for the nodes created next.
  void forgetChildren(const XMLNode* n) {
    for (const XMLNode* c = n->FirstChild(); c; c = c->NextSibling()) {
      forget(c);
      forgetChildren(c);
    }
  }

  std::string where(const XMLNode* n, const std::string& attr = "") const {
    if (!attr.empty()) {
      const auto it = set_by_.find({n, attr});
      if (it != set_by_.end()) return it->second;
    }
    const auto it = created_by_.find(n);
    if (it != created_by_.end()) return it->second;
    if (const auto original = original_.find(n); original != original_.end()) n = original->second;
    int line = n->GetLineNum();
    if (const XMLElement* e = n->ToElement(); e && !attr.empty())
      for (const auto* a = e->FirstAttribute(); a; a = a->Next())
        if (attr == a->Name()) line = a->GetLineNum();
    return file_ + ":" + std::to_string(line);
  }

  // "<where>: <element> attr: what"
  [[noreturn]] void failAttr(const XMLElement* e, const std::string& attr, const std::string& what) const {
    throw ScenarioError(where(e, attr) + ": <" + quotedForMessage(e->Name()) + "> " + quotedForMessage(attr) +
                        ": " + what);
  }

  // "<where of at>: <element> what"
  [[noreturn]] void failElem(const XMLElement* e, const std::string& what,
                             const XMLNode* at = nullptr) const {
    throw ScenarioError(where(at ? at : e) + ": <" + quotedForMessage(e->Name()) + "> " + what);
  }

  void checkAttributes(const XMLElement* e, const SettingsTable& table) const {
    checkAttributes(e, table.attributes, table.texts);
  }

  // Each attribute is declared in numbers or texts; the list of names is
  // made only for the message.
  void checkAttributes(const XMLElement* e, const std::vector<ParamSpec>& numbers,
                       const std::vector<TextSpec>& texts = {}) const {
    for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
      const char* name = a->Name();
      const auto named = [&](const auto& spec) { return spec.name == name; };
      if (std::none_of(numbers.begin(), numbers.end(), named) &&
          std::none_of(texts.begin(), texts.end(), named)) {
        std::vector<std::string> allowed;
        for (const auto& spec : numbers) allowed.push_back(spec.name);
        for (const auto& spec : texts) allowed.push_back(spec.name);
        checkAttributes(e, allowed);
      }
    }
  }

  void checkAttributes(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
      bool known = false;
      for (const auto& name : allowed) known = known || name == a->Name();
      if (!known) failAttr(e, a->Name(), std::string("unknown attribute; allowed: ") + join(allowed));
    }
  }

  void checkNoText(const XMLElement* e) const {
    for (const XMLNode* n = e->FirstChild(); n; n = n->NextSibling())
      if (n->ToText())
        failElem(e,
                 "unexpected text " + inQuotes(n->Value()) +
                     "; only child elements and attributes are allowed here",
                 n);
  }

  // The child elements of e by name: known and at most one of each.
  Children children(const XMLElement* e, const std::vector<std::string>& allowed) const {
    checkNoText(e);
    Children found;
    found.reserve(allowed.size());
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const char* name = c->Name();
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        failElem(e, "unknown element <" + quotedForMessage(name) + ">; allowed: " + join(allowed), c);
      if (find(found, name))
        failElem(e, std::string("duplicate element <") + name + ">; it may appear once", c);
      found.emplace_back(name, c);
    }
    return found;
  }

  // The attribute as SI value (degrees converted for angles), nothing if
  // absent; malformed or out-of-range text is an error.
  std::optional<double> number(const XMLElement* e, const ParamSpec& spec) const {
    const char* raw = e ? e->Attribute(spec.name.c_str()) : nullptr;
    if (!raw) return std::nullopt;
    return convert(e, spec, raw);
  }

  // A list attribute: numbers separated by blanks, each converted and
  // range-checked like a scalar; empty when absent.
  std::vector<double> numberList(const XMLElement* e, const ParamSpec& spec) const {
    std::vector<double> values;
    const char* raw = e ? e->Attribute(spec.name.c_str()) : nullptr;
    if (!raw) return values;
    for (const std::string& word : words(raw)) values.push_back(convert(e, spec, word));
    if (values.empty()) failAttr(e, spec.name, "empty list; expected numbers separated by blanks");
    return values;
  }

  // One number in the parameter's unit, degrees converted for angles. A
  // non-zero angle or rate must carry its unit.
  double convert(const XMLElement* e, const ParamSpec& spec, const std::string& raw) const {
    // Built only for a message: most numbers are fine.
    const auto got = [&] { return "got " + inQuotes(raw); };
    const WrittenNumber w = splitUnit(raw);
    checkSuffix(e, spec, raw, w.suffix);
    std::string problem;
    const std::optional<double> plain = parsePlain(w.number, &problem);
    if (!problem.empty()) failAttr(e, spec.name, got() + ": " + problem);
    if (!plain)
      failAttr(e, spec.name,
               "malformed number, " + got() + "; expected " + unitWrittenAs(spec.unit) +
                   (spec.list ? ", or a list of them separated by blanks" : ""));
    const double value = *plain * suffixScale(w.suffix);
    if (w.suffix.empty() && isAngular(spec.unit) && value != 0)
      failAttr(e, spec.name, bareAngleProblem(spec.unit, raw, value));
    if (spec.unit == Unit::Count && value != std::floor(value))
      failAttr(e, spec.name, "must be an integer, " + got());
    if (!spec.inRange(value))
      failAttr(e, spec.name,
               std::string(spec.list ? "each element " : "") + "must be in " + spec.rangeText() + ", got " +
                   asWritten(spec, raw, w.suffix, value));
    return value;
  }

  // A unit suffix fits the parameter: rad or deg on an angle, rad/s or
  // deg/s on an angular rate, none on anything else.
  void checkSuffix(const XMLElement* e, const ParamSpec& spec, const std::string& raw,
                   const std::string& suffix) const {
    if (suffix.empty()) return;
    const auto got = [&] { return "got " + inQuotes(raw); };
    const bool rate = endsWith(suffix, "/s");
    if (spec.unit == Unit::Radian && rate)
      failAttr(e, spec.name, got() + "; an angle is written with suffix rad or deg");
    if (spec.unit == Unit::RadianPerSecond && !rate)
      failAttr(e, spec.name, got() + "; an angular rate is written with suffix rad/s or deg/s");
    if (!isAngular(spec.unit))
      failAttr(e, spec.name,
               got() + ", but \"" + suffix +
                   "\" is allowed only on angles and angular rates; this value is in " +
                   unitSymbol(spec.unit) + ", write " + unitWrittenAs(spec.unit));
  }

  // An out-of-range value as it was written (a bare one is 0); one written
  // in rad or rad/s is followed by its degrees, the unit of the range:
  // "95rad (5443deg)".
  static std::string asWritten(const ParamSpec& spec, const std::string& raw, const std::string& suffix,
                               double value) {
    if (!isAngular(spec.unit)) return formatValue(spec, value);
    if (suffix.empty() || suffix.rfind("deg", 0) == 0) return quotedForMessage(raw);
    return quotedForMessage(raw) + " (" + significant(value * kRadToDeg) +
           (spec.unit == Unit::Radian ? "deg" : "deg/s") + ")";
  }

  std::string text(const XMLElement* e, const TextSpec& spec) const {
    // Built only for a message.
    const auto allowed = [&] { return spec.choices.empty() ? "any non-empty text" : join(spec.choices); };
    const char* raw = e ? e->Attribute(spec.name.c_str()) : nullptr;
    if (!raw) {
      if (spec.required) failAttr(e, spec.name, "required, allowed: " + allowed());
      return spec.default_value;
    }
    const auto allowedWord = [&](const std::string& word) {
      return spec.choices.empty() ||
             std::find(spec.choices.begin(), spec.choices.end(), word) != spec.choices.end();
    };
    if (spec.list) {
      for (const std::string& word : words(raw))
        if (!allowedWord(word)) failAttr(e, spec.name, inQuotes(word) + " is not one of: " + allowed());
      if (words(raw).empty()) failAttr(e, spec.name, "empty; give at least one of: " + allowed());
      return raw;
    }
    if (*raw == '\0' || !allowedWord(raw))
      failAttr(e, spec.name, "got " + inQuotes(raw) + ", allowed: " + allowed());
    return raw;
  }

  // A leaf element (if given) has only declared attributes, and no children
  // or text.
  void checkLeaf(const XMLElement* e, const std::vector<ParamSpec>& numbers,
                 const std::vector<TextSpec>& texts = {}) const {
    if (!e) return;
    checkAttributes(e, numbers, texts);
    children(e, {});
  }

  // A leaf element's attributes, defaults filled in. e may be null (element
  // absent) only when nothing is required.
  Values read(const XMLElement* e, const std::vector<ParamSpec>& numbers,
              const std::vector<TextSpec>& texts = {}) const {
    checkLeaf(e, numbers, texts);
    Values v;
    for (const ParamSpec& spec : numbers) {
      if (spec.list) {
        v.numbers.lists[spec.name] = numberList(e, spec);
        continue;
      }
      const std::optional<double> x = number(e, spec);
      if (!x && spec.required()) {
        if (!e) throw std::logic_error("no default for required parameter " + spec.name);
        failAttr(e, spec.name, "required, allowed: " + spec.rangeText());
      }
      v.numbers[spec.name] = x ? *x : spec.default_value;
    }
    for (const TextSpec& spec : texts) v.texts[spec.name] = text(e, spec);
    return v;
  }

  std::string description(const XMLElement* e) const {
    if (!e) return "";
    checkAttributes(e, tableOf("description"));
    std::string text;
    for (const XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
      if (n->ToElement())
        failElem(e, "unexpected element <" + quotedForMessage(n->Value()) + ">; only text is allowed", n);
      if (n->ToText()) text += n->Value();
    }
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    text = text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
    if (const std::string problem = freeTextProblem(text); !problem.empty()) failElem(e, "text: " + problem);
    return text;
  }

  // The model type's defaults ([P1] Table 1), or with leg_mass_ratio the
  // XTSLIP of the leg-mass family ([P1] 3.2.1); explicit <trunk>, <leg> and
  // <gravity> attributes override either.
  ModelParams model(const XMLElement* e) const {
    ModelParams p = defaultTslipParams();
    if (!e) return p;
    const SettingsTable& table = tableOf("model");
    checkAttributes(e, table);
    const std::string type = text(e, textOf(table, "type"));
    p = defaultParams(*modelTypeFromName(type));
    if (e->Attribute("leg_mass_ratio")) {
      if (p.type != ModelType::Xtslip)
        failAttr(e, "leg_mass_ratio", "only for <model type=\"xtslip\">; the TSLIP leg is massless");
      p = xtslipFamily(*number(e, legMassRatioSpec()));
    }
    static const std::vector<std::string> allowed = {"trunk", "leg", "gravity"};
    const Children c = children(e, allowed);
    // Absent <trunk> attributes keep the values of p (the model type's
    // defaults, or the leg-mass family's).
    const XMLElement* trunk = find(c, "trunk");
    checkLeaf(trunk, trunkParamSpecs(p.type));
    for (const ParamSpec& spec : trunkParamSpecs(p.type))
      if (const std::optional<double> x = number(trunk, spec)) trunkField(p.trunk, spec.name) = *x;
    p.gravity = read(find(c, "gravity"), gravityParamSpecs()).numbers.at("g");
    readLeg(find(c, "leg"), p);
    p.leg_mass_ratio = p.leg.mass / p.totalMass();
    try {
      validate(p);
    } catch (const std::invalid_argument& x) {
      failElem(e, std::string("invalid model: ") + x.what());
    }
    return p;
  }

  // specs with the defaults replaced by the values of the model being read.
  // The field of the trunk's parameters that a <trunk> attribute sets.
  static double& trunkField(TrunkParams& trunk, const std::string& name) {
    if (name == "mass") return trunk.mass;
    if (name == "inertia") return trunk.inertia;
    if (name == "hip_to_com") return trunk.hip_to_com;
    throw std::logic_error("<trunk> declares " + name + ", which the model has no field for");
  }

  // Leg stiffness is given either directly or relative to m g / l_0 with m
  // the total mass ([P1] 2.1.2); the relative form needs trunk mass and
  // gravity, read before, and the leg mass, read here first. Absent
  // attributes keep the values of p (the model type's defaults).
  void readLeg(const XMLElement* e, ModelParams& p) const {
    const std::vector<ParamSpec>& specs = legParamSpecs(p.type);
    const auto kept = [&](const ParamSpec& spec) {
      if (spec.name == "rest_length") return p.leg.rest_length;
      if (spec.name == "damping_ratio") return p.leg.damping_ratio;
      if (spec.name == "mass") return p.leg.mass;
      if (spec.name == "inertia") return p.leg.inertia;
      if (spec.name == "hip_to_com") return p.leg.hip_to_com;
      return spec.default_value;
    };
    if (e) {
      if (p.type == ModelType::Tslip)
        for (const char* name : {"mass", "inertia", "hip_to_com"})
          if (e->Attribute(name)) failAttr(e, name, "the TSLIP leg is massless; use <model type=\"xtslip\">");
      checkAttributes(e, specs);
      children(e, {});
    }
    ParamValues v;
    std::set<std::string> given;
    for (const ParamSpec& spec : specs) {
      const std::optional<double> x = number(e, spec);
      if (x) given.insert(spec.name);
      v[spec.name] = x.value_or(kept(spec));
    }
    if (given.count("stiffness") && given.count("relative_stiffness")) {
      const bool relative_overridden = set_by_.count({e, "relative_stiffness"}) > 0;
      throw ScenarioError(where(e, relative_overridden ? "relative_stiffness" : "stiffness") +
                          ": <leg> stiffness: not allowed together with relative_stiffness; "
                          "give one of them");
    }
    p.leg.rest_length = v.at("rest_length");
    p.leg.damping_ratio = v.at("damping_ratio");
    if (p.type == ModelType::Xtslip) {
      p.leg.mass = v.at("mass");
      p.leg.inertia = v.at("inertia");
      p.leg.hip_to_com = v.at("hip_to_com");
      checkLegComOnLeg(e, p, specs, given);
    }
    p.leg.stiffness =
        given.count("stiffness") ? v.at("stiffness") : stiffnessFromRelative(v.at("relative_stiffness"), p);
  }

  // The leg CoM lies on the leg, between hip and foot of the uncompressed
  // leg: each of the two bounds the other's range. The message names the
  // attribute that was given (hip_to_com when both were).
  void checkLegComOnLeg(const XMLElement* e, const ModelParams& p, const std::vector<ParamSpec>& specs,
                        const std::set<std::string>& given) const {
    if (p.leg.hip_to_com < p.leg.rest_length) return;
    const auto spec = [&](const std::string& name) {
      return *std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
    };
    ParamSpec range = spec("hip_to_com");
    std::string attr = "hip_to_com", bound = "below rest_length";
    double value = p.leg.hip_to_com;
    if (given.count("hip_to_com")) {
      range.range.max = p.leg.rest_length;
      range.range.max_bound = Bound::Open;
    } else {
      range = spec("rest_length");
      range.range.min = p.leg.hip_to_com;
      range.range.min_bound = Bound::Open;
      attr = "rest_length";
      bound = "above the leg's hip_to_com";
      value = p.leg.rest_length;
    }
    failAttr(e, attr,
             "must be in " + range.rangeText() + " (" + bound + "), got " + formatValue(range, value));
  }

  // Each law of <plugins><require name> must be registered by a library the
  // user loaded, before anything else of the file is read. A scenario from
  // someone else is untrusted: it names laws, never a library, and anything
  // in <plugins> that could name one is refused with that reason.
  void checkPluginLaws(const XMLElement* e) const {
    if (!e) return;
    const std::string never_a_library =
        "a scenario names the laws it needs, never a library: load libraries with --plugin PATH or "
        "VPPSIM_PLUGIN_PATH (docs/plugins.md)";
    if (const auto* a = e->FirstAttribute()) failAttr(e, a->Name(), "unknown attribute; " + never_a_library);
    checkNoText(e);
    const TextSpec& name_spec = textOf(tableOf("require"), "name");
    for (const XMLElement* r = e->FirstChildElement(); r; r = r->NextSiblingElement()) {
      if (std::strcmp(r->Name(), "require") != 0)
        failElem(
            e, "unknown element <" + quotedForMessage(r->Name()) + ">; allowed: require. " + never_a_library,
            r);
      for (const auto* a = r->FirstAttribute(); a; a = a->Next())
        if (a->Name() != name_spec.name)
          failAttr(r, a->Name(), "unknown attribute; allowed: " + name_spec.name + ". " + never_a_library);
      children(r, {});
      const std::string name = text(r, name_spec);
      if (name.find('/') != std::string::npos || name.find(".so") != std::string::npos)
        failAttr(r, name_spec.name, inQuotes(name) + " looks like a library; " + never_a_library);
      if (!slotOfLawNamed(name))
        failAttr(r, name_spec.name,
                 "no loaded plugin provides the law " + inQuotes(name) + "; " + pluginsText());
    }
  }

  // One law per slot the model has; the required slots must be given.
  std::map<Slot, LawSelection> control(const XMLElement* root, const XMLElement* e,
                                       const ModelParams& model) const {
    const ModelType type = model.type;
    Children c;
    if (e) {
      checkAttributes(e, tableOf("control"));
      static const std::vector<std::string> names = [] {
        std::vector<std::string> list;
        for (Slot slot : allSlots()) list.push_back(slotName(slot));
        return list;
      }();
      c = children(e, names);
    }
    for (Slot slot : allSlots())
      if (const XMLElement* given = find(c, slotName(slot)); given && !slotApplies(slot, type))
        failElem(given, std::string("the TSLIP leg is massless and placed without a hip torque in flight; ") +
                            slotName(slot) + " applies to <model type=\"xtslip\">");
    std::map<Slot, LawSelection> laws;
    for (Slot slot : slotsOf(type)) {
      const XMLElement* given = find(c, slotName(slot));
      if (!given && slotRequired(slot))
        failElem(e ? e : root, std::string(e ? "" : "has no <control>: ") + "needs <" + slotName(slot) +
                                   "> with one law element; registered: " + lawNames(slot));
      laws[slot] = law(slot, given, model);
    }
    return laws;
  }

  LawSelection law(Slot slot, const XMLElement* e, const ModelParams& model) const {
    const ModelType type = model.type;
    if (!e) {
      const LawEntry* entry = findLaw(slot, defaultLawName(slot));
      if (!entry)
        throw std::logic_error(std::string("default law ") + defaultLawName(slot) + " not registered");
      LawSelection choice{entry->name, read(nullptr, entry->params).numbers};
      if (entry->resolve)
        if (const std::optional<ParamProblem> problem = entry->resolve(choice.params, {}, model))
          throw std::logic_error("default law " + entry->name + ": " + problem->message);
      return choice;
    }
    checkAttributes(e, std::vector<std::string>{});
    checkNoText(e);
    const XMLElement* l = e->FirstChildElement();
    if (!l) failElem(e, "needs one law element; registered: " + lawNames(slot));
    if (const XMLElement* extra = l->NextSiblingElement())
      failElem(e, "second law element <" + quotedForMessage(extra->Name()) + ">; give exactly one", extra);
    const LawEntry* entry = findLaw(slot, l->Name());
    if (!entry)
      failElem(e,
               "unknown law <" + quotedForMessage(l->Name()) + ">; registered: " + lawNames(slot) +
                   (std::strchr(l->Name(), '.') ? ". A plugin law? " + pluginsText() : ""),
               l);
    if (!entry->models.empty() &&
        std::find(entry->models.begin(), entry->models.end(), type) == entry->models.end())
      failElem(l,
               std::string("is not for <model type=\"") + modelTypeName(type) + "\">: " + entry->wrong_model);
    LawSelection choice{entry->name, read(l, entry->params).numbers};
    checkListLengths(l, *entry, choice, type);
    resolveForms(l, *entry, choice, model);
    return choice;
  }

  // A law's parameters given in another form (LawEntry::resolve), with the
  // attributes the element gave.
  void resolveForms(const XMLElement* e, const LawEntry& entry, LawSelection& law,
                    const ModelParams& model) const {
    if (!entry.resolve) return;
    std::vector<std::string> given;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
      given.emplace_back(a->Name());
    if (const std::optional<ParamProblem> problem = entry.resolve(law.params, given, model))
      failAttr(e, problem->param, problem->message);
  }

  // The law's own model-dependent check (LawEntry::check): a wrong list
  // length would otherwise surface only when a design or the hopper is built.
  void checkListLengths(const XMLElement* e, const LawEntry& entry, const LawSelection& law,
                        ModelType type) const {
    if (!entry.check) return;
    if (const std::optional<ParamProblem> problem = entry.check(law.params, {type, apexLayoutOf(type)}))
      failAttr(e, problem->param, problem->message);
  }

  // The hopper cannot start from an apex at which the leg, at its rest
  // length and placed as in flight, already reaches the ground: the run
  // would end at once as no_touchdown (sim/hopper.cpp). That is bad
  // input, rejected here with the lowest height that works. The TSLIP leg
  // points where the scenario's leg placement law puts it at this apex (it
  // reads only the CoM velocity); the XTSLIP leg has its own angle in the
  // apex state. Geometry: apexFootHeight, bodies/parameters.h.
  void checkInitialFoot(const XMLElement* root, const XMLElement* initial_element, const Scenario& s) const {
    const ParamSpec angle{"", Unit::Radian, 0, Range::closed(0, 0), ""};
    double dir_y = -1;
    std::optional<Direction2> placed;  // the TSLIP leg's direction
    if (s.model.type == ModelType::Tslip) {
      const LawSelection& choice = s.control.at(Slot::LegPlacement);
      const LawEntry* entry = findLaw(Slot::LegPlacement, choice.name);
      Signals apex;
      apex.phase = Phase::FlightDescent;
      apex.trunk_angle = s.initial.phi;
      apex.trunk_rate = s.initial.phidot;
      apex.com_y = s.initial.y;
      apex.com_vx = s.initial.vx;
      apex.rest_length = apex.leg_length = s.model.leg.rest_length;
      const auto law = makeLaw<LegPlacementLaw>(*entry, choice.params, LawContext{s.model});
      placed = law->footDirection(SignalView(apex, law->sensors()));
      dir_y = placed->y;
    }
    const double clearance = apexFootHeight(s.model, s.initial, dir_y);
    if (clearance > 0) return;
    const std::string leg = placed
                                ? "placed by <" + s.control.at(Slot::LegPlacement).name + "> at leg angle " +
                                      formatValue(angle, std::atan2(-placed->y, -placed->x))
                                : "at leg_angle " + formatValue(angle, s.initial.phi_leg);
    ParamSpec height = apexSpecs(s.model.type)[0];
    height.range.min = s.initial.y - clearance;
    height.range.min_bound = Bound::Open;
    const std::string range =
        "must be in " + height.rangeText() + ", got " + formatValue(height, s.initial.y);
    const std::string reason = "the foot of the leg (rest length " +
                               formatValue(height, s.model.leg.rest_length) + " m, " + leg + ") would be " +
                               formatValue(height, -clearance) +
                               " m below the ground at this apex, and the hopper could not start";
    const XMLElement* apex = initial_element ? initial_element->FirstChildElement("apex") : nullptr;
    if (apex) failAttr(apex, "height", range + ": " + reason);
    const XMLElement* at = initial_element ? initial_element : root;
    throw ScenarioError(where(at) + ": <" + at->Name() +
                        "> initial apex height (the default, no <apex height> given): " + range + ": " +
                        reason);
  }

  // The apex state of the model type: XTSLIP adds the leg angle and rate
  // ([P1] eq. 1).
  ApexState initial(const XMLElement* e, ModelType type) const {
    const XMLElement* apex = nullptr;
    if (e) {
      checkAttributes(e, tableOf("initial"));
      static const std::vector<std::string> allowed = {"apex"};
      apex = find(children(e, allowed), "apex");
    }
    if (apex && type == ModelType::Tslip)
      for (const char* name : {"leg_angle", "leg_rate"})
        if (apex->Attribute(name))
          failAttr(apex, name, "TSLIP has no leg state in flight; use <model type=\"xtslip\">");
    const ParamValues v = read(apex, tableOf("apex", type).attributes).numbers;
    ApexState a{v.at("height"), v.at("trunk_angle"), v.at("vx"), v.at("trunk_rate")};
    if (type == ModelType::Xtslip) {
      a.phi_leg = v.at("leg_angle");
      a.phi_leg_rate = v.at("leg_rate");
    }
    return a;
  }

  RunLimits simulate(const XMLElement* e) const {
    const SettingsTable& table = tableOf("simulate");
    const Values v = read(e, table.attributes, table.texts);
    RunLimits o;
    o.hops = static_cast<int>(v.numbers.at("hops"));
    o.max_time = v.numbers.at("max_time");
    o.accuracy = v.numbers.at("accuracy");
    o.integrator = *integratorFromName(v.texts.at("integrator"));
    o.engine = *engineFromName(v.texts.at("engine"));
    const bool simbody_integrator =
        o.integrator == Integrator::SimbodyMerson || o.integrator == Integrator::SimbodyCpodes;
    if (simbody_integrator && o.engine != Engine::Simbody)
      failAttr(e, "engine",
               std::string("must be simbody with integrator ") + integratorName(o.integrator) + ", got " +
                   engineName(o.engine) + " (Simbody's TimeStepper integrates only the Simbody system)");
    return o;
  }

  // The plot range must overlap the run: plot_from before max_time, plot_to after plot_from.
  OutputOptions output(const XMLElement* e, double max_time) const {
    const SettingsTable& table = tableOf("output");
    const Values v = read(e, table.attributes, table.texts);
    OutputOptions o{v.numbers.at("trajectory_interval"), v.texts.at("plots") == "true",
                    v.numbers.at("plot_from"), v.numbers.at("plot_to"),
                    static_cast<int>(v.numbers.at("grf_hops"))};
    if (o.plot_from >= o.plot_to)
      failAttr(e, "plot_to",
               "must be after plot_from (" + formatNumber(o.plot_from) + " s), got " +
                   formatNumber(o.plot_to) + " s");
    if (o.plot_from >= max_time)
      failAttr(e, "plot_from",
               "must be before <simulate> max_time (" + formatNumber(max_time) + " s), got " +
                   formatNumber(o.plot_from) + " s");
    return o;
  }

  std::vector<Expectation> expects(const XMLElement* e, const std::vector<std::string>& variant_names,
                                   const SweepOptions& sweep_options, ModelType type,
                                   const std::vector<std::string>& claim_metrics) const {
    std::vector<Expectation> list;
    if (!e) return list;
    checkAttributes(e, tableOf("expect"));
    checkNoText(e);
    const std::string outcome = text(e, textOf(tableOf("expect"), "outcome"));
    if (!outcome.empty() && !sweep_options.parameters.empty())
      failAttr(e, "outcome",
               "not for a sweep: each grid point's outcome is in sweep.csv, and a "
               "check at a failed point fails");
    if (!outcome.empty()) {
      Expectation x;
      x.kind = "outcome";
      x.outcome = outcome;
      x.line = e->GetLineNum();
      list.push_back(x);
    }
    std::vector<std::string> allowed;
    for (const auto& s : expectSchemas()) allowed.push_back(s.element);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const SettingsTable* schema = nullptr;
      for (const auto& s : expectSchemas())
        if (s.element == c->Name()) schema = &s;
      if (!schema)
        failElem(e, "unknown element <" + quotedForMessage(c->Name()) + ">; allowed: " + join(allowed), c);
      Expectation x = expectation(c, *schema, claim_metrics);
      resolveAt(c, x, sweep_options, type);
      if (variant_names.empty() && !x.variant.empty())
        failAttr(c, "variant", "only a scenario with a <compare> has variants");
      if (!variant_names.empty()) {
        bool known = false;
        for (const auto& n : variant_names) known = known || n == x.variant;
        if (!known)
          failAttr(c, "variant",
                   (x.variant.empty() ? std::string("required in a comparison")
                                      : "unknown variant " + inQuotes(x.variant)) +
                       "; variants: " + join(variant_names));
        // A sweep's points are in blocks of one variant each.
        if (x.at_point >= 0 && !sweep_options.parameters.empty()) {
          std::size_t grid = 1;
          for (const SweepParameter& a : sweep_options.parameters) grid *= a.values.size();
          const std::size_t v =
              std::find(variant_names.begin(), variant_names.end(), x.variant) - variant_names.begin();
          x.at_point += static_cast<int>(v * grid);
        }
      }
      list.push_back(x);
    }
    return list;
  }

  AnalysisOptions analysis(const XMLElement* e, ModelType type) const {
    AnalysisOptions o;
    if (!e) return o;
    const SettingsTable& table = tableOf("analysis");
    checkAttributes(e, table);
    o.accuracy = number(e, numberOf(table, "accuracy")).value_or(o.accuracy);
    o.refine = text(e, textOf(table, "refine")) == "true";
    const std::vector<ParamSpec>& specs = apexComponentSpecs(type);
    if (const char* raw = e->Attribute("fixed_point")) {
      const std::vector<std::string> parts = words(raw);
      if (parts.size() != specs.size())
        failAttr(e, "fixed_point",
                 "needs " + std::to_string(specs.size()) + " values " + componentList(type) + ", got " +
                     std::to_string(parts.size()));
      for (std::size_t i = 0; i < parts.size(); ++i) o.fixed_point.push_back(convert(e, specs[i], parts[i]));
    }
    static const std::vector<std::string> allowed = {"stability", "robustness", "vpp_estimate"};
    const Children c = children(e, allowed);
    if (const XMLElement* st = find(c, "stability")) {
      o.stability = true;
      const SettingsTable& table = tableOf("stability");
      const Values v = read(st, table.attributes, stabilityTexts(type));
      o.steps = v.numbers.list("steps");
      o.hold = v.texts.at("hold");
      o.exclude_neutral = v.texts.at("exclude_neutral") == "true";
      if (!o.steps.empty() && o.steps.size() != specs.size())
        failAttr(st, "steps",
                 "needs " + std::to_string(specs.size()) + " values, one per apex component " +
                     componentList(type));
    }
    if (const XMLElement* ve = find(c, "vpp_estimate")) {
      const ParamValues v = read(ve, tableOf("vpp_estimate").attributes).numbers;
      o.vpp_estimate = true;
      o.vpp_min_force = v.at("min_force");
      o.vpp_skip_hops = static_cast<int>(v.at("skip_hops"));
    }
    if (const XMLElement* ro = find(c, "robustness")) {
      o.robustness = true;
      o.robustness_params = read(ro, robustnessSpecs()).numbers;
      checkProbeBudget(ro, o.robustness_params);
    }
    return o;
  }

  // The most probes the three searches can need, against the budget that
  // analyseRobustness enforces too (analysis/robustness.h): a tiny step or
  // tolerance is refused here, naming the attribute that asks for the most.
  void checkProbeBudget(const XMLElement* e, const ParamValues& p) const {
    long long total = 0, worst = -1;
    std::string attribute;
    for (const char* kind : {"vx", "phi", "phidot"}) {
      const std::string k = kind;
      const double cap = p.at(k + "_cap"), step = p.at(k + "_step"), tolerance = p.at(k + "_tolerance");
      const long long scan = maxSearchProbes({cap, step, step});
      const long long bisection = maxSearchProbes({cap, step, tolerance}) - scan;
      total += scan + bisection;
      if (std::max(scan, bisection) > worst) {
        worst = std::max(scan, bisection);
        attribute = k + (scan >= bisection ? "_step" : "_tolerance");
      }
    }
    // maxSearchProbes stops counting a scan at 1e15 points.
    const auto count = [](long long n) {
      return n >= 1000000000000000LL ? "1e15 or more" : std::to_string(n);
    };
    if (total > kMaxRobustnessProbes)
      failAttr(e, attribute,
               "the three searches could need " + count(total) + " probes, more than the budget of " +
                   std::to_string(kMaxRobustnessProbes) + " (" + attribute + " asks for " + count(worst) +
                   "); use a larger step or tolerance");
  }

  // A <parameter> of a <sweep>: path@attr and either from/to/steps or values.
  SweepParameter sweepParameter(const XMLElement* e) const {
    const SettingsTable& table = tableOf("parameter");
    checkAttributes(e, table);
    children(e, {});
    if (e->Attribute("laws"))
      failAttr(e, "laws", "belongs to a law axis, which names its slot=\"...\" and no path");
    SweepParameter p;
    p.path = text(e, required(textOf(table, "path")));
    try {
      // "*" for the law of a law axis (checkLawPath) is checked as a name.
      parseOverride(withLaw(p.path, "law") + "=0");
    } catch (const ScenarioError&) {
      failAttr(e, "path",
               "got " + inQuotes(p.path) + "; expected path@attribute as for --set, e.g. " +
                   exampleParameterPath());
    }
    if (const char* list = e->Attribute("values")) {
      if (e->Attribute("from") || e->Attribute("to") || e->Attribute("steps"))
        failAttr(e, "values", "give either values or from/to/steps, not both");
      sweepValues(e, list, p);
    } else {
      sweepRange(e, p);
    }
    return p;
  }

  // values="...": each word a swept value, kept as written.
  void sweepValues(const XMLElement* e, const char* list, SweepParameter& p) const {
    for (const std::string& word : words(list)) {
      const std::optional<double> v = sweepValue(word);
      if (!v) failAttr(e, "values", "malformed number " + inQuotes(word));
      if (suffixScale(splitUnit(word).suffix) != 1.0) p.angle = true;
      p.values.push_back(*v);
      p.texts.push_back(word);
    }
    if (p.values.empty()) failAttr(e, "values", "empty list");
  }

  // from/to/steps: steps values evenly spaced from from to to.
  void sweepRange(const XMLElement* e, SweepParameter& p) const {
    const auto value = [&](const char* attr) {
      const char* raw = e->Attribute(attr);
      if (!raw) failAttr(e, attr, "required with from/to/steps");
      const std::optional<double> v = sweepValue(raw);
      if (!v)
        failAttr(e, attr,
                 "malformed number, got " + inQuotes(raw) +
                     "; expected a number, with suffix rad, deg, rad/s or deg/s for an angle or rate");
      if (suffixScale(splitUnit(raw).suffix) != 1.0) p.angle = true;
      return *v;
    };
    const double from = value("from");
    const double to = value("to");
    // Only the first point sees from as written (the others are computed, in
    // SI), so both ends must be in the same unit for its rules to cover all.
    const auto suffix = [&](const char* attr) { return splitUnit(e->Attribute(attr)).suffix; };
    if (suffix("from") != suffix("to"))
      failAttr(e, "to", "written in another unit than from; give both in the same unit");
    const ParamSpec& steps_spec = numberOf(tableOf("parameter"), "steps");
    const std::optional<double> steps = number(e, steps_spec);
    if (!steps) failAttr(e, "steps", "required with from/to, allowed: " + steps_spec.rangeText());
    const int n = static_cast<int>(*steps);
    if (n == 1 && from != to) failAttr(e, "steps", "1 step needs from = to");
    // The last point is `to` itself: from + (to - from) can round one unit
    // in the last place past it, out of the attribute's range ([0, 1] for a
    // to of 1 from 0.23 in 8 steps).
    for (int k = 0; k < n; ++k) {
      p.values.push_back(k == 0 ? from : k == n - 1 ? to : from + (to - from) * k / (n - 1));
      p.texts.push_back(k == 0 ? e->Attribute("from")
                               : formatNumber(p.values.back()) + siSuffixLike(e->Attribute("from")));
    }
  }

  // A metric may also be a column of the scenario's claims.
  Expectation expectation(const XMLElement* e, SettingsTable schema,
                          const std::vector<std::string>& claim_metrics) const {
    for (TextSpec& t : schema.texts)
      if (t.name == "metric") t.choices.insert(t.choices.end(), claim_metrics.begin(), claim_metrics.end());
    const Values v = read(e, schema.attributes, schema.texts);
    const ParamValues& n = v.numbers;
    Expectation x;
    x.kind = schema.element;
    x.line = e->GetLineNum();
    if (v.texts.count("metric")) x.metric = v.texts.at("metric");
    if (v.texts.count("variant")) x.variant = v.texts.at("variant");
    if (v.texts.count("at")) x.at = v.texts.at("at");
    if (x.kind == "near") {
      x.value = n.at("value");
      x.tolerance = n.at("tolerance");
    } else if (x.kind == "settling_time") {
      x.signal = v.texts.at("signal");
      x.fraction = n.at("fraction");
      x.below = n.at("below");
      x.above = n.at("above");
      // A window [above, below) that is empty can never be met.
      const ParamSpec& above = numberOf(schema, "above");
      if (x.above >= x.below)
        failAttr(e, "above",
                 "must be less than below (" + formatValue(above, x.below) + " s), got " +
                     formatValue(above, x.above));
    } else {
      x.value = n.at("than");
    }
    return x;
  }

  std::string file_;
  std::map<const XMLNode*, std::string> created_by_;
  std::map<std::pair<const XMLNode*, std::string>, std::string> set_by_;
  // A copied node's original in the document that was parsed (adopt).
  std::map<const XMLNode*, const XMLNode*> original_;
};
}  // namespace

std::vector<std::string> claimMetricNames(const std::vector<Claim>& claims) {
  std::vector<std::string> names;
  if (claims.empty()) return names;
  names.emplace_back(kClaimsHeldMetric);
  for (const Claim& c : claims) {
    names.push_back("claim." + c.name);
    for (const ClaimCondition& condition : c.conditions)
      names.push_back("claim." + c.name + "." + condition.name);
  }
  return names;
}

const std::vector<SettingsTable>& scenarioSettingsTables(ModelType type) {
  static const std::vector<SettingsTable> tslip = makeSettingsTables(ModelType::Tslip);
  static const std::vector<SettingsTable> xtslip = makeSettingsTables(ModelType::Xtslip);
  return type == ModelType::Xtslip ? xtslip : tslip;
}

// The defaults are those of RobustnessSettings, the owner of the
// robustness settings ([P1] 2.5).
const std::vector<ParamSpec>& robustnessSpecs() {
  static const std::vector<ParamSpec> specs = [] {
    const RobustnessSettings d;
    return std::vector<ParamSpec>{
        {"horizon", Unit::Count, static_cast<double>(d.horizon), Range::closed(1, 1e5),
         "hops within which the state must enter the neighbourhood ([P1] Definition 1)"},
        {"hold", Unit::Count, static_cast<double>(d.hold_hops), Range::closed(0, 1e5),
         "further hops it must stay there, unless settled earlier"},
        {"settled_fraction", Unit::None, d.settled_fraction, Range::openClosed(0.0, 1.0),
         "inside this fraction of the neighbourhood a probe counts as settled"},
        {"linear_margin", Unit::None, d.linear_margin, Range::closed(0.0, 1.0),
         "settled also when it and its continuation by the Jacobian stay inside this fraction "
         "of the neighbourhood until the end of the hold (needs <stability/>); 0: off"},
        {"accuracy", Unit::None, d.accuracy, Range::closed(kFinestAccuracy, 1e-4),
         "integration accuracy of the probes"},
        {"neighbourhood_vx", Unit::MeterPerSecond, d.vx, Range::openClosed(0.0, 10.0), "A_n: |vx| below"},
        {"neighbourhood_y", Unit::Meter, d.y, Range::openClosed(0.0, 10.0), "A_n: |y - y*| below"},
        {"neighbourhood_phi", Unit::Radian, d.phi, Range::openClosed(0.0, kPi), "A_n: |phi - phi*| below"},
        {"neighbourhood_phidot", Unit::RadianPerSecond, d.phidot, Range::openClosed(0.0, 100.0),
         "A_n: |phidot| below"},
        {"phi_reduction", Unit::None, d.phi_reduction, Range::openClosed(0.0, 1.0),
         "dphi_max: reduce the trunk deviation below this fraction of the initial one"},
        {"phidot_final", Unit::RadianPerSecond, d.phidot_final, Range::openClosed(0.0, 100.0),
         "dphidot_max: reduce the trunk rate below this"},
        {"vx_cap", Unit::MeterPerSecond, d.vx_search.cap, Range::openClosed(0.0, 100.0),
         "largest vx perturbation tried"},
        {"phi_cap", Unit::Radian, d.phi_search.cap, Range::openClosed(0.0, kPi / 2),
         "largest trunk-angle perturbation tried"},
        {"phidot_cap", Unit::RadianPerSecond, d.phidot_search.cap, Range::openClosed(0.0, 100.0),
         "largest trunk-rate perturbation tried"},
        {"vx_step", Unit::MeterPerSecond, d.vx_search.scan_step, Range::closed(kFinestRobustnessStep, 100.0),
         "coarse scan step of vx"},
        {"phi_step", Unit::Radian, d.phi_search.scan_step, Range::closed(kFinestRobustnessStep, kPi / 2),
         "coarse scan step of phi"},
        {"phidot_step", Unit::RadianPerSecond, d.phidot_search.scan_step,
         Range::closed(kFinestRobustnessStep, 100.0), "coarse scan step of phidot"},
        {"vx_tolerance", Unit::MeterPerSecond, d.vx_search.tolerance,
         Range::closed(kFinestRobustnessTolerance, 100.0), "bisection resolution of vx"},
        {"phi_tolerance", Unit::Radian, d.phi_search.tolerance,
         Range::closed(kFinestRobustnessTolerance, kPi / 2), "bisection resolution of phi"},
        {"phidot_tolerance", Unit::RadianPerSecond, d.phidot_search.tolerance,
         Range::closed(kFinestRobustnessTolerance, 100.0), "bisection resolution of phidot"},
    };
  }();
  return specs;
}

std::optional<ParamSpec> declarationAt(const std::string& path, ModelType type) {
  const std::size_t at = path.find('@');
  if (at == std::string::npos) return std::nullopt;
  const std::string element = path.substr(0, at), attribute = path.substr(at + 1);
  const std::vector<ParamSpec>* specs = nullptr;
  std::vector<ParamSpec> law_specs;
  if (element == "model/trunk")
    specs = &trunkParamSpecs(type);
  else if (element == "model/leg")
    specs = &legParamSpecs(type);
  else if (element == "model/gravity")
    specs = &gravityParamSpecs();
  else if (element == "apex" || element == "initial/apex")
    specs = &apexSpecs(type);
  else if (element == "simulate")
    specs = &simulateSpecs();
  else if (element == "analysis/robustness")
    specs = &robustnessSpecs();
  else if (element.rfind("control/", 0) == 0) {
    const std::string rest = element.substr(8);
    const std::size_t slash = rest.find('/');
    const std::optional<Slot> slot = slotFromName(rest.substr(0, slash));
    if (slot && slash != std::string::npos)
      if (const LawEntry* law = findLaw(*slot, rest.substr(slash + 1))) specs = &law->params;
  }
  if (!specs) return std::nullopt;
  for (const ParamSpec& s : *specs)
    if (s.name == attribute) return s;
  return std::nullopt;
}

namespace {
// "<vppc> r_vpp [m]": the attribute's element (the last of the path), its
// name and the unit its values are plotted in.
// A path into the law of a law axis ("*") is declared by its first law and
// labelled "<hip_torque/*> r_vpp [m]".
std::string axisLabelOf(const SweepParameter& p, ModelType type, const std::string& first_law) {
  const std::optional<ParamSpec> spec = declarationAt(withLaw(p.path, first_law), type);
  if (!spec) return p.path;
  const std::string element = p.path.substr(0, p.path.find('@'));
  std::size_t slash = element.rfind('/');
  if (element.size() > 2 && element.compare(element.size() - 2, 2, "/*") == 0)
    slash = element.rfind('/', element.size() - 3);
  std::string label =
      "<" + (slash == std::string::npos ? element : element.substr(slash + 1)) + "> " + spec->name;
  std::string unit = unitSymbol(spec->unit);
  if (spec->unit == Unit::Radian) unit = p.angle ? "deg" : "rad";
  if (spec->unit == Unit::RadianPerSecond) unit = p.angle ? "deg/s" : "rad/s";
  if (spec->unit != Unit::None && spec->unit != Unit::Count) label += " [" + unit + "]";
  return label;
}
}  // namespace

Override parseOverride(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::size_t eq = at == std::string::npos ? std::string::npos : text.find('=', at);
  bool ok = eq != std::string::npos;
  Override o;
  if (ok) {
    o = {text.substr(0, at), text.substr(at + 1, eq - at - 1), text.substr(eq + 1), text, ""};
    ok = isXmlName(o.attribute);
    for (const std::string& part : splitPath(o.path)) ok = ok && isXmlName(part);
  }
  if (!ok)
    throw ScenarioError("--set " + quotedForMessage(text) +
                        ": malformed override; expected path@attribute=value, e.g. " +
                        exampleParameterPath() + "=0.3 or @name=x for <scenario> itself");
  return o;
}

namespace {
XMLElement* parseRoot(XMLDocument& doc, const std::string& xml, const std::string& name_for_messages) {
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() repeats name and line before the detail; keep only the detail.
    const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    const std::size_t colon = full.find(": ");
    const std::string detail =
        colon == std::string::npos ? "" : " (" + quotedForMessage(full.substr(colon + 2)) + ")";
    const int line = doc.ErrorLineNum();
    throw ScenarioError(name_for_messages + (line > 0 ? ":" + std::to_string(line) : "") +
                        ": XML syntax error: " + doc.ErrorName() + detail);
  }
  XMLElement* root = doc.RootElement();
  if (!root) throw ScenarioError(name_for_messages + ": no root element; expected <scenario>");
  if (std::strcmp(root->Name(), "scenario") != 0)
    throw ScenarioError(name_for_messages + ":" + std::to_string(root->GetLineNum()) + ": root element is <" +
                        quotedForMessage(root->Name()) + ">; expected <scenario>");
  if (const XMLElement* second = root->NextSiblingElement())
    throw ScenarioError(name_for_messages + ":" + std::to_string(second->GetLineNum()) +
                        ": second top-level element <" + quotedForMessage(second->Name()) +
                        ">; a file holds one <scenario>");
  // tinyxml2 keeps text outside the root element as a node and reads on: it
  // would be silently ignored.
  for (const tinyxml2::XMLNode* n = doc.FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* stray = n->ToText())
      throw ScenarioError(name_for_messages + ":" + std::to_string(stray->GetLineNum()) + ": text \"" +
                          quotedForMessage(stray->Value()) +
                          "\" outside <scenario>; a file holds one element");
  return root;
}

// Where in the text the line holding byte `at` is, 1-based.
int lineAt(const std::string& text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// The index just past the end marker found from `from` on, or the end of
// the text when it is missing (the parser then reports the syntax error).
std::size_t skipPast(const std::string& text, std::size_t from, const char* marker) {
  const std::size_t at = text.find(marker, from);
  return at == std::string::npos ? text.size() : at + std::strlen(marker);
}

// Checks of the raw text before tinyxml2 sees it, each linear in its size:
// its length, that it is UTF-8 (the JSON writer refuses anything else, and a
// message can name the line only here), and the number of attributes of each
// start tag (the parser's duplicate check is quadratic in it). Comments,
// CDATA sections, processing instructions, declarations and quoted values
// are skipped, so that an "=" in them is not counted.
void checkRawText(const std::string& xml, const std::string& name) {
  if (xml.size() > kMaxScenarioBytes)
    throw ScenarioError(name + ": " + std::to_string(xml.size()) + " bytes; a scenario may have at most " +
                        std::to_string(kMaxScenarioBytes) + " (16 MiB)");
  int line = 1;
  for (std::size_t begin = 0; begin < xml.size(); ++line) {
    const std::size_t end = std::min(xml.find('\n', begin), xml.size());
    const std::string text = xml.substr(begin, end - begin);
    // tinyxml2 stops at a NUL byte and would ignore the rest of the file.
    if (text.find('\0') != std::string::npos)
      throw ScenarioError(name + ":" + std::to_string(line) +
                          ": a NUL byte (a scenario is UTF-8 text): " + inQuotes(text));
    if (!isValidUtf8(text))
      throw ScenarioError(name + ":" + std::to_string(line) +
                          ": not valid UTF-8 (a scenario is UTF-8 text): " + inQuotes(text));
    begin = end + 1;
  }
  for (std::size_t i = 0; (i = xml.find('<', i)) != std::string::npos;) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipPast(xml, i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipPast(xml, i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skipPast(xml, i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "</") == 0) {
      i = skipPast(xml, i + 2, ">");
    } else {
      const std::size_t tag = i++;
      std::size_t attributes = 0;
      while (i < xml.size() && xml[i] != '>') {
        if (xml[i] == '"' || xml[i] == '\'') {
          const std::size_t close = xml.find(xml[i], i + 1);
          i = close == std::string::npos ? xml.size() : close + 1;
          continue;
        }
        if (xml[i++] == '=') ++attributes;
      }
      if (attributes > kMaxAttributesPerElement) {
        const std::size_t name_end = xml.find_first_of(" \t\r\n/>", tag + 1);
        throw ScenarioError(name + ":" + std::to_string(lineAt(xml, tag)) + ": <" +
                            quotedForMessage(xml.substr(tag + 1, name_end - tag - 1)) + "> has " +
                            std::to_string(attributes) + " attributes; an element may have at most " +
                            std::to_string(kMaxAttributesPerElement));
      }
    }
  }
}

// Puts a <variant>'s <control> slots into copy (a document of reader) in
// place of the base's; returns its <set>s, to apply after the overrides.
std::vector<Override> applyVariant(Reader& reader, const Reader& base, const XMLElement* variant,
                                   XMLElement* copy) {
  XMLDocument& doc = *copy->GetDocument();
  std::vector<Override> sets;
  std::vector<const XMLElement*> slots;
  for (const XMLElement* c = variant->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), "set") == 0) sets.push_back(base.setOverride(c));
    if (std::strcmp(c->Name(), "control") == 0)
      for (const XMLElement* slot = c->FirstChildElement(); slot; slot = slot->NextSiblingElement())
        slots.push_back(slot);
  }
  XMLElement* control = copy->FirstChildElement("control");
  if (!control && !slots.empty()) {
    control = doc.NewElement("control");
    copy->InsertEndChild(control);
  }
  for (const XMLElement* slot : slots) {
    if (XMLElement* old = control->FirstChildElement(slot->Name())) reader.remove(old);
    control->InsertEndChild(reader.adopt(base, slot, doc));
  }
  return sets;
}

// The <variant> elements of the document's <compare>, in order.
std::vector<const XMLElement*> variantElements(const XMLElement* root) {
  std::vector<const XMLElement*> list;
  if (const XMLElement* compare = root->FirstChildElement("compare"))
    for (const XMLElement* v = compare->FirstChildElement("variant"); v; v = v->NextSiblingElement("variant"))
      list.push_back(v);
  return list;
}

// The scenarios of each claim's probes at one configuration: config_root is
// its document (a document of config_reader, every override applied), and
// claims_element the file's <claims>, which Reader::claims has checked. Each
// probe point is the configuration with the probe's <control> slots and
// <set>s and its axis value applied last, read like any scenario.
void readClaimProbes(const Reader& config_reader, const XMLElement* config_root,
                     const XMLElement* claims_element, std::vector<Claim>& claims, const std::string& name) {
  const XMLElement* claim_element = claims_element->FirstChildElement("claim");
  for (Claim& claim : claims) {
    const XMLElement* probe_element = claim_element->FirstChildElement("probe");
    for (ClaimProbe& probe : claim.probes) {
      const XMLElement* parameter = probe_element->FirstChildElement("parameter");
      const std::size_t n = probe.axis ? probe.axis->texts.size() : 1;
      for (std::size_t k = 0; k < n; ++k) {
        XMLDocument doc;
        Reader reader(name);
        XMLElement* copy = reader.adoptBase(config_reader, config_root, doc);
        std::vector<Override> sets = applyVariant(reader, config_reader, probe_element, copy);
        if (probe.axis) sets.push_back(config_reader.probeOverride(parameter, *probe.axis, k));
        reader.applyOverrides(copy, sets);
        probe.points.push_back(reader.read(copy));
      }
      probe_element = probe_element->NextSiblingElement("probe");
    }
    claim_element = claim_element->NextSiblingElement("claim");
  }
}

std::size_t probePointsOf(const std::vector<Claim>& claims) {
  std::size_t n = 0;
  for (const Claim& c : claims)
    for (const ClaimProbe& p : c.probes) n += p.axis ? p.axis->values.size() : 1;
  return n;
}

// The document of variant k of the sweep's variant dimension (k < 0: the
// base): a copy of the base document (with the command-line overrides
// applied) with a <variant>'s slots in place of the base's and its <set>s
// applied after the overrides, or with the law axis's law k put into its
// slot (Reader::putLaw). claims: the file's claims as Reader::claims read
// them, without probe points; each scenario read gets them with its own.
class VariantDocument {
 public:
  VariantDocument(const Reader& base, const XMLElement* root, const SweepOptions& sweep,
                  const std::vector<Claim>& claims, int k, const std::string& name)
      : base_(base),
        base_root_(root),
        sweep_(sweep),
        claims_(claims),
        k_(k),
        name_(name),
        reader_(name),
        root_(reader_.adoptBase(base, root, doc_)) {
    std::vector<Override> sets;
    if (k >= 0 && sweep.law_slot)
      reader_.putLaw(root_, *sweep.law_slot, sweep.variants[static_cast<std::size_t>(k)]);
    else if (k >= 0)
      sets = applyVariant(reader_, base, variantElements(root)[static_cast<std::size_t>(k)], root_);
    reader_.applyOverrides(root_, sets);
  }

  // The scenario of the document as it is, with the file's claims, whose
  // probes start from this document.
  Scenario read() const {
    Scenario scenario = reader_.read(root_);
    if (!claims_.empty()) {
      scenario.claims = claims_;
      readClaimProbes(reader_, root_, base_root_->FirstChildElement("claims"), scenario.claims, name_);
    }
    return scenario;
  }

  // The scenario with a grid point's values applied last. Values on
  // elements the document has are set and undone (Reader::withValues); a
  // point with a value that creates an element gets a copy of its own.
  Scenario readPoint(const std::vector<const Override*>& values) {
    std::vector<Reader::Target> targets;
    for (const Override* o : values) {
      XMLElement* e = Reader::reached(root_, *o);
      if (!e) {
        VariantDocument copy(base_, base_root_, sweep_, claims_, k_, name_);
        std::vector<Override> list;
        for (const Override* v : values) list.push_back(*v);
        copy.reader_.applyOverrides(copy.root_, list);
        return copy.read();
      }
      targets.emplace_back(e, o);
    }
    return reader_.withValues(targets, [this] { return read(); });
  }

 private:
  const Reader& base_;
  const XMLElement* base_root_;
  const SweepOptions& sweep_;
  const std::vector<Claim>& claims_;
  int k_;
  std::string name_;
  XMLDocument doc_;
  Reader reader_;
  XMLElement* root_;
};

// Every grid point of the sweep, variant slowest (docs/conventions.md).
void readSweepPoints(const Reader& reader, const XMLElement* root, SweepOptions& sweep,
                     const std::vector<Claim>& claims, std::size_t total, const std::string& name) {
  const int variants = static_cast<int>(sweep.variants.size());
  sweep.points.reserve(total * std::max<std::size_t>(1, sweep.variants.size()));
  for (int v = variants > 0 ? 0 : -1; v < std::max(variants, 0); ++v) {
    const std::string law = v >= 0 && sweep.law_slot ? sweep.variants[static_cast<std::size_t>(v)] : "";
    const std::vector<std::vector<Override>> values =
        reader.axisOverrides(root->FirstChildElement("sweep"), sweep, law);
    VariantDocument variant(reader, root, sweep, claims, v, name);
    std::vector<std::size_t> index(sweep.parameters.size(), 0);
    std::vector<const Override*> point_values(sweep.parameters.size());
    for (std::size_t k = 0; k < total; ++k) {
      std::size_t rest = k;
      for (std::size_t a = sweep.parameters.size(); a-- > 0;) {
        index[a] = rest % sweep.parameters[a].values.size();
        rest /= sweep.parameters[a].values.size();
        point_values[a] = &values[a][index[a]];
      }
      SweepGridPoint point;
      for (std::size_t a = 0; a < index.size(); ++a)
        point.values.push_back(sweep.parameters[a].values[index[a]]);
      point.variant = v >= 0 ? sweep.variants[static_cast<std::size_t>(v)] : "";
      point.scenario = variant.readPoint(point_values);
      sweep.points.push_back(std::move(point));
    }
  }
}

// The number of grid points per variant of the scenario's <sweep> (1
// without one), checked against kMaxSweepPoints before each multiplication,
// so that it cannot overflow.
std::size_t sweepGridSize(const XMLElement* root, const SweepOptions& sweep, const std::string& name) {
  std::size_t total = 1;
  std::string shape;
  if (!sweep.variants.empty()) {
    shape = std::to_string(sweep.variants.size()) + " variants";
    total = sweep.variants.size();
  }
  for (const SweepParameter& p : sweep.parameters) {
    shape += (shape.empty() ? "" : " x ") + std::to_string(p.values.size());
    if (total > kMaxSweepPoints / p.values.size())
      total = kMaxSweepPoints + 1;
    else
      total *= p.values.size();
  }
  if (total > kMaxSweepPoints)
    throw ScenarioError(name + ":" + std::to_string(root->FirstChildElement("sweep")->GetLineNum()) +
                        ": <sweep> grid of " + shape + " points: more than " +
                        std::to_string(kMaxSweepPoints) + ", the most a sweep may have");
  return sweep.parameters.empty() ? 1 : total / std::max<std::size_t>(1, sweep.variants.size());
}
}  // namespace

Scenario readScenarioText(const std::string& xml, const std::string& name_for_messages,
                          const std::vector<Override>& overrides) {
  checkRawText(xml, name_for_messages);
  for (const Override& o : overrides)
    if (!isValidUtf8(o.value)) throw ScenarioError(overrideText(o) + ": the value is not valid UTF-8");
  XMLDocument doc;
  XMLElement* root = parseRoot(doc, xml, name_for_messages);
  Reader reader(name_for_messages);
  reader.applyOverrides(root, overrides);
  Scenario scenario = reader.read(root);
  SweepOptions& sweep = scenario.sweep;
  // Each grid point is a whole scenario, read and kept before anything runs.
  const std::size_t grid = sweepGridSize(root, sweep, name_for_messages);
  const std::size_t variants = std::max<std::size_t>(1, sweep.variants.size());
  const std::vector<const XMLElement*> variant_elements = variantElements(root);
  // The claims as read, before the base's probe points are added: every
  // variant and grid point gets its own.
  const std::vector<Claim> claims = scenario.claims;
  // The claims' probes at each configuration: the base, each variant of a
  // <compare> or law axis, each grid point.
  if (const XMLElement* claims_element = root->FirstChildElement("claims")) {
    const std::size_t variants_read = sweep.law_slot ? sweep.variants.size() : variant_elements.size();
    reader.checkClaimBudget(claims_element, probePointsOf(claims),
                            1 + variants_read + (sweep.parameters.empty() ? 0 : variants * grid));
    readClaimProbes(reader, root, claims_element, scenario.claims, name_for_messages);
  }
  // The variants of a <compare>, or of a law axis: `run --base` compares them.
  if (sweep.law_slot)
    for (std::size_t k = 0; k < sweep.variants.size(); ++k)
      scenario.variants.push_back(
          {sweep.variants[k],
           VariantDocument(reader, root, sweep, claims, static_cast<int>(k), name_for_messages).read()});
  for (std::size_t k = 0; k < variant_elements.size(); ++k)
    scenario.variants.push_back(
        {variant_elements[k]->Attribute("name"),
         VariantDocument(reader, root, sweep, claims, static_cast<int>(k), name_for_messages).read()});
  if (!sweep.parameters.empty()) {
    for (SweepParameter& p : sweep.parameters)
      p.label = axisLabelOf(p, scenario.model.type, sweep.variants.empty() ? "" : sweep.variants.front());
    readSweepPoints(reader, root, sweep, claims, grid, name_for_messages);
  }
  return scenario;
}

std::string readScenarioBytes(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ScenarioError(path + ": cannot read: " + std::strerror(errno));
  const auto fail = [&](const std::string& what) {
    ::close(fd);
    throw ScenarioError(path + ": cannot read: " + what);
  };
  const std::string too_large =
      "more than " + std::to_string(kMaxScenarioBytes) + " bytes (16 MiB), the most a scenario file may have";
  struct stat st;
  if (::fstat(fd, &st) != 0) fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail("not a regular file (a folder, a FIFO or a device); a scenario is a file");
  if (static_cast<unsigned long long>(st.st_size) > kMaxScenarioBytes) fail(too_large);
  // The size may change after fstat: read at most one byte more than allowed.
  std::string bytes;
  char buffer[65536];
  while (bytes.size() <= kMaxScenarioBytes) {
    const ssize_t n = ::read(fd, buffer, std::min(sizeof buffer, kMaxScenarioBytes + 1 - bytes.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::strerror(errno));
    if (n == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  if (bytes.size() > kMaxScenarioBytes) fail(too_large);
  ::close(fd);
  return bytes;
}

Scenario readScenarioFile(const std::string& path, const std::vector<Override>& overrides) {
  Scenario s = readScenarioText(readScenarioBytes(path), path, overrides);
  s.file = path;
  return s;
}

}  // namespace vppsim
