// Tests of the exact VPPC for XTSLIP, `evppc` ([P1] App. B, eq. B.2;
// derivation in controllers/evppc.h, minimal coordinates [l, phi_l, phi]).
//
// The independent reference is a second formulation of the same stance
// written in the test: the Newton-Euler equations of trunk and leg as one
// 9x9 linear system (CoM accelerations, angular accelerations, hip pin force,
// F_N) with the pin's acceleration coupling and the second derivative of
// "the foot stays on the leg axis". Against it: F_N(tau) = f0 + f1 tau on
// random states, the GRF line through the VPP under the eVPPC torque, the
// massless-leg limit against [P1] eq. 2 (vppcTorque), the guards, and the
// registry entry with its signal mapping.
//
// Measured values are printed ("[Evppc...]" lines) so that the tolerances
// can be re-justified when the formulation changes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <utility>

#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/evppc.h"
#include "controllers/registry.h"
#include "controllers/vppc.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

struct Vec {
  double x, y;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y}; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
Vec perp(Vec a) { return {-a.y, a.x}; }  // turned counter-clockwise: k x a
Vec unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The stance's geometry from the state, built from points and body axes.
struct Pose {
  Vec foot, axis_leg, axis_trunk, hip, com_leg, com_trunk, vel_com_leg;
  Vec normal;  // the leg axis turned clockwise, the direction of F_N
};

Pose pose(const XtslipStance& s) {
  Pose p;
  p.foot = {s.foot_x, 0.0};
  p.axis_leg = unit(s.leg_angle);
  p.axis_trunk = unit(s.trunk_angle);
  p.normal = -1.0 * perp(p.axis_leg);
  p.hip = p.foot + s.leg_length * p.axis_leg;
  p.com_leg = p.hip - s.r_l * p.axis_leg;
  p.com_trunk = p.hip + s.r_t * p.axis_trunk;
  // Hip velocity from d/dt (foot + l u), then the leg CoM as a point of the
  // rigid leg: v = v_hip + omega k x (p - hip).
  const Vec vel_hip = s.leg_rate * p.axis_leg + s.leg_length * s.leg_angle_rate * perp(p.axis_leg);
  p.vel_com_leg = vel_hip + s.leg_angle_rate * perp(p.com_leg - p.hip);
  return p;
}

// F_N for hip torque tau from the 9x9 Newton-Euler system. Unknowns
// z = [a_t (2), alpha_t, a_l (2), alpha_l, P (2), F_N]; P is the force of the
// leg on the trunk at the hip, the leg receives -P; GRF = F_leg u + F_N n at
// the foot.
double newtonEulerNormalForce(const XtslipStance& s, double tau) {
  const Pose p = pose(s);
  const Vec rt = p.hip - p.com_trunk;  // CoM -> hip, trunk
  const Vec rl = p.hip - p.com_leg;    // CoM -> hip, leg
  const Vec rf = p.foot - p.com_leg;   // CoM -> foot, leg
  const double wt = s.trunk_rate, wl = s.leg_angle_rate;
  Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> rhs = Eigen::Matrix<double, 9, 1>::Zero();
  enum { atx, aty, alt, alx, aly, all, px, py, fn };
  // Trunk: m_t a_t = P - m_t g y^.
  A(0, atx) = s.m_t;
  A(0, px) = -1;
  A(1, aty) = s.m_t;
  A(1, py) = -1;
  rhs(1) = -s.m_t * s.g;
  // Trunk: J_t alpha_t = tau + rt x P.
  A(2, alt) = s.J_t;
  A(2, px) = rt.y;
  A(2, py) = -rt.x;
  rhs(2) = tau;
  // Leg: m_l a_l = F_leg u + F_N n - P - m_l g y^.
  A(3, alx) = s.m_l;
  A(3, px) = 1;
  A(3, fn) = -p.normal.x;
  rhs(3) = s.leg_force * p.axis_leg.x;
  A(4, aly) = s.m_l;
  A(4, py) = 1;
  A(4, fn) = -p.normal.y;
  rhs(4) = s.leg_force * p.axis_leg.y - s.m_l * s.g;
  // Leg: J_l alpha_l = -tau + rf x GRF + rl x (-P).
  A(5, all) = s.J_l;
  A(5, fn) = -cross(rf, p.normal);
  A(5, px) = -rl.y;
  A(5, py) = rl.x;
  rhs(5) = -tau + cross(rf, s.leg_force * p.axis_leg);
  // The hip's acceleration as a point of the trunk equals that as a point of
  // the leg: a + alpha k x r - omega^2 r.
  const Vec kt = perp(rt), kl = perp(rl);
  A(6, atx) = 1;
  A(6, alt) = kt.x;
  A(6, alx) = -1;
  A(6, all) = -kl.x;
  A(7, aty) = 1;
  A(7, alt) = kt.y;
  A(7, aly) = -1;
  A(7, all) = -kl.y;
  rhs(6) = wt * wt * rt.x - wl * wl * rl.x;
  rhs(7) = wt * wt * rt.y - wl * wl * rl.y;
  // (foot - p_l) x u = 0 differentiated twice, u' = omega k x u:
  // -a_l x u + alpha rf x (k x u) = 2 omega v_l x (k x u) + omega^2 rf x u.
  const Vec ku = perp(p.axis_leg);
  A(8, alx) = -p.axis_leg.y;
  A(8, aly) = p.axis_leg.x;
  A(8, all) = cross(rf, ku);
  rhs(8) = 2 * wl * cross(p.vel_com_leg, ku) + wl * wl * cross(rf, p.axis_leg);
  const Eigen::Matrix<double, 9, 1> z = A.fullPivLu().solve(rhs);
  return z(fn);
}

