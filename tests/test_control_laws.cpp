// Unit tests of the control laws against their equations ([P1] eq. 2 VPPC,
// eq. 14 VBLA), the sensor check of SignalView, and the law registry.
//
// Every expectation is independent of the code under test: hand-computed
// numbers (arithmetic written out below), or a second formulation (the
// geometric construction "GRF passes through the VPP" from which eq. 2 is
// derived, built here from points in the plane with the conventions of
// docs/conventions.md, not from the law's own formula).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "bodies/tslip_model.h"
#include "controllers/flight_hip.h"
#include "controllers/height_control.h"
#include "controllers/registry.h"
#include "controllers/vbla.h"
#include "controllers/vppc.h"
#include "bodies/units.h"

namespace vppsim {
namespace {

// --- 1. Eq. (2) against a hand-computed value --------------------------------

TEST(ControlLawVppc, TorqueMatchesHandComputedValue) {
  // F_s = 1000 N, l = 1 m, psi = 60 deg, gamma = 30 deg, r_CoM = 0.1 m,
  // r_VPP = 0.2 m.
  //   num = r_CoM sin 60 + r_VPP sin 30 = 0.1 (sqrt3/2) + 0.2 (1/2) = 0.1 + 0.05 sqrt3
  //   den = l + r_CoM cos 60 + r_VPP cos 30 = 1 + 0.05 + 0.1 sqrt3 = 1.05 + 0.1 sqrt3
  //   tau = 1000 * 1 * num / den; multiply num and den by 20:
  //       = 1000 (2 + sqrt3) / (21 + 2 sqrt3)
  //       = 1000 (2 + sqrt3)(21 - 2 sqrt3) / (441 - 12)
  //       = 1000 (42 - 4 sqrt3 + 21 sqrt3 - 6) / 429 = 1000 (36 + 17 sqrt3) / 429
  //       = 152.5521299036618 N m.
  const double expected = 1000.0 * (36.0 + 17.0 * std::sqrt(3.0)) / 429.0;
  EXPECT_NEAR(expected, 152.5521299036618, 1e-12);  // the decimal above
  const double tau = vppcTorque(1000.0, 1.0, kPi / 3, 0.1, 0.2, kPi / 6);
  // A handful of roundings in sin/cos and four products: relative 1e-14.
  EXPECT_NEAR(tau, expected, 1e-14 * expected);

  // Leg along the trunk axis (psi = 0) with the VPP on it (gamma = 0): the
  // spring force already passes through CoM and VPP, tau = 0 exactly
  // (sin 0 = 0 in both numerator terms).
  EXPECT_EQ(vppcTorque(2000.0, 0.9, 0.0, 0.075, 0.08, 0.0), 0.0);

  // Same pose, VPP below the CoM at r_VPP = -0.2 m:
  //   num = 0.1 sqrt3/2 - 0.2/2 = 0.05 sqrt3 - 0.1, den = 1.05 - 0.1 sqrt3;
  //   times 20: tau = 1000 (sqrt3 - 2) / (21 - 2 sqrt3)
  //       = 1000 (sqrt3 - 2)(21 + 2 sqrt3) / 429 = 1000 (17 sqrt3 - 36) / 429
  //       = -15.28003792850603 N m (the torque changes sign: the GRF must now
  //   pass below the CoM).
  const double expected_below = 1000.0 * (17.0 * std::sqrt(3.0) - 36.0) / 429.0;
  EXPECT_NEAR(expected_below, -15.28003792850603, 1e-12);
  EXPECT_NEAR(vppcTorque(1000.0, 1.0, kPi / 3, 0.1, -0.2, kPi / 6), expected_below,
              1e-12 * std::fabs(expected_below));
}

TEST(ControlLawVppc, LawReadsOnlyForceLengthHipAngleAndUsesVppAngleInForce) {
  // [P1] 2.3.1: aVPPC needs F_s and psi (and l) only; the VPP angle is
  // controller state. Fill the other signals with nonsense: they must not
  // change the torque, and the view must not throw with the declared set.
  Signals s;
  s.leg_force = 1000.0;
  s.leg_length = 1.0;
  s.hip_angle = kPi / 3;
  s.vpp_angle = kPi / 6;
  s.trunk_angle = 123.0;
  s.trunk_rate = -7.0;
  s.com_vx = 99.0;
  s.leg_angle = -3.0;
  const Vppc law(0.2, 0.1);
  EXPECT_EQ(law.sensors(), static_cast<SensorSet>(kLegForce | kLegLength | kHipAngle));
  const double tau = law.stanceTorque(SignalView(s, law.sensors()));
  const double expected = 1000.0 * (36.0 + 17.0 * std::sqrt(3.0)) / 429.0;  // see above
  EXPECT_NEAR(tau, expected, 1e-14 * expected);
  // Reading through a view that lacks one of its declared sensors must throw,
  // so the declaration is what the law actually reads.
  EXPECT_THROW(law.stanceTorque(SignalView(s, kLegForce | kLegLength)), std::logic_error);
  EXPECT_THROW(law.stanceTorque(SignalView(s, kLegForce | kHipAngle)), std::logic_error);
  EXPECT_THROW(law.stanceTorque(SignalView(s, kLegLength | kHipAngle)), std::logic_error);
}

// --- 2. Eq. (2) against the geometric construction ---------------------------

TEST(ControlLawVppc, GrfPassesThroughVppForRandomPoses) {
  // Second formulation: put the points in the plane with the conventions of
  // docs/conventions.md and check that F_s e + (tau/l) n points from the foot
  // to the VPP.
  //   trunk axis u = (cos phi, sin phi), hip = CoM - r_CoM u,
  //   VPP = CoM + r_VPP (cos(phi + gamma), sin(phi + gamma)),
  //   leg e = (cos phi_l, sin phi_l) (foot -> hip), foot = hip - l e,
  //   n = (e_y, -e_x) (e turned clockwise), psi = phi_l - phi.
  std::mt19937 rng(20130915u);
  std::uniform_real_distribution<double> trunk(kPi / 4, 3 * kPi / 4);
  std::uniform_real_distribution<double> leg_angle(kPi / 4, 3 * kPi / 4);
  std::uniform_real_distribution<double> length(0.6, 1.1);
  std::uniform_real_distribution<double> r_com_d(0.0, 0.35);
  std::uniform_real_distribution<double> r_vpp_d(-0.2, 0.2);
  std::uniform_real_distribution<double> gamma_d(-0.6, 0.6);
  std::uniform_real_distribution<double> force_d(1.0, 4000.0);
  double worst = 0;
  int nontrivial = 0;
  for (int i = 0; i < 1000; ++i) {
    const double phi = trunk(rng), phi_l = leg_angle(rng), l = length(rng);
    const double r_com = r_com_d(rng), r_vpp = r_vpp_d(rng), gamma = gamma_d(rng);
    const double f = force_d(rng);
    const double com_x = 0.3, com_y = 1.1;  // arbitrary
    const double hip_x = com_x - r_com * std::cos(phi), hip_y = com_y - r_com * std::sin(phi);
    const double vpp_x = com_x + r_vpp * std::cos(phi + gamma);
    const double vpp_y = com_y + r_vpp * std::sin(phi + gamma);
    const double ex = std::cos(phi_l), ey = std::sin(phi_l);
    const double foot_x = hip_x - l * ex, foot_y = hip_y - l * ey;
    const double nx = ey, ny = -ex;

    const double tau = vppcTorque(f, l, phi_l - phi, r_com, r_vpp, gamma);
    const double gx = f * ex + (tau / l) * nx, gy = f * ey + (tau / l) * ny;
    const double dx = vpp_x - foot_x, dy = vpp_y - foot_y;
    const double sine = std::fabs(gx * dy - gy * dx) / (std::hypot(gx, gy) * std::hypot(dx, dy));
    worst = std::max(worst, sine);
    // Parallel, not anti-parallel: the GRF pushes from the foot towards the VPP.
    EXPECT_GT(gx * dx + gy * dy, 0.0) << "pose " << i;
    if (std::fabs(tau) > 1e-3 * f * l) ++nontrivial;

    // The library's GRF of the massless leg is the same vector.
    StanceLeg leg;
    leg.ex = ex;
    leg.ey = ey;
    leg.length = l;
    const Force2 grf = masslessLegGrf(leg, f, tau);
    EXPECT_NEAR(grf.x, gx, 1e-12 * f);
    EXPECT_NEAR(grf.y, gy, 1e-12 * f);
  }
  // |sin| of the angle between two vectors built from O(1) quantities with a
  // few dozen roundings: ~1e-15; 1e-12 leaves room and still fails for any
  // wrong sign or term (those give sines of order r/l ~ 0.1).
  EXPECT_LT(worst, 1e-12);
  RecordProperty("max_sine_grf_vs_vpp", std::to_string(worst));
  std::printf("[ControlLawVppc] max |sin(GRF, VPP - foot)| over 1000 poses: %.3e\n", worst);
  // The check is meaningful only if most poses need a torque.
  EXPECT_GT(nontrivial, 900);
}

// --- 3. Eq. (14) -------------------------------------------------------------

TEST(ControlLawVbla, DirectionLimitsAndMixedCase) {
  const double g = 9.81;
  // mu = 1: O = G = (0, -g), vertical whatever the velocity.
  for (const auto& v : std::vector<std::pair<double, double>>{{2.0, -3.0}, {-1.0, 4.0}, {0, 0}}) {
    const Direction2 d = vblaDirection(1.0, v.first, v.second, g);
    EXPECT_NEAR(d.x, 0.0, 1e-15);
    EXPECT_NEAR(d.y, -1.0, 1e-15);
  }
  // mu = 0: O = V; (3, -4) / 5 = (0.6, -0.8); (-1, 2)/sqrt5.
  Direction2 d = vblaDirection(0.0, 3.0, -4.0, g);
  EXPECT_NEAR(d.x, 0.6, 1e-15);
  EXPECT_NEAR(d.y, -0.8, 1e-15);
  d = vblaDirection(0.0, -1.0, 2.0, g);
  EXPECT_NEAR(d.x, -1.0 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(d.y, 2.0 / std::sqrt(5.0), 1e-15);
  // mu = 0.5, g = 10, V = (6, 2): O = (3, 1) + (0, -5) = (3, -4) -> (0.6, -0.8).
  d = vblaDirection(0.5, 6.0, 2.0, 10.0);
  EXPECT_NEAR(d.x, 0.6, 1e-15);
  EXPECT_NEAR(d.y, -0.8, 1e-15);
  // mu = 0.36, g = 9.81, V = (1, -2):
  //   O = 0.64 (1, -2) + 0.36 (0, -9.81) = (0.64, -1.28 - 3.5316) = (0.64, -4.8116)
  //   |O| = sqrt(0.4096 + 23.15149456) = sqrt(23.56109456) = 4.853977189892841
  //   O/|O| = (0.1318506401992649, -0.9912695943480986).
  d = vblaDirection(0.36, 1.0, -2.0, g);
  EXPECT_NEAR(d.x, 0.1318506401992649, 1e-15);
  EXPECT_NEAR(d.y, -0.9912695943480986, 1e-15);
  EXPECT_NEAR(std::hypot(d.x, d.y), 1.0, 1e-15);

  // The law object reads the CoM velocity through its view and agrees.
  Signals s;
  s.com_vx = 1.0;
  s.com_vy = -2.0;
  const Vbla law(0.36, g);
  EXPECT_EQ(law.sensors(), static_cast<SensorSet>(kComVelocity));
  const Direction2 dl = law.footDirection(SignalView(s, law.sensors()));
  EXPECT_EQ(dl.x, d.x);
  EXPECT_EQ(dl.y, d.y);
  EXPECT_THROW(law.footDirection(SignalView(s, kLegForce)), std::logic_error);
}

// --- 4. Sensor declarations are enforced --------------------------------------

TEST(ControlLawFlightPd, TorqueSaturatesWhereTheKinkMarginChangesSign) {
  // k_p 8000 N m/rad, k_d 500 N m s/rad, 400 N m. Leg angle 1.00 rad,
  // desired 0.97 rad, leg rate = trunk rate 0.1 + hip rate -0.3 = -0.2
  // rad/s: unsaturated 8000 * 0.03 + 500 * -0.2 = 140 N m, margin 260 N m.
  // With desired 0.90 rad: 800 - 100 = 700 N m, saturated at 400, margin
  // -300 N m. Across the margin's zero the torque passes +-400 N m
  // continuously: at desired 1 - 500 / 8000 = 0.9375 rad the unsaturated
  // torque is exactly 400 N m.
  const PdFlightHip law(8000, 500, 400);
  Signals s;
  s.leg_angle = 1.0;
  s.trunk_rate = 0.1;
  s.hip_rate = -0.3;
  const SignalView view(s, law.sensors());
  EXPECT_NEAR(law.flightTorque(view, 0.97), 140.0, 1e-9);
  EXPECT_NEAR(law.kinkMargin(view, 0.97), 260.0, 1e-9);
  EXPECT_DOUBLE_EQ(law.flightTorque(view, 0.90), 400.0);
  EXPECT_NEAR(law.kinkMargin(view, 0.90), -300.0, 1e-9);
  EXPECT_NEAR(law.kinkMargin(view, 0.9375), 0.0, 1e-9);
  EXPECT_NEAR(law.flightTorque(view, 0.9375), 400.0, 1e-9);
  // The negative side saturates at -400 N m with the same margin rule.
  EXPECT_DOUBLE_EQ(law.flightTorque(view, 1.2), -400.0);
  EXPECT_NEAR(law.kinkMargin(view, 1.2), 400.0 - 1700.0, 1e-9);
  // A smooth law has no kink: a constant margin.
  const NoFlightHipTorque none;
  EXPECT_EQ(none.kinkMargin(SignalView(s, none.sensors()), 0.9),
            none.kinkMargin(SignalView(s, none.sensors()), 1.2));
}

TEST(ControlLawSignals, UndeclaredReadThrowsLogicError) {
  Signals s;
  s.leg_force = 1234.5;
  s.trunk_angle = 1.5;
  s.rest_length = 0.97;
  s.vpp_angle = 0.1;
  const SignalView view(s, kLegForce);
  EXPECT_EQ(view.legForce(), 1234.5);
  // Controller state is always readable.
  EXPECT_EQ(view.restLength(), 0.97);
  EXPECT_EQ(view.vppAngle(), 0.1);
  EXPECT_THROW(view.trunkAngle(), std::logic_error);
  EXPECT_THROW(view.legLength(), std::logic_error);
  EXPECT_THROW(view.hipAngle(), std::logic_error);
  EXPECT_THROW(view.comVx(), std::logic_error);
  EXPECT_THROW(view.comY(), std::logic_error);
  EXPECT_THROW(view.footX(), std::logic_error);
  try {
    view.trunkAngle();
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("trunk_angle"), std::string::npos) << e.what();
  }
  // The full state declares everything.
  const SignalView all(s, kFullState);
  EXPECT_NO_THROW({
    all.legForce();
    all.legLength();
    all.legRate();
    all.hipAngle();
    all.hipRate();
    all.trunkAngle();
    all.trunkRate();
    all.legAngle();
    all.comVx();
    all.comVy();
    all.comX();
    all.comY();
    all.footX();
  });
}

// --- 5. Registry ------------------------------------------------------------

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> out;
  std::string::size_type start = 0;
  while (start <= text.size()) {
    const auto end = text.find(", ", start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 2;
  }
  return out;
}

TEST(ControlLawRegistry, FindSortedUnknown) {
  // The laws [P1] needs for TSLIP, by slot (others may be added later).
  const std::vector<std::pair<Slot, std::vector<std::string>>> required = {
      {Slot::LegPlacement, {"vbla"}},
      {Slot::HipTorque, {"evppc", "hzd", "none", "vppc"}},
      {Slot::VppAdaptation, {"fixed", "lqr"}},
      {Slot::Height, {"none", "rest_length_at_mlc"}},
      {Slot::FlightHip, {"none", "pd"}}};
  ASSERT_EQ(allSlots().size(), 5u);
  for (const auto& [slot, names] : required)
    for (const auto& name : names) {
      const LawEntry* e = findLaw(slot, name);
      ASSERT_NE(e, nullptr) << slotName(slot) << "/" << name;
      EXPECT_EQ(e->name, name);
    }

  const ModelParams model = defaultTslipParams();
  const LawContext context{model};
  for (Slot slot : allSlots()) {
    const auto& laws = lawsOf(slot);
    ASSERT_FALSE(laws.empty()) << slotName(slot);
    // lawNames lists the entries, comma separated, strictly sorted (unique).
    const std::vector<std::string> listed = splitNames(lawNames(slot));
    ASSERT_EQ(listed.size(), laws.size()) << lawNames(slot);
    for (std::size_t i = 0; i < laws.size(); ++i) EXPECT_EQ(listed[i], laws[i].name);
    for (std::size_t i = 1; i < listed.size(); ++i)
      EXPECT_LT(listed[i - 1], listed[i]) << slotName(slot) << ": " << lawNames(slot);
    for (const auto& e : laws) {
      EXPECT_EQ(findLaw(slot, e.name), &e);
      // Exactly the factory of this slot is set, and the law it makes with
      // the declared defaults declares the catalogue's sensors.
      ParamValues defaults;
      for (const auto& spec : e.params) {
        // A list parameter has no scalar default; give one TSLIP-sized list
        // (an lqr gain, for instance) so that the factory can build the law.
        if (spec.list) {
          defaults.lists[spec.name] = {spec.range.min, spec.range.max,
                                       0.5 * (spec.range.min + spec.range.max)};
          continue;
        }
        if (!spec.optional) {
          EXPECT_TRUE(spec.inRange(spec.default_value)) << e.name << "@" << spec.name;
        }
        defaults[spec.name] = spec.default_value;
      }
      // The factory's type is the slot, and the law it makes reads what it declares.
      ASSERT_EQ(slotOf(e), slot) << e.name;
      switch (slot) {
        case Slot::LegPlacement:
          EXPECT_EQ(makeLaw<LegPlacementLaw>(e, defaults, context)->sensors(), e.sensors) << e.name;
          EXPECT_THROW(makeLaw<HipTorqueLaw>(e, defaults, context), std::logic_error) << e.name;
          break;
        case Slot::HipTorque:
          EXPECT_EQ(makeLaw<HipTorqueLaw>(e, defaults, context)->sensors(), e.sensors) << e.name;
          EXPECT_THROW(makeLaw<HeightLaw>(e, defaults, context), std::logic_error) << e.name;
          break;
        case Slot::VppAdaptation:
          EXPECT_NE(makeLaw<VppAdaptationLaw>(e, defaults, context), nullptr) << e.name;
          EXPECT_THROW(makeLaw<FlightHipLaw>(e, defaults, context), std::logic_error) << e.name;
          break;
        case Slot::Height:
          EXPECT_EQ(makeLaw<HeightLaw>(e, defaults, context)->sensors(), e.sensors) << e.name;
          EXPECT_THROW(makeLaw<LegPlacementLaw>(e, defaults, context), std::logic_error) << e.name;
          break;
        case Slot::FlightHip:
          EXPECT_EQ(makeLaw<FlightHipLaw>(e, defaults, context)->sensors(), e.sensors) << e.name;
          EXPECT_THROW(makeLaw<VppAdaptationLaw>(e, defaults, context), std::logic_error) << e.name;
          break;
      }
    }
    EXPECT_EQ(findLaw(slot, "no_such_law"), nullptr);
    EXPECT_EQ(findLaw(slot, ""), nullptr);
  }
  // Names are per slot: a law of one slot is unknown in another, and lookup
  // is exact (case-sensitive, no prefixes).
  EXPECT_EQ(findLaw(Slot::LegPlacement, "vppc"), nullptr);
  EXPECT_EQ(findLaw(Slot::HipTorque, "vbla"), nullptr);
  EXPECT_EQ(findLaw(Slot::HipTorque, "VPPC"), nullptr);
  EXPECT_EQ(findLaw(Slot::HipTorque, "vpp"), nullptr);
  EXPECT_EQ(findLaw(Slot::Height, "rest_length"), nullptr);
  EXPECT_STREQ(slotName(Slot::LegPlacement), "leg_placement");
  EXPECT_STREQ(slotName(Slot::HipTorque), "hip_torque");
  EXPECT_STREQ(slotName(Slot::VppAdaptation), "vpp_adaptation");
  EXPECT_STREQ(slotName(Slot::Height), "height");
}

TEST(ControlLawRegistry, VppcFactoryUsesModelHipToCom) {
  // The registry's vppc must take r_CoM from the model, r_VPP from its
  // parameters: with r_CoM = 0.1 (model) and r_VPP = 0.2 the hand-computed
  // pose of TorqueMatchesHandComputedValue gives 152.5521299036618 N m.
  ModelParams model = defaultTslipParams();
  model.trunk.hip_to_com = 0.1;
  const LawEntry* e = findLaw(Slot::HipTorque, "vppc");
  ASSERT_NE(e, nullptr);
  const auto law = makeLaw<HipTorqueLaw>(*e, {{"r_vpp", 0.2}, {"gamma", kPi / 6}}, LawContext{model});
  Signals s;
  s.leg_force = 1000.0;
  s.leg_length = 1.0;
  s.hip_angle = kPi / 3;
  s.vpp_angle = kPi / 6;  // the VPP angle in force
  const double expected = 1000.0 * (36.0 + 17.0 * std::sqrt(3.0)) / 429.0;
  EXPECT_NEAR(law->stanceTorque(SignalView(s, law->sensors())), expected, 1e-14 * expected);
}

// The slot table: every slot's name parses back to it, and the default law
// of each is registered in it.
TEST(ControlLawRegistry, SlotNamesRoundTrip) {
  ASSERT_EQ(allSlots().size(), std::variant_size_v<LawFactory>);
  for (Slot slot : allSlots()) {
    EXPECT_EQ(slotFromName(slotName(slot)), slot) << slotName(slot);
    EXPECT_NE(findLaw(slot, defaultLawName(slot)), nullptr) << slotName(slot);
  }
  EXPECT_EQ(slotFromName("no_such_slot"), std::nullopt);
  EXPECT_EQ(slotFromName(""), std::nullopt);
}

TEST(ControlLawSignals, PhaseNamesRoundTrip) {
  ASSERT_EQ(allPhases().size(), 4u);
  for (Phase p : allPhases()) EXPECT_EQ(phaseFromName(phaseName(p)), p) << phaseName(p);
  EXPECT_EQ(phaseFromName("stance"), std::nullopt);
}

// The hooks say what the callers outside controllers/ need of a law, and an
// empty hook means nothing to say.
TEST(ControlLawRegistry, HooksOfTheLawsThatHaveThem) {
  const ParamValues vpp{{"r_vpp", 0.2}, {"gamma", 0.1}};
  for (const char* name : {"vppc", "evppc"}) {
    const LawEntry* e = findLaw(Slot::HipTorque, name);
    ASSERT_NE(e, nullptr);
    ASSERT_TRUE(e->nominal_vpp_angle) << name;
    EXPECT_EQ(e->nominal_vpp_angle(vpp), 0.1) << name;
    ASSERT_TRUE(e->draws) << name;
    EXPECT_EQ(e->draws(vpp).vpp_distance, 0.2) << name;
  }
  for (Slot slot : allSlots())
    for (const LawEntry& e : lawsOf(slot)) {
      const bool vpp_law = slot == Slot::HipTorque && (e.name == "vppc" || e.name == "evppc");
      EXPECT_EQ(bool(e.nominal_vpp_angle), vpp_law) << e.name;
      EXPECT_EQ(bool(e.draws), vpp_law) << e.name;
      EXPECT_EQ(bool(e.apex_height_target), slot == Slot::Height && e.name == "rest_length_at_mlc") << e.name;
      EXPECT_EQ(e.design.has_value(), slot == Slot::VppAdaptation && e.name == "lqr") << e.name;
      EXPECT_EQ(bool(e.check), slot == Slot::VppAdaptation && e.name == "lqr") << e.name;
    }
  const LawEntry* mlc = findLaw(Slot::Height, "rest_length_at_mlc");
  EXPECT_EQ(mlc->apex_height_target({{"apex_height", 1.2}}), 1.2);
}

TEST(ControlLawRegistry, LqrDesignAndCheckHooks) {
  const LawEntry* lqr = findLaw(Slot::VppAdaptation, "lqr");
  ASSERT_NE(lqr, nullptr);
  ASSERT_TRUE(lqr->design);
  const LinearDesign& d = *lqr->design;
  EXPECT_EQ(d.baseline_law, "fixed");
  EXPECT_NE(findLaw(Slot::VppAdaptation, d.baseline_law), nullptr);
  EXPECT_EQ(d.summary_key, "lqr");
  EXPECT_EQ(d.failure_outcome, "lqr_design_failed");
  const ModelInfo tslip{ModelType::Tslip, apexLayoutOf(ModelType::Tslip)};
  const ModelInfo xtslip{ModelType::Xtslip, apexLayoutOf(ModelType::Xtslip)};
  ParamValues p{{"r", 0.5}, {"design_accuracy", 1e-9}};
  EXPECT_TRUE(d.needed(p));
  DesignRequest r = d.request(p, tslip);
  EXPECT_EQ(r.weights, (std::vector<double>{8, 1, 1}));
  EXPECT_EQ(r.r, 0.5);
  EXPECT_EQ(r.accuracy, 1e-9);
  EXPECT_EQ(d.request(p, xtslip).weights, (std::vector<double>{0, 8, 1, 0, 1}));
  p.lists["weights"] = {1, 2, 3};
  EXPECT_EQ(d.request(p, tslip).weights, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(lqr->check(p, tslip), std::nullopt);
  const std::optional<ParamProblem> problem = lqr->check(p, xtslip);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->param, "weights");
  EXPECT_EQ(
      problem->message,
      "needs 5 values, one per state [phi_leg, phi, vx, phi_leg_rate, phidot] of the xtslip model, got 3");
  d.apply(p, DesignResult{{0.1, 0.2, 0.3}, {1.5, 0.0, 0.0}});
  EXPECT_FALSE(d.needed(p));
  EXPECT_EQ(p.list("gain"), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(p.list("reference"), (std::vector<double>{1.5, 0.0, 0.0}));
  EXPECT_EQ(controlledStateNames(tslip.layout), "phi, vx, phidot");
}

}  // namespace
}  // namespace vppsim
