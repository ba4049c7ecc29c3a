// The hopper models on Simbody, the reference engine: the trunk and the leg
// as Simbody bodies, the hybrid state (bodies/model_state.h) in discrete
// variables of the State, and SimbodyDynamics, the ModelDynamics
// (bodies/model_dynamics.h) that realizes a State for every evaluation.
//
// TSLIP ([P1] 2.1.1): the trunk is the only body, a MobilizedBody::Planar on
// Ground with q = [phi, x, y] and u = [phidot, vx, vy], the body origin at
// the trunk CoM and the body x axis along the trunk axis (hip -> CoM). The
// massless leg is not a body (a massless terminal body gives NaN
// accelerations in Simbody); it is the pair of force elements in forces/
// acting at the hip.
//
// XTSLIP ([P1] 2.1.2, App. A): the leg on a MobilizedBody::Pin at the hip
// (q = psi; body origin at the hip, body x axis along the leg from the foot
// to the hip, so the leg CoM is the station (-r_leg, 0, 0)). In stance a
// Constraint::SphereOnPlaneContact keeps the foot point on the leg axis (a
// plane through the leg axis, fixed to the leg, touching a zero-radius
// sphere at the foot point on Ground); it is enabled exactly in stance.
// Touchdown is a perfectly inelastic impact: the impulse perpendicular to
// the leg axis (the only direction the constraint holds) that brings the
// foot point's perpendicular velocity to zero,
//   u+ = u- - M^-1 G^T (G M^-1 G^T)^-1 G u-,
// from Simbody's constraint-impulse operators (a projection with a unit
// metric would not conserve angular momentum about the foot). The ground
// reaction force in stance is m_t a_t + m_l a_l + m g e_y (Newton for the
// whole body), which includes the constraint force.
#pragma once

#include <memory>

#include <Simbody.h>

#include "bodies/legged_model.h"
#include "bodies/model_dynamics.h"
#include "bodies/tslip_model.h"
#include "bodies/xtslip_model.h"

namespace vppsim {

class SimbodyModel {
 public:
  // The Simbody system of a TSLIP or XTSLIP model (which it keeps a reference to).
  static std::unique_ptr<SimbodyModel> build(const LeggedModel& model);
  virtual ~SimbodyModel() = default;
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  const LeggedModel& model() const { return model_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::SimbodyMatterSubsystem& matter() { return matter_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }

  HybridState hybrid(const SimTK::State& s) const;
  // The plain state of s.
  ModelState read(const SimTK::State& s) const;
  // Writes x into s: time, q and u, and the hybrid state and the stance
  // constraint where they differ from s's.
  void write(const ModelState& x, SimTK::State& s) const;

  // The touchdown impact at the foot point and stance of s (written by
  // write); returns the kinetic energy it removed (J). A massless leg lands
  // without impact.
  virtual double touchDown(SimTK::State& s) const { return 0.0; }
  // The stage the ground reaction force needs realized.
  virtual SimTK::Stage groundReactionStage() const = 0;
  virtual Force2 groundReaction(const SimTK::State& s, double stance_hip_torque) const = 0;

 protected:
  explicit SimbodyModel(const LeggedModel& model);
  // The stance constraint of the hybrid state `to`, coming from `from`.
  virtual void writeConstraint(const HybridState& from, const HybridState& to, SimTK::State& s) const {}

  const LeggedModel& model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;

 private:
  SimTK::Measure::Variable phase_;
  SimTK::Measure::Variable foot_x_;
  SimTK::Measure::Variable rest_length_;
  SimTK::Measure::Variable vpp_angle_;
};

class SimbodyTslip : public SimbodyModel {
 public:
  explicit SimbodyTslip(const TslipModel& model);
  const TslipModel& tslip() const { return tslip_; }
  const SimTK::MobilizedBody::Planar& trunk() const { return trunk_; }
  // The hip as a station of the trunk body (body frame, m).
  SimTK::Vec3 hipStation() const { return SimTK::Vec3(-tslip_.params().trunk.hip_to_com, 0, 0); }
  SimTK::Stage groundReactionStage() const override { return SimTK::Stage::Velocity; }
  Force2 groundReaction(const SimTK::State& s, double stance_hip_torque) const override;

