// Model parameters ([P1] 2.1.1-2.1.2, Table 1, 3.2.1): the XTSLIP defaults
// against Table 1, the total mass in k~ and d~, the leg-mass family (Table 1
// at p = 26/80, TSLIP at p = 0, the standing CoM height and total mass
// constant in p), and validate(): the damping limit d^2 < 4 k m with the
// total mass and the leg checks of each model type. Expected values are
// Table 1 or computed by hand; a tolerance of 1e-12 allows the rounding of
// a few floating-point operations on numbers of order 1-100.
#include "bodies/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {

constexpr double kPx = 26.0 / 80.0;  // Table 1 XTSLIP leg mass ratio

// The message of the std::invalid_argument validate(p) throws, "" if none.
std::string rejection(const ModelParams& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A number as validate() writes it (12 significant digits).
std::string number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// Whole-body CoM height standing: leg vertical at rest length on the ground,
// trunk upright; the trunk CoM r_t above the hip, the leg CoM r_leg below.
double standingComHeight(const ModelParams& p) {
  const double l0 = p.leg.rest_length;
  return (p.trunk.mass * (l0 + p.trunk.hip_to_com) + p.leg.mass * (l0 - p.leg.hip_to_com)) /
         (p.trunk.mass + p.leg.mass);
}

TEST(ParametersXtslip, DefaultsAreTable1) {
  const ModelParams p = defaultXtslipParams();
  EXPECT_EQ(p.type, ModelType::Xtslip);
  EXPECT_EQ(p.trunk.mass, 54.0);
  EXPECT_EQ(p.trunk.inertia, 10.6);
  EXPECT_EQ(p.trunk.hip_to_com, 0.33);
  EXPECT_EQ(p.leg.mass, 26.0);
  EXPECT_EQ(p.leg.inertia, 2.76);
  EXPECT_EQ(p.leg.hip_to_com, 0.45);
  EXPECT_EQ(p.leg.rest_length, 1.0);
  EXPECT_EQ(p.leg.damping_ratio, 0.0);
  EXPECT_EQ(p.gravity, 9.81);
  EXPECT_EQ(p.totalMass(), 80.0);
  EXPECT_NEAR(p.leg_mass_ratio, 0.325, 1e-15);
  // k~ = 20 with the total mass: k = 20 * 80 * 9.81 / 1 = 15696 N/m.
  EXPECT_NEAR(p.leg.stiffness, 15696.0, 1e-9);
  EXPECT_NEAR(p.relativeStiffness(), 20.0, 1e-12);
  EXPECT_EQ(rejection(p), "");
}

TEST(ParametersXtslip, SpecDefaultsAreThoseOfTheModelType) {
  const std::vector<ParamSpec>& trunk = trunkParamSpecs(ModelType::Xtslip);
  ASSERT_EQ(trunk.size(), 3u);
  EXPECT_EQ(trunk[0].default_value, 54.0);
  EXPECT_EQ(trunk[1].default_value, 10.6);
  EXPECT_EQ(trunk[2].default_value, 0.33);
  const std::vector<ParamSpec>& tslip_trunk = trunkParamSpecs(ModelType::Tslip);
  EXPECT_EQ(tslip_trunk[0].default_value, 80.0);
  EXPECT_EQ(tslip_trunk[1].default_value, 10.5);
  EXPECT_EQ(tslip_trunk[2].default_value, 0.075);
  const std::vector<ParamSpec>& leg = legParamSpecs(ModelType::Xtslip);
  ASSERT_EQ(leg.size(), 7u);
  EXPECT_EQ(leg[4].name, "mass");
  EXPECT_EQ(leg[4].default_value, 26.0);
  EXPECT_EQ(leg[5].name, "inertia");
  EXPECT_EQ(leg[5].default_value, 2.76);
  EXPECT_EQ(leg[6].name, "hip_to_com");
  EXPECT_EQ(leg[6].default_value, 0.45);
  EXPECT_EQ(legParamSpecs(ModelType::Tslip).size(), 4u);
}

TEST(ParametersTslip, LegIsMassless) {
  const ModelParams p = defaultTslipParams();
  EXPECT_EQ(p.type, ModelType::Tslip);
  EXPECT_EQ(p.leg.mass, 0.0);
  EXPECT_EQ(p.leg.inertia, 0.0);
  EXPECT_EQ(p.leg.hip_to_com, 0.0);
  EXPECT_EQ(p.leg_mass_ratio, 0.0);
  EXPECT_EQ(p.totalMass(), 80.0);
  EXPECT_NEAR(p.leg.stiffness, 15696.0, 1e-9);
  EXPECT_EQ(rejection(p), "");
}

TEST(ParametersMass, StiffnessAndDampingUseTheTotalMass) {
  ModelParams p = defaultXtslipParams();
  p.trunk.mass = 50.0;
  p.leg.mass = 30.0;
  p.gravity = 10.0;
  p.leg.stiffness = 16000.0;
  p.leg.damping_ratio = 0.25;
  EXPECT_EQ(p.totalMass(), 80.0);
  // k~ = 16000 * 1 / (80 * 10) = 20; the trunk mass alone would give 32.
  EXPECT_NEAR(p.relativeStiffness(), 20.0, 1e-12);
  EXPECT_NEAR(stiffnessFromRelative(20.0, p), 16000.0, 1e-9);
  // d = 2 * 0.25 * sqrt(80 * 16000) = 0.5 * 1131.370849898476 N s/m.
  EXPECT_NEAR(p.legDamping(), 565.685424949238, 1e-9);
}

TEST(ParametersFamily, TableOneAtItsLegMassRatio) {
  const ModelParams p = xtslipFamily(kPx);
  EXPECT_EQ(p.type, ModelType::Xtslip);
  EXPECT_NEAR(p.trunk.mass, 54.0, 1e-12);
  EXPECT_NEAR(p.leg.mass, 26.0, 1e-12);
  EXPECT_NEAR(p.trunk.inertia, 10.6, 1e-12);
  EXPECT_NEAR(p.leg.inertia, 2.76, 1e-12);
  EXPECT_EQ(p.leg.hip_to_com, 0.45);
  // Table 1 prints 0.33 m; the constant standing CoM gives
  // (0.075 + 0.325 * 0.45) / 0.675 = 0.32777... m.
  EXPECT_NEAR(p.trunk.hip_to_com, 0.33, 0.003);
  EXPECT_NEAR(p.trunk.hip_to_com, 0.22125 / 0.675, 1e-12);
  EXPECT_NEAR(p.leg_mass_ratio, kPx, 1e-15);
  EXPECT_NEAR(p.relativeStiffness(), 20.0, 1e-12);
  EXPECT_EQ(rejection(p), "");
}

TEST(ParametersFamily, ZeroLegMassIsTslip) {
  const ModelParams p = xtslipFamily(0.0);
  const ModelParams t = defaultTslipParams();
  EXPECT_EQ(p.trunk.mass, t.trunk.mass);
  EXPECT_EQ(p.trunk.inertia, t.trunk.inertia);
  EXPECT_EQ(p.trunk.hip_to_com, t.trunk.hip_to_com);
  EXPECT_EQ(p.leg.mass, 0.0);
  EXPECT_EQ(p.leg.inertia, 0.0);
  EXPECT_NEAR(p.leg.stiffness, t.leg.stiffness, 1e-9);
  // A massless leg is simulated as the TSLIP model, not as XTSLIP.
  EXPECT_EQ(rejection(p),
            "XTSLIP leg mass and inertia must be positive, got m_l = 0 kg, J_l = 0 kg m^2 (a "
            "massless leg is the TSLIP model)");
}

TEST(ParametersFamily, TotalMassAndStandingComHeightConstant) {
  // TSLIP stands with its CoM at l0 + r_CoM = 1.075 m.
  const ModelParams t = defaultTslipParams();
  const double tslip_height = t.leg.rest_length + t.trunk.hip_to_com;
  for (int i = 0; i <= 20; ++i) {
    const double ratio = 0.025 * i;
    const ModelParams p = xtslipFamily(ratio);
    EXPECT_NEAR(p.totalMass(), 80.0, 1e-12) << "p = " << ratio;
    EXPECT_NEAR(p.leg.mass, 80.0 * ratio, 1e-12) << "p = " << ratio;
    EXPECT_NEAR(standingComHeight(p), tslip_height, 1e-12) << "p = " << ratio;
    EXPECT_NEAR(p.relativeStiffness(), 20.0, 1e-12) << "p = " << ratio;
  }
}

TEST(ParametersFamily, InertiasLinearInLegMassRatio) {
  // Halfway to Table 1: J_l = 2.76 / 2, J_t = (10.5 + 10.6) / 2.
  const ModelParams half = xtslipFamily(kPx / 2);
  EXPECT_NEAR(half.leg.inertia, 1.38, 1e-12);
  EXPECT_NEAR(half.trunk.inertia, 10.55, 1e-12);
  // p = 0.5: r_t = (0.075 + 0.225) / 0.5 = 0.6 m.
  EXPECT_NEAR(xtslipFamily(0.5).trunk.hip_to_com, 0.6, 1e-12);
}

TEST(ParametersFamily, RatioOutsideRangeRejected) {
  for (double bad : {-0.01, 0.51, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(xtslipFamily(bad), std::invalid_argument) << bad;
  try {
    xtslipFamily(0.6);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "xtslipFamily: leg mass ratio p = m_l / m must be in [0, 0.5], got 0.6");
  }
}

TEST(ParametersValidate, OverdampedLegRejected) {
  const auto overdamped = [](const ModelParams& p, const std::string& ratio) {
    return "leg damping ratio must be below 1: with mass m = " + number(p.totalMass()) +
           " kg, stiffness k = " + number(p.leg.stiffness) + " N/m and d~ = " + ratio +
           ", the damping d = " + number(p.legDamping()) + " N s/m gives d / (2 sqrt(m k)) = ";
  };
  for (const ModelParams& base : {defaultTslipParams(), defaultXtslipParams()}) {
    ModelParams p = base;
    p.leg.damping_ratio = 1.0;
    EXPECT_EQ(rejection(p).rfind(overdamped(p, "1"), 0), 0u) << rejection(p);
    p.leg.damping_ratio = 1.5;
    EXPECT_EQ(rejection(p).rfind(overdamped(p, "1.5"), 0), 0u) << rejection(p);
    EXPECT_NE(rejection(p).find("= 1.5; with d^2 >= 4 k m the stance is overdamped"), std::string::npos);
    p.leg.damping_ratio = 0.999;
    EXPECT_EQ(rejection(p), "");
    p.leg.damping_ratio = -0.1;
    EXPECT_EQ(rejection(p), "leg damping ratio must be >= 0, got -0.1");
  }
}

TEST(ParametersValidate, DampingLimitDoesNotUnderflowForTinyMasses) {
  // A trunk mass of 2e-308 kg: 4 k m underflowed to 0 and d~ = 0 was
  // "not below 1". Masses and stiffnesses this small are accepted here (the
  // run then ends as an outcome); a ratio that is too large names them.
  ModelParams p = defaultTslipParams();
  p.trunk.mass = 2e-308;
  p.leg.stiffness = stiffnessFromRelative(20.0, p);
  EXPECT_EQ(rejection(p), "");
  p.leg.damping_ratio = 0.5;
  EXPECT_EQ(rejection(p), "");
  p.leg.damping_ratio = 1.0;
  EXPECT_NE(rejection(p).find("with mass m = 2e-308 kg, stiffness k = "), std::string::npos) << rejection(p);
}

TEST(ParametersValidate, DampingLimitUsesTheTotalMass) {
  // d~ = 0.9 on XTSLIP: d^2 = 4 * 0.81 * 80 k = 4 k * 64.8 kg, above
  // 4 k m_t (54 kg) but below 4 k m (80 kg): underdamped, accepted.
  ModelParams p = defaultXtslipParams();
  p.leg.damping_ratio = 0.9;
  const double d = p.legDamping();
  EXPECT_GT(d * d, 4.0 * p.leg.stiffness * p.trunk.mass);
  EXPECT_EQ(rejection(p), "");
}

TEST(ParametersValidate, LegOfEachModelType) {
  ModelParams x = defaultXtslipParams();
  x.leg.hip_to_com = 1.0;  // at the foot of the uncompressed leg
  EXPECT_EQ(rejection(x), "XTSLIP leg hip_to_com must be in (0, rest_length) = (0, 1) m, got 1 m");
  x.leg.hip_to_com = 0.0;
  EXPECT_EQ(rejection(x), "XTSLIP leg hip_to_com must be in (0, rest_length) = (0, 1) m, got 0 m");
  x.leg.hip_to_com = 0.999;
  EXPECT_EQ(rejection(x), "");
  x.leg.inertia = 0.0;
  EXPECT_EQ(rejection(x),
            "XTSLIP leg mass and inertia must be positive, got m_l = 26 kg, J_l = 0 kg m^2 (a "
            "massless leg is the TSLIP model)");

  ModelParams t = defaultTslipParams();
  t.leg.mass = 26.0;
  EXPECT_EQ(rejection(t),
            "the TSLIP leg is massless: leg mass, inertia and hip_to_com must be 0, got m_l = 26 "
            "kg, J_l = 0 kg m^2, r_leg = 0 m; use the XTSLIP model for a leg with mass");

  ModelParams bad = defaultXtslipParams();
  bad.trunk.mass = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rejection(bad), "trunk mass and inertia must be positive, got m_t = inf kg, J_t = 10.6 kg m^2");
  bad = defaultTslipParams();
  bad.trunk.hip_to_com = -0.01;
  EXPECT_EQ(rejection(bad), "trunk hip_to_com must be >= 0, got -0.01 m");
}

}  // namespace
}  // namespace vppsim
