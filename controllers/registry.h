// The controller registry: one explicit, sorted table per slot from the XML
// element name to a factory and the law's declaration (parameters with unit,
// default and range; sensors). No self-registration: every law is listed in
// registry.cpp, so reading that file tells what exists.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bodies/parameters.h"
#include "controllers/laws.h"

namespace vppsim {

enum class Slot { LegPlacement, HipTorque, VppAdaptation, Height, FlightHip };
const char* slotName(Slot slot);  // the XML element name: "leg_placement", ..., "flight_hip"
// The law a scenario gets when it leaves the slot out.
const char* defaultLawName(Slot slot);
const std::vector<Slot>& allSlots();

// Everything a factory may read besides the law's own parameters.
struct LawContext {
  const ModelParams& model;
};

struct LawEntry {
  std::string name;     // XML element name, e.g. "vppc"
  std::string summary;  // one line for `vppsim list`
  std::vector<ParamSpec> params;
  SensorSet sensors;
  // Exactly one of these is set, matching the slot.
  std::function<std::unique_ptr<LegPlacementLaw>(const ParamValues&, const LawContext&)> make_leg_placement;
  std::function<std::unique_ptr<HipTorqueLaw>(const ParamValues&, const LawContext&)> make_hip_torque;
  std::function<std::unique_ptr<VppAdaptationLaw>(const ParamValues&, const LawContext&)> make_vpp_adaptation;
  std::function<std::unique_ptr<HeightLaw>(const ParamValues&, const LawContext&)> make_height;
  std::function<std::unique_ptr<FlightHipLaw>(const ParamValues&, const LawContext&)> make_flight_hip;
};

// Entries of a slot, sorted by name.
const std::vector<LawEntry>& lawsOf(Slot slot);
// nullptr if the name is not registered in that slot.
const LawEntry* findLaw(Slot slot, const std::string& name);
// "none, vppc" for error messages.
std::string lawNames(Slot slot);

// A chosen law: its registered name and every declared parameter, with the
// defaults filled in; one per slot.
struct LawSelection {
  std::string name;
  ParamValues params;
};
using ControlSelection = std::map<Slot, LawSelection>;

}  // namespace vppsim
