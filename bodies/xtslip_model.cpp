// XTSLIP kinematics and state read-out; see xtslip_model.h. Kinematics
// [P1] App. A eq. A.3 (hip and the two CoMs), leg force [P1] 2.1.2.
#include "bodies/xtslip_model.h"

#include <cmath>

namespace vppsim {

// Positions and velocities of hip, trunk CoM and leg CoM in the ground frame.
struct XtslipModel::Kinematics {
  double phi, phidot, phi_l, phi_l_dot;
  double cl, sl;            // cos and sin of phi_l
  double tx, ty, tvx, tvy;  // trunk CoM
  double hx, hy, hvx, hvy;  // hip
  double lx, ly, lvx, lvy;  // leg CoM
};

XtslipModel::Kinematics XtslipModel::kinematics(const ModelState& x) const {
  const Coordinates& q = x.q;
  const Coordinates& u = x.u;
  const double rt = params_.trunk.hip_to_com, rl = params_.leg.hip_to_com;
  Kinematics k;
  k.phi = q[0];
  k.phidot = u[0];
  k.phi_l = q[0] + q[3];
  k.phi_l_dot = u[0] + u[3];
  k.tx = q[1], k.ty = q[2], k.tvx = u[1], k.tvy = u[2];
  const double ct = std::cos(k.phi), st = std::sin(k.phi);
  k.cl = std::cos(k.phi_l), k.sl = std::sin(k.phi_l);
  const double cl = k.cl, sl = k.sl;
  // hip = trunk CoM - r_t e_t; leg CoM = hip - r_leg e_l; d e/dt = phidot e_perp.
  k.hx = k.tx - rt * ct, k.hy = k.ty - rt * st;
  k.hvx = k.tvx + rt * k.phidot * st, k.hvy = k.tvy - rt * k.phidot * ct;
  k.lx = k.hx - rl * cl, k.ly = k.hy - rl * sl;
  k.lvx = k.hvx + rl * k.phi_l_dot * sl, k.lvy = k.hvy - rl * k.phi_l_dot * cl;
  return k;
}

// The whole-body CoM, the mass-weighted mean of the two bodies' CoMs.
LeggedModel::CentreOfMass XtslipModel::centreOfMass(const ModelState& x) const {
  return centreOfMass(kinematics(x));
}

LeggedModel::CentreOfMass XtslipModel::centreOfMass(const Kinematics& k) const {
  const double wt = params_.trunk.mass / params_.totalMass(), wl = params_.leg.mass / params_.totalMass();
  return {wt * k.tx + wl * k.lx, wt * k.ty + wl * k.ly, wt * k.tvx + wl * k.lvx, wt * k.tvy + wl * k.lvy};
}

double XtslipModel::hipX(const ModelState& x) const { return kinematics(x).hx; }
double XtslipModel::hipY(const ModelState& x) const { return kinematics(x).hy; }

StanceLeg XtslipModel::stanceLeg(const ModelState& x) const {
  return stanceLeg(kinematics(x), x.hybrid.foot_x);
}

StanceLeg XtslipModel::stanceLeg(const Kinematics& k, double foot_x) {
  // Length and rate from the foot point to the hip; direction from the leg
  // body, which the stance constraint keeps through the foot point.
  const double dx = k.hx - foot_x, dy = k.hy;
  StanceLeg leg;
  leg.length = std::hypot(dx, dy);
  leg.ex = k.cl;
  leg.ey = k.sl;
  leg.rate = (dx * k.hvx + dy * k.hvy) / leg.length;
  leg.angle = k.phi_l;
  leg.angle_rate = k.phi_l_dot;
  leg.hip_x = k.hx;
  return leg;
}

double XtslipModel::footOffAxis(const ModelState& x) const {
  const Kinematics k = kinematics(x);
  // (hip - foot) x e_l: the perpendicular distance of the foot from the axis.
  return (k.hx - x.hybrid.foot_x) * std::sin(k.phi_l) - k.hy * std::cos(k.phi_l);
}

Signals XtslipModel::signals(const ModelState& x, const StanceLeg* known_leg) const {
  // One evaluation of the kinematics for every field (their sines and
  // cosines were most of a native XTSLIP hop).
  const Kinematics k = kinematics(x);
  Signals out = bodySignals(x, centreOfMass(k));
  out.hip_angle = hipAngle(x);
  out.hip_rate = hipRate(x);
  out.leg_angle = legAngle(x);
  if (inStance(out.phase)) {
    const StanceLeg leg = known_leg ? *known_leg : stanceLeg(k, x.hybrid.foot_x);
    out.leg_length = leg.length;
    out.leg_rate = leg.rate;
    out.leg_force = legForce(leg, out.rest_length);
    out.foot_x = x.hybrid.foot_x;
  } else {
    // The massless spring is at its rest length; no force, no rate.
    out.leg_length = out.rest_length;
    out.foot_x = k.hx - out.rest_length * k.cl;
  }
  return out;
}

Signals XtslipModel::readSignals(const ModelState& x, double, double) const { return signals(x, nullptr); }

Signals XtslipModel::stanceSignals(const ModelState& x, const StanceLeg& leg) const {
  return signals(x, &leg);
}

ModelState XtslipModel::atApex(const ApexState& apex, double gamma) const {
  const double m = params_.totalMass(), ml = params_.leg.mass;
  const double rt = params_.trunk.hip_to_com, rl = params_.leg.hip_to_com;
  const double ct = std::cos(apex.phi), st = std::sin(apex.phi);
  const double cl = std::cos(apex.phi_leg), sl = std::sin(apex.phi_leg);
  // CoM = trunk CoM - (m_l/m)(r_t e_t + r_leg e_l): solve for the trunk CoM.
  const double w = ml / m;
  const Point2 trunk_com = trunkComOffset(w, rt, {ct, st}, rl, {cl, sl});
  ModelState x;
  x.q = {apex.phi, trunk_com.x, apex.y + trunk_com.y, apex.phi_leg - apex.phi};
  x.u = {apex.phidot, apex.vx + w * (-rt * apex.phidot * st - rl * apex.phi_leg_rate * sl),
         w * (rt * apex.phidot * ct + rl * apex.phi_leg_rate * cl), apex.phi_leg_rate - apex.phidot};
  x.hybrid = descendingFlight(gamma);
  return x;
}

ApexState XtslipModel::apexState(const ModelState& x) const {
  ApexState a = bodyApexState(x);
  a.phi_leg = legAngle(x);
  a.phi_leg_rate = legRate(x);
  return a;
}

double XtslipModel::kineticEnergy(const ModelState& x) const {
  const Kinematics k = kinematics(x);
  return 0.5 * params_.trunk.mass * (k.tvx * k.tvx + k.tvy * k.tvy) +
         0.5 * params_.trunk.inertia * k.phidot * k.phidot +
         0.5 * params_.leg.mass * (k.lvx * k.lvx + k.lvy * k.lvy) +
         0.5 * params_.leg.inertia * k.phi_l_dot * k.phi_l_dot;
}

double XtslipModel::mechanicalEnergy(const ModelState& x) const {
  const Kinematics k = kinematics(x);
  const double e = kineticEnergy(x) + params_.gravity * (params_.trunk.mass * k.ty + params_.leg.mass * k.ly);
  if (!inStance(x.hybrid.phase)) return e;
  return e + springEnergy(x);
}

double XtslipModel::angularMomentumAbout(const ModelState& x, double px) const {
  const Kinematics k = kinematics(x);
  // Sum of r x (m v) about (px, 0) plus the bodies' spin.
  const auto moment = [px](double cx, double cy, double vx, double vy) { return (cx - px) * vy - cy * vx; };
  return params_.trunk.mass * moment(k.tx, k.ty, k.tvx, k.tvy) +
         params_.leg.mass * moment(k.lx, k.ly, k.lvx, k.lvy) + params_.trunk.inertia * k.phidot +
         params_.leg.inertia * k.phi_l_dot;
}

Point2 XtslipModel::flightFoot(const ModelState& x, double, double) const {
  const Kinematics k = kinematics(x);
  const double l = x.hybrid.rest_length;
  return {k.hx - l * k.cl, k.hy - l * k.sl};
}

}  // namespace vppsim
