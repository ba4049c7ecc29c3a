// Model parameters of the TSLIP hopper ([P1] section 2.1.1, Table 1 TSLIP
// column) with units, defaults, valid ranges and validation.
//
// Every public parameter is declared once as a ParamSpec; the scenario reader,
// the `vppsim list` catalogue and the docs all read these declarations, so a
// range or default is written in exactly one place.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace vppsim {

// Physical unit of a parameter. Angles and angular rates are radians inside
// the code; a scenario may write them in degrees with a `deg` / `deg/s` suffix.
enum class Unit {
  None, Meter, Kilogram, KilogramMeter2, NewtonPerMeter, MeterPerSecond2,
  MeterPerSecond, Radian, RadianPerSecond, Second, NewtonMeter,
  NewtonMeterPerRadian, NewtonMeterSecondPerRadian, Newton, Count
};

const char* unitSymbol(Unit unit);

// One declared, range-checked parameter: a scalar, or a list of numbers
// written as one attribute ("8 1 1"), each element in the range.
struct ParamSpec {
  std::string name;
  Unit unit;
  double default_value;  // NaN: no default, the value is required
  double min;
  double max;
  bool min_inclusive;
  bool max_inclusive;
  std::string meaning;
  // A list parameter has no scalar default; absent, it is an empty list
  // (the law then derives the value, e.g. an LQR gain from its design).
  bool list = false;

  bool required() const;
  bool inRange(double value) const;
  // "[0, 1]", "(0, 1e4]" in the parameter's unit, with degrees for angles.
  std::string rangeText() const;
};

// Parameter values of one element, after defaults are filled in: scalars by
// name, and the list parameters beside them.
struct ParamValues : std::map<std::string, double> {
  using std::map<std::string, double>::map;
  std::map<std::string, std::vector<double>> lists;
  // The list, empty when it was not given.
  const std::vector<double>& list(const std::string& name) const;
};

// Formats a value in the parameter's unit for messages ("1.7", "110deg").
std::string formatValue(const ParamSpec& spec, double value);

enum class ModelType { Tslip };

struct TrunkParams {
  double mass = 80.0;        // m_t, kg
  double inertia = 10.5;     // J_t about the trunk CoM, kg m^2
  double hip_to_com = 0.075; // r_CoM, m
};

struct LegParams {
  double rest_length = 1.0;  // l_0, m
  double stiffness = 0.0;    // k, N/m (derived from relative_stiffness if not given)
  double damping_ratio = 0.0;// d~ = d / (2 sqrt(m k)), [P1] 2.1.2
};

struct ModelParams {
  ModelType type = ModelType::Tslip;
  TrunkParams trunk;
  LegParams leg;
  double gravity = 9.81;     // g, m/s^2

  double totalMass() const { return trunk.mass; }
  // Leg damping coefficient d = 2 d~ sqrt(m k) (N s/m), [P1] 2.1.2.
  double legDamping() const;
  // k~ = k l0 / (m g), [P1] 2.1.2.
  double relativeStiffness() const;
};

// TSLIP defaults with k~ = 20 ([P1] 3.1.1: "we choose the intermediate value").
ModelParams defaultTslipParams();
double stiffnessFromRelative(double relative_stiffness, const ModelParams& p);

// Declarations of the <trunk>, <leg> and <gravity> attributes.
const std::vector<ParamSpec>& trunkParamSpecs();
const std::vector<ParamSpec>& legParamSpecs();
const std::vector<ParamSpec>& gravityParamSpecs();

// Cross-parameter checks that single ranges cannot express; throws
// std::invalid_argument with the reason.
void validate(const ModelParams& params);

}  // namespace vppsim
