// The hybrid state and the parts common to every hopper model; see
// legged_model.h. Leg force [P1] 2.1.1-2.1.2.
#include "bodies/legged_model.h"

#include <stdexcept>

namespace vppsim {

LeggedModel::LeggedModel(const ModelParams& params)
    : params_(params),
      matter_(system_),
      forces_(system_),
      phase_(matter_, SimTK::Stage::Dynamics, static_cast<double>(Phase::FlightDescent)),
      foot_x_(matter_, SimTK::Stage::Dynamics, 0.0),
      rest_length_(matter_, SimTK::Stage::Dynamics, params.leg.rest_length),
      vpp_angle_(matter_, SimTK::Stage::Dynamics, 0.0) {
  validate(params_);
  SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, params_.gravity);
  system_.setUseUniformBackground(true);
}

Phase LeggedModel::phase(const SimTK::State& s) const {
  return static_cast<Phase>(static_cast<int>(phase_.getValue(s)));
}

void LeggedModel::setPhase(SimTK::State& s, Phase p) const { phase_.setValue(s, static_cast<double>(p)); }

Signals LeggedModel::bodySignals(const SimTK::State& s) const {
  Signals out;
  out.t = s.getTime();
  out.phase = phase(s);
  out.trunk_angle = trunkAngle(s);
  out.trunk_rate = trunkRate(s);
  out.com_x = comX(s);
  out.com_y = comY(s);
  out.com_vx = comVx(s);
  out.com_vy = comVy(s);
  out.rest_length = restLength(s);
  out.vpp_angle = vppAngle(s);
  return out;
}

ApexState LeggedModel::bodyApexState(const SimTK::State& s) const {
  ApexState a;
  a.y = comY(s);
  a.phi = trunkAngle(s);
  a.vx = comVx(s);
  a.phidot = trunkRate(s);
  return a;
}

void LeggedModel::startDescendingFlight(SimTK::State& s, double gamma) const {
  setPhase(s, Phase::FlightDescent);
  setFootX(s, 0.0);
  setRestLength(s, params_.leg.rest_length);
  setVppAngle(s, gamma);
}

double LeggedModel::legForce(const StanceLeg& leg, double rest_length) const {
  return params_.leg.stiffness * (rest_length - leg.length) - params_.legDamping() * leg.rate;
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
