// The control-law interfaces, one per slot ([P1] section 2.2, Fig. 2).
//
// A law turns signals into one output: a leg direction (leg placement, in
// flight), a hip torque (stance), a rest length (height control, at maximum
// leg compression) or a VPP angle (VPP adaptation, at apex). Laws build no
// Simbody objects and hold no mutable state; whatever must persist between
// events lives in the Simbody State (rest length, VPP angle).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bodies/export.h"
#include "bodies/parameters.h"
#include "bodies/signals.h"

namespace vppsim {

// Unit vector in the ground frame, x forward, y up.
struct Direction2 {
  double x = 0, y = -1;
};

// Thrown by a law that cannot compute its output in the state the run has
// reached (eVPPC where the hip torque cannot steer the ground force): the
// hopper ends the run as the outcome law_failure with this message as its
// reason. Never for parameters, which the reader checks before anything runs.
class VPPSIM_API LawFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VPPSIM_API ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  // The signals this law reads; its SignalView enforces it.
  virtual SensorSet sensors() const = 0;
};

class VPPSIM_API LegPlacementLaw : public ControlLaw {
 public:
  // Direction from hip to foot during flight.
  virtual Direction2 footDirection(const SignalView& s) const = 0;
};

class VPPSIM_API HipTorqueLaw : public ControlLaw {
 public:
  // Hip torque tau in stance, counter-clockwise on the trunk (N m).
  virtual double stanceTorque(const SignalView& s) const = 0;
  // Where the torque has a kink (a spring engages): a margin that is zero
  // there and changes sign across it, as FlightHipLaw::kinkMargin. A smooth
  // law has no kink: a constant.
  virtual double kinkMargin(const SignalView& s) const { return 1.0; }
};

class VPPSIM_API FlightHipLaw : public ControlLaw {
 public:
  // Hip torque in flight, counter-clockwise on the trunk (N m), that turns a
  // leg with mass towards the leg angle phi_l^d of the placement law (rad).
  virtual double flightTorque(const SignalView& s, double desired_leg_angle) const = 0;
  // Where the torque has a kink (a saturation begins or ends): a margin that
  // is zero there and changes sign across it. The integrator stops at the
  // kink as at an event (events/hop_events.h) instead of shrinking its steps
  // onto it. A smooth law has no kink: a constant.
  virtual double kinkMargin(const SignalView& s, double desired_leg_angle) const { return 1.0; }
};

class VPPSIM_API HeightLaw : public ControlLaw {
 public:
  // New leg rest length at maximum leg compression, or nothing to keep it.
  virtual std::optional<double> restLengthAtMaxCompression(const SignalView& s) const = 0;
};

class VPPSIM_API VppAdaptationLaw {
 public:
  virtual ~VppAdaptationLaw() = default;
  // VPP angle gamma for the stance after this apex (rad); nominal_gamma is
  // the hip-torque law's own gamma, gamma* of [P1] eq. (3).
  virtual double vppAngleAtApex(const ApexState& apex, double nominal_gamma) const = 0;
};

}  // namespace vppsim

namespace vppsim {

// The laws that control one hopper, one per slot.
struct ControlSet {
  std::unique_ptr<LegPlacementLaw> leg_placement;
  std::unique_ptr<HipTorqueLaw> hip_torque;
  std::unique_ptr<VppAdaptationLaw> vpp_adaptation;
  std::unique_ptr<HeightLaw> height;
  std::unique_ptr<FlightHipLaw> flight_hip;
};

}  // namespace vppsim
