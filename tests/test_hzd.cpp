// Tests of the HZD hip-torque law `hzd` ([P1] section 3.1.3; derivation in
// controllers/hzd.h): the torque against a value worked out by hand from the
// trunk's rigid-body equation, against a second formulation (the moment of
// the GRF built from vectors in the plane) on random poses, its guards, its
// registry declaration, and whole hopper runs in which the trunk angle must
// follow the closed-form solution of phi'' = -kp (phi - phi_ref) - kd phi'
// during every stance and approach upright from apex to apex.
//
// Measured values are printed ("[Hzd...]" lines) so that the tolerances can
// be re-justified when the integrator or the model changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/hopper.h"
#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/hzd.h"
#include "controllers/registry.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

// The law's scalar parameters as ParamValues.
ParamValues hzdParams(double kp, double kd, double phi_ref) {
  ParamValues p;
  p["kp"] = kp;
  p["kd"] = kd;
  p["phi_ref"] = phi_ref;
  return p;
}

// --- Unit: the torque -------------------------------------------------------

TEST(HzdTorque, MatchesHandComputedValue) {
  // J = 10 kg m^2, r_CoM = 0.1 m, l = 1 m, F_leg = 1000 N, psi = 60 deg,
  // phi = 90 deg + 0.1 rad, phi' = 0.5 rad/s, kp = 400, kd = 40, phi_ref = 90 deg.
  //   commanded phi'' = -400 (0.1) - 40 (0.5) = -60 rad/s^2.
  // Trunk equation (hip - CoM = -r t, GRF = F e + (tau/l) n,
  // t x e = sin psi, t x n = -cos psi):
  //   J phi'' = tau - r F sin psi + (r/l) cos psi tau
  //   10 (-60) = tau (1 + 0.1 * 0.5) - 0.1 * 1000 * sqrt3/2
  //   tau = (-600 + 50 sqrt3) / 1.05 = -488.9499615443391 N m.
  const double expected = (-600.0 + 50.0 * std::sqrt(3.0)) / 1.05;
  EXPECT_NEAR(expected, -488.9499615443391, 1e-12);  // the decimal above
  TrunkParams trunk;
  trunk.inertia = 10.0;
  trunk.hip_to_com = 0.1;
  const Hzd law(400.0, 40.0, kPi / 2, trunk);
  Signals s;
  s.phase = Phase::StanceCompression;
  s.leg_force = 1000.0;
  s.leg_length = 1.0;
  s.hip_angle = kPi / 3;
  s.trunk_angle = kPi / 2 + 0.1;
  s.trunk_rate = 0.5;
  s.leg_angle = s.trunk_angle + s.hip_angle;
  // A few roundings in sin/cos and products of O(1e3) terms: relative 1e-14.
  EXPECT_NEAR(law.stanceTorque(SignalView(s, law.sensors())), expected, 1e-14 * std::fabs(expected));

  // Upright, at rest, leg along the trunk axis: the spring force passes
  // through the CoM and nothing is commanded, so tau = 0 exactly
  // (kp * 0, kd * 0 and sin 0 are exact zeros).
  s.trunk_angle = kPi / 2;
  s.trunk_rate = 0.0;
  s.hip_angle = 0.0;
  EXPECT_EQ(law.stanceTorque(SignalView(s, law.sensors())), 0.0);
}

// Second formulation: build e, n, the GRF and hip - CoM as plane vectors,
// apply the law's torque, and compute the trunk's angular acceleration
// (tau + (hip - CoM) x GRF) / J from Newton-Euler; it must equal the
// commanded -kp (phi - phi_ref) - kd phi'.
TEST(HzdTorque, ProducesTheCommandedTrunkAccelerationOnRandomPoses) {
  std::mt19937 rng(20130101);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto uniform = [&](double a, double b) { return a + (b - a) * u01(rng); };
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double J = uniform(1.0, 20.0), r = uniform(0.0, 0.3);
    const double kp = uniform(0.0, 1000.0), kd = uniform(0.0, 100.0);
    const double phi_ref = uniform(60 * kDeg, 120 * kDeg);
    const double phi = uniform(30 * kDeg, 150 * kDeg), phidot = uniform(-5.0, 5.0);
    const double phi_l = uniform(30 * kDeg, 150 * kDeg);
    const double l = uniform(r + 0.3, 1.2), f = uniform(-500.0, 4000.0);
    const double tau = hzdTorque(f, l, phi_l - phi, phi, phidot, J, r, kp, kd, phi_ref);

    const double ex = std::cos(phi_l), ey = std::sin(phi_l);
    const double nx = ey, ny = -ex;
    const double grf_x = f * ex + tau / l * nx, grf_y = f * ey + tau / l * ny;
    const double dx = -r * std::cos(phi), dy = -r * std::sin(phi);  // hip - CoM
    const double moment = dx * grf_y - dy * grf_x;
    const double alpha = (tau + moment) / J;
    const double commanded = -kp * (phi - phi_ref) - kd * phidot;
    // The acceleration is a difference of terms of size (|tau| + |moment|) / J;
    // rounding leaves ~1e-16 of that, 1e-13 allows a few hundred ulps.
    const double scale = (std::fabs(tau) + std::fabs(moment)) / J + std::fabs(commanded);
    const double err = std::fabs(alpha - commanded) / scale;
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-13) << "pose " << i;
  }
  std::printf("[HzdTorque] 1000 random poses: max relative |phi'' - commanded| %.3e\n", worst);
}