// A stance state with XTSLIP-like masses, poses and rates of a hop.
XtslipStance randomStance(std::mt19937_64& rng) {
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  XtslipStance s;
  s.m_t = u(30, 90);
  s.J_t = u(2, 15);
  s.r_t = u(0, 0.4);
  s.m_l = u(1, 40);
  s.J_l = u(0.1, 5);
  s.r_l = u(0.1, 0.6);
  s.g = 9.81;
  s.foot_x = u(-2, 2);
  s.leg_length = u(0.7, 1.1);
  s.leg_rate = u(-2, 2);
  s.leg_angle = u(60, 120) * kDeg;
  s.leg_angle_rate = u(-5, 5);
  s.trunk_angle = u(50, 130) * kDeg;
  s.trunk_rate = u(-5, 5);
  s.leg_force = u(200, 3000);
  return s;
}

// --- The constraint force against Newton-Euler -------------------------------

TEST(EvppcConstraintForce, MatchesNewtonEulerOnRandomStates) {
  // Both sides solve well-conditioned systems (3x3 SPD and 9x9 full-pivot LU
  // with entries of O(1) to O(100) SI units), so they agree to rounding,
  // ~1e-13 relative; 1e-9 relative to the forces involved leaves room for
  // the conditioning of the 9x9 system and flags any modelling difference
  // (a wrong term is of order 1 relative).
  std::mt19937_64 rng(20130602);
  std::uniform_real_distribution<double> torque(-300, 300);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const XtslipStance s = randomStance(rng);
    const ConstraintForceLaw law = xtslipConstraintForce(s);
    for (double tau : {0.0, torque(rng), torque(rng)}) {
      const double reference = newtonEulerNormalForce(s, tau);
      const double scale = std::max({std::abs(reference), std::abs(law.f0), std::abs(law.f1 * tau)});
      const double err = std::abs(law.f0 + law.f1 * tau - reference) / scale;
      worst = std::max(worst, err);
      ASSERT_LE(err, 1e-9) << "state " << i << ", tau " << tau;
    }
  }
  std::printf("[EvppcConstraintForce] max relative |f0 + f1 tau - F_N(Newton-Euler)| = %.3g\n", worst);
}

