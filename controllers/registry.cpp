// The one table of control laws, per slot, sorted by XML element name.
// Adding a law: write its class, then add one entry here.
#include "controllers/registry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "controllers/evppc.h"
#include "controllers/fixed_angle.h"
#include "controllers/flight_hip.h"
#include "controllers/height_control.h"
#include "controllers/hip_springs.h"
#include "controllers/hzd.h"
#include "controllers/vbla.h"
#include "controllers/vpp_adaptation.h"
#include "controllers/vppc.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// An entry with its name, summary and sensors; the caller adds parameters
// and the factory of its slot.
LawEntry entry(std::string name, std::string summary, SensorSet sensors) {
  LawEntry e;
  e.name = std::move(name);
  e.summary = std::move(summary);
  e.sensors = sensors;
  return e;
}

std::vector<LawEntry> sorted(std::vector<LawEntry> entries) {
  std::sort(entries.begin(), entries.end(),
            [](const LawEntry& a, const LawEntry& b) { return a.name < b.name; });
  return entries;
}

std::vector<LawEntry> legPlacementLaws() {
  LawEntry vbla = entry("vbla", "velocity-based leg adjustment, [P1] eq. 14", Vbla::kSensors);
  vbla.params = {{"mu", Unit::None, 0.36, Range::closed(0.0, 1.0),
                  "weight of gravity against CoM velocity in the leg direction"}};
  vbla.make = Factory<LegPlacementLaw>([](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Vbla>(p.at("mu"), c.model.gravity);
  });
  LawEntry fixed_angle =
      entry("fixed_angle", "fixed angle of attack, classic SLIP running, [P2] II.B.1", FixedAngle::kSensors);
  fixed_angle.params = {{"angle_of_attack", Unit::Radian, 68.0 * kPi / 180, Range::open(0.0, kPi),
                         "leg angle to the ground at touchdown, foot ahead in the direction of "
                         "travel; 90deg is vertical"}};
  fixed_angle.make = Factory<LegPlacementLaw>([](const ParamValues& p, const LawContext&) {
    return std::make_unique<FixedAngle>(p.at("angle_of_attack"));
  });
  return {vbla, fixed_angle};
}

std::vector<LawEntry> hipSpringLaws();

std::vector<LawEntry> hipTorqueLaws() {
  LawEntry none = entry("none", "no hip torque", NoHipTorque::kSensors);
  none.make = Factory<HipTorqueLaw>(
      [](const ParamValues&, const LawContext&) { return std::make_unique<NoHipTorque>(); });
  LawEntry vppc = entry("vppc", "virtual pendulum posture control, [P1] eq. 2", Vppc::kSensors);
  vppc.params = {
      {"r_vpp", Unit::Meter, 0.08, Range::closed(-0.5, 2.0),
       "distance CoM to VPP; positive puts the VPP above the CoM"},
      {"gamma", Unit::Radian, 0.0, Range::open(-kPi / 2, kPi / 2),
       "VPP angle gamma*, counter-clockwise from the trunk axis"},
  };
  vppc.make = Factory<HipTorqueLaw>([](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Vppc>(p.at("r_vpp"), c.model.trunk.hip_to_com);
  });
  vppc.nominal_vpp_angle = [](const ParamValues& p) -> std::optional<double> { return p.at("gamma"); };
  vppc.draws = [](const ParamValues& p) { return DrawHints{p.at("r_vpp")}; };
  LawEntry hzd =
      entry("hzd", "hybrid zero dynamics: feedback-linearised trunk angle, [P1] 3.1.3", Hzd::kSensors);
  hzd.params = {
      {"kp", Unit::PerSecond2, 400.0, Range::closed(0.0, 1e6),
       "stiffness of the trunk-angle error dynamics; ours, [P1] gives none"},
      {"kd", Unit::PerSecond, 40.0, Range::closed(0.0, 1e4),
       "damping of the trunk-angle error dynamics; ours, [P1] gives none"},
      {"phi_ref", Unit::Radian, kPi / 2, Range::open(0.0, kPi),
       "desired trunk angle phi_ref, counter-clockwise from +x; 90deg is upright"},
  };
  hzd.make = Factory<HipTorqueLaw>([](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Hzd>(p.at("kp"), p.at("kd"), p.at("phi_ref"), c.model.trunk);
  });
  LawEntry evppc = entry("evppc",
                         "exact VPPC for XTSLIP: the GRF with the constraint force points at "
                         "the VPP, [P1] App. B",
                         Evppc::kSensors);
  // The same VPP as vppc: r_vpp from the trunk CoM, gamma from the trunk axis.
  evppc.params = vppc.params;
  evppc.make = Factory<HipTorqueLaw>([](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Evppc>(p.at("r_vpp"), c.model);
  });
  // On TSLIP the leg is massless, there is no constraint force and eVPPC is
  // VPPC ([P1] App. B): a scenario says vppc.
  evppc.models = {ModelType::Xtslip};
  evppc.wrong_model =
      "the TSLIP leg is massless, so the exact VPPC is the approximate one ([P1] App. B); write <" +
      vppc.name + "> instead";
  evppc.nominal_vpp_angle = vppc.nominal_vpp_angle;
  evppc.draws = vppc.draws;
  std::vector<LawEntry> laws = {none, vppc, hzd, evppc};
  for (LawEntry& e : hipSpringLaws()) laws.push_back(std::move(e));
  return laws;
}

