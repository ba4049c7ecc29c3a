// Parameter declarations for the TSLIP and XTSLIP models ([P1] Table 1), the
// leg-mass family of [P1] 3.2.1 and the checks that relate several
// parameters. Formulas and the reading of 3.2.1 are in parameters.h.
#include "bodies/parameters.h"
#include "bodies/geometry.h"
#include "bodies/name_table.h"
#include "bodies/units.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace vppsim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();

bool isAngular(Unit u) { return u == Unit::Radian || u == Unit::RadianPerSecond; }

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// [P1] Table 1, XTSLIP column (the TSLIP column is the TrunkParams and
// LegParams member defaults).
struct XtslipTable {
  double trunk_mass, trunk_inertia, trunk_hip_to_com;
  double leg_mass, leg_inertia, leg_hip_to_com;
};
constexpr XtslipTable kXtslip{54.0, 10.6, 0.33, 26.0, 2.76, 0.45};
}  // namespace

const char* unitSymbol(Unit unit) {
  for (const UnitInfo& info : kUnits)
    if (info.unit == unit) return info.symbol;
  return "?";
}

std::optional<Unit> unitFromSymbol(const std::string& symbol) {
  for (const UnitInfo& info : kUnits)
    if (symbol == info.symbol) return info.unit;
  return std::nullopt;
}

std::string unitWrittenAs(Unit unit) {
  for (const UnitInfo& info : kUnits)
    if (info.unit == unit && *info.written_as != '\0') return info.written_as;
  return std::string("a plain number in SI units (") + unitSymbol(unit) + ")";
}

bool ParamSpec::required() const { return !list && !optional && std::isnan(default_value); }

const std::vector<double>& ParamValues::list(const std::string& name) const {
  static const std::vector<double> empty;
  const auto it = lists.find(name);
  return it == lists.end() ? empty : it->second;
}

bool Range::contains(double v) const {
  const bool lo = min_bound == Bound::Closed ? v >= min : v > min;
  const bool hi = max_bound == Bound::Closed ? v <= max : v < max;
  return lo && hi;
}

bool ParamSpec::inRange(double v) const { return std::isfinite(v) && range.contains(v); }

std::string formatValue(const ParamSpec& spec, double value) {
  if (std::isinf(value)) return number(value);
  if (spec.unit == Unit::Radian) return number(value * 180.0 / kPi) + "deg";
  if (spec.unit == Unit::RadianPerSecond) return number(value * 180.0 / kPi) + "deg/s";
  return number(value);
}

