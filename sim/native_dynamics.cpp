// The native engine's TSLIP and XTSLIP; see native_dynamics.h and
// sim/native_xtslip.h.
#include "sim/native_dynamics.h"

#include <cmath>

#include "bodies/tslip_model.h"
#include "bodies/xtslip_model.h"
#include "forces/hip_torque.h"
#include "sim/native_xtslip.h"

namespace vppsim {
namespace {

class NativeTslip : public ModelDynamics {
 public:
  NativeTslip(const TslipModel& model, const ControlSet& control) : model_(model), control_(control) {}
  int coordinates() const override { return 3; }
  void derivatives(const ModelState& x, double* qdot, double* udot) override;
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) override {
    return model_.groundReaction(x, stance_hip_torque);
  }
  double touchDown(ModelState&) override { return 0.0; }
  bool project(ModelState&, double) override { return false; }

 private:
  const TslipModel& model_;
  const ControlSet& control_;
};

void NativeTslip::derivatives(const ModelState& x, double* qdot, double* udot) {
  const ModelParams& p = model_.params();
  for (int i = 0; i < 3; ++i) qdot[i] = x.u[i];
  double fx = 0, fy = 0, torque = 0;
  if (inStance(x.hybrid.phase)) {
    const StanceLeg leg = model_.stanceLeg(x);
    const Signals signals = model_.stanceSignals(x, leg);
    const double tau = stanceHipTorque(*control_.hip_torque, signals);
    // A massless leg passes the ground's force to the hip unchanged:
    // F_leg e + (tau / l) n, the sum of forces/leg_forces.h's two forces.
    const Force2 f = masslessLegGrf(leg, signals.leg_force, tau);
    fx = f.x;
    fy = f.y;
    // (h - c) x F, the hip h = f + l e from the foot f (no sine or cosine again).
    const double rx = x.hybrid.foot_x + leg.length * leg.ex - x.q[1], ry = leg.length * leg.ey - x.q[2];
    torque = tau + rx * fy - ry * fx;
  }
  udot[0] = torque / p.trunk.inertia;
  udot[1] = fx / p.trunk.mass;
  udot[2] = fy / p.trunk.mass - p.gravity;
}

// XTSLIP on sim/native_xtslip.h's equations, with the forces of the
// Simbody model's elements (forces/xtslip_forces.h): the leg spring in
// stance, the stance or flight hip torque.
class NativeXtslip : public ModelDynamics {
 public:
  NativeXtslip(const XtslipModel& model, const ControlSet& control)
      : model_(model), control_(control), bodies_(xtslipInertia(model.params())) {}
  int coordinates() const override { return 4; }
  void derivatives(const ModelState& x, double* qdot, double* udot) override {
    const XtslipAccelerations a = xtslipAccelerations(bodies_, x.q, x.u, loads(x, nullptr));
    for (int i = 0; i < 4; ++i) {
      qdot[i] = x.u[i];
      udot[i] = a.udot[i];
    }
  }
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) override {
    const Point2 grf = xtslipAccelerations(bodies_, x.q, x.u, loads(x, &stance_hip_torque)).grf;
    return {grf.x, grf.y};
  }
  double touchDown(ModelState& x) override {
    return xtslipTouchdownImpulse(bodies_, x.q, x.u, x.hybrid.foot_x);
  }
  bool project(ModelState& x, double tolerance) override {
    return inStance(x.hybrid.phase) && xtslipProjectOntoStance(bodies_, x.q, x.u, x.hybrid.foot_x, tolerance);
  }

 private:
  // The forces at x; the stance hip torque the law's, unless given.
  XtslipLoads loads(const ModelState& x, const double* stance_hip_torque) const {
    XtslipLoads out;
    if (!inStance(x.hybrid.phase)) {
      out.hip_torque = flightHipTorque(model_, *control_.leg_placement, *control_.flight_hip, x);
      return out;
    }
    // The stance signals hold the leg force: one evaluation of the kinematics.
    const Signals signals = model_.readSignals(x, 0.0, -1.0);
    out.stance = true;
    out.foot_x = x.hybrid.foot_x;
    out.leg_force = signals.leg_force;
    out.hip_torque = stance_hip_torque ? *stance_hip_torque : stanceHipTorque(*control_.hip_torque, signals);
    return out;
  }

  const XtslipModel& model_;
  const ControlSet& control_;
  XtslipInertia bodies_;
};

}  // namespace

std::unique_ptr<ModelDynamics> makeNativeDynamics(const LeggedModel& model, const ControlSet& control) {
  if (const auto* tslip = dynamic_cast<const TslipModel*>(&model))
    return std::make_unique<NativeTslip>(*tslip, control);
  return std::make_unique<NativeXtslip>(dynamic_cast<const XtslipModel&>(model), control);
}

}  // namespace vppsim
