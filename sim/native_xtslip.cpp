// The XTSLIP equations of motion, touchdown impulse and stance projection;
// see native_xtslip.h and docs/engines.md ("Native XTSLIP"). Mass matrix and
// generalised forces are [P1] (A.1)-(A.5) in the Simbody coordinates, the
// constraint (A.6)-(A.8) with c = (h - f) x e.
#include "sim/native_xtslip.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace vppsim {

namespace {

using Vector4 = Eigen::Vector4d;
using Row4 = Eigen::RowVector4d;
using Matrix4 = Eigen::Matrix4d;

// The trigonometry of one configuration, and the vectors built from it.
struct Pose {
  double ct, st;      // t = (cos phi, sin phi), the trunk axis hip -> CoM
  double cl, sl;      // e = (cos phi_l, sin phi_l), the leg axis foot -> hip
  double cpsi, spsi;  // t.e = cos psi, t.n = sin psi
  double hx, hy;      // the hip h = p_t - r_t t
};

Pose poseOf(const XtslipInertia& b, const Coordinates4& q) {
  Pose p;
  p.ct = std::cos(q[0]), p.st = std::sin(q[0]);
  p.cpsi = std::cos(q[3]), p.spsi = std::sin(q[3]);
  // phi_l = phi + psi by the addition theorem, as Simbody composes the
  // trunk's and the pin's rotations (and two sines and cosines fewer).
  p.cl = p.ct * p.cpsi - p.st * p.spsi, p.sl = p.st * p.cpsi + p.ct * p.spsi;
  p.hx = q[1] - b.r_t * p.ct, p.hy = q[2] - b.r_t * p.st;
  return p;
}

// M = sum over the bodies of m J^T J + I w^T w. The leg CoM moves as
// v_l = v_t + (r_t n_t + r_l n) phi' + r_l n psi' with n_t = (sin phi,
// -cos phi); the trunk CoM is the coordinate (x_t, y_t).
Matrix4 massMatrix(const XtslipInertia& b, const Pose& p) {
  const double m = b.m_t + b.m_l;
  const double sx = b.r_l * p.sl, sy = -b.r_l * p.cl;  // r_l n
  const double ax = b.r_t * p.st + sx, ay = -b.r_t * p.ct + sy;
  const double rr = b.r_t * b.r_l * p.cpsi;
  const double m33 = b.J_l + b.m_l * b.r_l * b.r_l;
  Matrix4 M;
  M(0, 0) = b.J_t + m33 + b.m_l * (b.r_t * b.r_t + 2 * rr);
  M(0, 1) = b.m_l * ax, M(0, 2) = b.m_l * ay, M(0, 3) = m33 + b.m_l * rr;
  M(1, 1) = m, M(1, 2) = 0, M(1, 3) = b.m_l * sx;
  M(2, 2) = m, M(2, 3) = b.m_l * sy;
  M(3, 3) = m33;
  return M.selfadjointView<Eigen::Upper>();
}

// Q: gravity on both CoMs, F_leg e at the hip (stance), -tau on psi (+tau on
// the trunk and -tau on the leg cancel on phi), minus the velocity terms
// m_l Jl^T kappa of the leg CoM's acceleration a_l = Jl u' + kappa,
// kappa = r_t phi'^2 t + r_l phi_l'^2 e.
Vector4 generalisedForces(const XtslipInertia& b, const Pose& p, const Coordinates4& u,
                          const XtslipLoads& loads) {
  const double w = u[0], wl = u[0] + u[3];
  const double kx = b.r_t * w * w * p.ct + b.r_l * wl * wl * p.cl;
  const double ky = b.r_t * w * w * p.st + b.r_l * wl * wl * p.sl;
  const double rrs = b.m_l * b.r_t * b.r_l * p.spsi;
  const double f = loads.stance ? loads.leg_force : 0.0;
  Vector4 Q;
  Q(0) = b.m_l * b.g * (b.r_t * p.ct + b.r_l * p.cl) - rrs * (w * w - wl * wl) - b.r_t * f * p.spsi;
  Q(1) = f * p.cl - b.m_l * kx;
  Q(2) = f * p.sl - (b.m_t + b.m_l) * b.g - b.m_l * ky;
  Q(3) = b.m_l * b.g * b.r_l * p.cl - rrs * w * w - loads.hip_torque;
  return Q;
}

// The stance constraint c = (h - f) x e and its gradient G (the Jacobian of
// the leg body's point at the foot, projected on n; l = (h - f).e).
struct Constraint {
  double c, l;
  Row4 G;
};

Constraint constraintOf(const XtslipInertia& b, const Pose& p, double foot_x) {
  const double dx = p.hx - foot_x, dy = p.hy;
  Constraint k;
  k.c = dx * p.sl - dy * p.cl;
  k.l = dx * p.cl + dy * p.sl;
  k.G << b.r_t * p.cpsi + k.l, p.sl, -p.cl, k.l;
  return k;
}

// G' u = c'' - G u': the velocity part of the constraint's second derivative.
double constraintBias(const XtslipInertia& b, const Pose& p, const Constraint& k, const Coordinates4& u) {
  const double w = u[0], wl = u[0] + u[3];
  const double hip_along_leg = u[1] * p.cl + u[2] * p.sl - b.r_t * w * p.spsi;  // h'.e
  return b.r_t * w * w * p.spsi + 2 * wl * hip_along_leg - wl * wl * k.c;
}

// M is singular only when the leg has no inertia about the hip
// (J_l + m_l r_l^2 = 0, a massless leg); it is positive definite otherwise
// (m_t, J_t > 0).
bool regular(const Matrix4& M) { return M(3, 3) > 0; }

// M^-1 by Eigen's closed-form 4x4 inverse: about 20 ns, where LLT or LDLT
// of this fixed size takes 90 with its solve, and the mass matrix is well
// conditioned (its eigenvalues span the masses and the inertias).
Matrix4 inverseOf(const Matrix4& M) { return M.inverse(); }

// The saddle-point system M x = f + G^T lambda, G x = gamma. For a regular
// M by the Schur complement: x0 = M^-1 f, y = M^-1 G^T,
// lambda = (gamma - G x0) / (G y), x = x0 + lambda y. For a massless leg by
// the 5x5 [M G^T; G 0] [x; -lambda] = [f; gamma] (LU with partial pivoting),
// regular while M is positive definite on G's null space, which holds
// there too.
struct Constrained {
  Vector4 x;
  double lambda;
};

Constrained solveConstrained(const Matrix4& M, const Row4& G, const Vector4& f, double gamma) {
  if (regular(M)) {
    const Matrix4 Minv = inverseOf(M);
    const Vector4 x0 = Minv * f, y = Minv * G.transpose();
    const double lambda = (gamma - G.dot(x0)) / G.dot(y);
    return {x0 + lambda * y, lambda};
  }
  Eigen::Matrix<double, 5, 5> K;
  K.topLeftCorner<4, 4>() = M;
  K.topRightCorner<4, 1>() = G.transpose();
  K.bottomLeftCorner<1, 4>() = G;
  K(4, 4) = 0;
  Eigen::Matrix<double, 5, 1> rhs;
  rhs << f, gamma;
  const Eigen::Matrix<double, 5, 1> z = K.partialPivLu().solve(rhs);
  return {z.head<4>(), -z(4)};
}

// Newton for the whole body: m_t a_t + m_l a_l + m g e_y, with
// a_l = a_t + (r_t n_t + r_l n) phi'' + r_l n psi'' + kappa (massMatrix,
// generalisedForces).
Point2 groundReaction(const XtslipInertia& b, const Pose& p, const Coordinates4& u, const Vector4& udot) {
  const double w = u[0], wl = u[0] + u[3];
  const double sx = b.r_l * p.sl, sy = -b.r_l * p.cl;
  const double ax = b.r_t * p.st + sx, ay = -b.r_t * p.ct + sy;
  const double alx = udot(1) + ax * udot(0) + sx * udot(3) + b.r_t * w * w * p.ct + b.r_l * wl * wl * p.cl;
  const double aly = udot(2) + ay * udot(0) + sy * udot(3) + b.r_t * w * w * p.st + b.r_l * wl * wl * p.sl;
  return {b.m_t * udot(1) + b.m_l * alx, b.m_t * udot(2) + b.m_l * aly + (b.m_t + b.m_l) * b.g};
}

Vector4 asVector(const Coordinates4& a) { return Vector4(a[0], a[1], a[2], a[3]); }

void add(Coordinates4& a, const Vector4& d) {
  for (int i = 0; i < 4; ++i) a[i] += d(i);
}

// The impulse that removes the velocity error G u: M du = G^T P,
// G (u + du) = 0 (the constraint's own impulse, so angular momentum about
// the foot is kept).
void removeVelocityError(const XtslipInertia& b, const Pose& p, const Constraint& k, Coordinates4& u) {
  const double verr = k.G.dot(asVector(u));
  add(u, solveConstrained(massMatrix(b, p), k.G, Vector4::Zero(), -verr).x);
}

}  // namespace

