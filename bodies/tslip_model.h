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
// Simbody State as discrete variables (legged_model.h), so a State copy is a
// complete snapshot and event handlers change it the Simbody way.
#pragma once

#include "bodies/legged_model.h"

namespace vppsim {

// Ground reaction force of the massless leg: the spring/damper force along
// the leg plus the hip torque's reaction perpendicular to it,
// GRF = F_leg e + (tau / l) n, n = [e_y, -e_x] ([P2] eq. 3).
Force2 masslessLegGrf(const StanceLeg& leg, double leg_force, double hip_torque);

class TslipModel : public LeggedModel {
 public:
  explicit TslipModel(const ModelParams& params);

  const SimTK::MobilizedBody::Planar& trunk() const { return trunk_; }
  // The hip as a station of the trunk body (body frame, m).
  SimTK::Vec3 hipStation() const { return SimTK::Vec3(-params_.trunk.hip_to_com, 0, 0); }

  // Kinematics straight from q and u (valid from Stage::Model on). The trunk
  // is the system's only mobilizer, so its q and u are the State's q and u;
  // reading them directly avoids MobilizedBody::getOneQ's subsystem lookups,
  // which cost a tenth of a hop when called in every force evaluation.
  double trunkAngle(const SimTK::State& s) const override { return s.getQ()[0]; }
  double trunkRate(const SimTK::State& s) const override { return s.getU()[0]; }
  double comX(const SimTK::State& s) const override { return s.getQ()[1]; }
  double comY(const SimTK::State& s) const override { return s.getQ()[2]; }
  double comVx(const SimTK::State& s) const override { return s.getU()[1]; }
  double comVy(const SimTK::State& s) const override { return s.getU()[2]; }
  double hipX(const SimTK::State& s) const override;
  double hipY(const SimTK::State& s) const override;
  StanceLeg stanceLeg(const SimTK::State& s) const override;

  Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y) const override;
  Signals stanceSignals(const SimTK::State& s, const StanceLeg& leg) const override;

  void setApex(SimTK::State& s, const ApexState& apex, double gamma) const override;
  ApexState apexState(const SimTK::State& s) const override;
  double mechanicalEnergy(const SimTK::State& s) const override;

  Point2 flightFoot(const SimTK::State& s, double placement_dir_x, double placement_dir_y) const override;
  double touchDown(SimTK::State& s, double foot_x) const override;
  void liftOff(SimTK::State&) const override {}
  SimTK::Stage groundReactionStage() const override { return SimTK::Stage::Velocity; }
  Force2 groundReaction(const SimTK::State& s, double stance_hip_torque) const override;

 private:
  Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y,
                      const StanceLeg* known_leg) const;

  SimTK::MobilizedBody::Planar trunk_;
};

}  // namespace vppsim
