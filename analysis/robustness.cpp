// Robustness evaluation of [P1] section 2.5 (Definition 1 and the tolerable
// perturbations): probe loop, limit search, and the three TSLIP/XTSLIP
// perturbation kinds, and the probe counts reported to progress displays.
// See robustness.h for the semantics and the choices.
#include "analysis/robustness.h"
#include "bodies/units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vppsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool constrained(double half_width) { return std::isfinite(half_width); }

bool insideBox(const Eigen::VectorXd& s, const ProbeSpec& spec, double fraction) {
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double w = spec.half_widths[i];
    if (constrained(w) && !(std::fabs(s[i] - spec.fixed_point[i]) < fraction * w)) return false;
  }
  return true;
}

// (b) of the settled rule in robustness.h: S_k and its linearised
// continuation up to hop last_hop stay inside linear_margin of the region.
bool settledByLinearisedMap(const Eigen::VectorXd& s, const ProbeSpec& spec, int hops_left) {
  if (spec.jacobian.size() == 0 || spec.linear_margin <= 0) return false;
  Eigen::VectorXd d = s - spec.fixed_point;
  const auto inside = [&](const Eigen::VectorXd& dev) {
    for (Eigen::Index i = 0; i < dev.size(); ++i) {
      const double w = spec.half_widths[i];
      if (constrained(w) && !(std::fabs(dev[i]) < spec.linear_margin * w)) return false;
    }
    return true;
  };
  if (!inside(d)) return false;
  for (int j = 0; j < hops_left; ++j) {
    d = spec.jacobian * d;
    if (!inside(d)) return false;
  }
  return true;
}

std::string componentText(const ProbeSpec& spec, Eigen::Index i) {
  if (spec.labels.empty()) return "S[" + std::to_string(i) + "]";
  return spec.labels[static_cast<std::size_t>(i)].name;
}

std::string valueText(const ProbeSpec& spec, Eigen::Index i, double v) {
  std::ostringstream out;
  out.precision(4);
  if (spec.labels.empty()) {
    out << v;
  } else {
    const ComponentLabel& l = spec.labels[static_cast<std::size_t>(i)];
    out << v * l.scale;
    if (!l.unit.empty()) out << ' ' << l.unit;
  }
  return out.str();
}

// The constrained component furthest outside relative to its half-width.
std::string worstViolation(const Eigen::VectorXd& s, const ProbeSpec& spec) {
  Eigen::Index worst = -1;
  double worst_ratio = -1;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double w = spec.half_widths[i];
    if (!constrained(w)) continue;
    const double ratio = std::fabs(s[i] - spec.fixed_point[i]) / w;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = i;
    }
  }
  const double dev = std::fabs(s[worst] - spec.fixed_point[worst]);
  return componentText(spec, worst) + ": |deviation| " + valueText(spec, worst, dev) +
         " >= " + valueText(spec, worst, spec.half_widths[worst]);
}

void validate(const ProbeSpec& spec) {
  const Eigen::Index n = spec.fixed_point.size();
  if (n == 0) throw std::invalid_argument("runProbe: empty fixed point");
  if (!spec.fixed_point.allFinite()) throw std::invalid_argument("runProbe: non-finite fixed point");
  if (spec.component < 0 || spec.component >= n)
    throw std::invalid_argument("runProbe: component " + std::to_string(spec.component) +
                                " out of range for a " + std::to_string(n) + "-D state");
  if (!std::isfinite(spec.perturbation)) throw std::invalid_argument("runProbe: non-finite perturbation");
  if (spec.half_widths.size() != n)
    throw std::invalid_argument("runProbe: " + std::to_string(spec.half_widths.size()) +
                                " half-widths for a " + std::to_string(n) + "-D state");
  bool any = false;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = spec.half_widths[i];
    if (!(w > 0))  // also rejects NaN
      throw std::invalid_argument("runProbe: half-width " + std::to_string(i) + " is " + std::to_string(w) +
                                  "; must be > 0 or +inf");
    any = any || constrained(w);
  }
  if (!any) throw std::invalid_argument("runProbe: every half-width is +inf; the region constrains nothing");
  if (spec.horizon < 0 || spec.hold_hops < 0 ||
      spec.horizon > std::numeric_limits<int>::max() - spec.hold_hops)
    throw std::invalid_argument("runProbe: horizon " + std::to_string(spec.horizon) + " and hold_hops " +
                                std::to_string(spec.hold_hops) + " must be >= 0 with a representable sum");
  if (!(spec.settled_fraction >= 0 && spec.settled_fraction < 1))
    throw std::invalid_argument("runProbe: settled_fraction " + std::to_string(spec.settled_fraction) +
                                " not in [0, 1)");
  if (spec.jacobian.size() != 0 &&
      (spec.jacobian.rows() != n || spec.jacobian.cols() != n || !spec.jacobian.allFinite()))
    throw std::invalid_argument("runProbe: the Jacobian must be a finite " + std::to_string(n) + " x " +
                                std::to_string(n) + " matrix, got " + std::to_string(spec.jacobian.rows()) +
                                " x " + std::to_string(spec.jacobian.cols()));
  if (!(spec.linear_margin >= 0 && spec.linear_margin <= 1))
    throw std::invalid_argument("runProbe: linear_margin " + std::to_string(spec.linear_margin) +
                                " not in [0, 1]");
  if (!spec.labels.empty() && static_cast<Eigen::Index>(spec.labels.size()) != n)
    throw std::invalid_argument("runProbe: " + std::to_string(spec.labels.size()) + " labels for a " +
                                std::to_string(n) + "-D state");
}

