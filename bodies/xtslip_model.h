// The XTSLIP model ([P1] section 2.1.2, Fig. 1b, Appendix A): a rigid trunk
// and a leg with mass joined at the hip, and below the leg's mass a massless
// spring and damper reaching the foot along the leg axis. q = [phi, x, y,
// psi] (trunk angle, trunk CoM, hip angle psi = phi_l - phi), u = dq/dt
// (bodies/model_state.h). The leg CoM lies on the leg axis, r_leg from the
// hip towards the foot. In flight the foot is at the rest length from the
// hip; in stance it is a fixed ground point the stance constraint keeps on
// the leg axis. The equations of motion are an engine's
// (bodies/simbody_bodies.h, sim/native_xtslip.h).
#pragma once

#include "bodies/legged_model.h"

namespace vppsim {

class XtslipModel : public LeggedModel {
 public:
  explicit XtslipModel(const ModelParams& params) : LeggedModel(params) {}

  int coordinates() const override { return 4; }
  double hipAngle(const ModelState& x) const { return x.q[3]; }
  double hipRate(const ModelState& x) const { return x.u[3]; }
  double legAngle(const ModelState& x) const { return trunkAngle(x) + hipAngle(x); }
  double legRate(const ModelState& x) const { return trunkRate(x) + hipRate(x); }
  CentreOfMass centreOfMass(const ModelState& x) const override;
  double hipX(const ModelState& x) const override;
  double hipY(const ModelState& x) const override;
  StanceLeg stanceLeg(const ModelState& x) const override;

  Signals readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y) const override;
  Signals stanceSignals(const ModelState& x, const StanceLeg& leg) const override;

  ModelState atApex(const ApexState& apex, double gamma) const override;
  ApexState apexState(const ModelState& x) const override;
  double mechanicalEnergy(const ModelState& x) const override;
  double kineticEnergy(const ModelState& x) const;
  // Angular momentum of the whole body about a ground point (px, 0), z axis.
  double angularMomentumAbout(const ModelState& x, double px) const;

  Point2 flightFoot(const ModelState& x, double, double) const override;
  // Distance of the foot point from the leg axis (m); zero when the stance
  // constraint holds.
  double footOffAxis(const ModelState& x) const;

 private:
  struct Kinematics;
  Kinematics kinematics(const ModelState& x) const;
  CentreOfMass centreOfMass(const Kinematics& k) const;
  static StanceLeg stanceLeg(const Kinematics& k, double foot_x);
  Signals signals(const ModelState& x, const StanceLeg* leg) const;
};

}  // namespace vppsim
