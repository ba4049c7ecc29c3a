// Linearisation of the VPPC-FP apex map and the LQR gain; see lqr_design.h.
#include "analysis/lqr_design.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "analysis/stability.h"
#include "controllers/vpp_adaptation.h"

namespace vppsim {

namespace {
// The slot of control whose law has a design step; nullopt for none.
std::optional<Slot> designedSlot(const ControlSelection& control) {
  for (const auto& [slot, law] : control) {
    const LawEntry* entry = findLaw(slot, law.name);
    if (entry && entry->design) return slot;
  }
  return std::nullopt;
}

const LinearDesign& designOf(const ControlSelection& control, Slot slot) {
  return *findLaw(slot, control.at(slot).name)->design;
}

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
// B_gamma = dF/dgamma at the fixed point by central differences; false,
// with the failure, when a hop did not complete.
bool inputColumn(const ApexMap& map, double gamma_star, double gamma_step, LqrDesign& d) {
  const InputMap with_gamma = [&map](const Eigen::VectorXd& x,
                                     double gamma) -> std::optional<Eigen::VectorXd> {
    const ApexStep step = map.withVppAngle(x, gamma);
    if (!step.ok) return std::nullopt;
    return step.next;
  };
  const std::optional<Eigen::VectorXd> b =
      centralDifferenceInput(with_gamma, d.fixed_point, gamma_star, gamma_step);
  if (!b) {
    d.failure = "B_gamma by central differences failed: a hop with gamma* +- " + std::to_string(gamma_step) +
                " rad did not complete";
    return false;
  }
  d.B_full = *b;
  return true;
}

// A and B of eq. 9 over the states X (the height y dropped, eq. 7), the
// largest dropped coupling, and eig(A).
void reduceToX(int y, LqrDesign& d) {
  const Eigen::Index m = static_cast<Eigen::Index>(d.states.size());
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
}
}  // namespace

Eigen::VectorXd defaultLqrWeights(const ApexLayout& layout) { return toVector(lqrDefaultWeights(layout)); }

std::optional<Slot> designStepSlot(const ControlSelection& control) {
  const std::optional<Slot> slot = designedSlot(control);
  if (slot && designOf(control, *slot).needed(control.at(*slot).params)) return slot;
  return std::nullopt;
}

const LinearDesign* linearDesignOf(const LawSelection& law, Slot slot) {
  const LawEntry* entry = findLaw(slot, law.name);
  return entry && entry->design ? &*entry->design : nullptr;
}

LqrDesignSettings lqrDesignSettings(const LawSelection& law) {
  LqrDesignSettings s;
  const LinearDesign* design = linearDesignOf(law, Slot::VppAdaptation);
  if (!design) return s;
  // r and the accuracy do not depend on the model; the weights do, and
  // designLqr asks for them with the model's layout.
  const ModelType any = ModelType::Tslip;
  const DesignRequest request = design->request(law.params, {any, apexLayoutOf(any)});
  s.r = request.r;
  s.accuracy = request.accuracy;
  return s;
}

LqrDesign designLqr(const ModelParams& model, const ControlSelection& control, const Eigen::VectorXd& start,
                    const LqrDesignSettings& settings) {
  LqrDesign d;
  const std::optional<Slot> slot = designedSlot(control);
  if (!slot) {
    d.failure = "no law of this control has a design step";
    return d;
  }
  const LinearDesign& design = designOf(control, *slot);
  d.summary_key = design.summary_key;
  ControlSelection fp = control;
  fp[*slot] = {design.baseline_law, {}};
  Hopper hopper(model, fp);
  ApexMapSettings map_settings;
  map_settings.accuracy = settings.accuracy;
  map_settings.engine = settings.engine;
  const ApexMap map(hopper, map_settings);
  const ApexLayout& layout = map.layout();
  const int y = layout.y;

  for (int i = 0; i < static_cast<int>(layout.size()); ++i)
    if (i != y) {
      d.states.push_back(i);
      d.state_names.push_back(layout.names[static_cast<std::size_t>(i)]);
    }
  const Eigen::Index m = static_cast<Eigen::Index>(d.states.size());
  const Eigen::VectorXd w =
      settings.weights.size()
          ? settings.weights
          : toVector(design.request(control.at(*slot).params, {model.type, layout}).weights);
  if (w.size() != m) {
    d.failure = "<" + control.at(*slot).name + "> design: need " + std::to_string(m) +
                " values of W (one per state " + controlledStateNames(layout) + "), got " +
                std::to_string(w.size());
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

  if (!inputColumn(map, hopper.nominalGamma(), settings.gamma_step, d)) return d;
  reduceToX(y, d);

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
  const std::optional<Slot> slot = designedSlot(control);
  if (!slot) throw std::logic_error("withDesignedGain: no law of this control has a design step");
  DesignResult result;
  for (Eigen::Index i = 0; i < design.lqr.K.cols(); ++i) result.gain.push_back(design.lqr.K(0, i));
  for (int i : design.states) result.reference.push_back(design.fixed_point[i]);
  designOf(control, *slot).apply(control.at(*slot).params, result);
  return control;
}

}  // namespace vppsim
