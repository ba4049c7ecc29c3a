// Model parameters of the TSLIP and XTSLIP hoppers ([P1] sections 2.1.1,
// 2.1.2, Table 1) with units, defaults, valid ranges and validation, and the
// leg-mass family of [P1] 3.2.1 between them.
//
// TSLIP: rigid trunk, massless leg (leg mass, inertia and hip_to_com are 0).
// XTSLIP: part of the total mass m = m_t + m_l moves into the leg. Everything
// that [P1] normalises by "the" mass uses the total mass: k~ = k l0 / (m g),
// d~ = d / (2 sqrt(m k)) ([P1] 2.1.2).
//
// Every public parameter is declared once as a ParamSpec; the scenario reader,
// the `vppsim list` catalogue and the docs all read these declarations, so a
// range or default is written in exactly one place.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bodies/export.h"
#include "bodies/signals.h"

namespace vppsim {

// Physical unit of a parameter. Angles and angular rates are radians inside
// the code; a scenario writes a non-zero one with its unit, `rad` or `deg`,
// `rad/s` or `deg/s` (docs/conventions.md, "Units").
enum class Unit {
  None,
  Meter,
  Kilogram,
  KilogramMeter2,
  NewtonPerMeter,
  MeterPerSecond2,
  MeterPerSecond,
  Radian,
  RadianPerSecond,
  Second,
  NewtonMeter,
  NewtonMeterPerRadian,
  NewtonMeterSecondPerRadian,
  Newton,
  PerSecond2,  // a stiffness per unit inertia, e.g. a PD gain on an angle (1/s^2)
  PerSecond,   // a damping per unit inertia, e.g. a PD gain on a rate (1/s)
  Count
};

// One row of the unit table: the symbol printed in ranges, `vppsim list` and
// the reference, and how a value is written, for messages ("" for the usual
// "a plain number in SI units (<symbol>)").
struct UnitInfo {
  Unit unit;
  const char* symbol;
  const char* written_as;
};

// The one table of Unit, in declaration order.
inline constexpr UnitInfo kUnits[] = {
    {Unit::None, "1", "a plain number"},
    {Unit::Meter, "m", ""},
    {Unit::Kilogram, "kg", ""},
    {Unit::KilogramMeter2, "kg m^2", ""},
    {Unit::NewtonPerMeter, "N/m", ""},
    {Unit::MeterPerSecond2, "m/s^2", ""},
    {Unit::MeterPerSecond, "m/s", ""},
    {Unit::Radian, "rad", "a number with suffix rad or deg (e.g. 1.92rad or 110deg); 0 may be bare"},
    {Unit::RadianPerSecond, "rad/s",
     "a number with suffix rad/s or deg/s (e.g. 0.87rad/s or 50deg/s); 0 may be bare"},
    {Unit::Second, "s", ""},
    {Unit::NewtonMeter, "N m", ""},
    {Unit::NewtonMeterPerRadian, "N m/rad", ""},
    {Unit::NewtonMeterSecondPerRadian, "N m s/rad", ""},
    {Unit::Newton, "N", ""},
    {Unit::PerSecond2, "1/s^2", ""},
    {Unit::PerSecond, "1/s", ""},
    {Unit::Count, "count", "an integer"},
};

VPPSIM_API const char* unitSymbol(Unit unit);
// The unit with this symbol, or nothing.
VPPSIM_API std::optional<Unit> unitFromSymbol(const std::string& symbol);
// How a value in this unit is written: "a plain number in SI units (m/s)".
VPPSIM_API std::string unitWrittenAs(Unit unit);

// Whether an end of a range belongs to it.
enum class Bound : bool { Open, Closed };

// The values a parameter may take, named as intervals are written:
// Range::closed(0, 1) is [0, 1], Range::openClosed(0, 1e4) is (0, 1e4].
struct VPPSIM_API Range {
  double min;
  Bound min_bound;
  double max;
  Bound max_bound;