std::string ParamSpec::rangeText() const {
  std::string text = std::string(range.min_bound == Bound::Closed ? "[" : "(") +
                     formatValue(*this, range.min) + ", " + formatValue(*this, range.max) +
                     (range.max_bound == Bound::Closed ? "]" : ")");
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

const char* modelTypeName(ModelType type) { return nameIn(kModelTypeNames, type); }

std::optional<ModelType> modelTypeFromName(const std::string& name) { return valueIn(kModelTypeNames, name); }

std::vector<std::string> modelTypeNames() { return namesIn(kModelTypeNames); }

ModelParams defaultTslipParams() {
  ModelParams p;
  p.leg.stiffness = stiffnessFromRelative(20.0, p);
  return p;
}

ModelParams defaultXtslipParams() {
  ModelParams p;
  p.type = ModelType::Xtslip;
  p.trunk = {kXtslip.trunk_mass, kXtslip.trunk_inertia, kXtslip.trunk_hip_to_com};
  p.leg.mass = kXtslip.leg_mass;
  p.leg.inertia = kXtslip.leg_inertia;
  p.leg.hip_to_com = kXtslip.leg_hip_to_com;
  p.leg_mass_ratio = p.leg.mass / p.totalMass();
  p.leg.stiffness = stiffnessFromRelative(20.0, p);
  return p;
}

ModelParams defaultParams(ModelType type) {
  return type == ModelType::Xtslip ? defaultXtslipParams() : defaultTslipParams();
}

ModelParams xtslipFamily(double ratio) {
  if (!(ratio >= 0 && ratio <= 0.5))
    throw std::invalid_argument("xtslipFamily: leg mass ratio p = m_l / m must be in [0, 0.5], got " +
                                number(ratio));
  const TrunkParams tslip;
  const double m = tslip.mass;
  // Table 1's XTSLIP leg is 26 of the 80 kg; the inertias grow in
  // proportion to p, reaching Table 1 there.
  const double s = ratio / (kXtslip.leg_mass / m);
  ModelParams p = defaultXtslipParams();
  p.leg.mass = ratio * m;
  p.leg.inertia = s * kXtslip.leg_inertia;
  p.trunk.mass = (1.0 - ratio) * m;
  p.trunk.inertia = tslip.inertia + s * (kXtslip.trunk_inertia - tslip.inertia);
  // Standing whole-body CoM stays tslip.hip_to_com above the hip.
  p.trunk.hip_to_com = (tslip.hip_to_com + ratio * p.leg.hip_to_com) / (1.0 - ratio);
  p.leg_mass_ratio = ratio;
  p.leg.stiffness = stiffnessFromRelative(20.0, p);
  return p;
}

const std::vector<ParamSpec>& trunkParamSpecs(ModelType type) {
  const auto make = [](double mass, double inertia, double hip_to_com) {
    return std::vector<ParamSpec>{
        {"mass", Unit::Kilogram, mass, Range::openClosed(0.0, 1e4), "trunk mass m_t ([P1] Table 1)"},
        {"inertia", Unit::KilogramMeter2, inertia, Range::openClosed(0.0, 1e4),
         "trunk moment of inertia J_t about its CoM"},
        {"hip_to_com", Unit::Meter, hip_to_com, Range::closed(0.0, 2.0),
         "distance r_CoM from the hip up the trunk axis to the trunk CoM"},
    };
  };
  const TrunkParams tslip;
  static const std::vector<ParamSpec> tslip_specs = make(tslip.mass, tslip.inertia, tslip.hip_to_com);
  static const std::vector<ParamSpec> xtslip_specs =
      make(kXtslip.trunk_mass, kXtslip.trunk_inertia, kXtslip.trunk_hip_to_com);
  return type == ModelType::Xtslip ? xtslip_specs : tslip_specs;
}

const std::vector<ParamSpec>& legParamSpecs(ModelType type) {
  static const std::vector<ParamSpec> tslip_specs = {
      {"rest_length", Unit::Meter, 1.0, Range::openClosed(0.0, 10.0), "leg rest length l_0"},
      {"relative_stiffness", Unit::None, 20.0, Range::openClosed(0.0, 1e4),
       "dimensionless stiffness k~ = k l_0 / (m g), m the total mass; not together with stiffness"},
      {"stiffness", Unit::NewtonPerMeter, kNoDefault, Range::openClosed(0.0, 1e8),
       "leg stiffness k; replaces relative_stiffness when given"},
      {"damping_ratio", Unit::None, 0.0, Range::closedOpen(0.0, 1.0),
       "d~ = d / (2 sqrt(m k)), m the total mass; d~ >= 1 (d^2 >= 4 k m) allows no bounce"},
  };
  static const std::vector<ParamSpec> xtslip_specs = [] {
    std::vector<ParamSpec> specs = tslip_specs;
    specs.push_back({"mass", Unit::Kilogram, kXtslip.leg_mass, Range::openClosed(0.0, 1e4),
                     "leg mass m_l ([P1] Table 1)"});
    specs.push_back({"inertia", Unit::KilogramMeter2, kXtslip.leg_inertia, Range::openClosed(0.0, 1e4),
                     "leg moment of inertia J_l about the leg CoM"});
    specs.push_back({"hip_to_com", Unit::Meter, kXtslip.leg_hip_to_com, Range::open(0.0, 10.0),
                     "distance r_leg from the hip down the leg axis to the leg CoM; below rest_length"});
    return specs;
  }();
  return type == ModelType::Xtslip ? xtslip_specs : tslip_specs;
}

const std::vector<ParamSpec>& gravityParamSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"g", Unit::MeterPerSecond2, 9.81, Range::openClosed(0.0, 100.0), "gravitational acceleration"},
  };
  return specs;
}

const ParamSpec& legMassRatioSpec() {
  static const ParamSpec spec{
      "leg_mass_ratio", Unit::None, kNoDefault, Range::openClosed(0.0, 0.5),
      "p = m_l / m: the XTSLIP model of the leg-mass family ([P1] 3.2.1) replaces masses, "
      "inertias and trunk hip_to_com; p = 0 is <model type=\"tslip\">"};
  return spec;
}

