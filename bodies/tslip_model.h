// The TSLIP model ([P1] section 2.1.1, Fig. 1a; [P2] eqs. 1-4): a rigid
// trunk and a massless leg. q = [phi, x, y] of the trunk CoM, u = dq/dt
// (bodies/model_state.h). The massless leg has no state: in stance it
// reaches from the foot point to the hip, in flight it points where the leg
// placement law says, at its rest length.
#pragma once

#include "bodies/legged_model.h"

namespace vppsim {

// Ground reaction force of the massless leg: the spring/damper force along
// the leg plus the hip torque's reaction perpendicular to it,
// GRF = F_leg e + (tau / l) n, n = [e_y, -e_x] ([P2] eq. 3).
Force2 masslessLegGrf(const StanceLeg& leg, double leg_force, double hip_torque);

class TslipModel : public LeggedModel {
 public:
  explicit TslipModel(const ModelParams& params) : LeggedModel(params) {}

  int coordinates() const override { return 3; }
  CentreOfMass centreOfMass(const ModelState& x) const override { return {x.q[1], x.q[2], x.u[1], x.u[2]}; }
  double hipX(const ModelState& x) const override;
  double hipY(const ModelState& x) const override;
  StanceLeg stanceLeg(const ModelState& x) const override;

  Signals readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y) const override;
  Signals stanceSignals(const ModelState& x, const StanceLeg& leg) const override;

  ModelState atApex(const ApexState& apex, double gamma) const override;
  ApexState apexState(const ModelState& x) const override { return bodyApexState(x); }
  double mechanicalEnergy(const ModelState& x) const override;

  Point2 flightFoot(const ModelState& x, double placement_dir_x, double placement_dir_y) const override;
  // The GRF of the massless leg at x (stance).
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) const;

 private:
  Signals readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y,
                      const StanceLeg* known_leg) const;
};

}  // namespace vppsim
