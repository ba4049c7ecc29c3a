// What a control law declares to the rest of vppsim: its slot, its factory,
// its parameters and sensors, and the hooks through which the reader, the
// hopper, the study and the outputs learn the law's specifics without naming
// it. Only the standard library and vppsim's plain headers: this is the
// interface a plugin law implements (controllers/plugin.h). docs/adding-a-law.md walks
// through one entry.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "bodies/export.h"
#include "bodies/apex_layout.h"
#include "bodies/parameters.h"
#include "controllers/laws.h"

namespace vppsim {

// The five places a law can sit in ([P1] Fig. 2), in the order of LawFactory.
enum class Slot { LegPlacement, HipTorque, VppAdaptation, Height, FlightHip };
VPPSIM_API const char* slotName(Slot slot);  // the XML element name: "leg_placement", ..., "flight_hip"
// The law of a hopper built without one for the slot; a scenario that
// leaves out a slot that is not required gets it.
VPPSIM_API const char* defaultLawName(Slot slot);
// Whether a scenario must name the slot's law (leg_placement, hip_torque).
VPPSIM_API bool slotRequired(Slot slot);
// Whether a model of this type has the slot (flight_hip: XTSLIP only).
VPPSIM_API bool slotApplies(Slot slot, ModelType type);
// The slots of a model type, in slot order: what a scenario of that type
// holds and its summary lists.
VPPSIM_API std::vector<Slot> slotsOf(ModelType type);
// The slot of an XML element name; nullopt for none.
VPPSIM_API std::optional<Slot> slotFromName(const std::string& name);
VPPSIM_API const std::vector<Slot>& allSlots();

// Everything a factory may read besides the law's own parameters.
struct LawContext {
  const ModelParams& model;
};

template <class Law>
using Factory = std::function<std::unique_ptr<Law>(const ParamValues&, const LawContext&)>;
// One factory per entry, by type: the alternative's index is its Slot.
using LawFactory = std::variant<Factory<LegPlacementLaw>, Factory<HipTorqueLaw>, Factory<VppAdaptationLaw>,
                                Factory<HeightLaw>, Factory<FlightHipLaw>>;
static_assert(
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(Slot::LegPlacement), LawFactory>,
                   Factory<LegPlacementLaw>>);
static_assert(
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(Slot::HipTorque), LawFactory>,
                   Factory<HipTorqueLaw>>);
static_assert(
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(Slot::VppAdaptation), LawFactory>,
                   Factory<VppAdaptationLaw>>);
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(Slot::Height), LawFactory>,
                             Factory<HeightLaw>>);
static_assert(
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(Slot::FlightHip), LawFactory>,
                   Factory<FlightHipLaw>>);
static_assert(std::variant_size_v<LawFactory> == 5, "one factory type per Slot");

// The model a law's parameters are checked against.
struct ModelInfo {
  ModelType type;
  const ApexLayout& layout;
};

// A parameter the model cannot take, with the reader's message for it.
struct ParamProblem {
  std::string param;
  std::string message;
};

// The settings of a linear design step (discrete LQR on the linearised apex
// map, analysis/lqr_design.h): diag(W) over the states X, the input weight R
// and the integration accuracy of the linearisation.
struct DesignRequest {
  std::vector<double> weights;
  double r = 0;
  double accuracy = 1e-10;
};

// What the design found, over controlledStateNames(layout): the gain K and
// the fixed point's X*.
struct DesignResult {
  std::vector<double> gain, reference;
};

// A step the study runs before the simulation: LQR on the linearised apex
// map of the hopper with this slot's law replaced by baseline_law.
struct LinearDesign {
  std::string baseline_law;                        // the law the map is linearised with
  std::string summary_key;                         // summary.json key and summary text label of the design
  std::string failure_outcome;                     // outcome name of a run whose design failed
  std::function<bool(const ParamValues&)> needed;  // false: given in full
  std::function<DesignRequest(const ParamValues&, const ModelInfo&)> request;  // with the defaults
  std::function<void(ParamValues&, const DesignResult&)> apply;                // writes the result back
};

// What an animation may draw for a law.
struct DrawHints {
  std::optional<double> vpp_distance;  // m from the trunk CoM along the VPP direction
};

struct LawEntry {
  std::string name;     // XML element name, e.g. "vppc"
  std::string summary;  // one line for `vppsim list`
  std::vector<ParamSpec> params;
  SensorSet sensors = 0;
  LawFactory make;  // its alternative is the slot (slotOf)

  // Hooks; an empty one means the law has nothing to say.
  // Model-dependent checks of the parameters (the reader reports the problem).
  std::function<std::optional<ParamProblem>(const ParamValues&, const ModelInfo&)> check;
  // The hip-torque law's own VPP angle gamma* ([P1] eq. 3), rad.
  std::function<std::optional<double>(const ParamValues&)> nominal_vpp_angle;
  // The apex height a height law steers to, m.
  std::function<std::optional<double>(const ParamValues&)> apex_height_target;
  // The model types the law is for; empty: every type. On another type the
  // reader refuses it with the text of wrong_model, which says what to
  // write instead.
  std::vector<ModelType> models;
  std::string wrong_model;
  // Parameters that may be given in a second form (the flight PD's
  // natural frequency and damping ratio instead of its gains): run by the
  // reader once the model is read, with the names of the attributes the
  // scenario gave. It derives each form from the other, so that summary.json
  // shows both, or returns the problem of a form given in part or of both
  // forms given.
  std::function<std::optional<ParamProblem>(ParamValues&, const std::vector<std::string>& given,
                                            const ModelParams&)>
      resolve;
  // A design step before the run.
  std::optional<LinearDesign> design;
  std::function<DrawHints(const ParamValues&)> draws;
};

inline Slot slotOf(const LawEntry& entry) { return static_cast<Slot>(entry.make.index()); }

// The slot whose factory makes a Law.
template <class Law, std::size_t I = 0>
constexpr Slot slotOfLaw() {
  if constexpr (std::is_same_v<std::variant_alternative_t<I, LawFactory>, Factory<Law>>)
    return static_cast<Slot>(I);
  else
    return slotOfLaw<Law, I + 1>();
}

// The entry's law; std::logic_error when the entry is not of Law's slot or
// has no factory.
template <class Law>
std::unique_ptr<Law> makeLaw(const LawEntry& entry, const ParamValues& params, const LawContext& context) {
  const auto* factory = std::get_if<Factory<Law>>(&entry.make);
  if (!factory)
    throw std::logic_error("<" + entry.name + "> is a " + slotName(slotOf(entry)) + " law, not a " +
                           slotName(slotOfLaw<Law>()) + " law");
  if (!*factory) throw std::logic_error("<" + entry.name + "> has no factory");
  return (*factory)(params, context);
}

}  // namespace vppsim
