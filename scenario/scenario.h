// A scenario: the unit users write, share, compare and test (docs/architecture.md,
// "Scenario files"). The reader is strict: every element and attribute is
// known, every value is range-checked against its declaration, and every
// error names file, line, element, attribute, what is wrong and what is
// allowed. Nothing is simulated before the whole file has been validated.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/laws.h"
#include "controllers/registry.h"
#include "sim/run_limits.h"

namespace vppsim {

// Bad input: the CLI prints what() and exits with status 2.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OutputOptions {
  double trajectory_interval = 0.005;  // s between trajectory.csv rows; 0: none
  bool plots = true;
  // The time axis of the time plots (s); NaN: the start or the end of the run.
  double plot_from = std::numeric_limits<double>::quiet_NaN();
  double plot_to = std::numeric_limits<double>::quiet_NaN();
  int grf_hops = 1;  // grf_vpp.png draws the stances of the last grf_hops gait cycles
};

// One <expect> entry. kind: "outcome", "near", "less", "greater",
// "settling_time".
struct Expectation {
  std::string kind;
  std::string variant;  // <compare>: the variant it checks
  // <sweep>: the grid point it checks (index into sweep.points), or every
  // point when at_all.
  std::string at;     // as written: "all" or "path@attr=value ..."
  int at_point = -1;  // index into sweep.points (variant blocks included)
  bool at_all = false;
  std::string metric;      // metric name (near / less / greater)
  std::string outcome;     // expected outcome name (outcome)
  std::string signal;      // settling_time: trunk_angle, vx or trunk_rate
  double value = 0;        // near: expected value; less/greater: bound
  double tolerance = 0;    // near
  double fraction = 0.05;  // settling_time
  double below = 0;        // settling_time: upper bound (s)
  double above = 0;        // settling_time: lower bound (s), 0: none
  int line = 0;            // where it was written, for messages
};

// <analysis>: studies of the apex return map ([P1] 2.2.2, 2.5).
struct AnalysisOptions {
  // S* (refine false) or the start of the Newton search (refine true);
  // empty: in-place hopping [y0, 90deg, 0, 0] with y0 the height law's apex
  // height, or the initial apex height without one.
  std::vector<double> fixed_point;
  bool refine = true;
  double accuracy = 1e-10;        // integration accuracy of the map
  bool stability = false;         // <stability/>
  std::vector<double> steps;      // finite-difference steps; empty: defaults
  std::string hold;               // apex component held in the fixed-point search; "": none
  bool exclude_neutral = false;   // the eigenvalue nearest 1 is the gait family's, not in lambda_max
  bool vpp_estimate = false;      // <vpp_estimate/>
  double vpp_min_force = 50.0;    // N: weaker GRFs have no reliable line
  int vpp_skip_hops = 1;          // stances of the first hops left out (transients)
  bool robustness = false;        // <robustness/>
  ParamValues robustness_params;  // <robustness> attributes, SI (see robustnessSpecs)
};

struct Variant;
struct SweepGridPoint;
struct Claim;

// <sweep>: one axis per <parameter>.
struct SweepParameter {
  // "control/leg_placement/vbla@mu"; "control/hip_torque/*@r_vpp" in a sweep
  // with a law axis on that slot: the attribute of whichever law the point has.
  std::string path;
  std::vector<double> values;  // SI
  // Each value as the grid point's reader sees it: a word of values= as
  // written ("10deg"), so that the attribute's own unit rules apply to it;
  // from/to/steps: from as written for the first value, the others in SI,
  // with suffix rad or rad/s when from has a unit (a bare non-zero angle is
  // an error).
  std::vector<std::string> texts;
  bool angle = false;  // written in degrees
  // The axis label of plots, from the attribute's declaration: element,
  // attribute and unit ("<vbla> mu", "<vppc> r_vpp [m]", "<trunk> mass
  // [kg]"); the path for an attribute declared otherwise.
  std::string label;
};

// The largest <sweep> grid the reader accepts, a 316 x 316 map. Every point
// is read, validated and kept as a whole scenario before anything runs
// (measured: about 2.5 kB and 35 us per point, so 250 MB and 3.5 s at the
// limit); a larger grid is bad input.
constexpr std::size_t kMaxSweepPoints = 100000;

// The most <variant>s a <compare> may have: each is a whole scenario, read
// and run before the comparison is written.
constexpr std::size_t kMaxVariants = 1000;

// The largest scenario file the reader accepts (16 MiB); the bundled ones
// are a few kB.
constexpr std::size_t kMaxScenarioBytes = 16u << 20;

// The most attributes one element may carry: no element of the schema has
// more than about 25. Checked by a linear scan before the XML parser sees
// the text, because tinyxml2 looks for duplicate attributes pairwise.
constexpr std::size_t kMaxAttributesPerElement = 64;

struct SweepOptions {
  std::vector<SweepParameter> parameters;  // the numeric axes; empty: no sweep
  // The metrics as columns: a group name of metrics= expanded (eig_abs:
  // eig_abs_1..n, n the apex map's dimension, analysis/metric_names.h).
  std::vector<std::string> metrics;
  unsigned threads = 0;  // 0: every core
  // The variant dimension, crossed with the grid: the <compare>'s variant
  // names, or the laws of the law axis (<parameter slot=".." laws=".."/>);
  // empty: none. The variant is the slowest index of points.
  std::vector<std::string> variants;
  std::optional<Slot> law_slot;        // the law axis's slot, when there is one
  std::vector<SweepGridPoint> points;  // variant slowest, then the first parameter
  // Points per variant: the product of the numeric axes' sizes.
  std::size_t gridSize() const { return variants.empty() ? points.size() : points.size() / variants.size(); }
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;  // path it was read from ("" for built-ins)
  ModelParams model;
  std::map<Slot, LawSelection> control;  // every slot present (default "none"/"fixed")
  ApexState initial;                     // SI, radians
  RunLimits simulate;
  OutputOptions output;
  AnalysisOptions analysis;
  std::vector<Variant> variants;  // <compare>: empty when there is none
  SweepOptions sweep;
  std::vector<Expectation> expects;
  // <claims>: statements about this configuration, each computed from
  // scenarios of its own (study/claims.h); empty when there are none.
  std::vector<Claim> claims;
};

