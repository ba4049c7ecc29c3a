// The XTSLIP equations of motion written out ([P1] 2.1.2, App. A), in the
// coordinates of the Simbody model (bodies/xtslip_model.h), as pure
// functions: no Simbody, no heap. The derivation is docs/engines.md,
// "Native XTSLIP".
//
// q = [phi, x_t, y_t, psi], u = q'. With t = (cos phi, sin phi), the leg axis
// e = (cos phi_l, sin phi_l), phi_l = phi + psi, n = (e_y, -e_x):
//   hip h = p_t - r_t t, leg CoM p_l = h - r_l e,
//   M(q) = m_t Jt^T Jt + J_t w_t^T w_t + m_l Jl^T Jl + J_l w_l^T w_l (Jacobians of
//          p_t, p_l; w_t = [1 0 0 0], w_l = [1 0 0 1]),
//   Q = gravity + F_leg e at the hip + [0 0 0 -tau] - m_l Jl^T (r_t phi'^2 t + r_l phi_l'^2 e).
// Stance: the foot f = (foot_x, 0) stays on the leg axis,
//   c(q) = (h - f) x e = 0,  G = dc/dq = [r_t cos psi + l, sin phi_l, -cos phi_l, l],
//   l = (h - f).e,  G' u = r_t phi'^2 sin psi + 2 phi_l' (h'.e) - phi_l'^2 c,
// and the constraint force F_N n at the foot enters as G^T F_N:
//   [M G^T; G 0] [u'; -F_N] = [Q; -G' u],
// solved by its Schur complement, F_N = (-G' u - G M^-1 Q) / (G M^-1 G^T),
// with Eigen's closed-form 4x4 inverse of M; for a massless leg
// (J_l + m_l r_l^2 = 0, M singular) as the 5x5 system (LU), which stays
// regular. Flight: u' = M^-1 Q. The touchdown impulse is the constraint
// impulse that removes G u-: M du = G^T P, G (u- + du) = 0.
#pragma once

#include <array>

#include "bodies/geometry.h"
#include "bodies/parameters.h"

namespace vppsim {

// The two bodies of XTSLIP (SI): trunk mass, inertia about its CoM, hip ->
// CoM distance; the same for the leg (its CoM on the leg axis towards the
// foot); gravity.
struct XtslipInertia {
  double m_t, J_t, r_t, m_l, J_l, r_l, g;
};
// From p.trunk.*, p.leg.mass/inertia/hip_to_com and p.gravity.
XtslipInertia xtslipInertia(const ModelParams& p);

// Simbody's coordinates of bodies/xtslip_model.h: q = [phi, x_t, y_t, psi]
// (trunk angle, trunk CoM, hip angle psi = phi_l - phi), u = q'.
using Coordinates4 = std::array<double, 4>;

struct XtslipLoads {
  double hip_torque = 0;  // tau: +tau on the trunk, -tau on the leg (N m)
  bool stance = false;    // the foot at (foot_x, 0) held on the leg axis
  double foot_x = 0;      // m
  double leg_force = 0;   // F_leg (N) along e_l on the leg body at the hip; stance only
};

struct XtslipAccelerations {
  Coordinates4 udot{};
  double normal_force = 0;  // F_N: the constraint force on the leg, along n (N); 0 in flight
  Point2 grf;               // ground reaction on the foot: m_t a_t + m_l a_l + m g e_y (N); 0 in flight
};

// The equations of motion M(q) u' = Q(q, u) + G^T F_N, G u' = -G' u in
// stance. Throws std::domain_error in flight when M is not positive definite
// (a massless leg has no flight dynamics).
XtslipAccelerations xtslipAccelerations(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u,
                                        const XtslipLoads& loads);

// The perfectly inelastic touchdown impulse perpendicular to the leg:
// u+ = u- - M^-1 G^T (G M^-1 G^T)^-1 G u-. Returns the kinetic energy
// removed (J).
double xtslipTouchdownImpulse(const XtslipInertia& b, const Coordinates4& q, Coordinates4& u, double foot_x);

// Kinetic energy (J).
double xtslipKineticEnergy(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u);

// The stance constraint's position error c (the foot's distance from the
// leg axis, m; as XtslipModel::footOffAxis) and velocity error G u (m/s).
double xtslipConstraintPosition(const XtslipInertia& b, const Coordinates4& q, double foot_x);
double xtslipConstraintVelocity(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u,
                                double foot_x);

// Projects q, then u, onto the stance constraint when either error exceeds
// tol: Newton steps of c along M^-1 G^T (the smallest change in the
// kinetic-energy metric) until |c| <= 1e-3 tol (at most 4), then the
// velocity impulse as at touchdown. Returns true if it moved the state.
bool xtslipProjectOntoStance(const XtslipInertia& b, Coordinates4& q, Coordinates4& u, double foot_x,
                             double tol);

}  // namespace vppsim
