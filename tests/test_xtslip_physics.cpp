// Physics tests of the XTSLIP hopper ([P1] 2.1.2, 3.2.1, App. A): the
// touchdown impact against momentum conservation about the foot, the stance
// constraint along whole runs, energy conservation without damping, hip
// torque and impacts, the ground reaction force against the leg's own
// force balance, and the leg-mass family approaching TSLIP as p -> 0.
//
// Measured values are printed ("[Xtslip...]" lines) so that the tolerances
// can be re-justified when the integrator or the model changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/apex_map.h"
#include "sim/hopper.h"
#include "bodies/geometry.h"
#include "bodies/simbody_bodies.h"
#include "bodies/xtslip_model.h"
#include "forces/hip_torque.h"
#include "forces/xtslip_forces.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

ControlSelection control(const std::string& hip = "vppc", const std::string& flight = "pd") {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.27}}};
  if (hip == "vppc")
    c[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.05}, {"gamma", 0.0}}};
  else
    c[Slot::HipTorque] = {hip, {}};
  c[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  c[Slot::FlightHip] = {flight, {}};
  return c;
}

RunSettings oneHop() {
  RunSettings rs;
  rs.hops = 1;
  rs.max_time = 10;
  rs.accuracy = 1e-10;
  return rs;
}

// A bare Simbody XTSLIP (no forces but gravity) and a State of it.
struct BareXtslip {
  XtslipModel model;
  SimbodyXtslip bodies{model};
  SimbodyDynamics dynamics{bodies};
  SimTK::State s;
  explicit BareXtslip(const ModelParams& p) : model(p) {
    dynamics.realizeTopology();
    s = dynamics.defaultState();
  }
  ModelState x() const { return bodies.read(s); }
};

ApexState perturbed() {
  ApexState a;
  a.y = 1.125;
  a.phi = 100 * kDeg;
  a.vx = 0.8;
  a.phidot = 20 * kDeg;
  a.phi_leg = 80 * kDeg;
  a.phi_leg_rate = -1.0;
  return a;
}

// The one hip-from-CoM formula (bodies/geometry.h) is the hip of the model
// set to an apex, and apexFootHeight's foot is the model's flight foot.
TEST(XtslipApex, HipFromComIsTheModelsHip) {
  const ModelParams p = defaultXtslipParams();
  const XtslipModel model(p);
  const ApexState a = perturbed();
  const ModelState x = model.atApex(a, 0.0);
  const double w = p.leg.mass / p.totalMass();
  const Point2 hip =
      hipFromCom({model.comX(x), a.y}, w, p.trunk.hip_to_com, {std::cos(a.phi), std::sin(a.phi)},
                 p.leg.hip_to_com, {std::cos(a.phi_leg), std::sin(a.phi_leg)});
  EXPECT_NEAR(hip.x, model.hipX(x), 1e-14);
  EXPECT_NEAR(hip.y, model.hipY(x), 1e-14);
  EXPECT_NEAR(model.comY(x), a.y, 1e-14);
  EXPECT_NEAR(apexFootHeight(p, a, 0.0), model.flightFoot(x, 0, 0).y, 1e-14);
}

