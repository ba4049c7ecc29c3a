// The native engine's TSLIP and XTSLIP; see native_dynamics.h and
// sim/native_xtslip.h.
#include "sim/native_dynamics.h"

#include <cmath>

#include "bodies/tslip_model.h"
#include "bodies/xtslip_model.h"
#include "sim/native_xtslip.h"

namespace vppsim {
namespace {

class NativeTslip : public ModelDynamics {
 public:
  NativeTslip(const TslipModel& model, StateReader& reader) : model_(model), reader_(reader) {}
  int coordinates() const override { return 3; }
  void derivatives(const ModelState& x, double* qdot, double* udot) override;
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) override {
    return model_.groundReaction(x, stance_hip_torque);
  }
  double touchDown(ModelState&) override { return 0.0; }
  bool project(ModelState&, double) override { return false; }

 private:
  const TslipModel& model_;
  StateReader& reader_;
};

void NativeTslip::derivatives(const ModelState& x, double* qdot, double* udot) {
  const ModelParams& p = model_.params();
  for (int i = 0; i < 3; ++i) qdot[i] = x.u[i];
  double fx = 0, fy = 0, torque = 0;
  if (inStance(x.hybrid.phase)) {
    const StateReading& r = reader_.at(x);
    const StanceLeg& leg = r.leg;
    const double tau = r.hip_torque;
    // A massless leg passes the ground's force to the hip unchanged:
    // F_leg e + (tau / l) n, the sum of forces/leg_forces.h's two forces;
    // the same force is the takeoff witness's ground reaction.
    const Force2 f = masslessLegGrf(leg, r.signals.leg_force, tau);
    reader_.rememberGroundReaction(f);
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
  NativeXtslip(const XtslipModel& model, StateReader& reader)
      : reader_(reader), bodies_(xtslipInertia(model.params())) {}
  int coordinates() const override { return 4; }
  void derivatives(const ModelState& x, double* qdot, double* udot) override {
    const StateReading& r = reader_.at(x);
    const XtslipAccelerations a = xtslipAccelerations(bodies_, x.q, x.u, loads(x, r, r.hip_torque));
    // The takeoff witness's ground reaction at this state, with the law's torque.
    if (inStance(x.hybrid.phase)) reader_.rememberGroundReaction({a.grf.x, a.grf.y});
    for (int i = 0; i < 4; ++i) {
      qdot[i] = x.u[i];
      udot[i] = a.udot[i];
    }
  }
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) override {
    const Point2 grf = xtslipAccelerations(bodies_, x.q, x.u, loads(x, reader_.at(x), stance_hip_torque)).grf;
    return {grf.x, grf.y};
  }
  double touchDown(ModelState& x) override {
    return xtslipTouchdownImpulse(bodies_, x.q, x.u, x.hybrid.foot_x);
  }
  bool project(ModelState& x, double tolerance) override {
    return inStance(x.hybrid.phase) && xtslipProjectOntoStance(bodies_, x.q, x.u, x.hybrid.foot_x, tolerance);
  }

 private:
  // The forces at x, read as r, with this hip torque (the stance or the
  // flight law's).
  static XtslipLoads loads(const ModelState& x, const StateReading& r, double hip_torque) {
    XtslipLoads out;
    out.hip_torque = hip_torque;
    if (!inStance(x.hybrid.phase)) return out;
    out.stance = true;
    out.foot_x = x.hybrid.foot_x;
    out.leg_force = r.signals.leg_force;
    return out;
  }

  StateReader& reader_;
  XtslipInertia bodies_;
};

}  // namespace

std::unique_ptr<ModelDynamics> makeNativeDynamics(const LeggedModel& model, StateReader& reader) {
  if (const auto* tslip = dynamic_cast<const TslipModel*>(&model))
    return std::make_unique<NativeTslip>(*tslip, reader);
  return std::make_unique<NativeXtslip>(dynamic_cast<const XtslipModel&>(model), reader);
}

}  // namespace vppsim
