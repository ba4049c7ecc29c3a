// The native XTSLIP equations (sim/native_xtslip.h) against the Simbody
// model (bodies/xtslip_model.h) and against independent expectations:
//   flight:    u' = Simbody's getUDot(), without and with a hip torque;
//   stance:    u' and the GRF = Simbody's with the stance constraint, the leg
//              spring and a hip torque, and GRF = F_leg e + F_N n; off the
//              axis, d(G u)/dt = 0 by central differences;
//   touchdown: u+ and the energy loss = XtslipModel::touchDown's; angular
//              momentum about the foot kept, G u+ = 0, loss >= 0;
//   projection back under tol, and no change on the constraint;
//   massless leg (native only): F_N = tau / l, GRF = F_leg e + (tau / l) n
//              ([P1] eq. 2, docs/conventions.md) and the trunk's rotation
//              J_t phi'' = tau + (h - p_t) x GRF ([P2] eq. 4).
// At random states (fixed seed) of four bodies: [P1] Table 1, a 10 kg leg,
// a trunk CoM at the hip (r_t = 0) and the light leg of the leg-mass family
// at p = 0.005 ([P1] 3.2.1). Relative differences are
// max_i |a_i - b_i| / max_i |b_i|; the worst are printed ("[NativeXtslip...]").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "bodies/units.h"
#include "bodies/simbody_bodies.h"
#include "bodies/xtslip_model.h"
#include "forces/xtslip_forces.h"
#include "sim/native_xtslip.h"