// The impact alone, on the bare model: a state with the foot on the ground,
// falling and turning, and touchDown() at the foot point.
TEST(XtslipImpact, ConservesAngularMomentumAboutTheFootAndStopsItsNormalVelocity) {
  BareXtslip bare(defaultXtslipParams());
  const XtslipModel& model = bare.model;
  SimTK::State& s = bare.s;
  ModelState x = model.atApex(perturbed(), 0.0);
  // Lower the whole body until the foot touches y = 0, and give it a fall.
  x.q[2] -= model.flightFoot(x, 0, 0).y;
  x.u[2] = -2.0;
  bare.bodies.write(x, s);
  bare.bodies.system().realize(s, SimTK::Stage::Velocity);
  const Point2 at = model.flightFoot(x, 0, 0);
  ASSERT_NEAR(at.y, 0.0, 1e-12);
  const double before = model.angularMomentumAbout(x, at.x);
  const double vx0 = model.comVx(x), vy0 = model.comVy(x);
  // Normal velocity of the leg's material point at the foot before impact.
  const double l0 = model.params().leg.rest_length;
  const SimTK::Vec3 v0 = bare.bodies.leg().findStationVelocityInGround(s, SimTK::Vec3(-l0, 0, 0));
  const double ex = std::cos(model.legAngle(x)), ey = std::sin(model.legAngle(x));
  const double normal_before = v0[0] * ey - v0[1] * ex;
  x.hybrid.phase = Phase::StanceCompression;
  x.hybrid.foot_x = at.x;
  bare.bodies.write(x, s);
  const double lost = bare.bodies.touchDown(s);
  x = bare.x();
  const double after = model.angularMomentumAbout(x, at.x);
  // The foot point of the leg moves along the leg axis only.
  const StanceLeg leg = model.stanceLeg(x);
  const SimTK::Vec3 v = bare.bodies.leg().findStationVelocityInGround(s, SimTK::Vec3(-leg.length, 0, 0));
  const double normal = v[0] * leg.ey - v[1] * leg.ex;
  std::printf("[XtslipImpact] L %.12g -> %.12g (rel %.2e), normal foot speed %.2e m/s, lost %.6g J\n", before,
              after, std::abs(after - before) / std::abs(before), normal, lost);
  // The impulse acts at the foot: no moment about it.
  EXPECT_LE(std::abs(after - before), 1e-10 * std::abs(before));
  EXPECT_LT(std::abs(normal), 1e-12);
  EXPECT_NEAR(model.footOffAxis(x), 0.0, 1e-12);
  // The ground's impulse is the change of the whole body's momentum; it is
  // normal to the leg (the massless spring gives way along the axis), and a
  // perfectly inelastic impulse P that stops a normal speed v removes
  // P v / 2 of kinetic energy.
  const double m = model.params().totalMass();
  const double px = m * (model.comVx(x) - vx0), py = m * (model.comVy(x) - vy0);
  const double axial = px * ex + py * ey, impulse = px * ey - py * ex;
  std::printf("[XtslipImpact] impulse normal %.6g N s, axial %.2e; P v / 2 = %.9g J, lost %.9g J\n", impulse,
              axial, -0.5 * impulse * normal_before, lost);
  EXPECT_LT(std::abs(axial), 1e-10 * std::abs(impulse));
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(lost, -0.5 * impulse * normal_before, 1e-9 * lost);
}

// Whole runs: the foot stays on the leg axis in every stance sample, and
// without damping, hip torque and impact (vertical legs land with no
// normal velocity) the mechanical energy is conserved.
TEST(XtslipStance, ConstraintHoldsAlongARun) {
  // The samples are states of the integrator's dense output between its
  // steps (the steps themselves are projected onto the constraint to 1e-10).
  // The interpolant's error per coordinate is bounded by the step's
  // tolerance acc (1 + |q_i|), about 2.5 acc for the trunk angle, height
  // and hip angle (|q| <= 1.6); the foot's distance from the leg axis moves
  // with each of those with a lever arm of at most the leg length (1 m), and
  // not with x. So |d| <= 3 * 2.5 acc < 10 acc, at every accuracy: a foot
  // held by a wrong constraint would stay off the axis as acc shrinks.
  for (double acc : {1e-8, 1e-10}) {
    Hopper hopper(defaultXtslipParams(), control());
    RunSettings rs;
    rs.hops = 6;
    rs.accuracy = acc;
    rs.trajectory_interval = 1e-3;
    double worst = 0;
    long samples = 0;
    const auto& model = static_cast<const XtslipModel&>(hopper.model());
    rs.observer = [&](const ModelState& x) {
      if (!inStance(x.hybrid.phase)) return;
      worst = std::max(worst, std::abs(model.footOffAxis(x)));
      ++samples;
    };
    const RunResult r = hopper.run(perturbed(), rs);
    ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
    std::printf(
        "[XtslipStance] accuracy %.0e: %ld stance samples, worst foot distance from the leg "
        "axis %.3g m\n",
        acc, samples, worst);
    EXPECT_GT(samples, 500);
    EXPECT_LE(worst, 10 * acc);
    if (acc == 1e-8) {
      // Every touchdown after a swinging flight costs energy.
      for (std::size_t k = 1; k < r.apexes.size(); ++k) EXPECT_GE(r.apexes[k].impact_loss, 0.0) << k;
    }
  }
}

TEST(XtslipEnergy, ConservedWithoutDampingTorqueAndImpact) {
  ControlSelection c = control("none", "none");
  c[Slot::Height] = {"none", {}};
  Hopper hopper(defaultXtslipParams(), c);
  ApexState a;
  a.y = 1.2;
  a.phi = kPi / 2;
  a.phi_leg = kPi / 2;
  RunSettings rs;
  rs.hops = 4;
  rs.accuracy = 1e-10;
  rs.trajectory_interval = 2e-3;
  const RunResult r = hopper.run(a, rs);
  ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
  double worst = 0;
  const double e0 = r.trajectory.front().energy;
  for (const auto& t : r.trajectory) worst = std::max(worst, std::abs(t.energy - e0));
  std::printf("[XtslipEnergy] worst |E - E0| / E0 = %.3g over %zu samples\n", worst / e0,
              r.trajectory.size());
  EXPECT_LE(worst, 1e-6 * e0);
}

