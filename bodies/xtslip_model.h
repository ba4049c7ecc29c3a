// The XTSLIP model on Simbody ([P1] section 2.1.2, Fig. 1b, Appendix A).
//
// Two bodies: the trunk on a MobilizedBody::Planar (q = [phi, x, y] of its
// CoM, body x axis along the trunk, hip -> CoM) and the leg on a
// MobilizedBody::Pin at the hip (q = psi = phi_l - phi, the hip angle; body
// origin at the hip, body x axis along the leg from the foot to the hip, so
// phi_l = phi + psi and the leg CoM is the station (-r_leg, 0, 0)). Below the
// leg's mass a massless spring and damper reach the foot along the leg axis:
// in flight the foot is at the rest length from the hip; in stance it is a
// fixed ground point that a Constraint::SphereOnPlaneContact keeps on the
// leg axis (a plane through the leg axis, fixed to the leg, touching a
// zero-radius sphere at the foot point on Ground; the foot point is set per
// State, the constraint is enabled at touchdown and disabled at takeoff).
//
// Touchdown is a perfectly inelastic impact ([P1] 2.1.2): the impulse
// perpendicular to the leg axis (the only direction the constraint holds;
// along the axis the massless spring gives way) that brings the foot point's
// perpendicular velocity to zero,
//   u+ = u- - M^-1 G^T (G M^-1 G^T)^-1 G u-,
// from Simbody's constraint-impulse operators (a projection with a unit
// metric would not conserve angular momentum about the foot).
//
// The ground reaction force in stance is m a_CoM + m g e_y (Newton for the
// whole body), which includes the constraint force.
#pragma once

#include "bodies/legged_model.h"

namespace vppsim {

class XtslipModel : public LeggedModel {
 public:
  explicit XtslipModel(const ModelParams& params);

  const SimTK::MobilizedBody::Planar& trunk() const { return trunk_; }
  const SimTK::MobilizedBody::Pin& leg() const { return leg_; }
  // The leg CoM as a station of the leg body (m).
  SimTK::Vec3 legComStation() const { return SimTK::Vec3(-params_.leg.hip_to_com, 0, 0); }

  double trunkAngle(const SimTK::State& s) const override { return s.getQ()[0]; }
  double trunkRate(const SimTK::State& s) const override { return s.getU()[0]; }
  double hipAngle(const SimTK::State& s) const { return s.getQ()[3]; }
  double hipRate(const SimTK::State& s) const { return s.getU()[3]; }
  double legAngle(const SimTK::State& s) const { return trunkAngle(s) + hipAngle(s); }
  double legRate(const SimTK::State& s) const { return trunkRate(s) + hipRate(s); }
  double comX(const SimTK::State& s) const override { return com(s).x; }
  double comY(const SimTK::State& s) const override { return com(s).y; }
  double comVx(const SimTK::State& s) const override { return com(s).vx; }
  double comVy(const SimTK::State& s) const override { return com(s).vy; }
  double hipX(const SimTK::State& s) const override;
  double hipY(const SimTK::State& s) const override;
  StanceLeg stanceLeg(const SimTK::State& s) const override;

  Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y) const override;
  Signals stanceSignals(const SimTK::State& s, const StanceLeg& leg) const override;

  void setApex(SimTK::State& s, const ApexState& apex, double gamma) const override;
  ApexState apexState(const SimTK::State& s) const override;
  double mechanicalEnergy(const SimTK::State& s) const override;
  double kineticEnergy(const SimTK::State& s) const;
  // Angular momentum of the whole body about a ground point (x, 0), z axis.
  double angularMomentumAbout(const SimTK::State& s, double x) const;

  Point2 flightFoot(const SimTK::State& s, double, double) const override;
  double touchDown(SimTK::State& s, double foot_x) const override;
  void liftOff(SimTK::State& s) const override;
  SimTK::Stage groundReactionStage() const override { return SimTK::Stage::Acceleration; }
  Force2 groundReaction(const SimTK::State& s, double) const override;
  // Distance of the foot point from the leg axis (m); zero when the stance
  // constraint holds.
  double footOffAxis(const SimTK::State& s) const;

 private:
  struct Kinematics;
  struct Com {
    double x, y, vx, vy;
  };
  Com com(const SimTK::State& s) const;
  Kinematics kinematics(const SimTK::State& s) const;
  Signals signals(const SimTK::State& s, const StanceLeg* leg) const;

  SimTK::MobilizedBody::Planar trunk_;
  SimTK::MobilizedBody::Pin leg_;
  SimTK::Constraint::SphereOnPlaneContact contact_;
};

}  // namespace vppsim