namespace vppsim {
namespace {

struct Case {
  const char* name;
  ModelParams params;
};

std::vector<Case> cases() {
  ModelParams table1 = defaultXtslipParams();
  table1.leg.damping_ratio = 0.1;
  ModelParams leg10 = table1;
  leg10.leg.mass = 10.0;
  ModelParams centred = table1;
  centred.trunk.hip_to_com = 0.0;
  ModelParams light = xtslipFamily(0.005);  // m_l 0.4 kg: M's condition number ~1e3
  light.leg.damping_ratio = 0.1;
  return {{"Table 1", table1}, {"m_l 10 kg", leg10}, {"r_t 0", centred}, {"family p 0.005", light}};
}

// +tau on the trunk, -tau on the leg, as XtslipHipActuator applies it.
class ConstantHipTorque : public SimTK::Force::Custom::Implementation {
 public:
  ConstantHipTorque(const SimbodyXtslip& model, double tau) : model_(model), tau_(tau) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    model_.trunk().applyBodyTorque(s, SimTK::Vec3(0, 0, tau_), body_forces);
    model_.leg().applyBodyTorque(s, SimTK::Vec3(0, 0, -tau_), body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimbodyXtslip& model_;
  double tau_;
};

// A Simbody XTSLIP (gravity built in) with a constant hip torque and the
// leg spring, and its state.
struct Rig {
  Rig(const ModelParams& p, double tau) : model(p), bodies(model), dynamics(bodies) {
    SimTK::Force::Custom(bodies.forces(), new ConstantHipTorque(bodies, tau));
    SimTK::Force::Custom(bodies.forces(), new XtslipLegSpring(bodies));
    dynamics.realizeTopology();
    s = dynamics.defaultState();
  }
  ModelState x() const { return bodies.read(s); }
  // Starts a stance at foot_x with the rest length l_r: the Simbody
  // touchdown impact; returns its energy loss.
  double touchDown(double foot_x, double l_r) {
    ModelState now = x();
    now.hybrid.phase = Phase::StanceCompression;
    now.hybrid.foot_x = foot_x;
    now.hybrid.rest_length = l_r;
    bodies.write(now, s);
    return bodies.touchDown(s);
  }
  // Ends the stance (the constraint off).
  void liftOff() {
    ModelState now = x();
    now.hybrid.phase = Phase::FlightAscent;
    bodies.write(now, s);
  }
  void set(const Coordinates4& q, const Coordinates4& u) {
    for (int i = 0; i < 4; ++i) s.updQ()[i] = q[i], s.updU()[i] = u[i];
  }
  Coordinates4 u() const { return {s.getU()[0], s.getU()[1], s.getU()[2], s.getU()[3]}; }
  XtslipModel model;
  SimbodyXtslip bodies;
  SimbodyDynamics dynamics;
  SimTK::State s;
};

template <class A, class B>
double relative(const A& a, const B& b, int n) {
  double diff = 0, scale = 0;
  for (int i = 0; i < n; ++i)
    diff = std::max(diff, std::abs(a[i] - b[i])), scale = std::max(scale, std::abs(b[i]));
  return diff / scale;
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<>(lo, hi)(rng);
}

Coordinates4 randomVelocity(std::mt19937& rng) {
  return {uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -6, 6)};
}

// A configuration with the foot at (foot_x, 0) on the leg axis, the leg
// l long: h = f + l e, p_t = h + r_t t.
struct StanceState {
  Coordinates4 q;
  double foot_x;
};

StanceState randomStance(std::mt19937& rng, double r_t) {
  const double phi = uniform(rng, 60, 120) * kDeg, psi = uniform(rng, -50, 50) * kDeg;
  const double phi_l = phi + psi, l = uniform(rng, 0.7, 1.0), foot_x = uniform(rng, -1, 1);
  const double hx = foot_x + l * std::cos(phi_l), hy = l * std::sin(phi_l);
  return {{phi, hx + r_t * std::cos(phi), hy + r_t * std::sin(phi), psi}, foot_x};
}

using Vector2 = std::array<double, 2>;

Vector2 components(Point2 p) { return {p.x, p.y}; }

Vector2 grfOf(const SimbodyXtslip& bodies, const SimTK::State& s) {
  const Force2 f = bodies.groundReaction(s, 0.0);
  return {f.x, f.y};
}

double axisX(const Coordinates4& q) { return std::cos(q[0] + q[3]); }
double axisY(const Coordinates4& q) { return std::sin(q[0] + q[3]); }

TEST(NativeXtslipFlight, AccelerationsMatchSimbody) {
  std::mt19937 rng(17);
  for (const Case& c : cases()) {
    const XtslipInertia b = xtslipInertia(c.params);
    for (double tau : {0.0, 40.0}) {
      Rig rig(c.params, tau);
      double worst = 0;
      for (int k = 0; k < 20; ++k) {
        const Coordinates4 q = {uniform(rng, 0.5, 2.5), uniform(rng, -1, 1), uniform(rng, 0.5, 1.5),
                                uniform(rng, -1.5, 1.5)};
        const Coordinates4 u = randomVelocity(rng);
        rig.set(q, u);
        rig.bodies.system().realize(rig.s, SimTK::Stage::Acceleration);
        XtslipLoads loads;
        loads.hip_torque = tau;
        const XtslipAccelerations a = xtslipAccelerations(b, q, u, loads);
        worst = std::max(worst, relative(a.udot, rig.s.getUDot(), 4));
        EXPECT_EQ(a.normal_force, 0.0);
        EXPECT_EQ(a.grf.x, 0.0);
        EXPECT_EQ(a.grf.y, 0.0);
        EXPECT_NEAR(xtslipKineticEnergy(b, q, u), rig.model.kineticEnergy(rig.x()),
                    1e-12 * rig.model.kineticEnergy(rig.x()));
      }
      std::printf("[NativeXtslipFlight] %s, tau %g N m: worst relative |u' - Simbody| %.2e\n", c.name, tau,
                  worst);
      EXPECT_LE(worst, 1e-12) << c.name;
    }
  }
}

// The stance state of Simbody as XtslipModel::touchDown leaves it, with the
// leg spring on: the native touchdown impulse and accelerations at it.
TEST(NativeXtslipStance, AccelerationsAndGroundReactionMatchSimbody) {
  std::mt19937 rng(18);
  for (const Case& c : cases()) {
    const XtslipInertia b = xtslipInertia(c.params);
    const double tau = 40.0;
    Rig rig(c.params, tau);
    double worst_udot = 0, worst_grf = 0, worst_split = 0;
    for (int k = 0; k < 20; ++k) {
      const StanceState st = randomStance(rng, b.r_t);
      rig.set(st.q, randomVelocity(rng));
      rig.touchDown(st.foot_x, c.params.leg.rest_length);
      rig.bodies.system().realize(rig.s, SimTK::Stage::Acceleration);
      XtslipLoads loads;
      loads.hip_torque = tau;
      loads.stance = true;
      loads.foot_x = st.foot_x;
      loads.leg_force = rig.model.legForce(rig.model.stanceLeg(rig.x()), rig.x().hybrid.rest_length);
      const XtslipAccelerations a = xtslipAccelerations(b, st.q, rig.u(), loads);
      const Vector2 grf = grfOf(rig.bodies, rig.s);
      worst_udot = std::max(worst_udot, relative(a.udot, rig.s.getUDot(), 4));
      worst_grf = std::max(worst_grf, relative(components(a.grf), grf, 2));
      // The ground's force is the spring's along e and the constraint's along n.
      const double ex = axisX(st.q), ey = axisY(st.q);
      const Vector2 split = {loads.leg_force * ex + a.normal_force * ey,
                             loads.leg_force * ey - a.normal_force * ex};
      worst_split = std::max(worst_split, relative(split, grf, 2));
    }
    std::printf(
        "[NativeXtslipStance] %s: worst relative |u' - Simbody| %.2e, |GRF - Simbody| %.2e, "
        "|F_leg e + F_N n - Simbody GRF| %.2e\n",
        c.name, worst_udot, worst_grf, worst_split);
    EXPECT_LE(worst_udot, 1e-10) << c.name;
    EXPECT_LE(worst_grf, 1e-10) << c.name;
    EXPECT_LE(worst_split, 1e-10) << c.name;
  }
}

// Off the axis too (c != 0, G u != 0, where the Simbody comparisons do not
// reach), the stance accelerations keep the velocity error constant:
// d(G u)/dt = G u' + G' u = 0, by central differences along the motion.
TEST(NativeXtslipStance, AccelerationsHoldTheVelocityErrorOffTheAxis) {
  std::mt19937 rng(22);
  const XtslipInertia b = xtslipInertia(defaultXtslipParams());
  const double h = 1e-6;
  double worst = 0, least_c = 1e300;
  for (int k = 0; k < 20; ++k) {
    StanceState st = randomStance(rng, b.r_t);
    st.q[2] += uniform(rng, 0.01, 0.05);  // lift the trunk: the foot leaves the axis
    const Coordinates4 u = randomVelocity(rng);
    XtslipLoads loads;
    loads.hip_torque = 40.0;
    loads.stance = true;
    loads.foot_x = st.foot_x;
    loads.leg_force = 1500.0;
    const XtslipAccelerations a = xtslipAccelerations(b, st.q, u, loads);
    const auto velocityErrorAt = [&](double dt) {
      Coordinates4 q = st.q, v = u;
      for (int i = 0; i < 4; ++i) q[i] += dt * u[i] + 0.5 * dt * dt * a.udot[i], v[i] += dt * a.udot[i];
      return xtslipConstraintVelocity(b, q, v, st.foot_x);
    };
    const double rate = (velocityErrorAt(h) - velocityErrorAt(-h)) / (2 * h);
    double scale = 0;
    for (double x : a.udot) scale = std::max(scale, std::abs(x));
    worst = std::max(worst, std::abs(rate) / scale);
    least_c = std::min(least_c, std::abs(xtslipConstraintPosition(b, st.q, st.foot_x)));
  }
  std::printf("[NativeXtslipStance] off the axis (|c| >= %.3g m): worst |d(G u)/dt| / max |u'| %.2e\n",
              least_c, worst);
  EXPECT_GT(least_c, 1e-3);
  EXPECT_LE(worst, 1e-8);
}

// Angular momentum of the whole body about the ground point (x, 0), from
// the model's own formula at the native velocities.
double momentumAbout(Rig& rig, const Coordinates4& q, const Coordinates4& u, double x) {
  rig.set(q, u);
  return rig.model.angularMomentumAbout(rig.x(), x);
}

TEST(NativeXtslipTouchdown, ImpulseMatchesSimbodyAndKeepsMomentumAboutTheFoot) {
  std::mt19937 rng(19);
  for (const Case& c : cases()) {
    const XtslipInertia b = xtslipInertia(c.params);
    Rig rig(c.params, 0.0);
    double worst_u = 0, worst_loss = 0, worst_l = 0, worst_gu = 0, least_loss = 1e300;
    for (int k = 0; k < 20; ++k) {
      const StanceState st = randomStance(rng, b.r_t);
      const Coordinates4 before = randomVelocity(rng);
      Coordinates4 after = before;
      const double loss = xtslipTouchdownImpulse(b, st.q, after, st.foot_x);
      rig.set(st.q, before);
      const double simbody_loss = rig.touchDown(st.foot_x, c.params.leg.rest_length);
      const Coordinates4 simbody_u = rig.u();
      rig.liftOff();
      const double energy = xtslipKineticEnergy(b, st.q, before);
      worst_u = std::max(worst_u, relative(after, simbody_u, 4));
      worst_loss = std::max(worst_loss, std::abs(loss - simbody_loss) / energy);
      const double l0 = momentumAbout(rig, st.q, before, st.foot_x);
      const double l1 = momentumAbout(rig, st.q, after, st.foot_x);
      worst_l = std::max(worst_l, std::abs(l1 - l0) / std::abs(l0));
      worst_gu = std::max(worst_gu, std::abs(xtslipConstraintVelocity(b, st.q, after, st.foot_x)));
      least_loss = std::min(least_loss, loss);
    }
    std::printf(
        "[NativeXtslipTouchdown] %s: worst relative |u+ - Simbody| %.2e, |loss - Simbody| / E %.2e, "
        "|dL| / |L| %.2e, |G u+| %.2e m/s, least loss %.4g J\n",
        c.name, worst_u, worst_loss, worst_l, worst_gu, least_loss);
    EXPECT_LE(worst_u, 1e-12) << c.name;
    EXPECT_LE(worst_loss, 1e-12) << c.name;
    EXPECT_LE(worst_l, 1e-12) << c.name;
    EXPECT_LE(worst_gu, 1e-12) << c.name;
    EXPECT_GE(least_loss, 0.0) << c.name;
  }
}

TEST(NativeXtslipProjection, BringsAPerturbedStateBackAndLeavesOneOnTheConstraint) {
  std::mt19937 rng(20);
  const double tol = 1e-10;
  for (const Case& c : cases()) {
    const XtslipInertia b = xtslipInertia(c.params);
    double worst_c = 0, worst_gu = 0;
    for (int k = 0; k < 20; ++k) {
      const StanceState st = randomStance(rng, b.r_t);
      Coordinates4 u = randomVelocity(rng);
      xtslipTouchdownImpulse(b, st.q, u, st.foot_x);
      // On the constraint: untouched, to the bit.
      Coordinates4 q_on = st.q, u_on = u;
      EXPECT_FALSE(xtslipProjectOntoStance(b, q_on, u_on, st.foot_x, tol));
      EXPECT_EQ(q_on, st.q);
      EXPECT_EQ(u_on, u);
      // Off it by about an integration step's error.
      Coordinates4 q = st.q;
      for (int i = 0; i < 4; ++i) q[i] += uniform(rng, -1e-6, 1e-6), u[i] += uniform(rng, -1e-5, 1e-5);
      EXPECT_TRUE(xtslipProjectOntoStance(b, q, u, st.foot_x, tol));
      worst_c = std::max(worst_c, std::abs(xtslipConstraintPosition(b, q, st.foot_x)));
      worst_gu = std::max(worst_gu, std::abs(xtslipConstraintVelocity(b, q, u, st.foot_x)));
    }
    std::printf("[NativeXtslipProjection] %s: after projection worst |c| %.2e m, |G u| %.2e m/s\n", c.name,
                worst_c, worst_gu);
    EXPECT_LE(worst_c, tol) << c.name;
    EXPECT_LE(worst_gu, tol) << c.name;
  }
}

// A massless leg (m_l = J_l = 0; XtslipModel refuses it, the native
// equations do not need M regular in stance) transmits tau / l to the ground
// perpendicular to the leg and the spring force along it: TSLIP's GRF.
TEST(NativeXtslipMasslessLeg, StanceGivesTheTslipGroundForce) {
  std::mt19937 rng(21);
  ModelParams p = defaultXtslipParams();
  p.leg.mass = 0.0;
  p.leg.inertia = 0.0;
  const XtslipInertia b = xtslipInertia(p);
  double worst_fn = 0, worst_grf = 0, worst_spin = 0;
  for (int k = 0; k < 20; ++k) {
    const StanceState st = randomStance(rng, b.r_t);
    Coordinates4 u = randomVelocity(rng);
    xtslipTouchdownImpulse(b, st.q, u, st.foot_x);
    XtslipLoads loads;
    loads.hip_torque = uniform(rng, -100, 100);
    loads.stance = true;
    loads.foot_x = st.foot_x;
    loads.leg_force = uniform(rng, 0, 3000);
    const XtslipAccelerations a = xtslipAccelerations(b, st.q, u, loads);
    const double ex = axisX(st.q), ey = axisY(st.q);
    const double hx = st.q[1] - b.r_t * std::cos(st.q[0]), hy = st.q[2] - b.r_t * std::sin(st.q[0]);
    const double l = std::hypot(hx - st.foot_x, hy), fn = loads.hip_torque / l;
    worst_fn = std::max(worst_fn, std::abs(a.normal_force - fn) / std::abs(fn));
    const Vector2 grf = {loads.leg_force * ex + fn * ey, loads.leg_force * ey - fn * ex};
    worst_grf = std::max(worst_grf, relative(components(a.grf), grf, 2));
    // The trunk alone carries the GRF at the hip and tau.
    const double spin = loads.hip_torque + (hx - st.q[1]) * grf[1] - (hy - st.q[2]) * grf[0];
    worst_spin = std::max(worst_spin, std::abs(b.J_t * a.udot[0] - spin) / std::abs(spin));
  }
  std::printf(
      "[NativeXtslipMasslessLeg] worst relative |F_N - tau / l| %.2e, |GRF - (F_leg e + tau / l n)| %.2e, "
      "|J_t phi'' - tau - (h - p_t) x GRF| %.2e\n",
      worst_fn, worst_grf, worst_spin);
  EXPECT_LE(worst_fn, 1e-12);
  EXPECT_LE(worst_grf, 1e-12);
  EXPECT_LE(worst_spin, 1e-12);
  // Without the constraint the massless leg's angle has no dynamics.
  const StanceState st = randomStance(rng, b.r_t);
  EXPECT_THROW(xtslipAccelerations(b, st.q, randomVelocity(rng), XtslipLoads{}), std::domain_error);
}

}  // namespace
}  // namespace vppsim