XtslipInertia xtslipInertia(const ModelParams& p) {
  return {p.trunk.mass,  p.trunk.inertia,  p.trunk.hip_to_com, p.leg.mass,
          p.leg.inertia, p.leg.hip_to_com, p.gravity};
}

XtslipAccelerations xtslipAccelerations(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u,
                                        const XtslipLoads& loads) {
  const Pose p = poseOf(b, q);
  const Matrix4 M = massMatrix(b, p);
  const Vector4 Q = generalisedForces(b, p, u, loads);
  XtslipAccelerations out;
  Vector4 udot;
  if (loads.stance) {
    const Constraint k = constraintOf(b, p, loads.foot_x);
    const Constrained s = solveConstrained(M, k.G, Q, -constraintBias(b, p, k, u));
    udot = s.x;
    out.normal_force = s.lambda;
  } else {
    if (!regular(M)) throw std::domain_error("xtslipAccelerations: a massless leg has no flight dynamics");
    udot = inverseOf(M) * Q;
  }
  for (int i = 0; i < 4; ++i) out.udot[i] = udot(i);
  if (loads.stance) out.grf = groundReaction(b, p, u, udot);
  return out;
}

double xtslipTouchdownImpulse(const XtslipInertia& b, const Coordinates4& q, Coordinates4& u, double foot_x) {
  const Pose p = poseOf(b, q);
  const double before = xtslipKineticEnergy(b, q, u);
  removeVelocityError(b, p, constraintOf(b, p, foot_x), u);
  return before - xtslipKineticEnergy(b, q, u);
}

