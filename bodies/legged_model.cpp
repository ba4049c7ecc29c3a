// The parts common to every hopper model; see legged_model.h. Leg force
// [P1] 2.1.1-2.1.2.
#include "bodies/legged_model.h"

#include <stdexcept>

namespace vppsim {

LeggedModel::LeggedModel(const ModelParams& params) : params_(params) {
  validate(params_);
  leg_damping_ = params_.legDamping();
}

Signals LeggedModel::bodySignals(const ModelState& x, const CentreOfMass& com) const {
  Signals out;
  out.t = x.t;
  out.phase = x.hybrid.phase;
  out.trunk_angle = trunkAngle(x);
  out.trunk_rate = trunkRate(x);
  out.com_x = com.x;
  out.com_y = com.y;
  out.com_vx = com.vx;
  out.com_vy = com.vy;
  out.rest_length = x.hybrid.rest_length;
  out.vpp_angle = x.hybrid.vpp_angle;
  return out;
}

ApexState LeggedModel::bodyApexState(const ModelState& x) const {
  ApexState a;
  const CentreOfMass com = centreOfMass(x);
  a.y = com.y;
  a.phi = trunkAngle(x);
  a.vx = com.vx;
  a.phidot = trunkRate(x);
  return a;
}

HybridState LeggedModel::descendingFlight(double gamma) const {
  HybridState h;
  h.phase = Phase::FlightDescent;
  h.foot_x = 0.0;
  h.rest_length = params_.leg.rest_length;
  h.vpp_angle = gamma;
  return h;
}

double LeggedModel::springEnergy(const ModelState& x) const {
  if (!inStance(x.hybrid.phase)) return 0.0;
  const double compression = x.hybrid.rest_length - stanceLeg(x).length;
  return 0.5 * params_.leg.stiffness * compression * compression;
}

double LeggedModel::legForce(const StanceLeg& leg, double rest_length) const {
  return params_.leg.stiffness * (rest_length - leg.length) - leg_damping_ * leg.rate;
}

Eigen::VectorXd apexVector(const ApexState& a, const ApexLayout& l) {
  const std::vector<double> v = apexValues(a, l);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ApexState apexFromVector(const Eigen::VectorXd& v, const ApexLayout& l) {
  if (static_cast<std::size_t>(v.size()) != l.size())
    throw std::invalid_argument("the apex state of this model has " + std::to_string(l.size()) +
                                " components, got " + std::to_string(v.size()));
  ApexState a;
  a.y = v[l.y];
  a.phi = v[l.phi];
  a.vx = v[l.vx];
  a.phidot = v[l.phidot];
  if (l.phi_leg >= 0) a.phi_leg = v[l.phi_leg];
  if (l.phi_leg_rate >= 0) a.phi_leg_rate = v[l.phi_leg_rate];
  return a;
}

}  // namespace vppsim
