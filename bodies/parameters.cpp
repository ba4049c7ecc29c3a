// Parameter declarations for the TSLIP model ([P1] Table 1, TSLIP column) and
// the checks that relate several parameters.
#include "bodies/parameters.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace vppsim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

bool isAngular(Unit u) { return u == Unit::Radian || u == Unit::RadianPerSecond; }

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}
}  // namespace

const char* unitSymbol(Unit unit) {
  switch (unit) {
    case Unit::None: return "1";
    case Unit::Meter: return "m";
    case Unit::Kilogram: return "kg";
    case Unit::KilogramMeter2: return "kg m^2";
    case Unit::NewtonPerMeter: return "N/m";
    case Unit::MeterPerSecond2: return "m/s^2";
    case Unit::MeterPerSecond: return "m/s";
    case Unit::Radian: return "rad";
    case Unit::RadianPerSecond: return "rad/s";
    case Unit::Second: return "s";
    case Unit::NewtonMeter: return "N m";
    case Unit::NewtonMeterPerRadian: return "N m/rad";
    case Unit::NewtonMeterSecondPerRadian: return "N m s/rad";
    case Unit::Newton: return "N";
    case Unit::Count: return "count";
  }
  return "?";
}

bool ParamSpec::required() const { return !list && std::isnan(default_value); }

const std::vector<double>& ParamValues::list(const std::string& name) const {
  static const std::vector<double> empty;
  const auto it = lists.find(name);
  return it == lists.end() ? empty : it->second;
}

bool ParamSpec::inRange(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo = min_inclusive ? v >= min : v > min;
  const bool hi = max_inclusive ? v <= max : v < max;
  return lo && hi;
}

std::string formatValue(const ParamSpec& spec, double value) {
  if (std::isinf(value)) return number(value);
  if (spec.unit == Unit::Radian) return number(value * 180.0 / kPi) + "deg";
  if (spec.unit == Unit::RadianPerSecond) return number(value * 180.0 / kPi) + "deg/s";
  return number(value);
}

std::string ParamSpec::rangeText() const {
  std::string text = std::string(min_inclusive ? "[" : "(") + formatValue(*this, min) + ", " +
                     formatValue(*this, max) + (max_inclusive ? "]" : ")");
  if (!isAngular(unit) && unit != Unit::None && unit != Unit::Count)
    text += std::string(" ") + unitSymbol(unit);
  return text;
}

double ModelParams::legDamping() const {
  return 2.0 * leg.damping_ratio * std::sqrt(totalMass() * leg.stiffness);
}

double ModelParams::relativeStiffness() const {
  return leg.stiffness * leg.rest_length / (totalMass() * gravity);
}

double stiffnessFromRelative(double relative_stiffness, const ModelParams& p) {
  return relative_stiffness * p.totalMass() * p.gravity / p.leg.rest_length;
}

ModelParams defaultTslipParams() {
  ModelParams p;
  p.leg.stiffness = stiffnessFromRelative(20.0, p);
  return p;
}

const std::vector<ParamSpec>& trunkParamSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"mass", Unit::Kilogram, 80.0, 0.0, 1e4, false, true, "trunk mass m_t ([P1] Table 1)"},
      {"inertia", Unit::KilogramMeter2, 10.5, 0.0, 1e4, false, true,
       "trunk moment of inertia J_t about its CoM"},
      {"hip_to_com", Unit::Meter, 0.075, 0.0, 2.0, true, true,
       "distance r_CoM from the hip up the trunk axis to the trunk CoM"},
  };
  return specs;
}

const std::vector<ParamSpec>& legParamSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"rest_length", Unit::Meter, 1.0, 0.0, 10.0, false, true, "leg rest length l_0"},
      {"relative_stiffness", Unit::None, 20.0, 0.0, 1e4, false, true,
       "dimensionless stiffness k~ = k l_0 / (m g); not together with stiffness"},
      {"stiffness", Unit::NewtonPerMeter, kNoDefault, 0.0, 1e8, false, true,
       "leg stiffness k; replaces relative_stiffness when given"},
      {"damping_ratio", Unit::None, 0.0, 0.0, 1.0, true, false,
       "d~ = d / (2 sqrt(m k)); d~ >= 1 (d^2 >= 4 k m) allows no bounce"},
  };
  return specs;
}

const std::vector<ParamSpec>& gravityParamSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"g", Unit::MeterPerSecond2, 9.81, 0.0, 100.0, false, true, "gravitational acceleration"},
  };
  return specs;
}

void validate(const ModelParams& p) {
  if (!(p.trunk.mass > 0) || !(p.trunk.inertia > 0))
    throw std::invalid_argument("trunk mass and inertia must be positive");
  if (!(p.leg.rest_length > 0) || !(p.leg.stiffness > 0))
    throw std::invalid_argument("leg rest length and stiffness must be positive");
  if (!(p.gravity > 0)) throw std::invalid_argument("gravity must be positive");
  if (!(p.leg.damping_ratio >= 0 && p.leg.damping_ratio < 1))
    throw std::invalid_argument(
        "leg damping ratio must be in [0, 1): d^2 >= 4 k m means the leg never rebounds "
        "([P1] eq. 17: omega = sqrt(4 k m - d^2) / (2 m) must be real)");
}

}  // namespace vppsim