// The passive hip laws of [P2].
std::vector<LawEntry> hipSpringLaws() {
  // [P2] eqs. 8-9; signs, eq. 9's reading and the defaults in hip_springs.h.
  const auto springParams = [](double k, double psi1, double psi2, double d) {
    return std::vector<ParamSpec>{
        {"k1", Unit::NewtonMeterPerRadian, k, Range::closed(0.0, 1e5),
         "stiffness of the spring acting for psi > psi1"},
        {"k2", Unit::NewtonMeterPerRadian, k, Range::closed(0.0, 1e5),
         "stiffness of the spring acting for psi < psi2"},
        {"psi1", Unit::Radian, psi1, Range::closed(-kPi / 2, kPi / 2),
         "rest angle of spring 1; psi1 < psi2 overlaps the springs, psi1 > psi2 is a dead zone"},
        {"psi2", Unit::Radian, psi2, Range::closed(-kPi / 2, kPi / 2), "rest angle of spring 2"},
        {"damping", Unit::NewtonMeterSecondPerRadian, d, Range::closed(0.0, 1e4),
         "hip damping d, torque +d psi' (dissipative)"}};
  };
  const auto springSet = [](const ParamValues& p) {
    return HipSpringSet{p.at("k1"), p.at("k2"), p.at("psi1"), p.at("psi2"), p.at("damping")};
  };
  LawEntry compliant =
      entry("compliant_hip", "passive hip springs and damper, [P2] eq. 8", CompliantHip::kSensors);
  compliant.params = springParams(300.0, -5.0 * kPi / 180, 5.0 * kPi / 180, 0.5);
  compliant.make = Factory<HipTorqueLaw>([springSet](const ParamValues& p, const LawContext&) {
    return std::make_unique<CompliantHip>(springSet(p));
  });
  LawEntry modulated =
      entry("force_modulated_hip", "hip springs with stiffness k0 F_leg / F_n, [P2] eq. 9, App. A",
            ForceModulatedHip::kSensors);
  modulated.params = springParams(250.0, 0.0, 0.0, 0.0);
  modulated.params[0].meaning = "stiffness k1^0 at leg force force_norm, spring for psi > psi1";
  modulated.params[1].meaning = "stiffness k2^0 at leg force force_norm, spring for psi < psi2";
  modulated.params.push_back({"force_norm", Unit::Newton, kDefaultHipForceNorm, Range::openClosed(0.0, 1e6),
                              "leg force F_s^n at which the stiffnesses are k1, k2"});
  ParamSpec vpp_distance{"vpp_distance", Unit::Meter, kNaN, Range::closed(0.0, 2.0),
                         "r_VPP to mimic: k1 = k2 from [P2] eq. 14 at the rest length "
                         "(replaces k1, k2); default: k1, k2 as given"};
  vpp_distance.optional = true;
  modulated.params.push_back(vpp_distance);
  modulated.make = Factory<HipTorqueLaw>([springSet](const ParamValues& p, const LawContext& c) {
    HipSpringSet springs = springSet(p);
    if (!std::isnan(p.at("vpp_distance")))
      springs.k1 = springs.k2 = forceModulatedStiffnessForVpp(p.at("vpp_distance"), c.model.trunk.hip_to_com,
                                                              c.model.leg.rest_length, p.at("force_norm"));
    return std::make_unique<ForceModulatedHip>(springs, p.at("force_norm"));
  });
  return {compliant, modulated};
}

