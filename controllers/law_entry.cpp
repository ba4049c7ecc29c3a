// The one table of slots: XML element name and default law; see law_entry.h.
#include "controllers/law_entry.h"

#include <iterator>

namespace vppsim {
namespace {
struct SlotRow {
  Slot slot;
  const char* name;         // XML element name
  const char* default_law;  // the law of a hopper built without one
  bool required;            // a scenario must name the law
  bool xtslip_only;         // only the XTSLIP leg has a state in flight
};
// Leg placement and hip torque decide whether the hopper stands up at all:
// a scenario names them (issue 16, item 4). The others are layers on top of
// them (an adaptation of the VPP, height control) or the XTSLIP flight-phase
// PD of [P1] 2.4.1, whose default is the paper's.
constexpr SlotRow kSlots[] = {
    {Slot::LegPlacement, "leg_placement", "vbla", true, false},
    {Slot::HipTorque, "hip_torque", "none", true, false},
    {Slot::VppAdaptation, "vpp_adaptation", "fixed", false, false},
    {Slot::Height, "height", "none", false, false},
    {Slot::FlightHip, "flight_hip", "pd", false, true},
};
static_assert(std::size(kSlots) == std::variant_size_v<LawFactory>, "one row per Slot");

const SlotRow& rowOf(Slot slot) {
  for (const SlotRow& row : kSlots)
    if (row.slot == slot) return row;
  throw std::logic_error("slot " + std::to_string(static_cast<int>(slot)) + " has no row");
}
}  // namespace

const char* slotName(Slot slot) { return rowOf(slot).name; }

const char* defaultLawName(Slot slot) { return rowOf(slot).default_law; }

bool slotRequired(Slot slot) { return rowOf(slot).required; }

bool slotApplies(Slot slot, ModelType type) { return !rowOf(slot).xtslip_only || type == ModelType::Xtslip; }

std::vector<Slot> slotsOf(ModelType type) {
  std::vector<Slot> slots;
  for (const SlotRow& row : kSlots)
    if (slotApplies(row.slot, type)) slots.push_back(row.slot);
  return slots;
}

std::optional<Slot> slotFromName(const std::string& name) {
  for (const SlotRow& row : kSlots)
    if (name == row.name) return row.slot;
  return std::nullopt;
}

const std::vector<Slot>& allSlots() {
  static const std::vector<Slot> slots = [] {
    std::vector<Slot> all;
    for (const SlotRow& row : kSlots) all.push_back(row.slot);
    return all;
  }();
  return slots;
}

}  // namespace vppsim
