// What a control law may sense, and the check that it senses only that.
//
// [P1] compares controllers by their sensory needs: aVPPC reads only the leg
// force F_s and the hip angle psi (eq. 2), VBLA reads the CoM velocity
// (eq. 14), HZD and eVPPC need the full state. A law declares its sensors as
// a SensorSet; it receives a SignalView that throws std::logic_error when the
// law reads a signal it did not declare, so the declaration cannot drift from
// the code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bodies/export.h"
namespace vppsim {

enum class Phase : int {
  FlightAscent = 0,        // takeoff -> apex
  FlightDescent = 1,       // apex -> touchdown
  StanceCompression = 2,   // touchdown -> maximum leg compression
  StanceDecompression = 3  // maximum leg compression -> takeoff
};
inline bool inStance(Phase p) { return p == Phase::StanceCompression || p == Phase::StanceDecompression; }
// The phase names of trajectory.csv and events.csv: "flight_ascent", ...
VPPSIM_API const char* phaseName(Phase p);
// The phase of a name; nullopt for none.
VPPSIM_API std::optional<Phase> phaseFromName(const std::string& name);
VPPSIM_API const std::vector<Phase>& allPhases();

enum Sensor : std::uint32_t {
  kLegForce = 1u << 0,       // F_leg = F_s + F_d along the leg (N)
  kLegLength = 1u << 1,      // l (m)
  kLegRate = 1u << 2,        // dl/dt (m/s)
  kHipAngle = 1u << 3,       // psi = phi_l - phi (rad)
  kHipRate = 1u << 4,        // dpsi/dt (rad/s)
  kTrunkAngle = 1u << 5,     // phi, absolute (rad)
  kTrunkRate = 1u << 6,      // dphi/dt (rad/s)
  kComVelocity = 1u << 7,    // [vx, vy] of the whole-body CoM (m/s)
  kComPosition = 1u << 8,    // [x, y] of the whole-body CoM (m)
  kLegAngle = 1u << 9,       // phi_l, absolute (rad)
  kFootPosition = 1u << 10,  // contact point on the ground (m)
};
using SensorSet = std::uint32_t;
constexpr SensorSet kFullState = (1u << 11) - 1;

// Sensor names for catalogues, in bit order.
VPPSIM_API std::vector<std::string> sensorNames(SensorSet set);

// Every signal, in SI units and radians (conventions in docs/conventions.md).
struct Signals {
  double t = 0;
  Phase phase = Phase::FlightDescent;
  double leg_force = 0, leg_length = 0, leg_rate = 0;
  double hip_angle = 0, hip_rate = 0;
  double trunk_angle = 0, trunk_rate = 0;
  double leg_angle = 0;
  double com_x = 0, com_y = 0, com_vx = 0, com_vy = 0;
  double foot_x = 0;
  // Controller state, not sensed: the rest length and VPP angle in force.
  double rest_length = 0, vpp_angle = 0;
};

// Apex state S_k of [P1] eq. (1): TSLIP [y, phi, xdot, phidot]; XTSLIP
// adds the leg angle and rate, [y, phi_l, phi, xdot, phi_l dot, phidot]
// (y and xdot of the whole-body CoM). TSLIP ignores the leg fields: its
// massless leg has no state in flight.
struct ApexState {
  double y = 0, phi = 0, vx = 0, phidot = 0;
  double phi_leg = 1.5707963267948966, phi_leg_rate = 0;  // vertical leg at rest
};

class VPPSIM_API SignalView {
 public:
  SignalView(const Signals& s, SensorSet declared) : s_(s), declared_(declared) {}

  double legForce() const { return get(kLegForce, s_.leg_force); }
  double legLength() const { return get(kLegLength, s_.leg_length); }
  double legRate() const { return get(kLegRate, s_.leg_rate); }
  double hipAngle() const { return get(kHipAngle, s_.hip_angle); }
  double hipRate() const { return get(kHipRate, s_.hip_rate); }
  double trunkAngle() const { return get(kTrunkAngle, s_.trunk_angle); }
  double trunkRate() const { return get(kTrunkRate, s_.trunk_rate); }
  double legAngle() const { return get(kLegAngle, s_.leg_angle); }
  double comVx() const { return get(kComVelocity, s_.com_vx); }
  double comVy() const { return get(kComVelocity, s_.com_vy); }
  double comX() const { return get(kComPosition, s_.com_x); }
  double comY() const { return get(kComPosition, s_.com_y); }
  double footX() const { return get(kFootPosition, s_.foot_x); }
  // The controller's own state is always readable.
  double restLength() const { return s_.rest_length; }
  double vppAngle() const { return s_.vpp_angle; }
  Phase phase() const { return s_.phase; }
  double time() const { return s_.t; }

 private:
  double get(Sensor which, double value) const {
    if (!(declared_ & which)) throwUndeclared(which);
    return value;
  }
  [[noreturn]] static void throwUndeclared(Sensor which);

  const Signals& s_;
  SensorSet declared_;
};

}  // namespace vppsim