 private:
  const TslipModel& tslip_;
  SimTK::MobilizedBody::Planar trunk_;
};

class SimbodyXtslip : public SimbodyModel {
 public:
  explicit SimbodyXtslip(const XtslipModel& model);
  const XtslipModel& xtslip() const { return xtslip_; }
  const SimTK::MobilizedBody::Planar& trunk() const { return trunk_; }
  const SimTK::MobilizedBody::Pin& leg() const { return leg_; }
  // The leg CoM as a station of the leg body (m).
  SimTK::Vec3 legComStation() const { return SimTK::Vec3(-xtslip_.params().leg.hip_to_com, 0, 0); }
  double touchDown(SimTK::State& s) const override;
  SimTK::Stage groundReactionStage() const override { return SimTK::Stage::Acceleration; }
  Force2 groundReaction(const SimTK::State& s, double) const override;

 protected:
  void writeConstraint(const HybridState& from, const HybridState& to, SimTK::State& s) const override;

 private:
  const XtslipModel& xtslip_;
  SimTK::MobilizedBody::Planar trunk_;
  SimTK::MobilizedBody::Pin leg_;
  SimTK::Constraint::SphereOnPlaneContact contact_;
};

// The equations of a SimbodyModel: each evaluation writes the plain state
// into a Simbody State and realizes it. The State remembers what it holds,
// so a second evaluation at the same point (a witness after the derivative
// there) realizes nothing again.
class SimbodyDynamics : public ModelDynamics {
 public:
  explicit SimbodyDynamics(SimbodyModel& bodies) : bodies_(bodies) {}
  // Completes the system once every force element and event handler is in
  // it; before any evaluation.
  void realizeTopology();
  // The system's default State, realized to Model.
  const SimTK::State& defaultState() const { return default_state_; }

  int coordinates() const override { return bodies_.model().coordinates(); }
  void derivatives(const ModelState& x, double* qdot, double* udot) override;
  Force2 groundReaction(const ModelState& x, double stance_hip_torque) override;
  double touchDown(ModelState& x) override;
  bool project(ModelState& x, double tolerance) override;
  // A fresh State for a run: the default state with x written into it.
  void start(const ModelState& x);

  // While a Binding lives, the evaluations use the State a Simbody event
  // handler was called with (Simbody's TimeStepper owns it, realized to the
  // handler's stage), for the state read from it: a handler's witness or
  // touchdown then needs no second State, and no realize from inside one
  // of Simbody's own. Bindings nest (a handler's realize evaluates the
  // witnesses): each restores the one before.
  class Binding {
   public:
    Binding(SimbodyDynamics& dynamics, const SimTK::State& s);
    Binding(SimbodyDynamics& dynamics, SimTK::State& s);
    ~Binding();
    Binding(const Binding&) = delete;
    Binding& operator=(const Binding&) = delete;

   private:
    SimbodyDynamics& dynamics_;
    const SimTK::State* view_;
    SimTK::State* target_;
    ModelState held_;
  };

 private:
  // The State holding x, realized to stage; writable for touchDown and
  // project.
  const SimTK::State& loaded(const ModelState& x, SimTK::Stage stage);
  SimTK::State& writable(const ModelState& x, SimTK::Stage stage);
  bool holds(const ModelState& x) const;

  SimbodyModel& bodies_;
  SimTK::State default_state_, own_;
  const SimTK::State* view_ = &own_;  // the State evaluated
  SimTK::State* target_ = &own_;      // the same, when it may be written; null for a const Binding
  ModelState held_;                   // what *view_ holds
};

}  // namespace vppsim