void validate(const SearchSettings& s, const char* what) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(s.cap) || !positive(s.scan_step) || !positive(s.tolerance)) {
    std::ostringstream out;
    out << what << ": cap " << s.cap << ", scan_step " << s.scan_step << ", tolerance " << s.tolerance
        << " must all be finite and > 0";
    throw std::invalid_argument(out.str());
  }
}

void checkBudget(long long most_probes, const char* what) {
  if (most_probes > kMaxRobustnessProbes)
    throw std::invalid_argument(std::string(what) + ": the settings could need " +
                                std::to_string(most_probes) + " probes, more than the budget of " +
                                std::to_string(kMaxRobustnessProbes) +
                                "; use a larger scan step or tolerance");
}

// The scan grid's last point: p = i scan_step is the cap from within 1e-9
// relative below it on (the same test as searchLimit's scan).
bool reachesCap(long long i, const SearchSettings& s) {
  return static_cast<double>(i) * s.scan_step >= s.cap * (1 - 1e-9);
}

long long scanPoints(const SearchSettings& s) {
  const double estimate = std::ceil(s.cap * (1 - 1e-9) / s.scan_step);
  if (estimate > 1e15) return static_cast<long long>(1e15);  // a scan nobody waits for
  long long n = std::max(1LL, static_cast<long long>(estimate));
  while (n > 1 && reachesCap(n - 1, s)) --n;
  while (!reachesCap(n, s)) ++n;
  return n;
}

// Bisection probes that shrink an interval of this width to <= tolerance,
// halving exactly.
long long bisectionProbes(double width, double tolerance) {
  long long n = 0;
  for (; width > tolerance; width *= 0.5) ++n;
  return n;
}

}  // namespace

// The one name table of ProbeVerdict.
constexpr std::pair<ProbeVerdict, const char*> kProbeVerdictNames[] = {
    {ProbeVerdict::Converged, "converged"},
    {ProbeVerdict::TooSlow, "too_slow"},
    {ProbeVerdict::Failed, "failed"},
};

const char* probeVerdictName(ProbeVerdict v) {
  for (const auto& [verdict, name] : kProbeVerdictNames)
    if (verdict == v) return name;
  return "?";
}

std::string probeOutcomeName(const ProbeResult& r) {
  return r.outcome ? outcomeName(*r.outcome) : probeVerdictName(r.verdict);
}

ProbeResult runProbe(const ReturnMap& map, const ProbeSpec& spec) {
  validate(spec);
  ProbeResult r;
  r.perturbation = spec.perturbation;
  const int last_hop = spec.horizon + spec.hold_hops;

  Eigen::VectorXd s = spec.fixed_point;
  s[spec.component] += spec.perturbation;
  int stint_start = -1;  // the last stay inside that ended, for the reason
  int stint_exit = -1;
  for (int k = 0;; ++k) {
    // s is S_k; k hops have been simulated.
    const bool in = insideBox(s, spec, 1.0);
    if (in && r.entered_at < 0) {
      r.entered_at = k;
    } else if (!in && r.entered_at >= 0) {
      stint_start = r.entered_at;
      stint_exit = k;
      r.entered_at = -1;
    }
    // Inside at hop k >= horizon means inside at every hop since one <=
    // horizon (an earlier exit after the horizon would have stopped the
    // loop), so both endings below satisfy Definition 1.
    if (in && (insideBox(s, spec, spec.settled_fraction) || k == last_hop ||
               settledByLinearisedMap(s, spec, last_hop - k))) {
      r.verdict = ProbeVerdict::Converged;
      return r;
    }
    if (!in && k >= spec.horizon) {
      r.verdict = ProbeVerdict::TooSlow;
      std::ostringstream why;
      if (stint_exit >= 0)
        why << "inside from hop " << stint_start << ", left the region at hop " << stint_exit << "; ";
      why << "outside at hop " << k << " (horizon " << spec.horizon << "): " << worstViolation(s, spec);
      r.reason = why.str();
      return r;
    }

    MapStep step = map(s);
    r.hops = k + 1;
    if (!step.ok) {
      r.verdict = ProbeVerdict::Failed;
      r.outcome = step.outcome;
      r.reason = "hop " + std::to_string(k + 1) + ": " + step.reason;
      return r;
    }
    if (step.next.size() != s.size())
      throw std::invalid_argument("runProbe: the return map returned a " + std::to_string(step.next.size()) +
                                  "-D state for a " + std::to_string(s.size()) + "-D one");
    if (!step.next.allFinite()) {
      r.verdict = ProbeVerdict::Failed;
      r.outcome = Outcome::NonFinite;
      r.reason = "hop " + std::to_string(k + 1) + ": the return map produced a non-finite state";
      return r;
    }
    s = std::move(step.next);
  }
}

