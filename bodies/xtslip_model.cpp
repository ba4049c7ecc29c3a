// XTSLIP system builder, state read-out, touchdown impact; see xtslip_model.h.
// Kinematics [P1] App. A eq. A.3 (hip and the two CoMs), leg force [P1]
// 2.1.2, impact [P1] 2.1.2.
#include "bodies/xtslip_model.h"

#include <cmath>

namespace vppsim {

// Positions and velocities of hip, trunk CoM and leg CoM in the ground frame.
struct XtslipModel::Kinematics {
  double phi, phidot, phi_l, phi_l_dot;
  double tx, ty, tvx, tvy;  // trunk CoM
  double hx, hy, hvx, hvy;  // hip
  double lx, ly, lvx, lvy;  // leg CoM
};

XtslipModel::Kinematics XtslipModel::kinematics(const SimTK::State& s) const {
  const SimTK::Vector& q = s.getQ();
  const SimTK::Vector& u = s.getU();
  const double rt = params_.trunk.hip_to_com, rl = params_.leg.hip_to_com;
  Kinematics k;
  k.phi = q[0];
  k.phidot = u[0];
  k.phi_l = q[0] + q[3];
  k.phi_l_dot = u[0] + u[3];
  k.tx = q[1], k.ty = q[2], k.tvx = u[1], k.tvy = u[2];
  const double ct = std::cos(k.phi), st = std::sin(k.phi);
  const double cl = std::cos(k.phi_l), sl = std::sin(k.phi_l);
  // hip = trunk CoM - r_t e_t; leg CoM = hip - r_leg e_l; d e/dt = phidot e_perp.
  k.hx = k.tx - rt * ct, k.hy = k.ty - rt * st;
  k.hvx = k.tvx + rt * k.phidot * st, k.hvy = k.tvy - rt * k.phidot * ct;
  k.lx = k.hx - rl * cl, k.ly = k.hy - rl * sl;
  k.lvx = k.hvx + rl * k.phi_l_dot * sl, k.lvy = k.hvy - rl * k.phi_l_dot * cl;
  return k;
}

XtslipModel::XtslipModel(const ModelParams& params) : LeggedModel(params) {
  const SimTK::Body::Rigid trunk_body(
      SimTK::MassProperties(params_.trunk.mass, SimTK::Vec3(0), SimTK::Inertia(params_.trunk.inertia)));
  trunk_ = SimTK::MobilizedBody::Planar(matter_.Ground(), SimTK::Transform(), trunk_body, SimTK::Transform());
  const SimTK::Vec3 leg_com = legComStation();
  const SimTK::Body::Rigid leg_body(SimTK::MassProperties(
      params_.leg.mass, leg_com,
      SimTK::Inertia(params_.leg.inertia).shiftFromMassCenter(leg_com, params_.leg.mass)));
  leg_ = SimTK::MobilizedBody::Pin(trunk_, SimTK::Transform(SimTK::Vec3(-params_.trunk.hip_to_com, 0, 0)),
                                   leg_body, SimTK::Transform());
  // The plane through the leg axis: frame P on the leg with Pz = leg y
  // (normal to the axis in the sagittal plane), Px = leg x (the axis).
  // Simbody's sphere needs a radius r > 0; the plane shifted by -r along
  // its normal puts the sphere's centre, the foot point, exactly on the
  // axis. The contact force acts at the sphere's bottom, r from the foot
  // along the force's own line, so its moment is the same.
  constexpr double r = 0.1;
  const SimTK::Rotation plane_axes(SimTK::UnitVec3(0, 1, 0), SimTK::ZAxis, SimTK::Vec3(1, 0, 0),
                                   SimTK::XAxis);
  contact_ =
      SimTK::Constraint::SphereOnPlaneContact(leg_, SimTK::Transform(plane_axes, SimTK::Vec3(0, -r, 0)),
                                              matter_.updGround(), SimTK::Vec3(0), r, false);
  contact_.setDisabledByDefault(true);
}

// The whole-body CoM, the mass-weighted mean of the two bodies' CoMs.
XtslipModel::Com XtslipModel::com(const SimTK::State& s) const {
  const Kinematics k = kinematics(s);
  const double wt = params_.trunk.mass / params_.totalMass(), wl = params_.leg.mass / params_.totalMass();
  return {wt * k.tx + wl * k.lx, wt * k.ty + wl * k.ly, wt * k.tvx + wl * k.lvx, wt * k.tvy + wl * k.lvy};
}

double XtslipModel::hipX(const SimTK::State& s) const { return kinematics(s).hx; }
double XtslipModel::hipY(const SimTK::State& s) const { return kinematics(s).hy; }

StanceLeg XtslipModel::stanceLeg(const SimTK::State& s) const {
  const Kinematics k = kinematics(s);
  // Length and rate from the foot point to the hip; direction from the leg
  // body, which the stance constraint keeps through the foot point.
  const double dx = k.hx - footX(s), dy = k.hy;
  StanceLeg leg;
  leg.length = std::hypot(dx, dy);
  leg.ex = std::cos(k.phi_l);
  leg.ey = std::sin(k.phi_l);
  leg.rate = (dx * k.hvx + dy * k.hvy) / leg.length;
  leg.angle = k.phi_l;
  leg.angle_rate = k.phi_l_dot;
  return leg;
}

double XtslipModel::footOffAxis(const SimTK::State& s) const {
  const Kinematics k = kinematics(s);
  // (hip - foot) x e_l: the perpendicular distance of the foot from the axis.
  return (k.hx - footX(s)) * std::sin(k.phi_l) - k.hy * std::cos(k.phi_l);
}

Signals XtslipModel::signals(const SimTK::State& s, const StanceLeg* known_leg) const {
  Signals out = bodySignals(s);
  out.hip_angle = hipAngle(s);
  out.hip_rate = hipRate(s);
  out.leg_angle = legAngle(s);
  if (inStance(out.phase)) {
    const StanceLeg leg = known_leg ? *known_leg : stanceLeg(s);
    out.leg_length = leg.length;
    out.leg_rate = leg.rate;
    out.leg_force = legForce(leg, out.rest_length);
    out.foot_x = footX(s);
  } else {
    // The massless spring is at its rest length; no force, no rate.
    out.leg_length = out.rest_length;
    out.foot_x = hipX(s) - out.rest_length * std::cos(out.leg_angle);
  }
  return out;
}

Signals XtslipModel::readSignals(const SimTK::State& s, double, double) const { return signals(s, nullptr); }

Signals XtslipModel::stanceSignals(const SimTK::State& s, const StanceLeg& leg) const {
  return signals(s, &leg);
}

void XtslipModel::setApex(SimTK::State& s, const ApexState& apex, double gamma) const {
  const double m = params_.totalMass(), ml = params_.leg.mass;
  const double rt = params_.trunk.hip_to_com, rl = params_.leg.hip_to_com;
  const double ct = std::cos(apex.phi), st = std::sin(apex.phi);
  const double cl = std::cos(apex.phi_leg), sl = std::sin(apex.phi_leg);
  // CoM = trunk CoM - (m_l/m)(r_t e_t + r_leg e_l): solve for the trunk CoM.
  const double w = ml / m;
  const Point2 trunk_com = trunkComOffset(w, rt, {ct, st}, rl, {cl, sl});
  SimTK::Vector& q = s.updQ();
  SimTK::Vector& u = s.updU();
  q[0] = apex.phi;
  q[1] = trunk_com.x;
  q[2] = apex.y + trunk_com.y;
  q[3] = apex.phi_leg - apex.phi;
  u[0] = apex.phidot;
  u[1] = apex.vx + w * (-rt * apex.phidot * st - rl * apex.phi_leg_rate * sl);
  u[2] = w * (rt * apex.phidot * ct + rl * apex.phi_leg_rate * cl);
  u[3] = apex.phi_leg_rate - apex.phidot;
  contact_.disable(s);
  startDescendingFlight(s, gamma);
}

ApexState XtslipModel::apexState(const SimTK::State& s) const {
  ApexState a = bodyApexState(s);
  a.phi_leg = legAngle(s);
  a.phi_leg_rate = legRate(s);
  return a;
}

double XtslipModel::kineticEnergy(const SimTK::State& s) const {
  const Kinematics k = kinematics(s);
  return 0.5 * params_.trunk.mass * (k.tvx * k.tvx + k.tvy * k.tvy) +
         0.5 * params_.trunk.inertia * k.phidot * k.phidot +
         0.5 * params_.leg.mass * (k.lvx * k.lvx + k.lvy * k.lvy) +
         0.5 * params_.leg.inertia * k.phi_l_dot * k.phi_l_dot;
}

double XtslipModel::mechanicalEnergy(const SimTK::State& s) const {
  const Kinematics k = kinematics(s);
  double e = kineticEnergy(s) + params_.gravity * (params_.trunk.mass * k.ty + params_.leg.mass * k.ly);
  if (inStance(phase(s))) {
    const double compression = restLength(s) - stanceLeg(s).length;
    e += 0.5 * params_.leg.stiffness * compression * compression;
  }
  return e;
}

double XtslipModel::angularMomentumAbout(const SimTK::State& s, double x) const {
  const Kinematics k = kinematics(s);
  // Sum of r x (m v) about (x, 0) plus the bodies' spin.
  const auto moment = [x](double px, double py, double vx, double vy) { return (px - x) * vy - py * vx; };
  return params_.trunk.mass * moment(k.tx, k.ty, k.tvx, k.tvy) +
         params_.leg.mass * moment(k.lx, k.ly, k.lvx, k.lvy) + params_.trunk.inertia * k.phidot +
         params_.leg.inertia * k.phi_l_dot;
}

Point2 XtslipModel::flightFoot(const SimTK::State& s, double, double) const {
  const Kinematics k = kinematics(s);
  const double l = restLength(s);
  return {k.hx - l * std::cos(k.phi_l), k.hy - l * std::sin(k.phi_l)};
}

double XtslipModel::touchDown(SimTK::State& s, double foot_x) const {
  setFootX(s, foot_x);
  contact_.setSphereCenter(s, SimTK::Vec3(foot_x, 0, 0));
  contact_.enable(s);
  // The impulse operators read the articulated-body inertias of Dynamics.
  system_.realize(s, SimTK::Stage::Dynamics);
  const double before = kineticEnergy(s);
  // The impulse that removes the constraint's velocity error G u-.
  SimTK::Vector verr, impulse, f, du;
  matter_.multiplyByG(s, s.getU(), verr);
  matter_.solveForConstraintImpulses(s, -verr, impulse);
  matter_.multiplyByGTranspose(s, impulse, f);
  matter_.multiplyByMInv(s, f, du);
  s.updU() += du;
  system_.realize(s, SimTK::Stage::Velocity);
  return before - kineticEnergy(s);
}

void XtslipModel::liftOff(SimTK::State& s) const { contact_.disable(s); }

Force2 XtslipModel::groundReaction(const SimTK::State& s, double) const {
  // Newton for the whole body: GRF = m_t a_t + m_l a_l + m g e_y.
  const SimTK::Vec3 at = trunk_.getBodyOriginAcceleration(s);
  const SimTK::Vec3 al = leg_.findStationAccelerationInGround(s, legComStation());
  const double mt = params_.trunk.mass, ml = params_.leg.mass;
  return {mt * at[0] + ml * al[0], mt * at[1] + ml * al[1] + params_.totalMass() * params_.gravity};
}

}  // namespace vppsim
