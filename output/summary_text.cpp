// The console summary of a run or a comparison (output/results.h
// summaryText): outcome, hops, first and last apex, settling times and the
// analyses, a few lines per run.
#include "output/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "bodies/units.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {

// Console numbers: 6 significant digits (text_rules.h), never float noise.
std::string num(double v) { return formatForPeople(v); }
constexpr double kInf = std::numeric_limits<double>::infinity();

// An apex vector with its component names and units, angles in degrees.
std::string apexText(const std::vector<std::string>& names, const Eigen::VectorXd& x) {
  std::ostringstream os;
  for (std::size_t i = 0; i < names.size() && static_cast<Eigen::Index>(i) < x.size(); ++i) {
    const std::string& n = names[i];
    const bool angle = n == "phi" || n == "phi_leg", rate = n == "phidot" || n == "phi_leg_rate";
    const double v = x[static_cast<Eigen::Index>(i)] * (angle || rate ? 180 / kPi : 1.0);
    char part[80];
    std::snprintf(part, sizeof part, "%s%s %.6g %s", i ? ", " : "", n.c_str(), v,
                  angle      ? "deg"
                  : rate     ? "deg/s"
                  : n == "y" ? "m"
                             : "m/s");
    os << part;
  }
  return os.str();
}

// What settling is measured against, with the reference's values when it
// is the gait's own fixed point.
std::string referenceText(const SettlingReference& ref) {
  std::string text = ref.description();
  if (ref.own_fixed_point && ref.failure.empty())
    text += " (trunk angle " + num(ref.point.phi * 180 / kPi) + " deg, vx " + num(ref.point.vx) +
            " m/s, trunk rate " + num(ref.point.phidot * 180 / kPi) + " deg/s)";
  return text;
}

// "trunk angle 105.733 s, vx: no settling time (starts at the reference),
// ...", or one reason for all when they share it (a run that fell).
std::string settleTimesText(const Settling& settling) {
  bool same = !settling.times.empty();
  for (const auto& [signal, time] : settling.times)
    same = same && !time.defined() && time.reason == settling.times.front().second.reason;
  if (same) return "no settling times (" + settling.times.front().second.reason + ")";
  std::string text;
  for (const auto& [signal, time] : settling.times) {
    std::string name = settlingSignalName(signal);
    std::replace(name.begin(), name.end(), '_', ' ');
    text +=
        (text.empty() ? "" : ", ") + name +
        (time.defined() ? " " + formatSeconds(time.t) + " s" : ": no settling time (" + time.reason + ")");
  }
  return text;
}

// The gain of a successful LQR design and the closed loop's lambda_max.
void lqrText(std::ostringstream& os, const LqrDesign& lqr) {
  const Eigen::MatrixXd& K = lqr.lqr.K;
  // The design's name, in the 10 columns of the summary's labels.
  os << lqr.summary_key << std::string(lqr.summary_key.size() < 10 ? 10 - lqr.summary_key.size() : 1, ' ')
     << "K = [";
  for (Eigen::Index i = 0; i < K.cols(); ++i) {
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", K(0, i));
    os << (i ? ", " : "") << value;
  }
  std::string states;
  for (const auto& n : lqr.state_names) states += (states.empty() ? "" : ", ") + n;
  char tail[120];
  std::snprintf(tail, sizeof tail, "] on [%s], closed-loop lambda_max %.4f\n", states.c_str(),
                lqr.lqr.closed_loop.lambda_max);
  os << tail;
}

// The first and last apex, angles in degrees; XTSLIP adds the leg's apex
// angle and rate (bodies/apex_layout.h phi_leg, phi_leg_rate).
std::string apexTable(const ApexState& a, const ApexState& f, bool leg_columns) {
  std::string text = leg_columns
                         ? "apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]  phi_leg [deg]  "
                           "phi_leg_rate [deg/s]\n"
                         : "apex      y [m]      phi [deg]   vx [m/s]    phidot [deg/s]\n";
  for (const auto& [label, s] : {std::pair{"first", &a}, std::pair{"last", &f}}) {
    char line[200];
    if (leg_columns)
      std::snprintf(line, sizeof line, "  %-7s %-10.5f %-11.4f %-11.5f %-15.4f %-14.4f %.4f\n", label, s->y,
                    s->phi * 180 / kPi, s->vx, s->phidot * 180 / kPi, s->phi_leg * 180 / kPi,
                    s->phi_leg_rate * 180 / kPi);
    else
      std::snprintf(line, sizeof line, "  %-7s %-10.5f %-11.4f %-11.5f %-11.4f\n", label, s->y,
                    s->phi * 180 / kPi, s->vx, s->phidot * 180 / kPi);
    text += line;
  }
  return text;
}