long long maxSearchProbes(const SearchSettings& settings) {
  validate(settings, "maxSearchProbes");
  return scanPoints(settings) + bisectionProbes(settings.scan_step, settings.tolerance);
}

SearchResult searchLimit(const std::function<ProbeResult(double)>& probe, const SearchSettings& settings,
                         const SearchProbeReport& after_probe) {
  validate(settings, "searchLimit");
  checkBudget(maxSearchProbes(settings), "searchLimit");
  SearchResult out;
  const long long scan_points = scanPoints(settings);
  const long long step_bisection = bisectionProbes(settings.scan_step, settings.tolerance);
  const auto report = [&](long long probes_left) {
    if (after_probe) after_probe(out.probes.back(), std::max(0LL, probes_left));
  };
  const auto run = [&](double p) {
    ProbeResult r = probe(p);
    r.perturbation = p;
    out.hops += r.hops;
    const bool ok = r.verdict == ProbeVerdict::Converged;
    out.probes.push_back(std::move(r));
    return ok;
  };

  // Coarse scan. p = i * scan_step, not a running sum, so that the grid has
  // no accumulated rounding; a grid point within rounding of the cap is the cap.
  double p_s = 0;
  double p_f = kInf;
  for (long i = 1; !std::isfinite(p_f); ++i) {
    const bool last = reachesCap(i, settings);
    const double p = last ? settings.cap : static_cast<double>(i) * settings.scan_step;
    if (run(p)) {
      p_s = p;
      if (last) {
        out.limit = p_s;
        out.capped = true;
        report(0);
        return out;
      }
      report(scan_points - i + step_bisection);
    } else {
      p_f = p;
      report(bisectionProbes(p_f - p_s, settings.tolerance));
    }
  }

  // Bisection keeps p_s converged and p_f not, down to the resolution of p.
  while (p_f - p_s > settings.tolerance) {
    const double mid = 0.5 * (p_s + p_f);
    if (mid <= p_s || mid >= p_f) break;
    if (run(mid))
      p_s = mid;
    else
      p_f = mid;
    report(bisectionProbes(p_f - p_s, settings.tolerance));
  }
  out.limit = p_s;
  return out;
}

namespace {
void validateRobustness(const ApexComponents& idx, const RobustnessSettings& settings, int n) {
  const int indices[] = {idx.y, idx.phi, idx.vx, idx.phidot};
  for (int a = 0; a < 4; ++a) {
    if (indices[a] < 0 || indices[a] >= n)
      throw std::invalid_argument("analyseRobustness: component index " + std::to_string(indices[a]) +
                                  " out of range for a " + std::to_string(n) + "-D apex state");
    for (int b = 0; b < a; ++b)
      if (indices[a] == indices[b])
        throw std::invalid_argument("analyseRobustness: component index " + std::to_string(indices[a]) +
                                    " used twice");
  }
  const double widths[] = {settings.y,      settings.phi,           settings.vx,
                           settings.phidot, settings.phi_reduction, settings.phidot_final};
  for (double w : widths)
    if (!(std::isfinite(w) && w > 0))
      throw std::invalid_argument(
          "analyseRobustness: neighbourhood widths, phi_reduction and phidot_final "
          "must be finite and > 0");
  validate(settings.vx_search, "analyseRobustness vx_search");
  validate(settings.phi_search, "analyseRobustness phi_search");
  validate(settings.phidot_search, "analyseRobustness phidot_search");
  checkBudget(maxRobustnessProbes(settings), "analyseRobustness");
}

// The probe the three searches start from: the region A_n around the fixed
// point, the horizon and the settled rules, and the components' labels.
ProbeSpec baseProbe(const Eigen::VectorXd& fixed_point, const ApexComponents& idx,
                    const RobustnessSettings& settings) {
  const int n = static_cast<int>(fixed_point.size());
  ProbeSpec base;
  base.fixed_point = fixed_point;
  base.half_widths = Eigen::VectorXd::Constant(n, kInf);
  base.half_widths[idx.y] = settings.y;
  base.half_widths[idx.phi] = settings.phi;
  base.half_widths[idx.vx] = settings.vx;
  base.half_widths[idx.phidot] = settings.phidot;
  base.horizon = settings.horizon;
  base.hold_hops = settings.hold_hops;
  base.settled_fraction = settings.settled_fraction;
  base.jacobian = settings.jacobian;
  base.linear_margin = settings.linear_margin;
  base.labels.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    base.labels[static_cast<std::size_t>(i)] = {"S[" + std::to_string(i) + "]", "", 1};
  base.labels[static_cast<std::size_t>(idx.y)] = {"y", "m", 1};
  base.labels[static_cast<std::size_t>(idx.phi)] = {"phi", "deg", kRadToDeg};
  base.labels[static_cast<std::size_t>(idx.vx)] = {"vx", "m/s", 1};
  base.labels[static_cast<std::size_t>(idx.phidot)] = {"phidot", "deg/s", kRadToDeg};
  return base;
}

// Progress across the three searches: the searches still to come can need
// at most their maxima.
class ProbeReporter {
 public:
  explicit ProbeReporter(const RobustnessSettings& settings) : settings_(settings) {}

