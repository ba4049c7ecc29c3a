// The TSLIP model on Simbody ([P1] section 2.1.1, Fig. 1a; [P2] eqs. 1-4).
//
// The trunk is the only body: a MobilizedBody::Planar on Ground with
// q = [phi, x, y] and u = [phidot, vx, vy], the body origin at the trunk CoM
// and the body x axis along the trunk axis (hip -> CoM), so q[0] is the trunk
// angle phi of docs/conventions.md directly. The massless leg is not a body
// (a massless terminal body gives NaN accelerations in Simbody); it is the
// pair of force elements in forces/ acting at the hip, with the foot fixed on
// the ground during stance.
//
// The hybrid state (phase, foot point, rest length, VPP angle) lives in the
// Simbody State as discrete variables, so a State copy is a complete
// snapshot and event handlers change it the Simbody way.
#pragma once

#include <Simbody.h>

#include "bodies/parameters.h"
#include "bodies/signals.h"

namespace vppsim {

// The leg of a stance phase, from the foot point to the hip.
struct StanceLeg {
  double ex = 0, ey = 0;    // unit vector foot -> hip
  double length = 0;        // l (m)
  double rate = 0;          // dl/dt (m/s)
  double angle = 0;         // phi_l (rad)
  double angle_rate = 0;    // dphi_l/dt (rad/s)
};

// Ground reaction force of the massless leg: the spring/damper force along
// the leg plus the hip torque's reaction perpendicular to it,
// GRF = F_leg e + (tau / l) n, n = [e_y, -e_x] ([P2] eq. 3).
struct Force2 {
  double x = 0, y = 0;
};
Force2 masslessLegGrf(const StanceLeg& leg, double leg_force, double hip_torque);

class TslipModel {
 public:
  explicit TslipModel(const ModelParams& params);
  TslipModel(const TslipModel&) = delete;
  TslipModel& operator=(const TslipModel&) = delete;

  const ModelParams& params() const { return params_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }
  const SimTK::MobilizedBody::Planar& trunk() const { return trunk_; }
  // The hip as a station of the trunk body (body frame, m).
  SimTK::Vec3 hipStation() const { return SimTK::Vec3(-params_.trunk.hip_to_com, 0, 0); }

  // Hybrid state.
  Phase phase(const SimTK::State& s) const;
  void setPhase(SimTK::State& s, Phase p) const;
  double footX(const SimTK::State& s) const { return foot_x_.getValue(s); }
  void setFootX(SimTK::State& s, double x) const { foot_x_.setValue(s, x); }
  double restLength(const SimTK::State& s) const { return rest_length_.getValue(s); }
  void setRestLength(SimTK::State& s, double l) const { rest_length_.setValue(s, l); }
  double vppAngle(const SimTK::State& s) const { return vpp_angle_.getValue(s); }
  void setVppAngle(SimTK::State& s, double g) const { vpp_angle_.setValue(s, g); }

  // Kinematics straight from q and u (valid from Stage::Model on). The trunk
  // is the system's only mobilizer, so its q and u are the State's q and u;
  // reading them directly avoids MobilizedBody::getOneQ's subsystem lookups,
  // which cost a tenth of a hop when called in every force evaluation.
  double trunkAngle(const SimTK::State& s) const { return s.getQ()[0]; }
  double trunkRate(const SimTK::State& s) const { return s.getU()[0]; }
  double comX(const SimTK::State& s) const { return s.getQ()[1]; }
  double comY(const SimTK::State& s) const { return s.getQ()[2]; }
  double comVx(const SimTK::State& s) const { return s.getU()[1]; }
  double comVy(const SimTK::State& s) const { return s.getU()[2]; }
  double hipX(const SimTK::State& s) const;
  double hipY(const SimTK::State& s) const;

  // The stance leg from the foot point to the hip.
  StanceLeg stanceLeg(const SimTK::State& s) const;
  // F_leg = k (l_r - l) - d dl/dt along the leg, [P1] 2.1.1 and 2.1.2.
  double legForce(const StanceLeg& leg, double rest_length) const;

  // Every signal a law may read; in flight the leg fields describe the
  // free leg at its rest length with the given direction (hip -> foot).
  Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y) const;
  // The same in stance, from a stance leg the caller already has.
  Signals stanceSignals(const SimTK::State& s, const StanceLeg& leg) const;

  // Puts the model at an apex: CoM at (0, y), vertical velocity zero,
  // descending flight, rest length l_0, VPP angle gamma.
  void setApex(SimTK::State& s, const ApexState& apex, double gamma) const;
  ApexState apexState(const SimTK::State& s) const;

  // Total mechanical energy (kinetic + gravity + leg spring), J.
  double mechanicalEnergy(const SimTK::State& s) const;

 private:
  Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y,
                      const StanceLeg* known_leg) const;

  ModelParams params_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Planar trunk_;
  SimTK::Measure::Variable phase_;
  SimTK::Measure::Variable foot_x_;
  SimTK::Measure::Variable rest_length_;
  SimTK::Measure::Variable vpp_angle_;
};

}  // namespace vppsim
