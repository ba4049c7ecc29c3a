// Exact virtual pendulum posture control, eVPPC, for XTSLIP ([P1] 2.1.2,
// 2.3.1, Fig. 1b, Appendices A and B, eq. B.2).
//
// XTSLIP's leg has mass, so the hip torque does not simply add tau / l to
// the GRF's perpendicular part as in [P1] eq. 2. This law computes the
// constraint force F_N the ground exerts perpendicular to the leg as a
// function of tau, F_N = F_N0 + F_N1 tau, and picks the tau that makes the
// whole GRF = F_leg e + F_N n point from the foot at the VPP.
//
// Model (signs of docs/conventions.md). Trunk: mass m_t, inertia J_t about
// its CoM p_t = h + r_t t. Leg: mass m_l, inertia J_l about its CoM
// p_l = h - r_l e, i.e. on the leg axis towards the foot. h is the hip pin,
// e = (cos phi_l, sin phi_l) the leg axis foot -> hip, n = (e_y, -e_x),
// t = (cos phi, sin phi), psi = phi_l - phi, e_perp = de/dphi_l = -n,
// t_perp = dt/dphi. Tau acts +tau on the trunk, -tau on the leg. In stance
// the foot f = (foot_x, 0) is fixed and stays on the leg axis, so the leg
// turns about f and slides through it: h = f + l e with l the spring length.
// The massless spring/damper below the leg mass transmits the ground force
// unchanged, so the leg body receives GRF = F_leg e + F_N n with its line of
// action through f.
//
// Derivation (Kane's / Lagrange's equations in the stance's minimal
// coordinates q = [l, phi_l, phi]; F_N and the pin force do no work):
//   p_l = f + (l - r_l) e,   p_t = f + l e + r_t t,
//   p_l'' = l'' e + (l - r_l) phi_l'' e_perp + 2 l' phi_l' e_perp - (l - r_l) phi_l'^2 e
//   p_t'' = l'' e + l phi_l'' e_perp + r_t phi'' t_perp
//           + 2 l' phi_l' e_perp - l phi_l'^2 e - r_t phi'^2 t.
// With m = m_l + m_t, S = m_l (l - r_l) + m_t l, I_f = J_l + m_l (l - r_l)^2
// + m_t l^2 and e.t = cos psi, t_perp.e = sin psi, t_perp.e_perp = cos psi,
// e_perp.t = -sin psi, the equations M q'' = Q are
//   M = [ m                 0                 m_t r_t sin psi
//         0                 I_f               m_t r_t l cos psi
//         m_t r_t sin psi   m_t r_t l cos psi J_t + m_t r_t^2 ]
//   Q_l    = F_leg - m g sin phi_l + S phi_l'^2 + m_t r_t cos psi phi'^2
//   Q_phil = -tau - S g cos phi_l - 2 S l' phi_l' - m_t r_t l sin psi phi'^2
//   Q_phi  = +tau - m_t r_t g cos phi - m_t r_t (2 l' phi_l' cos psi - l phi_l'^2 sin psi).
// M is the kinetic-energy matrix, positive definite for l > 0, m_t > 0,
// J_t > 0, also with m_l = J_l = 0. The whole body's momentum balance,
// m_l p_l'' + m_t p_t'' = GRF - m g y^, projected on n (n.e = 0,
// n.e_perp = -1, n.t_perp = -cos psi, n.t = sin psi) gives
//   F_N = -S phi_l'' - m_t r_t cos psi phi'' - 2 m l' phi_l'
//         - m_t r_t sin psi phi'^2 - m g cos phi_l,
// linear in tau through q'' = M^-1 Q: F_N0 is F_N at tau = 0, and F_N1 comes
// from q1'' = M^-1 [0, -1, 1] (the tau column of Q) as
//   F_N1 = -S phi_l1'' - m_t r_t cos psi phi1''.
// Massless leg (m_l = J_l = 0): F_N1 = 1 / l and F_N0 = 0 (the torque is then
// the only moment about the foot), i.e. GRF = F_leg e + (tau / l) n of the
// TSLIP and eVPPC reduces to [P1] eq. 2 (tested).
//
// Geometry: VPP - f = l e + r_t t + r_VPP u, u = (cos(phi+gamma), sin(phi+gamma)),
// = a e + b n with a = l + r_t cos psi + r_VPP cos(psi - gamma),
// b = r_t sin psi + r_VPP sin(psi - gamma) (docs/conventions.md, VPPC).
// GRF is parallel to it iff F_N a = F_leg b, so F_N* = F_leg b / a and
//   tau = (F_N* - F_N0) / F_N1.                                   (B.2)
//
// Relation to [P1] App. A/B. (A.1)-(A.8) use the hip coordinates
// q = [x, y, phi_l, phi] and a multiplier F_N for the constraint
// (h - f).n = 0; its gradient (A.7) and the velocity term (A.8),
// C = 2 phi_l' (e.h') - phi_l'^2 (h - f).n, agree with the derivation above,
// and B.2 is the same elimination. As printed: the second line of (A.6)
// must read J q'' + C = 0 (acceleration level, not J q'); (A.3) writes
// phi_t for phi; and Gamma = [0, 0, tau, 0, 0, -tau] applies +tau to the leg,
// the opposite of our sign (the trunk gets +tau). The minimal coordinates
// are used here because the 4x4 matrix T^T M T of App. A becomes singular
// as m_l, J_l -> 0, whereas M above stays well conditioned in that limit.
//
// Assumptions: rigid bodies, exact parameters and full-state measurement
// ([P1]: eVPPC "requires the knowledge of the full system states"); the foot
// point does not slip. The leg's CoM lies on the leg axis.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// One stance configuration of XTSLIP, SI units, radians; foot at (foot_x, 0).
struct XtslipStance {
  double m_t, J_t, r_t;  // trunk: mass, inertia about its CoM, hip -> CoM
  double m_l, J_l, r_l;  // leg: mass, inertia about its CoM, hip -> CoM (towards the foot)
  double g;
  double foot_x;
  double leg_length, leg_rate;       // l, dl/dt
  double leg_angle, leg_angle_rate;  // phi_l, dphi_l/dt
  double trunk_angle, trunk_rate;    // phi, dphi/dt
  double leg_force;                  // F_leg along e
};