  static constexpr Range closed(double a, double b) { return {a, Bound::Closed, b, Bound::Closed}; }
  static constexpr Range open(double a, double b) { return {a, Bound::Open, b, Bound::Open}; }
  static constexpr Range openClosed(double a, double b) { return {a, Bound::Open, b, Bound::Closed}; }
  static constexpr Range closedOpen(double a, double b) { return {a, Bound::Closed, b, Bound::Open}; }
  bool contains(double value) const;  // false for NaN
};

// One declared, range-checked parameter: a scalar, or a list of numbers
// written as one attribute ("8 1 1"), each element in the range.
struct VPPSIM_API ParamSpec {
  std::string name;
  Unit unit;
  double default_value;  // NaN: no default, the value is required
  Range range;
  std::string meaning;
  // A list parameter has no scalar default; absent, it is an empty list
  // (the law then derives the value, e.g. an LQR gain from its design).
  bool list = false;
  // An optional scalar has no default: absent, its value is NaN and the law
  // does without it (e.g. a stiffness derived from a VPP distance).
  bool optional = false;

  bool required() const;
  bool inRange(double value) const;
  // "[0, 1]", "(0, 1e4]" in the parameter's unit, with degrees for angles.
  std::string rangeText() const;
};

// Parameter values of one element, after defaults are filled in: scalars by
// name, and the list parameters beside them.
struct VPPSIM_API ParamValues : std::map<std::string, double> {
  using std::map<std::string, double>::map;
  std::map<std::string, std::vector<double>> lists;
  // The list, empty when it was not given.
  const std::vector<double>& list(const std::string& name) const;
};

// Formats a value in the parameter's unit for messages ("1.7", "110deg").
VPPSIM_API std::string formatValue(const ParamSpec& spec, double value);

enum class ModelType { Tslip, Xtslip };

struct TrunkParams {
  double mass = 80.0;         // m_t, kg
  double inertia = 10.5;      // J_t about the trunk CoM, kg m^2
  double hip_to_com = 0.075;  // r_CoM, m
};

struct LegParams {
  double rest_length = 1.0;    // l_0, m
  double stiffness = 0.0;      // k, N/m (derived from relative_stiffness if not given)
  double damping_ratio = 0.0;  // d~ = d / (2 sqrt(m k)), m the total mass, [P1] 2.1.2
  // XTSLIP only; 0 for the massless TSLIP leg.
  double mass = 0.0;        // m_l, kg
  double inertia = 0.0;     // J_l about the leg CoM, kg m^2
  double hip_to_com = 0.0;  // r_leg, from the hip down the leg axis to the leg CoM, m
};

struct VPPSIM_API ModelParams {
  ModelType type = ModelType::Tslip;
  TrunkParams trunk;
  LegParams leg;
  double gravity = 9.81;  // g, m/s^2
  // p = m_l / m, for reporting only (the model reads trunk and leg); set by
  // defaultXtslipParams, xtslipFamily and the scenario reader.
  double leg_mass_ratio = 0;