TEST(EvppcConstraintForce, MasslessLegGivesTauOverLength) {
  // m_l = J_l = 0: the leg's moment balance about the foot is
  // l (e x GRF) = -tau, so F_N = tau / l exactly (docs/conventions.md).
  std::mt19937_64 rng(7);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    XtslipStance s = randomStance(rng);
    s.m_l = 0;
    s.J_l = 0;
    const ConstraintForceLaw law = xtslipConstraintForce(s);
    // Rounding of a 3x3 solve with entries up to ~1e2: 1e-12 of the scale
    // F_leg of the forces (f0) and of 1/l (f1).
    worst = std::max({worst, std::abs(law.f0) / s.leg_force, std::abs(law.f1 * s.leg_length - 1)});
    EXPECT_NEAR(law.f0 / s.leg_force, 0.0, 1e-12);
    EXPECT_NEAR(law.f1 * s.leg_length, 1.0, 1e-12);
  }
  std::printf("[EvppcConstraintForce] massless leg: max |f0|/F_leg, |f1 l - 1| = %.3g\n", worst);
}

// --- The eVPPC torque ------------------------------------------------------------

TEST(EvppcTorque, GrfLinePassesThroughTheVpp) {
  // F_N from the Newton-Euler system at the eVPPC torque. The GRF line misses
  // the VPP by |VPP - foot| (~1 m) times the relative error of F_N (~1e-13,
  // see above); 1e-10 m is the brief's bound.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> r_vpp(-0.3, 0.5), gamma(-20 * kDeg, 20 * kDeg);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const XtslipStance s = randomStance(rng);
    const double rv = r_vpp(rng), gv = gamma(rng);
    const double tau = evppcTorque(s, rv, gv);
    const Pose p = pose(s);
    const Vec grf = s.leg_force * p.axis_leg + newtonEulerNormalForce(s, tau) * p.normal;
    const Vec vpp = p.com_trunk + rv * unit(s.trunk_angle + gv);
    const double distance = std::abs(cross(vpp - p.foot, grf)) / std::hypot(grf.x, grf.y);
    worst = std::max(worst, distance);
    ASSERT_LE(distance, 1e-10) << "state " << i;
    // Points at the VPP, not away from it.
    EXPECT_GT(dot(vpp - p.foot, grf), 0.0);
  }
  std::printf("[EvppcTorque] max distance of the VPP from the GRF line = %.3g m\n", worst);
}

TEST(EvppcTorque, ApproachesMasslessVppcAsLegMassVanishes) {
  // TSLIP: trunk CoM at r_CoM from the hip, VPP relative to it, as here with
  // the trunk CoM. The leg mass changes tau to first order in m_l, J_l:
  // ~ (m_l |a| + J_l |alpha| / l) l with accelerations up to ~1e2 SI units,
  // so 1e-9 kg, kg m^2 shift tau by ~1e-7 N m against F_leg l >= 140 N m:
  // ~1e-9 relative, asserted 1e-7. With m_l = J_l = 0 exactly only rounding
  // remains (1e-12).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> r_vpp(-0.3, 0.5), gamma(-20 * kDeg, 20 * kDeg);
  double worst_small = 0, worst_zero = 0;
  for (int i = 0; i < 1000; ++i) {
    XtslipStance s = randomStance(rng);
    const double rv = r_vpp(rng), gv = gamma(rng);
    const double eq2 = vppcTorque(s.leg_force, s.leg_length, s.leg_angle - s.trunk_angle, s.r_t, rv, gv);
    const double scale = s.leg_force * s.leg_length;
    s.m_l = 1e-9;
    s.J_l = 1e-9;
    const double small = std::abs(evppcTorque(s, rv, gv) - eq2) / scale;
    s.m_l = 0;
    s.J_l = 0;
    const double zero = std::abs(evppcTorque(s, rv, gv) - eq2) / scale;
    worst_small = std::max(worst_small, small);
    worst_zero = std::max(worst_zero, zero);
    ASSERT_LE(small, 1e-7) << "state " << i;
    ASSERT_LE(zero, 1e-12) << "state " << i;
  }
  std::printf("[EvppcTorque] |tau - eq.2| / (F_leg l): m_l = J_l = 1e-9: %.3g, = 0: %.3g\n", worst_small,
              worst_zero);
}