// One <variant> of a <compare>: the whole scenario with the variant's
// changes applied (no compare, no sweep, no expects of its own).
struct Variant {
  std::string name;
  Scenario scenario;
};

// <claims> (docs/claims.md): a paper's qualitative statement turned into a
// test that vppsim computes for one configuration. Each claim runs its
// probes, scenarios derived from the configuration (a <variant>'s <control>
// slots and <set>s, optionally swept along one <parameter>), and holds when
// every condition on what they measured holds. The thresholds are the
// study file's, never the program's.
struct ClaimProbe {
  std::string name;
  std::vector<std::string> metrics;    // metric names, each measured at every probe point
  std::optional<SweepParameter> axis;  // the probe's own sweep; none: one point
  std::vector<Scenario> points;        // one per axis value (one without an axis)
};

// What a condition reduces its probe's values to (docs/claims.md):
// undefined values (a failed point, no settling time) are left out of the
// reductions over values, and counted by Undefined.
enum class ClaimMeasure { Min, Max, ArgMin, ArgMax, Count, Span, Change, Undefined, MaxRelativeDifference };

struct ClaimCondition {
  std::string name;   // the column's last part: claim.<claim>.<name>
  std::string probe;  // the probe it reads
  std::string other;  // MaxRelativeDifference: the probe compared with
  ClaimMeasure measure = ClaimMeasure::Min;
  // Count, Span: only the values below this; NaN: every defined value.
  double below = std::numeric_limits<double>::quiet_NaN();
  double at_least = -std::numeric_limits<double>::infinity();  // the test: at_least <= value <= at_most
  double at_most = std::numeric_limits<double>::infinity();
  bool tested() const {
    return at_least > -std::numeric_limits<double>::infinity() ||
           at_most < std::numeric_limits<double>::infinity();
  }
};

struct Claim {
  std::string name;  // the column claim.<name>: 1 holds, 0 does not
  std::string text;  // the paper's statement, and the reading of it
  std::vector<ClaimProbe> probes;
  std::vector<ClaimCondition> conditions;
};

// The metric columns a scenario's claims give (study/claims.h):
// claims_held, then claim.<name> and claim.<name>.<condition> per claim.
inline constexpr const char* kClaimsMetricGroup = "claims";
inline constexpr const char* kClaimsHeldMetric = "claims_held";
std::vector<std::string> claimMetricNames(const std::vector<Claim>& claims);

// One point of a <sweep> grid: its parameter values and the scenario read
// with them (validated like any scenario before anything is simulated).
struct SweepGridPoint {
  std::vector<double> values;
  std::string variant;  // its variant's name ("" without a variant dimension)
  Scenario scenario;
};

// The attributes of <robustness>, with units, defaults and ranges.
const std::vector<ParamSpec>& robustnessSpecs();

// A non-numeric attribute: any non-empty text when choices is empty, else
// one of choices (each word one of them for a list). Absent and not
// required: default_value.
struct TextSpec {
  std::string name;
  bool required;
  std::string default_value;
  std::vector<std::string> choices;
  std::string meaning;
  bool list = false;  // words separated by blanks
};

// One element of the scenario's own structure as the reader declares it:
// what it holds, and every attribute it accepts, numeric and text. The
// reader checks each element's attributes against its table, and the
// reference lists the tables (the laws, the model and <robustness> have
// their own declarations).
struct SettingsTable {
  std::string element;
  std::vector<ParamSpec> attributes;
  std::vector<TextSpec> texts;
  std::string meaning;
};
// The tables of a model of this type (the <apex> differs), in file order.
const std::vector<SettingsTable>& scenarioSettingsTables(ModelType type);

// A command-line override "path@attr=value", e.g.
// "control/leg_placement/vbla@mu=0.3" (path relative to <scenario>).
struct Override {
  std::string path;
  std::string attribute;
  std::string value;
  std::string text;    // as written, for messages
  std::string origin;  // where it came from when not the command line ("file:12: <set>")
};
Override parseOverride(const std::string& text);  // throws ScenarioError

// The declaration an override path points at in a model of this type
// ("control/leg_placement/vbla@mu", "model/trunk@mass", "initial/apex@vx" or "apex@vx",
// "simulate@accuracy", "analysis/robustness@vx"); nullopt for an attribute
// that is not declared as a number.
std::optional<ParamSpec> declarationAt(const std::string& path, ModelType type);

// The bytes of a scenario file: only a regular file (not a FIFO, which would
// block, nor a device such as /dev/zero, which never ends) of at most
// kMaxScenarioBytes. Throws ScenarioError naming the path.
std::string readScenarioBytes(const std::string& path);

// Reads, applies the overrides to the document, and validates. Throws
// ScenarioError with "file:line: <element> attr: ..." on any problem.
Scenario readScenarioFile(const std::string& path, const std::vector<Override>& overrides = {});
Scenario readScenarioText(const std::string& xml, const std::string& name_for_messages,
                          const std::vector<Override>& overrides = {});

}  // namespace vppsim
