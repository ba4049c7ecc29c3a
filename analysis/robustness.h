// Robustness evaluation of [P1] section 2.5: the largest perturbation of one
// apex-state component from which the closed loop recovers, found on a given
// apex return map S_{k+1} = F(S_k) ([P1] section 2.2.2, eq. (1) state).
//
// Definition 1 ("100-step convergence condition"): a start converges if the
// map moves every state into the neighbourhood A_n of the fixed point within
// `horizon` hops and keeps it there afterward. The tolerable amounts:
//   Delta xdot_max:   largest xdot_0 with IC = [xdot_0, 90deg, 0] converging;
//   Delta phi_max:    largest Delta phi_0 = |phi_0 - 90deg| with IC =
//                     [0, phi_0, 0] converging and |phi - 90deg| brought
//                     below Delta phi_0 / 10 within the horizon;
//   Delta phidot_max: largest phidot_0 with IC = [0, 90deg, phidot_0]
//                     converging and |phidot| brought below 5 deg/s;
// each capped at 6 m/s, 90 deg, 230 deg/s.
//
// Values are SI and radians (docs/conventions.md); reasons print angles in
// degrees. Choices where [P1] leaves room:
// - "Keep them there afterward" cannot be checked forever. A probe that is
//   inside the region at hop `horizon` is followed for `hold_hops` more hops
//   and must stay inside at every one of them, unless it is settled first:
//   then it stops early as converged. Settled means either
//   (a) within settled_fraction of every constrained half-width, which is
//       exact for a contraction (a map whose deviation never grows) and an
//       assumption for any other map (settled_fraction = 0 disables it); or
//   (b) when the map's Jacobian J at S* is given (the stability analysis
//       computes it): the deviation d = S_k - S* and its linearised
//       continuation J d, J^2 d, ... for every hop left up to
//       horizon + hold_hops all lie inside linear_margin (default 0.5) of
//       the region. The linearised map then satisfies the rest of the
//       definition by itself, and half the region is left for what the
//       linearisation misses: the terms of second order in d, which in the
//       regions of [P1] (0.05 m/s, 2 deg, 10 deg/s) are a few per cent of
//       d. It is the check the remaining hops would make, made on J instead
//       of on simulated hops (docs/architecture.md, "Studies at scale": stop a probe once
//       provably settled). linear_margin = 0 disables it.
//   Probes at lambda_max 0.93 spend most of their hops shrinking from the
//   region's edge to 1 % of it (63 hops); (b) stops them within a few hops
//   of entering.
// - A probe outside the region at any hop k >= horizon can no longer satisfy
//   Definition 1 (it would enter after the horizon), so it stops there as
//   too slow instead of running on to horizon + hold_hops.
// - The "reduce to less than Delta phi_0 / 10" and "less than 5 deg/s"
//   rules are folded into the region: the phi (phidot) half-width becomes
//   min(A_n, rule), so the reduced bound must also hold afterward. The phi
//   region then depends on the perturbation being tried.
// - The region is the open box |S_i - S*_i| < half_width_i around the given
//   fixed point S*, the absolute values [P1] writes implicitly.
// - The limit search assumes convergence is monotone in the perturbation: a
//   coarse scan upward from 0 finds the first failure, bisection between the
//   last success and it refines the limit. A converging island above the
//   first failure is not looked for.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bodies/units.h"
#include "events/outcome.h"