void validate(const ModelParams& p) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!positive(p.trunk.mass) || !positive(p.trunk.inertia))
    throw std::invalid_argument("trunk mass and inertia must be positive, got m_t = " + number(p.trunk.mass) +
                                " kg, J_t = " + number(p.trunk.inertia) + " kg m^2");
  if (!(std::isfinite(p.trunk.hip_to_com) && p.trunk.hip_to_com >= 0))
    throw std::invalid_argument("trunk hip_to_com must be >= 0, got " + number(p.trunk.hip_to_com) + " m");
  if (!positive(p.leg.rest_length) || !positive(p.leg.stiffness))
    throw std::invalid_argument("leg rest length and stiffness must be positive, got l0 = " +
                                number(p.leg.rest_length) + " m, k = " + number(p.leg.stiffness) + " N/m");
  if (!positive(p.gravity)) throw std::invalid_argument("gravity must be positive, got " + number(p.gravity));
  if (p.type == ModelType::Tslip) {
    if (p.leg.mass != 0 || p.leg.inertia != 0 || p.leg.hip_to_com != 0)
      throw std::invalid_argument(
          "the TSLIP leg is massless: leg mass, inertia and hip_to_com must be 0, got m_l = " +
          number(p.leg.mass) + " kg, J_l = " + number(p.leg.inertia) +
          " kg m^2, r_leg = " + number(p.leg.hip_to_com) + " m; use the XTSLIP model for a leg with mass");
  } else {
    if (!positive(p.leg.mass) || !positive(p.leg.inertia))
      throw std::invalid_argument(
          "XTSLIP leg mass and inertia must be positive, got m_l = " + number(p.leg.mass) +
          " kg, J_l = " + number(p.leg.inertia) + " kg m^2 (a massless leg is the TSLIP model)");
    if (!(positive(p.leg.hip_to_com) && p.leg.hip_to_com < p.leg.rest_length))
      throw std::invalid_argument("XTSLIP leg hip_to_com must be in (0, rest_length) = (0, " +
                                  number(p.leg.rest_length) + ") m, got " + number(p.leg.hip_to_com) + " m");
  }
  if (!(std::isfinite(p.leg.damping_ratio) && p.leg.damping_ratio >= 0))
    throw std::invalid_argument("leg damping ratio must be >= 0, got " + number(p.leg.damping_ratio));
  // The test is on d itself, as the stance dynamics sees it, in the form
  // d / (2 sqrt(m) sqrt(k)) < 1: d^2 < 4 k m underflowed to 0 < 0 for a
  // mass of 2e-308 kg and rejected d~ = 0.
  const double d = p.legDamping();
  const double ratio = d / (2.0 * std::sqrt(p.totalMass()) * std::sqrt(p.leg.stiffness));
  if (!(p.leg.damping_ratio < 1 && ratio < 1))
    throw std::invalid_argument(
        "leg damping ratio must be below 1: with mass m = " + number(p.totalMass()) +
        " kg, stiffness k = " + number(p.leg.stiffness) + " N/m and d~ = " + number(p.leg.damping_ratio) +
        ", the damping d = " + number(d) + " N s/m gives d / (2 sqrt(m k)) = " + number(ratio) +
        "; with d^2 >= 4 k m the stance is overdamped and never reaches takeoff ([P1] 2.4.2)");
}

double apexFootHeight(const ModelParams& p, const ApexState& apex, double placement_dir_y) {
  const double l0 = p.leg.rest_length;
  if (p.type == ModelType::Tslip)
    return apex.y - p.trunk.hip_to_com * std::sin(apex.phi) + l0 * placement_dir_y;
  // The hip as the hopper starts from this apex (bodies/geometry.h), foot =
  // hip - l_0 e_l.
  const double w = p.leg.mass / p.totalMass();
  const Point2 trunk_axis{std::cos(apex.phi), std::sin(apex.phi)};
  const Point2 leg_axis{std::cos(apex.phi_leg), std::sin(apex.phi_leg)};
  const Point2 hip = hipFromCom({0.0, apex.y}, w, p.trunk.hip_to_com, trunk_axis, p.leg.hip_to_com, leg_axis);
  return hip.y - l0 * leg_axis.y;
}

}  // namespace vppsim