// The lists of the lqr law (weights of W, an explicit gain K, the reference
// X*) have one value per state X of [P1] eq. 8: every apex component but the
// height. A wrong length would otherwise surface only when the design or the
// hopper is built.
std::optional<ParamProblem> checkLqrLists(const ParamValues& p, const ModelInfo& model) {
  const std::size_t n = model.layout.size() - 1;
  for (const char* name : {"weights", "gain", "reference"}) {
    const std::vector<double>& list = p.list(name);
    if (!list.empty() && list.size() != n)
      return ParamProblem{name, "needs " + std::to_string(n) + " values, one per state [" +
                                    controlledStateNames(model.layout) + "] of the " +
                                    modelTypeName(model.type) + " model, got " + std::to_string(list.size())};
  }
  return std::nullopt;
}

// VPPC-LQR's design step (analysis/lqr_design.h): on the map of VPPC-FP,
// unless the gain is given.
LinearDesign lqrDesign() {
  LinearDesign d;
  d.baseline_law = "fixed";
  d.summary_key = "lqr";
  d.failure_outcome = "lqr_design_failed";
  d.needed = [](const ParamValues& p) { return p.list("gain").empty(); };
  d.request = [](const ParamValues& p, const ModelInfo& model) {
    DesignRequest r;
    r.weights = p.list("weights").empty() ? lqrDefaultWeights(model.layout) : p.list("weights");
    if (p.count("r")) r.r = p.at("r");
    if (p.count("design_accuracy")) r.accuracy = p.at("design_accuracy");
    return r;
  };
  d.apply = [](ParamValues& p, const DesignResult& result) {
    p.lists["gain"] = result.gain;
    p.lists["reference"] = result.reference;
  };
  return d;
}

std::vector<LawEntry> vppAdaptationLaws() {
  LawEntry fixed = entry("fixed", "VPPC-FP: the VPP angle stays gamma*, [P1] 2.3.2", 0);
  fixed.make = Factory<VppAdaptationLaw>(
      [](const ParamValues&, const LawContext&) { return std::make_unique<FixedVpp>(); });
  // The lqr gain is designed by the study (analysis/lqr_design.h) before the
  // hopper is built, which fills in gain and reference; the design settings
  // are parameters here so that a scenario holds them in one place.
  LawEntry lqr = entry("lqr", "VPPC-LQR: gamma = gamma* - K X at each apex, [P1] eqs. 8-13",
                       kTrunkAngle | kTrunkRate | kComVelocity);
  lqr.params = {
      {"weights", Unit::None, kNaN, Range::closed(0.0, 1e6),
       "diagonal of W, Q = W^T W, one per state X in SI/rad; default TSLIP 8 1 1, XTSLIP 0 8 1 0 1", true},
      {"r", Unit::None, 0.0, Range::closed(0.0, 1e9), "input weight R on gamma (rad); 0 allowed"},
      {"gain", Unit::None, kNaN, Range::closed(-1e9, 1e9),
       "K given explicitly (rad per SI unit of each state of X); default: designed", true},
      {"reference", Unit::None, kNaN, Range::closed(-1e3, 1e3),
       "X* = the fixed point's X (rad, m/s, rad/s); default: designed, or upright in place", true},
      {"design_accuracy", Unit::None, 1e-10, Range::closed(1e-14, 1e-4),
       "integration accuracy of the linearisation"},
  };
  lqr.make = Factory<VppAdaptationLaw>([](const ParamValues& p, const LawContext& c) {
    const ApexLayout& layout = apexLayoutOf(c.model.type);
    if (p.list("gain").empty())
      throw std::invalid_argument(
          "<lqr> gain: not designed; the study designs it from the linearised apex map before "
          "building the hopper, or give gain=\"...\" with one value per state (" +
          controlledStateNames(layout) + ")");
    std::vector<double> reference = p.list("reference");
    if (reference.empty()) {
      // Upright in-place hopping: every angle 90deg, every rate and speed 0.
      ApexState upright;
      upright.phi = kPi / 2;
      const std::vector<double> s = apexValues(upright, layout);
      for (std::size_t i = 0; i < s.size(); ++i)
        if (static_cast<int>(i) != layout.y) reference.push_back(s[i]);
    }
    return std::make_unique<LqrVpp>(p.list("gain"), reference, layout);
  });
  lqr.check = checkLqrLists;
  lqr.design = lqrDesign();
  return {fixed, lqr};
}

