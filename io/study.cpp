// One scenario's LQR design, simulation and analyses; see study.h.
#include "io/study.h"

#include <cmath>

namespace vppsim {
namespace {
constexpr double kPi = 3.14159265358979323846;

// The apex map's failure as the robustness search's MapStep.
ReturnMap returnMapOf(const ApexMap& map) {
  return [&map](const Eigen::VectorXd& s) {
    const ApexStep step = map(s);
    MapStep out;
    out.ok = step.ok;
    out.next = step.next;
    if (!step.ok) {
      out.outcome = outcomeName(step.outcome);
      out.reason = step.reason;
    }
    return out;
  };
}
}  // namespace

StudyOptions studyOptionsOf(const Scenario& sc) {
  StudyOptions o;
  o.stability = sc.analysis.stability;
  o.robustness = sc.analysis.robustness;
  o.vpp_estimate = sc.analysis.vpp_estimate;
  return o;
}

std::string StudyRun::outcome() const {
  if (!setup_failure.empty()) return "lqr_design_failed";
  if (!simulated) return "analysed";
  return outcomeName(run.outcome);
}

std::string StudyRun::reason() const {
  if (!setup_failure.empty()) return setup_failure;
  return simulated ? run.reason : "";
}

bool StudyRun::endedNormally() const {
  if (!setup_failure.empty()) return false;
  return !simulated || run.outcome == Outcome::Completed || run.outcome == Outcome::TimeLimit;
}

Eigen::VectorXd nominalFixedPoint(const Scenario& sc) {
  const std::vector<double>& given = sc.analysis.fixed_point;
  if (!given.empty())
    return Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
  double y0 = sc.initial.y;
  const LawChoice& height = sc.control.at(Slot::Height);
  if (height.params.count("apex_height")) y0 = height.params.at("apex_height");
  ApexState upright;
  upright.y = y0;
  upright.phi = kPi / 2;
  return apexVector(upright, apexLayoutOf(sc.model.type));
}

RunSettings runSettingsOf(const Scenario& sc, bool with_trajectory) {
  RunSettings rs;
  rs.hops = sc.simulate.hops;
  rs.max_time = sc.simulate.max_time;
  rs.accuracy = sc.simulate.accuracy;
  rs.integrator = sc.simulate.integrator;
  rs.trajectory_interval = with_trajectory ? sc.output.trajectory_interval : 0.0;
  return rs;
}

RobustnessSettings robustnessSettingsOf(const Scenario& sc) {
  RobustnessSettings r;
  const ParamValues& p = sc.analysis.robustness_params;
  if (p.empty()) return r;
  r.horizon = static_cast<int>(p.at("horizon"));
  r.hold_hops = static_cast<int>(p.at("hold"));
  r.settled_fraction = p.at("settled_fraction");
  r.vx = p.at("neighbourhood_vx");
  r.y = p.at("neighbourhood_y");
  r.phi = p.at("neighbourhood_phi");
  r.phidot = p.at("neighbourhood_phidot");
  r.phi_reduction = p.at("phi_reduction");
  r.phidot_final = p.at("phidot_final");
  r.vx_search = {p.at("vx_cap"), p.at("vx_step"), p.at("vx_tolerance")};
  r.phi_search = {p.at("phi_cap"), p.at("phi_step"), p.at("phi_tolerance")};
  r.phidot_search = {p.at("phidot_cap"), p.at("phidot_step"), p.at("phidot_tolerance")};
  return r;
}

StudyRun runStudy(const Scenario& sc, const StudyOptions& options, const std::string& name) {
  StudyRun out;
  out.name = name.empty() ? sc.name : name;
  out.scenario = sc;
  for (const auto& m : allMetricNames()) out.metrics[m] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd start = nominalFixedPoint(sc);

  ControlSelection control(sc.control.begin(), sc.control.end());
  const LawChoice& adaptation = sc.control.at(Slot::VppAdaptation);
  if (adaptation.name == "lqr" && adaptation.params.list("gain").empty()) {
    out.lqr = designLqr(sc.model, control, start, lqrDesignSettings(adaptation));
    if (!out.lqr->ok) {
      out.setup_failure = out.lqr->failure;
      return out;
    }
    control = withDesignedGain(control, *out.lqr);
    out.scenario.control = {control.begin(), control.end()};
  }

  Hopper hopper(sc.model, control);
  if (options.simulate) {
    out.run = hopper.run(sc.initial, runSettingsOf(sc, options.trajectory));
    out.simulated = true;
    for (const auto& [metric, value] : computeMetrics(out.run)) out.metrics[metric] = value;
  }
  if (options.vpp_estimate && out.simulated) {
    const double t_start = sc.analysis.vpp_skip_hops < static_cast<int>(out.run.apexes.size())
                               ? out.run.apexes[static_cast<std::size_t>(sc.analysis.vpp_skip_hops)].t
                               : out.run.t_end;
    std::vector<GrfSample> samples;
    for (const TrajectorySample& t : out.run.trajectory)
      if (inStance(t.phase) && t.t >= t_start)
        samples.push_back({t.t, t.foot_x, 0.0, t.grf_x, t.grf_y, t.x, t.y, t.phi});
    out.vpp_estimate = estimateVpp(samples, sc.analysis.vpp_min_force);
    if (out.vpp_estimate->ok) {
      out.metrics["vpp.r_vpp"] = out.vpp_estimate->r_vpp;
      out.metrics["vpp.rms_miss"] = out.vpp_estimate->rms_miss;
    }
  }
  if (options.stability) {
    ApexMapSettings ms;
    ms.accuracy = sc.analysis.accuracy;
    const ApexMap map(hopper, ms);
    StabilitySettings ss;
    ss.refine = sc.analysis.refine;
    ss.exclude_neutral = sc.analysis.exclude_neutral;
    const std::vector<std::string>& names = map.layout().names;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == sc.analysis.hold) ss.hold = static_cast<int>(i);
    if (!sc.analysis.steps.empty())
      ss.steps = Eigen::Map<const Eigen::VectorXd>(sc.analysis.steps.data(),
                                                   static_cast<Eigen::Index>(sc.analysis.steps.size()));
    out.stability = analyseStability(map, start, ss);
    if (out.stability->ok) out.metrics["lambda_max"] = out.stability->eigen.lambda_max;
  }
  if (options.robustness) {
    ApexMapSettings ms;
    const ParamValues& p = sc.analysis.robustness_params;
    ms.accuracy = p.count("accuracy") ? p.at("accuracy") : 1e-8;
    const ApexMap map(hopper, ms);
    // Perturb the fixed point the stability analysis found; without one,
    // search it the same way (Newton from the nominal start, at the
    // analysis accuracy) unless the scenario gives S* as exact.
    Eigen::VectorXd fixed_point = start;
    if (out.stability && out.stability->ok) {
      fixed_point = out.stability->fixed_point;
    } else if (sc.analysis.refine) {
      ApexMapSettings fs;
      fs.accuracy = sc.analysis.accuracy;
      const ApexMap fixed_point_map(hopper, fs);
      const FixedPointResult fp = findFixedPoint(vectorMapOf(fixed_point_map), start,
                                                 defaultJacobianSteps(static_cast<std::size_t>(start.size())),
                                                 newtonSettingsFor(fixed_point_map));
      if (fp.converged) fixed_point = fp.x;
    }
    const ApexLayout& layout = map.layout();
    RobustnessSettings settings = robustnessSettingsOf(sc);
    // The Jacobian at the same fixed point lets probes stop once the
    // linearised map settles them (analysis/robustness.h, rule (b)).
    if (out.stability && out.stability->ok) settings.jacobian = out.stability->jacobian;
    out.robustness = analyseRobustness(returnMapOf(map), fixed_point,
                                       {layout.y, layout.phi, layout.vx, layout.phidot}, settings);
    out.metrics["dvx_max"] = out.robustness->dvx.limit;
    out.metrics["dphi_max"] = out.robustness->dphi.limit;
    out.metrics["dphidot_max"] = out.robustness->dphidot.limit;
  }
  return out;
}

std::vector<StudyRun> runScenario(const Scenario& sc, const StudyOptions& options) {
  std::vector<StudyRun> runs;
  if (sc.variants.empty()) {
    runs.push_back(runStudy(sc, options));
    return runs;
  }
  for (const Variant& v : sc.variants) runs.push_back(runStudy(v.scenario, options, v.name));
  return runs;
}

}  // namespace vppsim
