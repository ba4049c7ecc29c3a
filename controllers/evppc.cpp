// eVPPC for XTSLIP; equations and derivation in evppc.h.
#include "controllers/evppc.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0; }
bool finitePositive(double v) { return std::isfinite(v) && v > 0; }

// The bodies' parameters, shared by the law's constructor and each call.
void checkBodies(double m_t, double J_t, double r_t, double m_l, double J_l, double r_l, double g) {
  if (!std::isfinite(g)) throw std::invalid_argument("evppc: gravity must be finite");
  if (!finitePositive(m_t) || !finitePositive(J_t) || !finiteNonNegative(r_t))
    throw std::invalid_argument("evppc: needs finite trunk mass > 0, inertia > 0, hip_to_com >= 0, got " +
                                std::to_string(m_t) + " kg, " + std::to_string(J_t) + " kg m^2, " +
                                std::to_string(r_t) + " m");
  if (!finiteNonNegative(m_l) || !finiteNonNegative(J_l) || !finiteNonNegative(r_l))
    throw std::invalid_argument("evppc: needs finite leg mass, inertia, hip_to_com >= 0, got " +
                                std::to_string(m_l) + " kg, " + std::to_string(J_l) + " kg m^2, " +
                                std::to_string(r_l) + " m");
}

void checkStance(const XtslipStance& s) {
  checkBodies(s.m_t, s.J_t, s.r_t, s.m_l, s.J_l, s.r_l, s.g);
  const double state[] = {s.foot_x,         s.leg_length,  s.leg_rate,   s.leg_angle,
                          s.leg_angle_rate, s.trunk_angle, s.trunk_rate, s.leg_force};
  for (double v : state)
    if (!std::isfinite(v)) throw LawFailure("evppc: non-finite XTSLIP stance state");
  if (!(s.leg_length > 0))
    throw LawFailure("evppc: leg length must be > 0, got " + std::to_string(s.leg_length) + " m");
}

}  // namespace

ConstraintForceLaw xtslipConstraintForce(const XtslipStance& s) {
  checkStance(s);
  const double l = s.leg_length, dl = s.leg_rate;
  const double dphil = s.leg_angle_rate, dphi = s.trunk_rate;
  const double psi = s.leg_angle - s.trunk_angle;
  const double spsi = std::sin(psi), cpsi = std::cos(psi);
  const double m = s.m_l + s.m_t;
  const double S = s.m_l * (l - s.r_l) + s.m_t * l;  // first mass moment about the foot
  const double mr = s.m_t * s.r_t;

  Eigen::Matrix3d M;
  M << m, 0.0, mr * spsi, 0.0, s.J_l + s.m_l * (l - s.r_l) * (l - s.r_l) + s.m_t * l * l, mr * l * cpsi,
      mr * spsi, mr * l * cpsi, s.J_t + mr * s.r_t;
  // Generalised forces at tau = 0, and the tau column [0, -1, 1].
  const Eigen::Vector3d q0(
      s.leg_force - m * s.g * std::sin(s.leg_angle) + S * dphil * dphil + mr * cpsi * dphi * dphi,
      -S * s.g * std::cos(s.leg_angle) - 2 * S * dl * dphil - mr * l * spsi * dphi * dphi,
      -mr * s.g * std::cos(s.trunk_angle) - mr * (2 * dl * dphil * cpsi - l * dphil * dphil * spsi));
  const Eigen::Vector3d q1(0.0, -1.0, 1.0);
  // M is symmetric positive definite (a kinetic-energy matrix).
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(M);
  const Eigen::Vector3d acc0 = ldlt.solve(q0);
  const Eigen::Vector3d acc1 = ldlt.solve(q1);

  ConstraintForceLaw law;
  law.f0 = -S * acc0[1] - mr * cpsi * acc0[2] - 2 * m * dl * dphil - mr * spsi * dphi * dphi -
           m * s.g * std::cos(s.leg_angle);
  law.f1 = -S * acc1[1] - mr * cpsi * acc1[2];
  return law;
}

double evppcTorque(const XtslipStance& s, double r_vpp, double gamma) {
  if (!std::isfinite(r_vpp) || !std::isfinite(gamma))
    throw LawFailure("evppc: r_vpp and gamma must be finite");
  const ConstraintForceLaw law = xtslipConstraintForce(s);
  const double l = s.leg_length;
  if (std::abs(law.f1) * l < 1e-12)
    throw LawFailure(
        "evppc: the hip torque cannot steer the GRF here (dF_N/dtau = " + std::to_string(law.f1) + " 1/m)");
  const double psi = s.leg_angle - s.trunk_angle;
  const double a = l + s.r_t * std::cos(psi) + r_vpp * std::cos(psi - gamma);
  const double b = s.r_t * std::sin(psi) + r_vpp * std::sin(psi - gamma);
  if (std::abs(a) < 1e-12 * (l + s.r_t + std::abs(r_vpp)))
    throw LawFailure(
        "evppc: the VPP lies on the line through the foot perpendicular to the leg; no GRF "
        "with the leg force along the leg points at it");
  const double wanted_normal_force = s.leg_force * b / a;
  return (wanted_normal_force - law.f0) / law.f1;
}

Evppc::Evppc(double r_vpp, const ModelParams& model)
    : r_vpp_(r_vpp),
      m_t_(model.trunk.mass),
      J_t_(model.trunk.inertia),
      r_t_(model.trunk.hip_to_com),
      m_l_(model.leg.mass),
      J_l_(model.leg.inertia),
      r_l_(model.leg.hip_to_com),
      g_(model.gravity) {
  if (!std::isfinite(r_vpp)) throw std::invalid_argument("evppc: r_vpp must be finite");
  checkBodies(m_t_, J_t_, r_t_, m_l_, J_l_, r_l_, g_);
}

double Evppc::stanceTorque(const SignalView& s) const {
  XtslipStance st;
  st.m_t = m_t_;
  st.J_t = J_t_;
  st.r_t = r_t_;
  st.m_l = m_l_;
  st.J_l = J_l_;
  st.r_l = r_l_;
  st.g = g_;
  st.foot_x = s.footX();
  st.leg_length = s.legLength();
  st.leg_rate = s.legRate();
  st.leg_angle = s.legAngle();
  st.leg_angle_rate = s.trunkRate() + s.hipRate();  // phi_l' = phi' + psi'
  st.trunk_angle = s.trunkAngle();
  st.trunk_rate = s.trunkRate();
  st.leg_force = s.legForce();
  return evppcTorque(st, r_vpp_, s.vppAngle());
}

}  // namespace vppsim