std::vector<LawEntry> heightLaws() {
  LawEntry none = entry("none", "rest length stays l_0", NoHeightControl::kSensors);
  none.make = Factory<HeightLaw>(
      [](const ParamValues&, const LawContext&) { return std::make_unique<NoHeightControl>(); });
  LawEntry mlc =
      entry("rest_length_at_mlc", "dead-beat rest length at maximum leg compression, [P1] eqs. 16-17, App. C",
            RestLengthAtMlc::kSensors);
  mlc.params = {
      {"apex_height", Unit::Meter, 1.125, Range::openClosed(0.0, 10.0), "desired CoM height y_d at apex"}};
  mlc.make = Factory<HeightLaw>([](const ParamValues& p, const LawContext& c) {
    return std::make_unique<RestLengthAtMlc>(p.at("apex_height"), c.model);
  });
  mlc.apex_height_target = [](const ParamValues& p) -> std::optional<double> { return p.at("apex_height"); };
  return {none, mlc};
}
// The flight PD's two forms (controllers/flight_hip.h): omega and zeta
// together replace kp and kd; otherwise kp and kd (given or the defaults)
// are the law, and omega and zeta are derived from them for the summary.
std::optional<ParamProblem> resolvePdForms(const std::vector<ParamSpec>& specs, ParamValues& p,
                                           const std::vector<std::string>& given, const ModelParams& model) {
  const auto gave = [&](const char* name) { return std::find(given.begin(), given.end(), name) != given.end(); };
  const double hip_inertia = model.legInertiaAboutHip();
  if (!gave("omega") && !gave("zeta")) {
    const PdModes modes = pdModesOf({p.at("kp"), p.at("kd")}, hip_inertia);
    p["omega"] = modes.omega;
    p["zeta"] = modes.zeta;
    return std::nullopt;
  }
  if (gave("omega") != gave("zeta"))
    return ParamProblem{gave("omega") ? "omega" : "zeta",
                        "omega and zeta go together (the leg's natural frequency and damping ratio about the "
                        "hip); give both, or the gains kp and kd"};
  for (const char* gain : {"kp", "kd"})
    if (gave(gain))
      return ParamProblem{gain, "the gains are given twice: as omega and zeta, and as kp and kd; give one form"};
  if (!(hip_inertia > 0))
    return ParamProblem{"omega", "the leg has no inertia about the hip (leg inertia and mass 0), so no natural "
                                 "frequency; give kp and kd"};
  const PdGains gains = pdGainsOf({p.at("omega"), p.at("zeta")}, hip_inertia);
  p["kp"] = gains.kp;
  p["kd"] = gains.kd;
  // The gains they make must be gains the law takes.
  const ParamSpec inertia{"I_h", Unit::KilogramMeter2, 0.0, Range::closed(0.0, 1e9), ""};
  for (const ParamSpec& spec : specs)
    if ((spec.name == "kp" || spec.name == "kd") && !spec.inRange(p.at(spec.name)))
      return ParamProblem{spec.name == "kp" ? "omega" : "zeta",
                          "gives " + spec.name + " = " + formatValue(spec, p.at(spec.name)) + " " +
                              unitSymbol(spec.unit) + " on this leg (I_h " + formatValue(inertia, hip_inertia) +
                              " kg m^2), outside " + spec.name + "'s range " + spec.rangeText()};
  return std::nullopt;
}

