// Linearisation of the VPPC-FP apex map and the LQR gain; see lqr_design.h.
#include "analysis/lqr_design.h"

#include <algorithm>
#include <cmath>

#include "analysis/stability.h"
#include "controllers/vpp_adaptation.h"

namespace vppsim {

Eigen::VectorXd defaultLqrWeights(const ApexLayout& layout) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(layout.size() - 1));
  if (layout.phi_leg < 0)
    w << 8, 1, 1;
  else
    w << 0, 8, 1, 0, 1;
  return w;
}

LqrDesignSettings lqrDesignSettings(const LawSelection& lqr) {
  LqrDesignSettings s;
  const std::vector<double>& w = lqr.params.list("weights");
  if (!w.empty())
    s.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  if (lqr.params.count("r")) s.r = lqr.params.at("r");
  if (lqr.params.count("design_accuracy")) s.accuracy = lqr.params.at("design_accuracy");
  return s;
}

LqrDesign designLqr(const ModelParams& model, const ControlSelection& control, const Eigen::VectorXd& start,
                    const LqrDesignSettings& settings) {
  LqrDesign d;
  ControlSelection fp = control;
  fp[Slot::VppAdaptation] = {"fixed", {}};
  Hopper hopper(model, fp);
  ApexMapSettings map_settings;
  map_settings.accuracy = settings.accuracy;
  const ApexMap map(hopper, map_settings);
  const ApexLayout& layout = map.layout();
  const int y = layout.y;

  for (int i = 0; i < static_cast<int>(layout.size()); ++i)
    if (i != y) {
      d.states.push_back(i);
      d.state_names.push_back(layout.names[static_cast<std::size_t>(i)]);
    }
  const Eigen::Index m = static_cast<Eigen::Index>(d.states.size());
  const Eigen::VectorXd w = settings.weights.size() ? settings.weights : defaultLqrWeights(layout);
  if (w.size() != m) {
    d.failure = "<lqr> weights: need " + std::to_string(m) + " values (one per state " +
                LqrVpp::controlledStates(layout) + "), got " + std::to_string(w.size());
    return d;
  }

  StabilitySettings stability;
  stability.newton = settings.newton;
  const StabilityResult s = analyseStability(map, start, stability);
  if (!s.ok) {
    d.failure = "linearisation of the VPPC-FP map failed: " + s.failure;
    return d;
  }
  d.fixed_point = s.fixed_point;
  d.residual = s.residual;
  d.A_full = s.jacobian;

  const double gamma_star = hopper.nominalGamma();
  const InputMap with_gamma = [&map](const Eigen::VectorXd& x,
                                     double gamma) -> std::optional<Eigen::VectorXd> {
    const ApexStep step = map.withVppAngle(x, gamma);
    if (!step.ok) return std::nullopt;
    return step.next;
  };
  const std::optional<Eigen::VectorXd> b =
      centralDifferenceInput(with_gamma, d.fixed_point, gamma_star, settings.gamma_step);
  if (!b) {
    d.failure = "B_gamma by central differences failed: a hop with gamma* +- " +
                std::to_string(settings.gamma_step) + " rad did not complete";
    return d;
  }
  d.B_full = *b;

  d.A.resize(m, m);
  d.B.resize(m, 1);
  for (Eigen::Index i = 0; i < m; ++i) {
    d.B(i, 0) = d.B_full[d.states[i]];
    for (Eigen::Index j = 0; j < m; ++j) d.A(i, j) = d.A_full(d.states[i], d.states[j]);
    d.dropped_coupling = std::max(
        {d.dropped_coupling, std::abs(d.A_full(y, d.states[i])), std::abs(d.A_full(d.states[i], y))});
  }
  d.dropped_coupling = std::max(d.dropped_coupling, std::abs(d.B_full[y]));
  d.open_loop = eigenvaluesOf(d.A);

  d.Q = w.asDiagonal();
  d.Q = d.Q.transpose() * d.Q;
  d.R = Eigen::MatrixXd::Constant(1, 1, settings.r);
  d.lqr = solveDiscreteLqr(d.A, d.B, d.Q, d.R);
  if (!d.lqr.converged) {
    d.failure = "discrete LQR did not converge: " + d.lqr.failure;
    return d;
  }
  d.ok = true;
  return d;
}

ControlSelection withDesignedGain(ControlSelection control, const LqrDesign& design) {
  LawSelection& lqr = control.at(Slot::VppAdaptation);
  std::vector<double> gain, reference;
  for (Eigen::Index i = 0; i < design.lqr.K.cols(); ++i) gain.push_back(design.lqr.K(0, i));
  for (int i : design.states) reference.push_back(design.fixed_point[i]);
  lqr.params.lists["gain"] = gain;
  lqr.params.lists["reference"] = reference;
  return control;
}

}  // namespace vppsim