TEST(EvppcTorque, DiffersFromEq2WithTheXtslipLeg) {
  // With [P1] Table 1's XTSLIP leg (26 kg, 2.76 kg m^2, 0.45 m) the exact law
  // is not eq. 2: on a non-symmetric pose the leg's inertia needs extra
  // torque of order m_l |a| l ~ 10..100 N m. This guards against the exact
  // law degenerating to eq. 2 (which would pass the limit test above).
  XtslipStance s{54,  10.6, 0.33,       26,   2.76,      0.45, 9.81, 0.0,
                 0.9, -0.5, 100 * kDeg, -1.5, 85 * kDeg, 0.8,  1500};
  const double exact = evppcTorque(s, 0.05, 0.0);
  const double eq2 = vppcTorque(s.leg_force, s.leg_length, s.leg_angle - s.trunk_angle, s.r_t, 0.05, 0.0);
  std::printf("[EvppcTorque] Table 1 XTSLIP pose: eVPPC %.6g N m, eq. 2 %.6g N m\n", exact, eq2);
  EXPECT_GT(std::abs(exact - eq2), 1.0);
}

TEST(EvppcTorque, SymmetricStanceNeedsNoTorque) {
  // Vertical leg, upright trunk, no rotation, VPP straight above (gamma = 0):
  // the VPP is on the leg axis (b = 0, so F_N* = 0) and by mirror symmetry
  // the torque-free F_N0 is 0, so tau = 0 up to cos(pi/2) ~ 6e-17 rounding.
  XtslipStance s{54, 10.6, 0.33, 26, 2.76, 0.45, 9.81, 0.3, 0.95, -1.0, kPi / 2, 0.0, kPi / 2, 0.0, 1200};
  EXPECT_NEAR(evppcTorque(s, 0.1, 0.0), 0.0, 1e-10);
}

TEST(EvppcTorque, GuardsAndInputChecks) {
  XtslipStance s{54, 10.6, 0.33, 26, 2.76, 0.45, 9.81, 0.0, 1.0, 0.0, kPi / 2, 0.0, kPi / 2, 0.0, 1000};
  // Upright trunk, vertical leg, foot at the origin: hip (0, 1), trunk CoM
  // (0, 1.33). A VPP at (0.5, 0) is on the ground line, perpendicular to the
  // leg through the foot (a = 0 up to rounding): no GRF with F_leg > 0 along
  // the leg points at it. At (0.5, 0.01), a = 0.01 m and the law works.
  auto vppAt = [](double x, double y) {
    const Vec d = Vec{x, y} - Vec{0.0, 1.33};
    return std::make_pair(std::hypot(d.x, d.y), std::atan2(d.y, d.x) - kPi / 2);
  };
  const auto on_line = vppAt(0.5, 0.0), above = vppAt(0.5, 0.01);
  EXPECT_THROW(evppcTorque(s, on_line.first, on_line.second), LawFailure);
  EXPECT_NO_THROW(evppcTorque(s, above.first, above.second));
  XtslipStance bad = s;
  bad.m_t = 0;
  EXPECT_THROW(xtslipConstraintForce(bad), std::invalid_argument);
  bad = s;
  bad.J_l = -1;
  EXPECT_THROW(xtslipConstraintForce(bad), std::invalid_argument);
  bad = s;
  bad.leg_length = 0;
  EXPECT_THROW(xtslipConstraintForce(bad), LawFailure);
  bad = s;
  bad.trunk_rate = std::nan("");
  EXPECT_THROW(xtslipConstraintForce(bad), LawFailure);
  EXPECT_THROW(evppcTorque(s, std::nan(""), 0.0), LawFailure);
}