TEST(HzdTorque, GuardsAndInputChecks) {
  // l <= r_CoM: l + r_CoM cos psi can vanish (psi = pi, l = r_CoM), so the
  // law refuses such a state.
  EXPECT_THROW(hzdTorque(1000.0, 0.1, kPi, kPi / 2, 0.0, 10.0, 0.1, 400.0, 40.0, kPi / 2), std::logic_error);
  EXPECT_THROW(hzdTorque(1000.0, 0.05, 0.0, kPi / 2, 0.0, 10.0, 0.1, 400.0, 40.0, kPi / 2), std::logic_error);
  EXPECT_NO_THROW(hzdTorque(1000.0, 0.11, 0.0, kPi / 2, 0.0, 10.0, 0.1, 400.0, 40.0, kPi / 2));

  TrunkParams trunk;
  EXPECT_THROW(Hzd(-1.0, 40.0, kPi / 2, trunk), std::invalid_argument);
  EXPECT_THROW(Hzd(400.0, -1.0, kPi / 2, trunk), std::invalid_argument);
  EXPECT_THROW(Hzd(NAN, 40.0, kPi / 2, trunk), std::invalid_argument);
  TrunkParams no_inertia = trunk;
  no_inertia.inertia = 0.0;
  EXPECT_THROW(Hzd(400.0, 40.0, kPi / 2, no_inertia), std::invalid_argument);
}

// --- Registry declaration ---------------------------------------------------

TEST(HzdRegistry, DeclaresGainsReferenceAndFullState) {
  const LawEntry* e = findLaw(Slot::HipTorque, "hzd");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->sensors, kFullState);
  ASSERT_EQ(e->params.size(), 3u);
  EXPECT_EQ(e->params[0].name, "kp");
  EXPECT_EQ(e->params[0].default_value, 400.0);
  EXPECT_EQ(e->params[0].range.min, 0.0);
  EXPECT_EQ(e->params[0].range.max, 1e6);
  EXPECT_EQ(e->params[1].name, "kd");
  EXPECT_EQ(e->params[1].default_value, 40.0);
  EXPECT_EQ(e->params[1].range.min, 0.0);
  EXPECT_EQ(e->params[1].range.max, 1e4);
  EXPECT_EQ(e->params[2].name, "phi_ref");
  EXPECT_EQ(e->params[2].unit, Unit::Radian);
  EXPECT_EQ(e->params[2].default_value, kPi / 2);
  // The defaults are critically damped: kd^2 = 4 kp.
  EXPECT_EQ(e->params[1].default_value * e->params[1].default_value, 4 * e->params[0].default_value);

  ASSERT_EQ(slotOf(*e), Slot::HipTorque);
  const ModelParams model = defaultTslipParams();
  const auto law = makeLaw<HipTorqueLaw>(*e, hzdParams(400.0, 40.0, kPi / 2), LawContext{model});
  EXPECT_EQ(law->sensors(), kFullState);

  // Out-of-range gains are rejected when the hopper is built.
  ControlSelection c;
  c[Slot::HipTorque].name = "hzd";
  c[Slot::HipTorque].params["kp"] = 2e6;
  EXPECT_THROW(Hopper(model, c), std::invalid_argument);
}

// --- Physics: whole hopper runs --------------------------------------------

constexpr double kKp = 400.0, kKd = 40.0;
constexpr double kPhiRef = kPi / 2;
// [P1] Fig. 8's trunk perturbation (20 deg, 50 deg/s) with vx = 0.5 m/s.
const ApexState kPerturbed{1.125, 110 * kDeg, 0.5, 50 * kDeg};

RunResult runHzd(int hops) {
  ControlSelection c;
  c[Slot::LegPlacement].name = "vbla";
  c[Slot::LegPlacement].params["mu"] = 0.36;
  c[Slot::HipTorque] = {"hzd", hzdParams(kKp, kKd, kPhiRef)};
  c[Slot::Height].name = "rest_length_at_mlc";
  c[Slot::Height].params["apex_height"] = 1.125;
  Hopper h(defaultTslipParams(), c);
  RunSettings rs;
  rs.hops = hops;
  rs.max_time = 100;
  rs.accuracy = 1e-10;
  rs.trajectory_interval = 1e-3;
  return h.run(kPerturbed, rs);
}