std::vector<LawEntry> flightHipLaws() {
  LawEntry none = entry("none", "no hip torque in flight", NoFlightHipTorque::kSensors);
  none.make = Factory<FlightHipLaw>(
      [](const ParamValues&, const LawContext&) { return std::make_unique<NoFlightHipTorque>(); });
  LawEntry pd =
      entry("pd", "PD on the leg angle to the placement law's, saturated, [P1] 2.4.1", PdFlightHip::kSensors);
  pd.params = {
      {"kp", Unit::NewtonMeterPerRadian, 8000.0, Range::closed(0.0, 1e6),
       "stiffness on the leg-angle error; ours, [P1] gives none"},
      {"kd", Unit::NewtonMeterSecondPerRadian, 500.0, Range::closed(0.0, 1e5),
       "damping on the leg rate; ours, [P1] gives none"},
      {"max_torque", Unit::NewtonMeter, 400.0, Range::openClosed(0.0, 1e5),
       "saturation |tau| <= max_torque, [P1] 2.4.1: 400 N m"},
  };
  ParamSpec omega{"omega", Unit::RadianPerSecond, kNaN, Range::openClosed(0.0, 1e3),
                  "natural frequency of the leg about the hip, sqrt(kp / I_h) (with zeta, replaces kp, kd); "
                  "default: from kp, kd"};
  ParamSpec zeta{"zeta", Unit::None, kNaN, Range::closed(0.0, 100.0),
                 "damping ratio of the leg about the hip, kd / (2 sqrt(kp I_h)) (with omega, replaces kp, kd); "
                 "default: from kp, kd"};
  omega.optional = zeta.optional = true;
  pd.params.push_back(omega);
  pd.params.push_back(zeta);
  pd.resolve = [specs = pd.params](ParamValues& p, const std::vector<std::string>& given,
                                   const ModelParams& model) { return resolvePdForms(specs, p, given, model); };
  pd.make = Factory<FlightHipLaw>([](const ParamValues& p, const LawContext&) {
    return std::make_unique<PdFlightHip>(p.at("kp"), p.at("kd"), p.at("max_torque"));
  });
  return {none, pd};
}

// The tables, built-in laws first; a plugin's laws join them at start-up
// (addPluginLaw), before anything reads them.
std::vector<LawEntry>& table(Slot slot) {
  static std::vector<LawEntry> leg = sorted(legPlacementLaws());
  static std::vector<LawEntry> hip = sorted(hipTorqueLaws());
  static std::vector<LawEntry> vpp = sorted(vppAdaptationLaws());
  static std::vector<LawEntry> height = sorted(heightLaws());
  static std::vector<LawEntry> flight = sorted(flightHipLaws());
  switch (slot) {
    case Slot::LegPlacement:
      return leg;
    case Slot::HipTorque:
      return hip;
    case Slot::VppAdaptation:
      return vpp;
    case Slot::Height:
      return height;
    case Slot::FlightHip:
      return flight;
  }
  return leg;
}
}  // namespace

const std::vector<LawEntry>& lawsOf(Slot slot) { return table(slot); }

void addPluginLaw(LawEntry entry) {
  std::vector<LawEntry>& laws = table(slotOf(entry));
  const auto at = std::upper_bound(laws.begin(), laws.end(), entry,
                                   [](const LawEntry& a, const LawEntry& b) { return a.name < b.name; });
  laws.insert(at, std::move(entry));
}

std::optional<Slot> slotOfLawNamed(const std::string& name) {
  for (Slot slot : allSlots())
    if (findLaw(slot, name)) return slot;
  return std::nullopt;
}

const LawEntry* findLaw(Slot slot, const std::string& name) {
  for (const auto& e : lawsOf(slot))
    if (e.name == name) return &e;
  return nullptr;
}

std::string lawNames(Slot slot) {
  std::string names;
  for (const auto& e : lawsOf(slot)) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

std::string exampleParameterPath() {
  const Slot slot = Slot::LegPlacement;
  const LawEntry* law = findLaw(slot, defaultLawName(slot));
  return std::string("control/") + slotName(slot) + "/" + law->name + "@" + law->params.front().name;
}

std::string exampleLawElement() { return "<vppc r_vpp=\"0.08\"/>"; }

std::string exampleListAttribute() { return "weights=\"8 1 1\""; }

}  // namespace vppsim