double xtslipKineticEnergy(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u) {
  // From the bodies' velocities, independently of massMatrix.
  const Pose p = poseOf(b, q);
  const double w = u[0], wl = u[0] + u[3];
  const double hvx = u[1] + b.r_t * w * p.st, hvy = u[2] - b.r_t * w * p.ct;
  const double lvx = hvx + b.r_l * wl * p.sl, lvy = hvy - b.r_l * wl * p.cl;
  return 0.5 * (b.m_t * (u[1] * u[1] + u[2] * u[2]) + b.J_t * w * w + b.m_l * (lvx * lvx + lvy * lvy) +
                b.J_l * wl * wl);
}

double xtslipConstraintPosition(const XtslipInertia& b, const Coordinates4& q, double foot_x) {
  return constraintOf(b, poseOf(b, q), foot_x).c;
}

double xtslipConstraintVelocity(const XtslipInertia& b, const Coordinates4& q, const Coordinates4& u,
                                double foot_x) {
  return constraintOf(b, poseOf(b, q), foot_x).G.dot(asVector(u));
}

bool xtslipProjectOntoStance(const XtslipInertia& b, Coordinates4& q, Coordinates4& u, double foot_x,
                             double tol) {
  // Newton converges quadratically: from an integration step's error of
  // 1e-6 m, two steps reach rounding; the target sits well below tol so that
  // the next step's check starts from (almost) zero.
  constexpr int kMaxNewtonSteps = 4;
  constexpr double kTarget = 1e-3;
  Pose p = poseOf(b, q);
  Constraint k = constraintOf(b, p, foot_x);
  const bool position = std::abs(k.c) > tol;
  if (!position && std::abs(k.G.dot(asVector(u))) <= tol) return false;
  // Newton on c along M^-1 G^T: the smallest kinetic-energy-metric step,
  // M dq = G^T mu, G dq = -c (q' = u, so the metric of u serves q).
  for (int i = 0; position && i < kMaxNewtonSteps && std::abs(k.c) > kTarget * tol; ++i) {
    add(q, solveConstrained(massMatrix(b, p), k.G, Vector4::Zero(), -k.c).x);
    p = poseOf(b, q);
    k = constraintOf(b, p, foot_x);
  }
  removeVelocityError(b, p, k, u);
  return true;
}

}  // namespace vppsim
