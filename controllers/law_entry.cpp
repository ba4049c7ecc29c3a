// The one table of slots: XML element name and default law; see law_entry.h.
#include "controllers/law_entry.h"

#include <iterator>

namespace vppsim {
namespace {
struct SlotRow {
  Slot slot;
  const char* name;         // XML element name
  const char* default_law;  // the law of a scenario that leaves the slot out
};
constexpr SlotRow kSlots[] = {
    {Slot::LegPlacement, "leg_placement", "vbla"},
    {Slot::HipTorque, "hip_torque", "none"},
    {Slot::VppAdaptation, "vpp_adaptation", "fixed"},
    {Slot::Height, "height", "none"},
    {Slot::FlightHip, "flight_hip", "pd"},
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
