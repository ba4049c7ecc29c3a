// TSLIP kinematics and state read-out. Equations: hip position [P2] eq. 2,
// leg force [P1] 2.1.1-2.1.2, GRF of the massless leg [P2] eq. 3.
#include "bodies/tslip_model.h"

#include <cmath>

namespace vppsim {

Force2 masslessLegGrf(const StanceLeg& leg, double leg_force, double hip_torque) {
  const double perpendicular = hip_torque / leg.length;
  return {leg_force * leg.ex + perpendicular * leg.ey, leg_force * leg.ey - perpendicular * leg.ex};
}

double TslipModel::hipX(const ModelState& x) const {
  return comX(x) - params_.trunk.hip_to_com * std::cos(trunkAngle(x));
}

double TslipModel::hipY(const ModelState& x) const {
  return comY(x) - params_.trunk.hip_to_com * std::sin(trunkAngle(x));
}

StanceLeg TslipModel::stanceLeg(const ModelState& x) const {
  const double phi = trunkAngle(x), phidot = trunkRate(x);
  const double r = params_.trunk.hip_to_com;
  const double c = std::cos(phi), sn = std::sin(phi);
  // Hip = CoM - r [cos phi, sin phi]; its velocity adds -r phidot [-sin, cos].
  const double hx = comX(x) - r * c, hy = comY(x) - r * sn;
  const double hvx = comVx(x) + r * phidot * sn, hvy = comVy(x) - r * phidot * c;
  StanceLeg leg;
  const double dx = hx - x.hybrid.foot_x, dy = hy;
  leg.length = std::hypot(dx, dy);
  leg.ex = dx / leg.length;
  leg.ey = dy / leg.length;
  leg.rate = leg.ex * hvx + leg.ey * hvy;
  leg.angle = std::atan2(dy, dx);
  leg.angle_rate = (dx * hvy - dy * hvx) / (leg.length * leg.length);
  leg.hip_x = hx;
  return leg;
}

Signals TslipModel::stanceSignals(const ModelState& x, const StanceLeg& leg) const {
  return readSignals(x, 0.0, -1.0, &leg);
}

Signals TslipModel::readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y) const {
  return readSignals(x, flight_dir_x, flight_dir_y, nullptr);
}

Signals TslipModel::readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y,
                                const StanceLeg* known_leg) const {
  Signals out = bodySignals(x);
  if (inStance(out.phase)) {
    const StanceLeg leg = known_leg ? *known_leg : stanceLeg(x);
    out.leg_length = leg.length;
    out.leg_rate = leg.rate;
    out.leg_angle = leg.angle;
    out.hip_angle = leg.angle - out.trunk_angle;
    out.hip_rate = leg.angle_rate - out.trunk_rate;
    out.leg_force = legForce(leg, out.rest_length);
    out.foot_x = leg.hip_x - leg.length * leg.ex;
  } else {
    // The free massless leg: rest length, no force, pointing hip -> foot.
    out.leg_length = out.rest_length;
    out.leg_angle = std::atan2(-flight_dir_y, -flight_dir_x);
    out.hip_angle = out.leg_angle - out.trunk_angle;
    out.foot_x = hipX(x) + out.rest_length * flight_dir_x;
  }
  return out;
}

ModelState TslipModel::atApex(const ApexState& apex, double gamma) const {
  ModelState x;
  x.q = {apex.phi, 0.0, apex.y, 0.0};
  x.u = {apex.phidot, apex.vx, 0.0, 0.0};
  x.hybrid = descendingFlight(gamma);
  return x;
}

Point2 TslipModel::flightFoot(const ModelState& x, double placement_dir_x, double placement_dir_y) const {
  const double l = x.hybrid.rest_length;
  return {hipX(x) + l * placement_dir_x, hipY(x) + l * placement_dir_y};
}

Force2 TslipModel::groundReaction(const ModelState& x, double stance_hip_torque) const {
  const StanceLeg leg = stanceLeg(x);
  return masslessLegGrf(leg, legForce(leg, x.hybrid.rest_length), stance_hip_torque);
}

double TslipModel::mechanicalEnergy(const ModelState& x) const {
  const double m = params_.trunk.mass;
  const double e = 0.5 * m * (comVx(x) * comVx(x) + comVy(x) * comVy(x)) +
                   0.5 * params_.trunk.inertia * trunkRate(x) * trunkRate(x) + m * params_.gravity * comY(x);
  if (!inStance(x.hybrid.phase)) return e;
  return e + springEnergy(x);
}

}  // namespace vppsim