// Hops, the first and last apex and the settling times of a simulated run.
void simulationText(std::ostringstream& os, const StudyRun& run) {
  const Metrics& m = run.metrics;
  const RunResult& r = run.run;
  const int hops = static_cast<int>(m.at("hops"));
  os << "hops      " << hops << " in " << num(r.t_end) << " s";
  if (hops > 0) os << ", " << num(m.at("steps_per_hop")) << " integration steps per hop";
  os << "\n";
  if (!r.apexes.empty()) {
    const std::string line = apexTable(r.apexes.front().state, r.apexes.back().state,
                                       run.scenario.model.type == ModelType::Xtslip);
    os << line;
  }
  os << "settling  5 % of the initial deviation, at apexes, against " << referenceText(run.settling.reference)
     << "\n          " << settleTimesText(run.settling) << "\n";
}

// The results of the analyses the scenario asked for.
void analysesText(std::ostringstream& os, const StudyRun& run) {
  if (run.stability) {
    if (run.stability->ok)
      os << "stability lambda_max " << num(run.stability->eigen.lambda_max) << " ("
         << (run.stability->eigen.lambda_max < 1 ? "asymptotically stable" : "not asymptotically stable")
         << "), fixed point residual " << num(run.stability->residual)
         << (std::isnan(run.stability->noise_floor)
                 ? std::string()
                 : " (at the map's noise floor " + num(run.stability->noise_floor) + ")")
         << "\n"
         << "          at S* = " << apexText(run.stability->components, run.stability->fixed_point) << "\n";
    else
      os << "stability failed: " << run.stability->failure << "\n";
  }
  if (run.vpp_estimate) {
    const VppEstimate& v = *run.vpp_estimate;
    char line[220];
    if (v.ok)
      std::snprintf(line, sizeof line,
                    "vpp       r_VPP %.4f m (along the trunk %.4f m, across %.4f m), GRF lines miss it "
                    "by %.2g m RMS, %.2g m at most, %zu samples\n",
                    v.r_vpp, v.along, v.across, v.rms_miss, v.max_miss, v.samples);
    else
      std::snprintf(line, sizeof line, "vpp       no estimate: %s\n", v.failure.c_str());
    os << line;
  }
  if (run.robustness) {
    const RobustnessResult& r = *run.robustness;
    char line[200];
    std::snprintf(
        line, sizeof line, "robust    dvx_max %.3g m/s%s, dphi_max %.3g deg%s, dphidot_max %.3g deg/s%s\n",
        r.dvx.limit, r.dvx.capped ? " (cap)" : "", r.dphi.limit * 180 / kPi, r.dphi.capped ? " (cap)" : "",
        r.dphidot.limit * 180 / kPi, r.dphidot.capped ? " (cap)" : "");
    os << line;
  }
}

// Each claim, whether it holds, and each condition's value against its test.
void claimsText(std::ostringstream& os, const StudyRun& run) {
  std::size_t held = 0;
  for (std::size_t k = 0; k < run.claims.size(); ++k) {
    const ClaimResult& r = run.claims[k];
    held += r.holds ? 1 : 0;
    os << "claim     " << r.name << ": " << (r.holds ? "holds" : "does not hold") << "\n          ";
    for (std::size_t c = 0; c < r.conditions.size(); ++c) {
      const ClaimCondition& spec = run.scenario.claims[k].conditions[c];
      os << (c ? ", " : "") << r.conditions[c].name << " " << num(r.conditions[c].value);
      if (spec.at_least > -kInf && spec.at_most < kInf)
        os << " (in " << num(spec.at_least) << ".." << num(spec.at_most) << ")";
      else if (spec.at_least > -kInf)
        os << " (>= " << num(spec.at_least) << ")";
      else if (spec.at_most < kInf)
        os << " (<= " << num(spec.at_most) << ")";
      if (spec.tested() && !r.conditions[c].holds) os << " fails";
    }
    os << "\n";
  }
  if (!run.claims.empty()) os << "claims    " << held << " of " << run.claims.size() << " hold\n";
}

void runText(std::ostringstream& os, const StudyRun& run) {
  os << "outcome   " << run.outcome() << (run.reason().empty() ? "" : " (" + run.reason() + ")") << "\n";
  if (run.lqr && run.lqr->ok) lqrText(os, *run.lqr);
  if (run.simulated) simulationText(os, run);
  analysesText(os, run);
  claimsText(os, run);
}
}  // namespace

std::string summaryText(const Scenario& sc, const std::vector<StudyRun>& runs) {
  std::ostringstream os;
  os.precision(6);
  os << "scenario  " << sc.name << (sc.description.empty() ? "" : " — " + sc.description) << "\n";
  if (sc.variants.empty()) {
    runText(os, runs.front());
    return os.str();
  }
  for (const StudyRun& run : runs) {
    os << "\n[" << run.name << "]\n";
    runText(os, run);
  }
  return os.str();
}

}  // namespace vppsim
