// Physics tests of the TSLIP hopper ([P1] sections 2.1.1, 2.3.1, 2.4):
// whole runs of analysis::Hopper checked against conservation laws, the
// geometry of the virtual pivot point, Newton-Euler for the recorded ground
// force, the exactly 1-D dead-beat height control, the symmetric fixed point,
// a second integrator (Simbody's RungeKuttaMerson + TimeStepper driving the
// same event handlers), the event sequence and a fall.
//
// Measured values are printed ("[Tslip...]" lines) so that the tolerances
// can be re-justified when the integrator or the model changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/hopper.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kRvpp = 0.08;
constexpr double kApexHeight = 1.125;

ControlSelection vppcControl(bool height_control, double gamma = 0.0) {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  c[Slot::HipTorque] = {"vppc", {{"r_vpp", kRvpp}, {"gamma", gamma}}};
  if (height_control)
    c[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", kApexHeight}}};
  else
    c[Slot::Height] = {"none", {}};
  return c;
}

ControlSelection passiveControl() {
  ControlSelection c;
  c[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  c[Slot::HipTorque] = {"none", {}};
  c[Slot::Height] = {"none", {}};
  return c;
}

RunSettings settings(int hops, double trajectory_interval, Integrator integrator = Integrator::Dop853) {
  RunSettings rs;
  rs.hops = hops;
  rs.max_time = 100;
  rs.accuracy = 1e-10;
  rs.trajectory_interval = trajectory_interval;
  rs.integrator = integrator;
  return rs;
}

const ApexState kUpright{kApexHeight, kPi / 2, 0.0, 0.0};
// The perturbed apex of the VPPC tests: trunk 10 deg forward of upright,
// moving forward and rotating.
const ApexState kPerturbed{kApexHeight, 100 * kDeg, 0.5, 0.3};

std::string describe(const RunResult& r) { return std::string(outcomeName(r.outcome)) + ": " + r.reason; }

// --- 6. The GRF line passes through the VPP during every stance ------------

TEST(TslipVppc, GrfLinePassesThroughVpp) {
  // gamma = 0 as in [P1]; gamma = 0.1 rad also checks the sign of gamma in
  // eq. (2) against the convention VPP = CoM + r_VPP (cos(phi + gamma), ...).
  for (const double gamma : {0.0, 0.1}) {
    Hopper h(defaultTslipParams(), vppcControl(true, gamma));
    const RunResult r = h.run(kPerturbed, settings(5, 0.001));
    ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
    double worst = 0, max_torque = 0;
    int samples = 0;
    for (const TrajectorySample& s : r.trajectory) {
      if (!inStance(s.phase) || s.leg_force <= 1.0) continue;
      EXPECT_EQ(s.vpp_angle, gamma);  // VPPC-FP: gamma stays gamma*
      const double vpp_x = s.x + kRvpp * std::cos(s.phi + s.vpp_angle);
      const double vpp_y = s.y + kRvpp * std::sin(s.phi + s.vpp_angle);
      // Distance from the VPP to the line through (foot_x, 0) along the GRF.
      const double dx = vpp_x - s.foot_x, dy = vpp_y;
      const double distance = std::fabs(dx * s.grf_y - dy * s.grf_x) / std::hypot(s.grf_x, s.grf_y);
      worst = std::max(worst, distance);
      max_torque = std::max(max_torque, std::fabs(s.hip_torque));
      ++samples;
      // The recorded leg is the line foot -> hip of the recorded pose.
      const double hip_x = s.x - h.model().params().trunk.hip_to_com * std::cos(s.phi);
      const double hip_y = s.y - h.model().params().trunk.hip_to_com * std::sin(s.phi);
      EXPECT_NEAR(std::hypot(hip_x - s.foot_x, hip_y), s.leg_length, 1e-12);
      EXPECT_NEAR(std::atan2(hip_y, hip_x - s.foot_x), s.leg_angle, 1e-12);
    }
    std::printf(
        "[TslipVppc] gamma %.2f: %d stance samples, max VPP-to-GRF-line distance %.3e m, "
        "max |tau| %.1f N m\n",
        gamma, samples, worst, max_torque);
    // Five stances of ~0.3 s at 1 ms.
    EXPECT_GT(samples, 5 * 150);
    // Points O(1) m apart, forces O(1e3) N: rounding gives ~1e-16 m; 1e-9 m
    // is the requested bound. A sign error in psi or gamma misses by ~r_VPP.
    EXPECT_LE(worst, 1e-9);
    // Non-trivial: the perturbation needs real torques.
    EXPECT_GT(max_torque, 10.0);
  }
}

// Newton-Euler for the massless leg: the recorded GRF is the only external
// force besides gravity, so m a = GRF + m g and J phi'' = (foot - CoM) x GRF.
// Accelerations by central differences of the recorded velocities; this
// checks that the force elements apply what the trajectory reports.
TEST(TslipVppc, RecordedGrfDrivesTheTrunk) {
  const ModelParams p = defaultTslipParams();
  Hopper h(p, vppcControl(true));
  const double dt = 0.001;
  const RunResult r = h.run(kPerturbed, settings(5, dt));
  ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
  const auto& tr = r.trajectory;
  const double m = p.trunk.mass, J = p.trunk.inertia, g = p.gravity;
  double worst_lin = 0, worst_ang = 0, max_grf = 0, max_moment = 0;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
    const auto &a = tr[i - 1], &b = tr[i], &c = tr[i + 1];
    // Central differences need one smooth piece: same phase and rest length
    // (the rest length jumps at MLC, the force with it).
    if (!inStance(b.phase) || a.phase != b.phase || c.phase != b.phase || a.rest_length != b.rest_length ||
        c.rest_length != b.rest_length)
      continue;
    const double span = c.t - a.t;
    ASSERT_NEAR(span, 2 * dt, 1e-12);
    const double ax = (c.vx - a.vx) / span, ay = (c.vy - a.vy) / span;
    const double alpha = (c.phidot - a.phidot) / span;
    const double moment = (b.foot_x - b.x) * b.grf_y - (0.0 - b.y) * b.grf_x;
    worst_lin = std::max({worst_lin, std::fabs(m * ax - b.grf_x), std::fabs(m * (ay + g) - b.grf_y)});
    worst_ang = std::max(worst_ang, std::fabs(J * alpha - moment));
    max_grf = std::max(max_grf, std::hypot(b.grf_x, b.grf_y));
    max_moment = std::max(max_moment, std::fabs(moment));
    ++checked;
  }
  // Central differences: (v(t+h) - v(t-h)) / 2h = a + a'' h^2 / 6. The
  // stance force oscillates at omega = sqrt(k/m) (~14 rad/s), so
  // |m a''| <= |F| omega^2 and the difference error is at most
  // |F|max omega^2 h^2 / 6 (0.07 N for 2200 N; 1e-3 N m for the moment).
  // Measured below that (printed); tolerance 2x the bound. A missing or
  // mis-signed torque term would miss by ~|tau| / l ~ 60 N (66 N m for
  // the moment).
  const double omega2 = p.leg.stiffness / m;
  const double bound_lin = max_grf * omega2 * dt * dt / 6;
  const double bound_ang = max_moment * omega2 * dt * dt / 6;
  std::printf(
      "[TslipVppc] Newton-Euler over %d samples: max |m a - F| %.3e N (bound %.3e N, "
      "max |GRF| %.0f N), max |J alpha - M| %.3e N m (bound %.3e N m, max |M| %.1f N m)\n",
      checked, worst_lin, bound_lin, max_grf, worst_ang, bound_ang, max_moment);
  EXPECT_GT(checked, 5 * 150);
  EXPECT_GT(max_moment, 10.0);  // the trunk really is being turned
  EXPECT_LT(worst_lin, 2 * bound_lin);
  EXPECT_LT(worst_ang, 2 * bound_ang);
}

// --- 7. Energy without hip torque and without height control -------------

struct EnergyCheck {
  double drift = 0;          // max |E - E0| / E0 over the run
  double formula_error = 0;  // max |E_recorded - E_independent| / E0
  double leg_error = 0;      // max |l_recorded - l_geometry| in stance
  std::size_t samples = 0;
};

EnergyCheck energyOf(const RunResult& r, const ModelParams& p) {
  EnergyCheck out;
  const double m = p.trunk.mass, J = p.trunk.inertia, g = p.gravity, k = p.leg.stiffness;
  const double r_com = p.trunk.hip_to_com;
  const double e0 = r.trajectory.front().energy;
  for (const TrajectorySample& s : r.trajectory) {
    double e = 0.5 * m * (s.vx * s.vx + s.vy * s.vy) + 0.5 * J * s.phidot * s.phidot + m * g * s.y;
    if (inStance(s.phase)) {
      const double l = std::hypot(s.x - r_com * std::cos(s.phi) - s.foot_x, s.y - r_com * std::sin(s.phi));
      out.leg_error = std::max(out.leg_error, std::fabs(l - s.leg_length));
      e += 0.5 * k * (s.rest_length - s.leg_length) * (s.rest_length - s.leg_length);
    }
    out.formula_error = std::max(out.formula_error, std::fabs(s.energy - e) / e0);
    out.drift = std::max(out.drift, std::fabs(s.energy - e0) / e0);
  }
  out.samples = r.trajectory.size();
  return out;
}

TEST(TslipEnergy, ConservedWithoutTorqueOrHeightControl) {
  const ModelParams p = defaultTslipParams();
  Hopper h(p, passiveControl());
  // Without hip torque the trunk is an inverted pendulum on the hip during
  // stance: measured, any apex perturbation of vx >= 1e-3 m/s or
  // phidot >= 1e-4 rad/s falls within 10 hops (vx = 0.1, phidot = 0.2 falls
  // in hop 4). So: upright at rest; the tiny perturbation vx = 1e-4 m/s,
  // phidot = 1e-5 rad/s, which completes 10 hops with the trunk tilted by
  // ~13 deg at the end; and vx = 0.1, phidot = 0.2 up to its fall, which
  // exercises large trunk rotations (energy is conserved until the end).
  struct Case {
    ApexState start;
    Outcome outcome;
  };
  const Case cases[] = {{kUpright, Outcome::Completed},
                        {{kApexHeight, kPi / 2, 1e-4, 1e-5}, Outcome::Completed},
                        {{kApexHeight, kPi / 2, 0.1, 0.2}, Outcome::Fell}};
  for (const Case& c : cases) {
    const ApexState& start = c.start;
    const RunResult r = h.run(start, settings(10, 0.001));
    ASSERT_EQ(r.outcome, c.outcome) << describe(r);
    if (c.outcome == Outcome::Completed) {
      ASSERT_EQ(r.apexes.size(), 11u);
    }
    const EnergyCheck e = energyOf(r, p);
    double max_tilt = 0;
    for (const TrajectorySample& s : r.trajectory) max_tilt = std::max(max_tilt, std::fabs(s.phi - kPi / 2));
    // E0 from the initial apex, independently of the recorded field.
    const double e0 = 0.5 * p.trunk.mass * start.vx * start.vx +
                      0.5 * p.trunk.inertia * start.phidot * start.phidot +
                      p.trunk.mass * p.gravity * start.y;
    std::printf(
        "[TslipEnergy] start vx=%.0e phidot=%.0e: %s after %zu hops, %zu samples, "
        "relative drift %.3e, recorded vs independent energy %.3e, leg length %.3e m, "
        "max tilt %.1f deg\n",
        start.vx, start.phidot, outcomeName(r.outcome), r.apexes.size() - 1, e.samples, e.drift,
        e.formula_error, e.leg_error, max_tilt / kDeg);
    EXPECT_NEAR(r.trajectory.front().energy, e0, 1e-12 * e0);
    // Integration at accuracy 1e-10 over ~5 s, sampled on the 4th-order
    // interpolant: measured ~2e-9; 1e-7 is the requested bound. A missing
    // term (J phidot^2 / 2 alone is 1e-3 J of ~880 J here, 5e-3 relative when
    // the trunk tilts) or a spring applied off the hip shows far above it.
    EXPECT_LT(e.drift, 1e-7);
    // The same formula from the recorded numbers: rounding only (~1e-16).
    EXPECT_LT(e.formula_error, 1e-13);
    // Recorded leg length against foot-to-hip geometry: rounding only.
    EXPECT_LT(e.leg_error, 1e-12);
    // Apex energies too (the apex state has vy = 0, no spring energy).
    for (const ApexRecord& a : r.apexes) {
      const double ea = 0.5 * p.trunk.mass * a.state.vx * a.state.vx +
                        0.5 * p.trunk.inertia * a.state.phidot * a.state.phidot +
                        p.trunk.mass * p.gravity * a.state.y;
      EXPECT_NEAR(ea, e0, 1e-7 * e0) << "hop " << a.hop;
    }
  }
}

// --- 8. Dead-beat height control ------------------------------------------

TEST(TslipHeight, DeadBeatVerticalHop) {
  for (const double damping_ratio : {0.0, 0.1}) {
    ModelParams p = defaultTslipParams();
    p.leg.damping_ratio = damping_ratio;
    Hopper h(p, vppcControl(true));
    const RunResult r = h.run({1.10, kPi / 2, 0.0, 0.0}, settings(3, 0));
    ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
    ASSERT_EQ(r.apexes.size(), 4u);
    double worst = 0;
    for (std::size_t k = 1; k < r.apexes.size(); ++k)
      worst = std::max(worst, std::fabs(r.apexes[k].state.y - kApexHeight));
    std::printf(
        "[TslipHeight] damping ratio %.1f: apex 1 error %.3e m, worst of 3 %.3e m, "
        "rest length at MLC %.9f m\n",
        damping_ratio, r.apexes[1].state.y - kApexHeight, worst, r.apexes[1].rest_length);
    // Required: 1 mm. Vertical hopping with an upright trunk is exactly the
    // 1-D problem the law solves (root-found to 1e-13 m), integrated at
    // 1e-10 with event times located to 1e-13 s: measured < 1e-10 m (printed).
    // 1e-8 m is 100x that.
    EXPECT_NEAR(r.apexes[1].state.y, kApexHeight, 1e-3);
    EXPECT_LT(worst, 1e-8);
    // The first stance had to add energy (1.10 -> 1.125 m): l_d > l_0.
    EXPECT_GT(r.apexes[1].rest_length, p.leg.rest_length);
  }
}

// --- 9. The fixed point maps to itself -------------------------------------

TEST(TslipFixedPoint, UprightApexMapsToItself) {
  Hopper h(defaultTslipParams(), vppcControl(true));
  for (const int hops : {1, 10}) {
    const RunResult r = h.run(kUpright, settings(hops, 0));
    ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
    ASSERT_EQ(r.apexes.size(), static_cast<std::size_t>(hops + 1));
    double dy = 0, dphi = 0, dvx = 0, dphidot = 0;
    for (const ApexRecord& a : r.apexes) {
      dy = std::max(dy, std::fabs(a.state.y - kApexHeight));
      dphi = std::max(dphi, std::fabs(a.state.phi - kPi / 2));
      dvx = std::max(dvx, std::fabs(a.state.vx));
      dphidot = std::max(dphidot, std::fabs(a.state.phidot));
    }
    std::printf(
        "[TslipFixedPoint] %d hop(s): max |dy| %.3e m, |dphi| %.3e, |vx| %.3e, "
        "|phidot| %.3e\n",
        hops, dy, dphi, dvx, dphidot);
    // y: dead-beat control, as in DeadBeatVerticalHop.
    EXPECT_LT(dy, 1e-8);
    // Mirror symmetry: only the rounding of cos(pi/2) = 6e-17 breaks it.
    EXPECT_LT(dphi, 1e-12);
    EXPECT_LT(dvx, 1e-12);
    EXPECT_LT(dphidot, 1e-12);
  }
}

// --- 10. Second integrator ------------------------------------------------

TEST(TslipIntegrators, BothVppsimMethodsAgreeWithSimbodyMerson) {
  Hopper h(defaultTslipParams(), vppcControl(true));
  const RunResult b = h.run(kPerturbed, settings(5, 0, Integrator::SimbodyMerson));
  ASSERT_EQ(b.outcome, Outcome::Completed) << describe(b);
  for (Integrator own : {Integrator::Dop853, Integrator::Dopri5}) {
    const RunResult a = h.run(kPerturbed, settings(5, 0, own));
    ASSERT_EQ(a.outcome, Outcome::Completed) << describe(a);
    ASSERT_EQ(a.apexes.size(), b.apexes.size());
    double worst = 0, worst_t = 0;
    for (std::size_t k = 0; k < a.apexes.size(); ++k) {
      const ApexState &x = a.apexes[k].state, &y = b.apexes[k].state;
      worst = std::max({worst, std::fabs(x.y - y.y), std::fabs(x.phi - y.phi), std::fabs(x.vx - y.vx),
                        std::fabs(x.phidot - y.phidot)});
      worst_t = std::max(worst_t, std::fabs(a.apexes[k].t - b.apexes[k].t));
    }
    std::printf(
        "[TslipIntegrators] %s vs Merson at 1e-10, 5 hops: max apex-state difference "
        "%.3e, apex time %.3e s (%ld steps, Merson %ld steps)\n",
        own == Integrator::Dop853 ? "DOP853" : "DOPRI5", worst, worst_t, a.stats.steps, b.stats.steps);
    // Two integrators, two event locators (Illinois on the interpolant vs.
    // Simbody's localisation window): measured 2.0e-9 in the state and
    // 1.1e-9 s in the apex times for DOPRI5 (printed line); 2e-8 is ~10x
    // that, 50x below the 1e-6 asked for. A model difference between the two
    // paths (e.g. a handler that reads a stale stage) would show as O(1e-3).
    EXPECT_LT(worst, 2e-8);
    EXPECT_LT(worst_t, 2e-8);
    // Same hybrid sequence.
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_STREQ(a.events[i].event, b.events[i].event) << i;
  }
}

// --- 11. Apex and event sequence -------------------------------------------

TEST(TslipEvents, HopSequenceAndApexes) {
  Hopper h(defaultTslipParams(), vppcControl(true));
  const int hops = 5;
  const RunResult r = h.run(kPerturbed, settings(hops, 0.001));
  ASSERT_EQ(r.outcome, Outcome::Completed) << describe(r);
  ASSERT_EQ(r.apexes.size(), static_cast<std::size_t>(hops + 1));
  const char* const cycle[] = {"touchdown", "max_compression", "takeoff", "apex"};
  ASSERT_EQ(r.events.size(), static_cast<std::size_t>(4 * hops));
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_STREQ(r.events[i].event, cycle[i % 4]) << "event " << i;
    EXPECT_EQ(r.events[i].hop, static_cast<int>(i / 4) + 1) << "event " << i;
    if (i > 0) {
      EXPECT_GT(r.events[i].t, r.events[i - 1].t) << "event " << i;
    }
  }
  for (int k = 0; k <= hops; ++k) {
    EXPECT_EQ(r.apexes[k].hop, k);
    if (k > 0) {
      EXPECT_GT(r.apexes[k].t, r.apexes[k - 1].t);
      EXPECT_EQ(r.apexes[k].t, r.events[4 * k - 1].t);
    }
  }
  // An apex is the top of its flight: no flight sample between the takeoff
  // and the next touchdown is higher (up to the event-time tolerance: at
  // |vy| <= g * 1e-10 s the height error is ~1e-20 m; 1e-12 m for rounding),
  // and the flight sample nearest the apex moves at most g * 0.5 ms.
  double worst_vy = 0;
  for (int k = 1; k < hops; ++k) {
    const double t_takeoff = r.events[4 * (k - 1) + 2].t, t_touchdown = r.events[4 * k].t;
    const double t_apex = r.apexes[k].t;
    double nearest = 1e9, vy_nearest = 0;
    for (const TrajectorySample& s : r.trajectory) {
      if (s.t <= t_takeoff || s.t >= t_touchdown) continue;
      EXPECT_LE(s.y, r.apexes[k].state.y + 1e-12) << "hop " << k << " t " << s.t;
      if (std::fabs(s.t - t_apex) < nearest) nearest = std::fabs(s.t - t_apex), vy_nearest = s.vy;
    }
    ASSERT_LE(nearest, 0.0005 + 1e-12);
    EXPECT_LE(std::fabs(vy_nearest), defaultTslipParams().gravity * (nearest + 1e-9));
    worst_vy = std::max(worst_vy, std::fabs(vy_nearest));
  }
  std::printf("[TslipEvents] max |vy| at the sample nearest an apex: %.3e m/s\n", worst_vy);
}