// Energy balance ([P1] 2.1.2): within a stance the mechanical energy changes
// by the hip's work and the leg damper's, within a flight by the hip's
// work alone, and a touchdown removes its logged impact loss. The powers
// tau (phi' - phi_l') and -d l'^2 are integrated by the trapezoidal rule on
// samples 2e-5 s apart, each phase on its own (the powers jump at the
// events, and the height law's new rest length at MLC shifts the spring's
// energy), against the change of the energy between the phase's first and
// last sample.
TEST(XtslipEnergy, BalanceClosesWithDampingHipWorkAndImpacts) {
  const ControlSelection c = control();
  ModelParams params = defaultXtslipParams();
  params.leg.damping_ratio = 0.1;
  Hopper hopper(params, c);
  const auto& model = static_cast<const XtslipModel&>(hopper.model());
  const double d = params.legDamping();
  struct Point {
    double t, e, power;
    Phase phase;
  };
  std::vector<Point> points;
  RunSettings rs;
  rs.hops = 3;
  rs.accuracy = 1e-11;
  rs.trajectory_interval = 2e-5;
  rs.observer = [&](const ModelState& x) {
    const bool stance = inStance(x.hybrid.phase);
    const double tau =
        stance ? stanceHipTorque(model, *hopper.control().hip_torque, x)
               : flightHipTorque(model, *hopper.control().leg_placement, *hopper.control().flight_hip, x);
    double power = tau * (model.trunkRate(x) - model.legRate(x));
    if (stance) {
      const double rate = model.stanceLeg(x).rate;
      power -= d * rate * rate;
    }
    points.push_back({x.t, model.mechanicalEnergy(x), power, x.hybrid.phase});
  };
  const RunResult r = hopper.run(perturbed(), rs);
  ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
  const double e0 = points.front().e;
  double worst = 0, damping = 0;
  std::size_t begin = 0;
  int segments = 0;
  for (std::size_t k = 1; k <= points.size(); ++k) {
    if (k < points.size() && points[k].phase == points[begin].phase) continue;
    double work = 0;
    for (std::size_t j = begin + 1; j < k; ++j)
      work += 0.5 * (points[j].power + points[j - 1].power) * (points[j].t - points[j - 1].t);
    worst = std::max(worst, std::abs(points[k - 1].e - points[begin].e - work));
    if (inStance(points[begin].phase)) damping += work;
    ++segments;
    begin = k;
  }
  double impacts = 0;
  for (std::size_t k = 1; k < r.apexes.size(); ++k) impacts += r.apexes[k].impact_loss;
  std::printf(
      "[XtslipEnergy] %d phases, worst |dE - W| = %.3g J (%.2e of E), stance work %.4g J, "
      "impacts %.4g J\n",
      segments, worst, worst / e0, damping, impacts);
  EXPECT_GE(segments, 12);
  EXPECT_LE(worst, 1e-6 * e0);
  EXPECT_GT(impacts, 0.0);
}

// Dead-beat height control on XTSLIP ([P1] eqs. 15-17): in vertical hopping
// the leg's mass rides on the spring with the trunk, so the whole body is the
// 1-D spring-mass of eq. 15 and the law, aiming the hip at y_d minus the
// whole-body CoM's height above the hip, reaches y_d in one hop.
TEST(XtslipHeight, DeadBeatReachesTheApexHeightInOneHop) {
  Hopper hopper(defaultXtslipParams(), control());
  ApexState a;
  a.y = 1.10;
  a.phi = kPi / 2;
  a.phi_leg = kPi / 2;
  RunSettings rs;
  rs.hops = 3;
  rs.accuracy = 1e-10;
  const RunResult r = hopper.run(a, rs);
  ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
  for (std::size_t k = 1; k < r.apexes.size(); ++k) {
    std::printf("[XtslipHeight] apex %zu: y - y_d = %.3g m\n", k, r.apexes[k].state.y - 1.125);
    // Within ten times the integration accuracy.
    EXPECT_NEAR(r.apexes[k].state.y, 1.125, 1e-9) << k;
  }
}