  // The report of search 0 (vx), 1 (phi) or 2 (phidot); null without on_probe.
  SearchProbeReport forSearch(int search) {
    if (!settings_.on_probe) return nullptr;
    long long later_maxima = 0;
    if (search < 1) later_maxima += maxSearchProbes(settings_.phi_search);
    if (search < 2) later_maxima += maxSearchProbes(settings_.phidot_search);
    return [this, search, later_maxima](const ProbeResult& probe, long long probes_left) {
      progress_.search = search;
      ++progress_.probes;
      progress_.hops += probe.hops;
      progress_.probes_left = probes_left + later_maxima;
      settings_.on_probe(progress_);
    };
  }

 private:
  const RobustnessSettings& settings_;
  RobustnessProgress progress_;
};

// Delta xdot_max: IC = [xdot_0, 90deg, 0], region A_n.
SearchResult searchVx(const ReturnMap& map, const ProbeSpec& base, const ApexComponents& idx,
                      const RobustnessSettings& settings, ProbeReporter& reporter) {
  ProbeSpec vx = base;
  vx.component = idx.vx;
  return searchLimit(
      [&](double p) {
        vx.perturbation = p;
        return runProbe(map, vx);
      },
      settings.vx_search, reporter.forSearch(0));
}

// Delta phi_max: IC = [0, 90deg + dphi_0, 0], and |phi - phi*| must fall
// below dphi_0 / 10, so the region depends on the perturbation tried.
SearchResult searchPhi(const ReturnMap& map, const ProbeSpec& base, const ApexComponents& idx,
                       const RobustnessSettings& settings, ProbeReporter& reporter) {
  ProbeSpec phi = base;
  phi.component = idx.phi;
  return searchLimit(
      [&](double p) {
        phi.perturbation = p;
        phi.half_widths[idx.phi] = std::min(settings.phi, p * settings.phi_reduction);
        return runProbe(map, phi);
      },
      settings.phi_search, reporter.forSearch(1));
}

// Delta phidot_max: IC = [0, 90deg, phidot_0], |phidot| below 5 deg/s.
SearchResult searchPhidot(const ReturnMap& map, const ProbeSpec& base, const ApexComponents& idx,
                          const RobustnessSettings& settings, ProbeReporter& reporter) {
  ProbeSpec phidot = base;
  phidot.component = idx.phidot;
  phidot.half_widths[idx.phidot] = std::min(settings.phidot, settings.phidot_final);
  return searchLimit(
      [&](double p) {
        phidot.perturbation = p;
        return runProbe(map, phidot);
      },
      settings.phidot_search, reporter.forSearch(2));
}
}  // namespace

RobustnessResult analyseRobustness(const ReturnMap& map, const Eigen::VectorXd& fixed_point,
                                   const ApexComponents& idx, const RobustnessSettings& settings) {
  validateRobustness(idx, settings, static_cast<int>(fixed_point.size()));
  const ProbeSpec base = baseProbe(fixed_point, idx, settings);
  ProbeReporter reporter(settings);
  RobustnessResult result;
  result.dvx = searchVx(map, base, idx, settings, reporter);
  result.dphi = searchPhi(map, base, idx, settings, reporter);
  result.dphidot = searchPhidot(map, base, idx, settings, reporter);
  return result;
}

long long maxRobustnessProbes(const RobustnessSettings& settings) {
  return maxSearchProbes(settings.vx_search) + maxSearchProbes(settings.phi_search) +
         maxSearchProbes(settings.phidot_search);
}

}  // namespace vppsim