// --- 12. A fall -------------------------------------------------------------

TEST(TslipFall, LargeTrunkPerturbationWithoutTorqueFalls) {
  Hopper h(defaultTslipParams(), passiveControl());
  RunSettings rs = settings(10, 0);
  rs.max_time = 20;
  const RunResult r = h.run({kApexHeight, 150 * kDeg, 0.0, 3.0}, rs);
  EXPECT_EQ(r.outcome, Outcome::Fell) << describe(r);
  EXPECT_FALSE(r.reason.empty());
  ASSERT_FALSE(r.events.empty());
  EXPECT_STREQ(r.events.back().event, "fall");
  // 30 deg to go at >= 3 rad/s: horizontal within ~0.2 s, before 10 hops.
  EXPECT_LT(r.t_end, 1.0);
  EXPECT_LT(r.apexes.size(), 11u);
  std::printf("[TslipFall] %s at t = %.3f s\n", describe(r).c_str(), r.t_end);
}

// Built once, run many: a run after a fall repeats an earlier run exactly.
TEST(TslipFall, HopperIsReusableAfterAFall) {
  Hopper h(defaultTslipParams(), vppcControl(true));
  const RunResult first = h.run(kPerturbed, settings(3, 0));
  const RunResult fall = h.run({kApexHeight, 175 * kDeg, 0.0, 3.0}, settings(3, 0));
  const RunResult again = h.run(kPerturbed, settings(3, 0));
  ASSERT_EQ(first.outcome, Outcome::Completed) << describe(first);
  EXPECT_EQ(fall.outcome, Outcome::Fell) << describe(fall);
  ASSERT_EQ(again.outcome, Outcome::Completed) << describe(again);
  ASSERT_EQ(first.apexes.size(), again.apexes.size());
  for (std::size_t k = 0; k < first.apexes.size(); ++k) {
    EXPECT_EQ(first.apexes[k].state.y, again.apexes[k].state.y);
    EXPECT_EQ(first.apexes[k].state.phi, again.apexes[k].state.phi);
    EXPECT_EQ(first.apexes[k].state.vx, again.apexes[k].state.vx);
    EXPECT_EQ(first.apexes[k].state.phidot, again.apexes[k].state.phidot);
    EXPECT_EQ(first.apexes[k].t, again.apexes[k].t);
  }
  EXPECT_EQ(first.events.size(), again.events.size());
}

}  // namespace
}  // namespace vppsim