TEST(HzdPhysics, StanceTrunkAngleFollowsTheClosedForm) {
  const RunResult r = runHzd(10);
  ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
  // kd^2 = 4 kp: critically damped, e = phi - phi_ref = (c1 + c2 t) e^{-w t},
  // w = sqrt(kp), c1 = e0, c2 = e0' + w e0.
  ASSERT_EQ(kKd * kKd, 4 * kKp);
  const double w = std::sqrt(kKp);
  const auto& tr = r.trajectory;
  int stances = 0, samples = 0;
  double worst_phi = 0, worst_rate = 0, max_error = 0, max_torque = 0;
  for (std::size_t i = 0; i < tr.size();) {
    if (!inStance(tr[i].phase)) {
      ++i;
      continue;
    }
    const TrajectorySample& first = tr[i];
    const double c1 = first.phi - kPhiRef, c2 = first.phidot + w * c1;
    std::size_t j = i + 1;
    for (; j < tr.size() && inStance(tr[j].phase); ++j) {
      const double t = tr[j].t - first.t, decay = std::exp(-w * t);
      const double phi = kPhiRef + (c1 + c2 * t) * decay;
      const double rate = (c2 - w * (c1 + c2 * t)) * decay;
      worst_phi = std::max(worst_phi, std::fabs(tr[j].phi - phi));
      worst_rate = std::max(worst_rate, std::fabs(tr[j].phidot - rate));
      max_error = std::max(max_error, std::fabs(tr[j].phi - kPhiRef));
      max_torque = std::max(max_torque, std::fabs(tr[j].hip_torque));
      ++samples;
    }
    ++stances;
    i = j;
  }
  std::printf(
      "[HzdPhysics] %d stances, %d samples: max |phi - closed form| %.3e rad, "
      "max |phi' - closed form| %.3e rad/s; max |phi - 90deg| %.2f deg, max |tau| %.0f N m\n",
      stances, samples, worst_phi, worst_rate, max_error / kDeg, max_torque);
  EXPECT_EQ(stances, 10);
  EXPECT_GT(samples, 10 * 150);  // stances of ~0.25 s at 1 ms
  // Non-trivial: the first stance starts ~20 deg off and needs real torque.
  EXPECT_GT(max_error, 10 * kDeg);
  EXPECT_GT(max_torque, 100.0);
  // The closed loop is exactly the linear ODE, so only the integrator's
  // error remains: DOPRI5 holds each step's local error to ~1e-10 of the
  // O(1) states, and the error dynamics contract (e^{-20 t}), so it does not
  // build up over a stance: ~1e-10 expected, 1e-9 rad allows 10x for the
  // dense-output samples; the rate is w = 20 times more sensitive, 1e-8
  // rad/s. Dropping the r_CoM cos psi term of the denominator (the GRF's
  // tau/l part) misses by 5e-3 rad (measured).
  EXPECT_LT(worst_phi, 1e-9);
  EXPECT_LT(worst_rate, 1e-8);
}

TEST(HzdPhysics, ApexTrunkAngleApproachesUpright) {
  const RunResult r = runHzd(10);
  ASSERT_EQ(r.outcome, Outcome::Completed) << r.reason;
  ASSERT_EQ(r.apexes.size(), 11u);
  for (const auto& a : r.apexes)
    std::printf("[HzdPhysics] apex %d: |phi - 90deg| = %.3e deg, phi' = %.3e deg/s, vx = %.4f m/s\n", a.hop,
                std::fabs(a.state.phi - kPhiRef) / kDeg, a.state.phidot / kDeg, a.state.vx);
  // One stance of T ~ 0.25 s maps the error e0 (rate 0) to
  // (1 + w T) e^{-w T} e0 ~ 0.04 e0, and the flight carries the small rate
  // left over; measured ~0.045 per hop. 0.2 per hop is a loose bound: it
  // fails if the stance control is missing or mis-signed (the passive trunk
  // falls within a few hops) or far too weak. Checked while the error is
  // above 1e-9 rad, where the integrator's error (previous test) is negligible.
  for (std::size_t k = 1; k < r.apexes.size(); ++k) {
    const double before = std::fabs(r.apexes[k - 1].state.phi - kPhiRef);
    if (before > 1e-9) {
      EXPECT_LT(std::fabs(r.apexes[k].state.phi - kPhiRef), 0.2 * before) << "apex " << k;
    }
  }
  const double initial = std::fabs(r.apexes.front().state.phi - kPhiRef);
  const double last = std::fabs(r.apexes.back().state.phi - kPhiRef);
  EXPECT_NEAR(initial, 20 * kDeg, 1e-12);
  // 0.2^10 ~ 1e-7 of the initial 20 deg.
  EXPECT_LT(last, 1e-7 * initial);
}

}  // namespace
}  // namespace vppsim