// The constraint force F_N (along n) that results from hip torque tau:
// F_N = f0 + f1 tau (f0 in N, f1 in 1/m).
struct ConstraintForceLaw {
  double f0, f1;
};

// F_N0 and F_N1 above. Throws std::invalid_argument for bodies the reader
// never accepts (m_t <= 0, J_t <= 0, a negative m_l, J_l, r_t or r_l,
// non-finite values), LawFailure for a state it cannot use (non-finite, l <= 0).
ConstraintForceLaw xtslipConstraintForce(const XtslipStance& s);

// The eVPPC hip torque (N m), eq. B.2 with the geometry above; r_vpp in m,
// gamma in rad. Throws LawFailure (the run ends as law_failure) when tau
// cannot steer the GRF (|F_N1| l < 1e-12; F_N1 l = 1 for a massless leg),
// when the VPP lies on the line through the foot perpendicular to the leg
// (|a| < 1e-12 (l + r_t + |r_vpp|)) or for a non-finite r_vpp, gamma; and
// as xtslipConstraintForce.
double evppcTorque(const XtslipStance& s, double r_vpp, double gamma);

class Evppc : public HipTorqueLaw {
 public:
  // Masses, inertias and distances from the model's trunk and leg, gravity
  // from the model. Throws std::invalid_argument for a non-finite r_vpp or
  // model values xtslipConstraintForce would reject.
  Evppc(double r_vpp, const ModelParams& model);
  // B.2 needs the absolute angles and all rates: the full state.
  static constexpr SensorSet kSensors = kFullState;
  SensorSet sensors() const override { return kSensors; }
  // gamma from the VPP angle in force (s.vppAngle()), as Vppc.
  double stanceTorque(const SignalView& s) const override;

 private:
  double r_vpp_;
  double m_t_, J_t_, r_t_;
  double m_l_, J_l_, r_l_;
  double g_;
};

}  // namespace vppsim