  double totalMass() const { return trunk.mass + leg.mass; }
  // I_h = J_l + m_l r_leg^2, the leg's inertia about the hip (kg m^2; 0 for
  // the massless TSLIP leg).
  double legInertiaAboutHip() const { return leg.inertia + leg.mass * leg.hip_to_com * leg.hip_to_com; }
  // Leg damping coefficient d = 2 d~ sqrt(m k) (N s/m), [P1] 2.1.2.
  double legDamping() const;
  // k~ = k l0 / (m g), [P1] 2.1.2.
  double relativeStiffness() const;
};

// The one name table of ModelType: the scenario names of <model type>.
inline constexpr std::pair<ModelType, const char*> kModelTypeNames[] = {
    {ModelType::Tslip, "tslip"},
    {ModelType::Xtslip, "xtslip"},
};
VPPSIM_API const char* modelTypeName(ModelType type);
// The model type of this name, or nothing.
VPPSIM_API std::optional<ModelType> modelTypeFromName(const std::string& name);
// Every name, in table order.
VPPSIM_API std::vector<std::string> modelTypeNames();

// TSLIP defaults with k~ = 20 ([P1] 3.1.1: "we choose the intermediate value").
VPPSIM_API ModelParams defaultTslipParams();
// XTSLIP defaults, [P1] Table 1 XTSLIP column: trunk 54 kg, 10.6 kg m^2,
// r_CoM 0.33 m; leg 26 kg, 2.76 kg m^2, r_leg 0.45 m; l0 1 m, g 9.81; k~ = 20
// with the total mass 80 kg; d~ = 0.
VPPSIM_API ModelParams defaultXtslipParams();
// The defaults of either type.
VPPSIM_API ModelParams defaultParams(ModelType type);

// The leg-mass family of [P1] 3.2.1, type XTSLIP, leg mass ratio p in
// [0, 0.5]: "the leg mass and inertia increasing from zero, as in the TSLIP
// model, to their values in the XTSLIP model; the mass and the CoM position
// of the trunk were adapted in order to keep constant the total mass and CoM
// position when standing". Our reading ([P1] gives no formulas):
//   m = 80 kg, m_l = p m, m_t = (1 - p) m, r_leg = 0.45 m for every p;
//   standing (leg vertical at rest length, trunk upright) the whole-body CoM
//   is r_t above the hip for TSLIP, r_t0 = 0.075 m. The trunk CoM is r_t
//   above and the leg CoM r_leg below the hip, so
//   (1 - p) r_t - p r_leg = r_t0  gives  r_t = (r_t0 + p r_leg) / (1 - p)
//   (p_X = 26/80: 0.3278 m; Table 1 rounds it to 0.33 m);
//   J_l = (p / p_X) 2.76 kg m^2 and J_t = 10.5 + (p / p_X)(10.6 - 10.5) kg m^2,
//   linear in p, [P1] does not say how they grow.
// l0, g, d~ and k (k~ = 20, the total mass is constant) are the XTSLIP
// defaults. p = 0 gives the TSLIP masses, but validate() rejects a massless
// XTSLIP leg: simulate p = 0 as type TSLIP. Throws std::invalid_argument
// for p outside [0, 0.5].
VPPSIM_API ModelParams xtslipFamily(double p);

// k = k~ m g / l0 with m the total mass ([P1] 2.1.2).
VPPSIM_API double stiffnessFromRelative(double relative_stiffness, const ModelParams& p);

// Declarations of the <trunk>, <leg> and <gravity> attributes, with the
// defaults of the model type. The XTSLIP leg adds mass, inertia and
// hip_to_com to the TSLIP leg's attributes.
VPPSIM_API const std::vector<ParamSpec>& trunkParamSpecs(ModelType type = ModelType::Tslip);
VPPSIM_API const std::vector<ParamSpec>& legParamSpecs(ModelType type = ModelType::Tslip);
VPPSIM_API const std::vector<ParamSpec>& gravityParamSpecs();
// The <model leg_mass_ratio> attribute (XTSLIP only), p in (0, 0.5].
VPPSIM_API const ParamSpec& legMassRatioSpec();

// Cross-parameter checks that single ranges cannot express; throws
// std::invalid_argument with the reason. Both types: masses, inertias,
// rest length, stiffness and gravity positive and finite, trunk hip_to_com
// >= 0, d~ >= 0 and d^2 < 4 k m. TSLIP: leg mass, inertia and hip_to_com 0.
// XTSLIP: leg mass and inertia > 0, 0 < hip_to_com < rest_length.
VPPSIM_API void validate(const ModelParams& params);

// Height of the foot above the ground at an apex state (CoM at apex.y, the
// leg at its rest length l_0), for validating an initial apex before a
// hopper is built. TSLIP: hip = CoM - r_CoM (cos phi, sin phi), and the
// massless leg points along the placement law's unit vector hip -> foot,
// of which placement_dir_y is the y component. XTSLIP: the leg has its own
// angle phi_l (foot -> hip) in the apex state and placement_dir_y is not
// used; the whole-body CoM is y, so the hip is at
// y - ((m_t r_CoM sin phi - m_l r_leg sin phi_l) / m). Zero or negative:
// the foot is on or below the ground, where sim/hopper.cpp ends the
// run at once as no_touchdown.
VPPSIM_API double apexFootHeight(const ModelParams& params, const ApexState& apex, double placement_dir_y);

}  // namespace vppsim