namespace vppsim {

// One hop of the apex return map S_{k+1} = F(S_k), or a failure.
struct MapStep {
  bool ok = false;
  Eigen::VectorXd next;
  std::optional<Outcome> outcome;  // how the hop failed (fell, no_touchdown, ...) when !ok, if known
  std::string reason;              // human-readable reason when !ok
};
using ReturnMap = std::function<MapStep(const Eigen::VectorXd&)>;

enum class ProbeVerdict { Converged, TooSlow, Failed };
const char* probeVerdictName(ProbeVerdict v);  // "converged", "too_slow", "failed"

// How a component is written in reasons: name, and value * scale in unit
// (angles are radians inside, degrees in text).
struct ComponentLabel {
  std::string name;
  std::string unit;
  double scale = 1;
};

// Definition 1's defaults, shared by ProbeSpec and RobustnessSettings (and
// through RobustnessSettings by the <robustness> attributes): 100 hops as in
// [P1], then a hold of 20 hops, settled within 1 % of the region, and the
// linearised stop inside half of it.
inline constexpr int kDefaultHorizon = 100;
inline constexpr int kDefaultHoldHops = 20;
inline constexpr double kDefaultSettledFraction = 0.01;
inline constexpr double kDefaultLinearMargin = 0.5;

// One perturbed start: fixed point + perturbation in one component, iterated hop by hop.
struct ProbeSpec {
  Eigen::VectorXd fixed_point;
  int component = 0;                 // index of the perturbed component
  double perturbation = 0;           // added to fixed_point[component]
  Eigen::VectorXd half_widths;       // region |S_i - S*_i| < half_widths[i]; +inf = unconstrained
  int horizon = kDefaultHorizon;     // Definition 1: inside within this many hops...
  int hold_hops = kDefaultHoldHops;  // ...and still inside for this many more hops, unless settled
  // inside settled_fraction * half_widths: settled, stop as converged
  double settled_fraction = kDefaultSettledFraction;
  // The map's Jacobian at fixed_point (empty: not known). With it, a state
  // inside linear_margin * the region whose linearised continuation
  // S* + J^j (S_k - S*) stays inside linear_margin * the region for every
  // remaining hop up to horizon + hold_hops is settled as well (see above).
  Eigen::MatrixXd jacobian;
  double linear_margin = kDefaultLinearMargin;  // in (0, 1]; 0 disables the linearised stop
  std::vector<ComponentLabel> labels;           // optional, one per component; empty: "S[i]", SI
};

struct ProbeResult {
  double perturbation = 0;
  ProbeVerdict verdict = ProbeVerdict::Failed;
  int hops = 0;         // map evaluations, a failing one included
  int entered_at = -1;  // hop index from which the state stayed inside (-1: outside at the end)
  // Failed: the map's failure outcome (NonFinite for a NaN or infinite
  // state), if it gave one; otherwise nullopt.
  std::optional<Outcome> outcome;
  std::string reason;  // empty when converged
};
// The probe's outcome as written in summary.json: the map's failure outcome
// name when there is one, else the verdict's ("converged", "too_slow",
// "failed").
std::string probeOutcomeName(const ProbeResult& r);

// S_0 = fixed point + perturbation; S_k after k hops. Converged at the first
// hop k at which S_k is settled (inside the settled box, every constrained
// component within settled_fraction * half_width, or settled by the
// linearised map as described above), or at hop horizon + hold_hops if
// S_k was inside at every hop from some hop <= horizon on. Too slow at the
// first hop k >= horizon with S_k outside; the reason names the component
// furthest outside relative to its half-width and, if the state had been
// inside before, when it entered and left. Failed when the map fails (its
// outcome and reason are kept) or returns a non-finite state.
// Throws std::invalid_argument for an inconsistent spec, or a map that
// returns a vector of the wrong size.
ProbeResult runProbe(const ReturnMap& map, const ProbeSpec& spec);

struct SearchSettings {
  double cap;        // largest perturbation tried ([P1]: 6 m/s, 90 deg, 230 deg/s)
  double scan_step;  // coarse scan step upward from 0
  double tolerance;  // bisection stops when first failure - last success <= tolerance
};

struct SearchResult {
  double limit = 0;                 // largest perturbation with Converged, found as below
  bool capped = false;              // every probe up to the cap converged
  std::vector<ProbeResult> probes;  // every probe, in the order run
  long long hops = 0;               // sum of the probes' hops: the cost of the search
};

// Called after every probe of a search, for progress displays, with the
// probe and the most probes still to come in this search: while scanning,
// the rest of the scan grid and the bisection of one scan step; once
// bisecting, the rest of the bisection; 0 after the last probe. The
// bisection counts assume exact halving, so rounding can make them one off.
using SearchProbeReport = std::function<void(const ProbeResult& probe, long long probes_left)>;

// Scan p = scan_step, 2 scan_step, ..., cap (the last probe is exactly cap;
// a multiple of scan_step within 1e-9 relative of cap is cap). At the first
// non-converged p_f with last converged p_s (0 if none), bisect between p_s
// and p_f until p_f - p_s <= tolerance; limit = p_s. The probe's result has
// its perturbation field set to the p it was called with.
// (docs/architecture.md, "Studies at scale": coarse scan, then bisection between last
// success and first failure.) The bisection also stops when the midpoint
// rounds onto an end (p_s and p_f adjacent doubles: a tolerance of 1e-300
// never ended). Throws std::invalid_argument unless cap, scan_step and
// tolerance are finite and > 0, and when maxSearchProbes exceeds
// kMaxRobustnessProbes.
SearchResult searchLimit(const std::function<ProbeResult(double)>& probe, const SearchSettings& settings,
                         const SearchProbeReport& after_probe = nullptr);

// The most probes searchLimit runs with these settings: the whole scan grid,
// then the bisection of one scan step. Throws like searchLimit.
long long maxSearchProbes(const SearchSettings& settings);

// The most probes one robustness analysis (the three searches together) may
// need before it starts; searchLimit and analyseRobustness refuse settings
// that could need more, and the scenario reader refuses them when it reads
// <robustness>. The [P1] defaults need 78; the bundled studies use them.
// Every probe is kept in the result (a few hundred bytes each) and runs up
// to horizon + hold hops (about 0.1 s at the defaults), so the budget bounds
// both: at most a few MB, and hours rather than years. A scan step of
// 1e-300 m/s asked for 6e300 probes: 2.8 GB in 25 s, with no end.
constexpr long long kMaxRobustnessProbes = 10000;

// [P1] Definition 1 and the three tolerable amounts, for an apex state with named component indices.
struct ApexComponents {
  int y, phi, vx, phidot;  // indices in the apex vector
};

// Where the robustness analysis stands after a probe, for progress displays.
// The number of probes is not known in advance (a scan, then a bisection),
// so probes_left is an upper bound that shrinks as the searches narrow:
// probes + probes_left <= maxRobustnessProbes(settings), up to the rounding
// noted at SearchProbeReport.
struct RobustnessProgress {
  int search = 0;             // the search running: 0 Delta xdot_max, 1 Delta phi_max, 2 Delta phidot_max
  int probes = 0;             // probes run so far, all searches
  long long hops = 0;         // map evaluations of those probes
  long long probes_left = 0;  // the most probes still to come, all searches
};

struct RobustnessSettings {
  // Neighbourhood A_n of [P1] 2.5 (half-widths, SI): about 1.5 standard
  // deviations of human hopping, apex height tight because height control
  // is dead beat.
  double vx = 0.05;           // m/s
  double y = 0.005;           // m
  double phi = 2 * kDeg;      // rad
  double phidot = 10 * kDeg;  // rad/s
  int horizon = kDefaultHorizon;
  int hold_hops = kDefaultHoldHops;
  double settled_fraction = kDefaultSettledFraction;
  // The apex map's Jacobian at the fixed point, for the linearised settled
  // test of ProbeSpec (empty: that test is off); linear_margin as there.
  Eigen::MatrixXd jacobian;
  double linear_margin = kDefaultLinearMargin;
  // Integration accuracy of the probes' apex map: the default of
  // <robustness accuracy>, which the study passes to the map it builds.
  double accuracy = 1e-8;
  double phi_reduction = 0.1;                 // Delta phi_max: reduce to below Delta phi_0 / 10
  double phidot_final = 5 * kDeg;             // Delta phidot_max: reduce to below 5 deg/s (rad/s)
  SearchSettings vx_search{6.0, 0.25, 0.01};  // m/s
  SearchSettings phi_search{90 * kDeg, 5 * kDeg, 0.5 * kDeg};     // rad
  SearchSettings phidot_search{230 * kDeg, 10 * kDeg, 1 * kDeg};  // rad/s
  // Called after every probe; results do not depend on it (empty: none).
  std::function<void(const RobustnessProgress&)> on_probe;
};

// The most probes analyseRobustness runs: maxSearchProbes of the three searches.
long long maxRobustnessProbes(const RobustnessSettings& settings);

struct RobustnessResult {
  SearchResult dvx, dphi,
      dphidot;  // dvx.limit = Delta xdot_max (m/s), dphi.limit (rad), dphidot.limit (rad/s)
};

// Perturbations are positive (vx0 > 0, phi0 = 90deg + dphi, phidot0 > 0),
// added to the given fixed point. The region for each kind: A_n; for dphi
// additionally |phi - phi*| < min(A_n phi, dphi0 * phi_reduction); for
// dphidot additionally |phidot| < phidot_final. Other components (leg angle
// etc.) are unconstrained. Throws std::invalid_argument for indices out of
// range or repeated, or non-positive widths, and when maxRobustnessProbes
// exceeds kMaxRobustnessProbes (before any probe runs).
RobustnessResult analyseRobustness(const ReturnMap& map, const Eigen::VectorXd& fixed_point,
                                   const ApexComponents& idx, const RobustnessSettings& settings);

}  // namespace vppsim
