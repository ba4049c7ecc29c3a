// The one table of control laws, per slot, sorted by XML element name.
// Adding a law: write its class, then add one entry here.
#include "controllers/registry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/height_control.h"
#include "controllers/vbla.h"
#include "controllers/vpp_adaptation.h"
#include "controllers/vppc.h"

namespace vppsim {
namespace {
constexpr double kPi = 3.14159265358979323846;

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
  vbla.params = {{"mu", Unit::None, 0.36, 0.0, 1.0, true, true,
                  "weight of gravity against CoM velocity in the leg direction"}};
  vbla.make_leg_placement = [](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Vbla>(p.at("mu"), c.model.gravity);
  };
  return {vbla};
}

std::vector<LawEntry> hipTorqueLaws() {
  LawEntry none = entry("none", "no hip torque", NoHipTorque::kSensors);
  none.make_hip_torque = [](const ParamValues&, const LawContext&) {
    return std::make_unique<NoHipTorque>();
  };
  LawEntry vppc =
      entry("vppc", "virtual pendulum posture control, [P1] eq. 2", Vppc::kSensors);
  vppc.params = {
      {"r_vpp", Unit::Meter, 0.08, -0.5, 2.0, true, true,
       "distance CoM to VPP; positive puts the VPP above the CoM"},
      {"gamma", Unit::Radian, 0.0, -kPi / 2, kPi / 2, false, false,
       "VPP angle gamma*, counter-clockwise from the trunk axis"},
  };
  vppc.make_hip_torque = [](const ParamValues& p, const LawContext& c) {
    return std::make_unique<Vppc>(p.at("r_vpp"), c.model.trunk.hip_to_com);
  };
  return {none, vppc};
}

std::vector<LawEntry> vppAdaptationLaws() {
  LawEntry fixed = entry("fixed", "VPPC-FP: the VPP angle stays gamma*, [P1] 2.3.2", 0);
  fixed.make_vpp_adaptation = [](const ParamValues&, const LawContext&) {
    return std::make_unique<FixedVpp>();
  };
  return {fixed};
}

std::vector<LawEntry> heightLaws() {
  LawEntry none = entry("none", "rest length stays l_0", NoHeightControl::kSensors);
  none.make_height = [](const ParamValues&, const LawContext&) {
    return std::make_unique<NoHeightControl>();
  };
  LawEntry mlc = entry("rest_length_at_mlc",
                       "dead-beat rest length at maximum leg compression, [P1] eqs. 16-17, App. C",
                       RestLengthAtMlc::kSensors);
  mlc.params = {{"apex_height", Unit::Meter, 1.125, 0.0, 10.0, false, true,
                 "desired CoM height y_d at apex"}};
  mlc.make_height = [](const ParamValues& p, const LawContext& c) {
    return std::make_unique<RestLengthAtMlc>(p.at("apex_height"), c.model);
  };
  return {none, mlc};
}
}  // namespace

const char* slotName(Slot slot) {
  switch (slot) {
    case Slot::LegPlacement: return "leg_placement";
    case Slot::HipTorque: return "hip_torque";
    case Slot::VppAdaptation: return "vpp_adaptation";
    case Slot::Height: return "height";
  }
  return "?";
}

const char* defaultLawName(Slot slot) {
  switch (slot) {
    case Slot::LegPlacement: return "vbla";
    case Slot::HipTorque: return "none";
    case Slot::VppAdaptation: return "fixed";
    case Slot::Height: return "none";
  }
  return "none";
}

const std::vector<Slot>& allSlots() {
  static const std::vector<Slot> slots = {Slot::LegPlacement, Slot::HipTorque,
                                          Slot::VppAdaptation, Slot::Height};
  return slots;
}

const std::vector<LawEntry>& lawsOf(Slot slot) {
  static const std::vector<LawEntry> leg = sorted(legPlacementLaws());
  static const std::vector<LawEntry> hip = sorted(hipTorqueLaws());
  static const std::vector<LawEntry> vpp = sorted(vppAdaptationLaws());
  static const std::vector<LawEntry> height = sorted(heightLaws());
  switch (slot) {
    case Slot::LegPlacement: return leg;
    case Slot::HipTorque: return hip;
    case Slot::VppAdaptation: return vpp;
    case Slot::Height: return height;
  }
  return leg;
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

}  // namespace vppsim