TEST(EvppcTorque, ThrowsWhereTheTorqueCannotSteerTheGrf) {
  // With [P1] Table 1's masses F_N1 l stays in [0.9, 1.17] over hop-like
  // poses (random search), but a heavy, nearly horizontal leg with a light
  // trunk reverses its sign: F_N1 > 0 at r_l = 0, < 0 at r_l = 0.96 m. The
  // root between them (by bisection on r_l) is a state where tau does not
  // change F_N; there the law must throw.
  XtslipStance s{79.88,  0.1425, 0.2878,  53.45, 0.1676,  0.0,  9.81, 0.0,
                 1.1725, 0.3,    0.12847, 1.0,   3.02907, -0.5, 1000};
  auto f1 = [&s](double r_l) {
    XtslipStance t = s;
    t.r_l = r_l;
    return xtslipConstraintForce(t).f1;
  };
  double lo = 0.0, hi = 0.96;
  ASSERT_GT(f1(lo), 0.0);
  ASSERT_LT(f1(hi), 0.0);
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (f1(mid) > 0 ? lo : hi) = mid;
  }
  s.r_l = std::abs(f1(lo)) < std::abs(f1(hi)) ? lo : hi;
  std::printf("[EvppcTorque] F_N1 = 0 at r_l = %.17g m: F_N1 l = %.3g\n", s.r_l, f1(s.r_l) * s.leg_length);
  EXPECT_THROW(evppcTorque(s, 0.05, 0.0), LawFailure);
  // The Newton-Euler system agrees that tau does not move F_N there:
  // 100 N m would move it by 100 / l ~ 85 N with a massless leg; here by
  // rounding only (1e-9 of the forces, as above).
  EXPECT_NEAR(newtonEulerNormalForce(s, 100.0), newtonEulerNormalForce(s, 0.0), 1e-9 * s.leg_force);
}

// --- Registry declaration and the signal mapping ----------------------------

TEST(EvppcRegistry, DeclaresVppParametersAndFullState) {
  const LawEntry* e = findLaw(Slot::HipTorque, "evppc");
  ASSERT_NE(e, nullptr);
  const LawEntry* vppc = findLaw(Slot::HipTorque, "vppc");
  ASSERT_NE(vppc, nullptr);
  EXPECT_EQ(e->sensors, kFullState);
  ASSERT_EQ(e->params.size(), 2u);
  EXPECT_EQ(e->params[0].name, "r_vpp");
  EXPECT_EQ(e->params[0].unit, Unit::Meter);
  EXPECT_EQ(e->params[0].default_value, 0.08);
  EXPECT_EQ(e->params[0].range.min, -0.5);
  EXPECT_EQ(e->params[0].range.max, 2.0);
  EXPECT_EQ(e->params[1].name, "gamma");
  EXPECT_EQ(e->params[1].unit, vppc->params[1].unit);
  EXPECT_EQ(e->params[1].default_value, vppc->params[1].default_value);
  EXPECT_EQ(e->params[1].range.min, vppc->params[1].range.min);
  EXPECT_EQ(e->params[1].range.max, vppc->params[1].range.max);
  ASSERT_EQ(slotOf(*e), Slot::HipTorque);

  ModelParams model = defaultTslipParams();
  model.trunk.mass = 54;
  model.trunk.inertia = 10.6;
  model.trunk.hip_to_com = 0.33;
  model.leg.mass = 26;
  model.leg.inertia = 2.76;
  model.leg.hip_to_com = 0.45;
  ParamValues p;
  p["r_vpp"] = 0.05;
  p["gamma"] = 3 * kDeg;
  const auto law = makeLaw<HipTorqueLaw>(*e, p, LawContext{model});
  EXPECT_EQ(law->sensors(), kFullState);

  // The law reads the Signals as the stance of evppcTorque, with
  // phi_l' = phi' + psi'.
  Signals sig;
  sig.phase = Phase::StanceCompression;
  sig.foot_x = 0.7;
  sig.leg_length = 0.92;
  sig.leg_rate = -0.4;
  sig.trunk_angle = 88 * kDeg;
  sig.trunk_rate = 0.6;
  sig.hip_angle = 14 * kDeg;
  sig.hip_rate = -1.9;
  sig.leg_angle = sig.trunk_angle + sig.hip_angle;
  sig.leg_force = 1700;
  sig.vpp_angle = 3 * kDeg;
  const XtslipStance expected{54,
                              10.6,
                              0.33,
                              26,
                              2.76,
                              0.45,
                              model.gravity,
                              0.7,
                              0.92,
                              -0.4,
                              sig.leg_angle,
                              0.6 - 1.9,
                              sig.trunk_angle,
                              0.6,
                              1700};
  EXPECT_DOUBLE_EQ(law->stanceTorque(SignalView(sig, law->sensors())), evppcTorque(expected, 0.05, 3 * kDeg));
}

}  // namespace
}  // namespace vppsim
