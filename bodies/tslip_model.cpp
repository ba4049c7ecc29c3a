// TSLIP system builder and state read-out. Equations: hip position [P2] eq. 2,
// leg force [P1] 2.1.1-2.1.2, GRF of the massless leg [P2] eq. 3.
#include "bodies/tslip_model.h"

#include <cmath>

namespace vppsim {

Force2 masslessLegGrf(const StanceLeg& leg, double leg_force, double hip_torque) {
  const double perpendicular = hip_torque / leg.length;
  return {leg_force * leg.ex + perpendicular * leg.ey, leg_force * leg.ey - perpendicular * leg.ex};
}

TslipModel::TslipModel(const ModelParams& params) : LeggedModel(params) {
  // Body frame origin at the trunk CoM, x axis along the trunk (hip -> CoM).
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(params_.trunk.mass, SimTK::Vec3(0), SimTK::Inertia(params_.trunk.inertia)));
  trunk_ = SimTK::MobilizedBody::Planar(matter_.Ground(), SimTK::Transform(), body, SimTK::Transform());
}

double TslipModel::hipX(const SimTK::State& s) const {
  return comX(s) - params_.trunk.hip_to_com * std::cos(trunkAngle(s));
}

double TslipModel::hipY(const SimTK::State& s) const {
  return comY(s) - params_.trunk.hip_to_com * std::sin(trunkAngle(s));
}

StanceLeg TslipModel::stanceLeg(const SimTK::State& s) const {
  const double phi = trunkAngle(s), phidot = trunkRate(s);
  const double r = params_.trunk.hip_to_com;
  const double c = std::cos(phi), sn = std::sin(phi);
  // Hip = CoM - r [cos phi, sin phi]; its velocity adds -r phidot [-sin, cos].
  const double hx = comX(s) - r * c, hy = comY(s) - r * sn;
  const double hvx = comVx(s) + r * phidot * sn, hvy = comVy(s) - r * phidot * c;
  StanceLeg leg;
  const double dx = hx - footX(s), dy = hy;
  leg.length = std::hypot(dx, dy);
  leg.ex = dx / leg.length;
  leg.ey = dy / leg.length;
  leg.rate = leg.ex * hvx + leg.ey * hvy;
  leg.angle = std::atan2(dy, dx);
  leg.angle_rate = (dx * hvy - dy * hvx) / (leg.length * leg.length);
  return leg;
}

Signals TslipModel::stanceSignals(const SimTK::State& s, const StanceLeg& leg) const {
  return readSignals(s, 0.0, -1.0, &leg);
}

Signals TslipModel::readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y) const {
  return readSignals(s, flight_dir_x, flight_dir_y, nullptr);
}

Signals TslipModel::readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y,
                                const StanceLeg* known_leg) const {
  Signals out = bodySignals(s);
  if (inStance(out.phase)) {
    const StanceLeg leg = known_leg ? *known_leg : stanceLeg(s);
    out.leg_length = leg.length;
    out.leg_rate = leg.rate;
    out.leg_angle = leg.angle;
    out.hip_angle = leg.angle - out.trunk_angle;
    out.hip_rate = leg.angle_rate - out.trunk_rate;
    out.leg_force = legForce(leg, out.rest_length);
    out.foot_x = hipX(s) - leg.length * leg.ex;
  } else {
    // The free massless leg: rest length, no force, pointing hip -> foot.
    out.leg_length = out.rest_length;
    out.leg_angle = std::atan2(-flight_dir_y, -flight_dir_x);
    out.hip_angle = out.leg_angle - out.trunk_angle;
    out.foot_x = hipX(s) + out.rest_length * flight_dir_x;
  }
  return out;
}

void TslipModel::setApex(SimTK::State& s, const ApexState& apex, double gamma) const {
  s.updQ() = 0;
  s.updU() = 0;
  trunk_.setOneQ(s, 0, apex.phi);
  trunk_.setOneQ(s, 1, 0.0);
  trunk_.setOneQ(s, 2, apex.y);
  trunk_.setOneU(s, 0, apex.phidot);
  trunk_.setOneU(s, 1, apex.vx);
  trunk_.setOneU(s, 2, 0.0);
  startDescendingFlight(s, gamma);
}

ApexState TslipModel::apexState(const SimTK::State& s) const { return bodyApexState(s); }

Point2 TslipModel::flightFoot(const SimTK::State& s, double placement_dir_x, double placement_dir_y) const {
  const double l = restLength(s);
  return {hipX(s) + l * placement_dir_x, hipY(s) + l * placement_dir_y};
}

double TslipModel::touchDown(SimTK::State& s, double foot_x) const {
  setFootX(s, foot_x);
  return 0.0;  // a massless leg lands without impact
}

Force2 TslipModel::groundReaction(const SimTK::State& s, double stance_hip_torque) const {
  const StanceLeg leg = stanceLeg(s);
  return masslessLegGrf(leg, legForce(leg, restLength(s)), stance_hip_torque);
}

double TslipModel::mechanicalEnergy(const SimTK::State& s) const {
  const double m = params_.trunk.mass;
  double e = 0.5 * m * (comVx(s) * comVx(s) + comVy(s) * comVy(s)) +
             0.5 * params_.trunk.inertia * trunkRate(s) * trunkRate(s) + m * params_.gravity * comY(s);
  if (inStance(phase(s))) {
    const double compression = restLength(s) - stanceLeg(s).length;
    e += 0.5 * params_.leg.stiffness * compression * compression;
  }
  return e;
}

}  // namespace vppsim