// The leg-mass family: as p -> 0 the XTSLIP apex map approaches TSLIP's.
// Two effects vanish: the leg's mass and inertia (linear in p) and the
// flight PD's tracking lag behind the placement law, which TSLIP's massless
// leg does not have. With k_p fixed and k_d for critical damping,
// k_d = 2 sqrt(k_p J_hip), the lag falls like 1/omega ~ sqrt(p); so halving
// p shrinks the difference by a factor between 1/2 and 1/sqrt(2).
TEST(XtslipFamily, ApexMapApproachesTslipAsLegMassVanishes) {
  ApexState start;
  start.y = 1.125;
  start.phi = 95 * kDeg;
  start.vx = 0.3;
  start.phidot = 10 * kDeg;
  Hopper tslip(defaultTslipParams(), control());
  const RunResult reference = tslip.run(start, oneHop());
  ASSERT_EQ(reference.outcome, Outcome::Completed) << reference.reason;
  const ApexState t = reference.apexes.back().state;
  double previous = 0;
  for (double p : {0.02, 0.01, 0.005}) {
    const ModelParams params = xtslipFamily(p);
    const double j_hip = params.leg.inertia + params.leg.mass * params.leg.hip_to_com * params.leg.hip_to_com;
    const double kp = 8000.0;
    ControlSelection c = control();
    c[Slot::FlightHip] = {"pd", {{"kp", kp}, {"kd", 2 * std::sqrt(kp * j_hip)}, {"max_torque", 1e5}}};
    Hopper x(params, c);
    // The TSLIP leg is placed instantly; start the XTSLIP leg where VBLA puts it.
    ApexState xs = start;
    const double vx = start.vx, vy = 0.0, mu = 0.27, g = 9.81;
    xs.phi_leg = std::atan2(-((1 - mu) * vy - mu * g), -((1 - mu) * vx));
    const RunResult r = x.run(xs, oneHop());
    ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
    const ApexState a = r.apexes.back().state;
    const double diff = std::max(
        {std::abs(a.y - t.y), std::abs(a.phi - t.phi), std::abs(a.vx - t.vx), std::abs(a.phidot - t.phidot)});
    std::printf("[XtslipFamily] p %.3f: max |S_xtslip - S_tslip| after one hop = %.3g\n", p, diff);
    if (previous > 0) {
      EXPECT_LT(diff, 0.75 * previous);
      EXPECT_GT(diff, 0.45 * previous);
    }
    previous = diff;
  }
  EXPECT_LT(previous, 1e-2);
}

// eVPPC makes the actual GRF, constraint force included, point at the VPP
// ([P1] App. B); aVPPC (eq. 2 on XTSLIP) only approximately. The distance of
// the VPP from the GRF line through the foot, over every stance sample of a
// perturbed VPPC-LQR run, with the GRF from Simbody's accelerations.
double worstVppMiss(const std::string& hip_law, double* typical) {
  ControlSelection c = control();
  c[Slot::HipTorque] = {hip_law, {{"r_vpp", 0.05}, {"gamma", 0.0}}};
  Hopper hopper(defaultXtslipParams(), c);
  const auto& model = static_cast<const XtslipModel&>(hopper.model());
  const double r_t = model.params().trunk.hip_to_com;
  double worst = 0, sum = 0;
  long n = 0;
  RunSettings rs;
  rs.hops = 4;
  rs.accuracy = 1e-10;
  rs.trajectory_interval = 2e-3;
  ModelDynamics& simbody = hopper.dynamics(Engine::Simbody);
  rs.observer = [&](const ModelState& x) {
    if (!inStance(x.hybrid.phase)) return;
    const Force2 grf = simbody.groundReaction(x, 0.0);
    if (grf.y < 50.0) return;  // the line of a vanishing force is undefined
    const double phi = model.trunkAngle(x), gamma = x.hybrid.vpp_angle;
    const double hx = model.hipX(x), hy = model.hipY(x);
    const double vx = hx + r_t * std::cos(phi) + 0.05 * std::cos(phi + gamma);
    const double vy = hy + r_t * std::sin(phi) + 0.05 * std::sin(phi + gamma);
    const double dx = vx - x.hybrid.foot_x, dy = vy;
    const double miss = std::abs(dx * grf.y - dy * grf.x) / std::hypot(grf.x, grf.y);
    worst = std::max(worst, miss);
    sum += miss;
    ++n;
  };
  const RunResult r = hopper.run(perturbed(), rs);
  EXPECT_EQ(r.outcome, Outcome::Completed) << r.reason;
  EXPECT_GT(n, 200);
  *typical = sum / n;
  return worst;
}

TEST(XtslipVppc, ExactVppcPointsTheWholeGrfAtTheVpp) {
  double mean_exact = 0, mean_approx = 0;
  const double exact = worstVppMiss("evppc", &mean_exact);
  const double approx = worstVppMiss("vppc", &mean_approx);
  std::printf(
      "[XtslipVppc] GRF line misses the VPP by: eVPPC worst %.3g m (mean %.3g), "
      "aVPPC worst %.3g m (mean %.3g)\n",
      exact, mean_exact, approx, mean_approx);
  EXPECT_LE(exact, 1e-8);
  // aVPPC ignores the leg's inertia: a clear miss, reported above (the worst
  // samples are just after touchdown, while the hip accelerates the leg).
  EXPECT_GT(approx, 1e-4);
}

}  // namespace
}  // namespace vppsim
