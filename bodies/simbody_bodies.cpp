// The Simbody systems of the hopper models and their dynamics; see
// simbody_bodies.h. Touchdown impact [P1] 2.1.2.
#include "bodies/simbody_bodies.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vppsim {

SimbodyModel::SimbodyModel(const LeggedModel& model)
    : model_(model),
      matter_(system_),
      forces_(system_),
      phase_(matter_, SimTK::Stage::Dynamics, static_cast<double>(Phase::FlightDescent)),
      foot_x_(matter_, SimTK::Stage::Dynamics, 0.0),
      rest_length_(matter_, SimTK::Stage::Dynamics, model.params().leg.rest_length),
      vpp_angle_(matter_, SimTK::Stage::Dynamics, 0.0) {
  SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, model.params().gravity);
  system_.setUseUniformBackground(true);
}

std::unique_ptr<SimbodyModel> SimbodyModel::build(const LeggedModel& model) {
  if (const auto* tslip = dynamic_cast<const TslipModel*>(&model))
    return std::make_unique<SimbodyTslip>(*tslip);
  return std::make_unique<SimbodyXtslip>(dynamic_cast<const XtslipModel&>(model));
}

HybridState SimbodyModel::hybrid(const SimTK::State& s) const {
  HybridState h;
  h.phase = static_cast<Phase>(static_cast<int>(phase_.getValue(s)));
  h.foot_x = foot_x_.getValue(s);
  h.rest_length = rest_length_.getValue(s);
  h.vpp_angle = vpp_angle_.getValue(s);
  return h;
}

ModelState SimbodyModel::read(const SimTK::State& s) const {
  ModelState x;
  x.t = s.getTime();
  const SimTK::Vector& q = s.getQ();
  const SimTK::Vector& u = s.getU();
  for (int i = 0; i < q.size(); ++i) x.q[i] = q[i];
  for (int i = 0; i < u.size(); ++i) x.u[i] = u[i];
  x.hybrid = hybrid(s);
  return x;
}

void SimbodyModel::write(const ModelState& x, SimTK::State& s) const {
  s.updTime() = x.t;
  SimTK::Vector& q = s.updQ();
  for (int i = 0; i < q.size(); ++i) q[i] = x.q[i];
  SimTK::Vector& u = s.updU();
  for (int i = 0; i < u.size(); ++i) u[i] = x.u[i];
  const HybridState from = hybrid(s);
  if (from == x.hybrid) return;
  // Each setValue invalidates the Dynamics stage: only what changed.
  if (from.phase != x.hybrid.phase) phase_.setValue(s, static_cast<double>(x.hybrid.phase));
  if (from.foot_x != x.hybrid.foot_x) foot_x_.setValue(s, x.hybrid.foot_x);
  if (from.rest_length != x.hybrid.rest_length) rest_length_.setValue(s, x.hybrid.rest_length);
  if (from.vpp_angle != x.hybrid.vpp_angle) vpp_angle_.setValue(s, x.hybrid.vpp_angle);
  writeConstraint(from, x.hybrid, s);
}

SimbodyTslip::SimbodyTslip(const TslipModel& model) : SimbodyModel(model), tslip_(model) {
  // Body frame origin at the trunk CoM, x axis along the trunk (hip -> CoM).
  const TrunkParams& trunk = model.params().trunk;
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(trunk.mass, SimTK::Vec3(0), SimTK::Inertia(trunk.inertia)));
  trunk_ = SimTK::MobilizedBody::Planar(matter_.Ground(), SimTK::Transform(), body, SimTK::Transform());
}

Force2 SimbodyTslip::groundReaction(const SimTK::State& s, double stance_hip_torque) const {
  return tslip_.groundReaction(read(s), stance_hip_torque);
}

SimbodyXtslip::SimbodyXtslip(const XtslipModel& model) : SimbodyModel(model), xtslip_(model) {
  const ModelParams& p = model.params();
  const SimTK::Body::Rigid trunk_body(
      SimTK::MassProperties(p.trunk.mass, SimTK::Vec3(0), SimTK::Inertia(p.trunk.inertia)));
  trunk_ = SimTK::MobilizedBody::Planar(matter_.Ground(), SimTK::Transform(), trunk_body, SimTK::Transform());
  const SimTK::Vec3 leg_com = legComStation();
  const SimTK::Body::Rigid leg_body(SimTK::MassProperties(
      p.leg.mass, leg_com, SimTK::Inertia(p.leg.inertia).shiftFromMassCenter(leg_com, p.leg.mass)));
  leg_ = SimTK::MobilizedBody::Pin(trunk_, SimTK::Transform(SimTK::Vec3(-p.trunk.hip_to_com, 0, 0)), leg_body,
                                   SimTK::Transform());
  // The plane through the leg axis: frame P on the leg with Pz = leg y
  // (normal to the axis in the sagittal plane), Px = leg x (the axis).
  // Simbody's sphere needs a radius r > 0; the plane shifted by -r along
  // its normal puts the sphere's centre, the foot point, exactly on the
  // axis. The contact force acts at the sphere's bottom, r from the foot
  // along the force's own line, so its moment is the same.
  constexpr double r = 0.1;
  const SimTK::Rotation plane_axes(SimTK::UnitVec3(0, 1, 0), SimTK::ZAxis, SimTK::Vec3(1, 0, 0),
                                   SimTK::XAxis);
  contact_ =
      SimTK::Constraint::SphereOnPlaneContact(leg_, SimTK::Transform(plane_axes, SimTK::Vec3(0, -r, 0)),
                                              matter_.updGround(), SimTK::Vec3(0), r, false);
  contact_.setDisabledByDefault(true);
}

void SimbodyXtslip::writeConstraint(const HybridState& from, const HybridState& to, SimTK::State& s) const {
  if (!inStance(to.phase)) {
    if (!contact_.isDisabled(s)) contact_.disable(s);
    return;
  }
  if (!inStance(from.phase) || from.foot_x != to.foot_x)
    contact_.setSphereCenter(s, SimTK::Vec3(to.foot_x, 0, 0));
  if (contact_.isDisabled(s)) contact_.enable(s);
}

double SimbodyXtslip::touchDown(SimTK::State& s) const {
  // The impulse operators read the articulated-body inertias of Dynamics.
  system_.realize(s, SimTK::Stage::Dynamics);
  const double before = xtslip_.kineticEnergy(read(s));
  // The impulse that removes the constraint's velocity error G u-.
  SimTK::Vector verr, impulse, f, du;
  matter_.multiplyByG(s, s.getU(), verr);
  matter_.solveForConstraintImpulses(s, -verr, impulse);
  matter_.multiplyByGTranspose(s, impulse, f);
  matter_.multiplyByMInv(s, f, du);
  s.updU() += du;
  system_.realize(s, SimTK::Stage::Velocity);
  return before - xtslip_.kineticEnergy(read(s));
}

Force2 SimbodyXtslip::groundReaction(const SimTK::State& s, double) const {
  // Newton for the whole body: GRF = m_t a_t + m_l a_l + m g e_y.
  const SimTK::Vec3 at = trunk_.getBodyOriginAcceleration(s);
  const SimTK::Vec3 al = leg_.findStationAccelerationInGround(s, legComStation());
  const ModelParams& p = xtslip_.params();
  const double mt = p.trunk.mass, ml = p.leg.mass;
  return {mt * at[0] + ml * al[0], mt * at[1] + ml * al[1] + p.totalMass() * p.gravity};
}

void SimbodyDynamics::realizeTopology() {
  default_state_ = bodies_.system().realizeTopology();
  bodies_.system().realizeModel(default_state_);
  // The plain state's q and u are the State's own, in mobilizer order.
  if (default_state_.getNQ() != coordinates() || default_state_.getNU() != coordinates())
    throw std::logic_error("the Simbody system must have exactly the model's coordinates");
  own_ = default_state_;
  held_ = bodies_.read(own_);
}

void SimbodyDynamics::start(const ModelState& x) {
  own_ = default_state_;
  bodies_.write(x, own_);
  held_ = x;
}

bool SimbodyDynamics::holds(const ModelState& x) const {
  return x.t == held_.t && x.q == held_.q && x.u == held_.u && x.hybrid == held_.hybrid;
}

const SimTK::State& SimbodyDynamics::loaded(const ModelState& x, SimTK::Stage stage) {
  if (!holds(x)) {
    if (!target_) throw std::logic_error("SimbodyDynamics: a handler's const State cannot take a new state");
    bodies_.write(x, *target_);
    held_ = x;
  } else if (view_ != &own_) {
    // A bound State as Simbody handed it to a handler, realized to the
    // handler's stage; a witness may be evaluated from inside Simbody's own
    // realize of it, which must not be entered again.
    return *view_;
  }
  bodies_.system().realize(*view_, stage);
  return *view_;
}

SimTK::State& SimbodyDynamics::writable(const ModelState& x, SimTK::Stage stage) {
  if (!target_) throw std::logic_error("SimbodyDynamics: a handler's const State cannot be changed");
  loaded(x, stage);
  return *target_;
}

void SimbodyDynamics::derivatives(const ModelState& x, double* qdot, double* udot) {
  const SimTK::State& s = loaded(x, SimTK::Stage::Acceleration);
  const SimTK::Vector& sq = s.getQDot();
  const SimTK::Vector& su = s.getUDot();
  for (int i = 0; i < sq.size(); ++i) qdot[i] = sq[i];
  for (int i = 0; i < su.size(); ++i) udot[i] = su[i];
}

Force2 SimbodyDynamics::groundReaction(const ModelState& x, double stance_hip_torque) {
  return bodies_.groundReaction(loaded(x, bodies_.groundReactionStage()), stance_hip_torque);
}

double SimbodyDynamics::touchDown(ModelState& x) {
  SimTK::State& s = writable(x, SimTK::Stage::Instance);
  const double lost = bodies_.touchDown(s);
  x = bodies_.read(s);
  held_ = x;
  return lost;
}

bool SimbodyDynamics::project(ModelState& x, double tolerance) {
  SimTK::State& s = writable(x, SimTK::Stage::Instance);
  if (s.getNQErr() == 0) return false;
  bodies_.system().realize(s, SimTK::Stage::Velocity);
  double worst = 0;
  for (int i = 0; i < s.getNQErr(); ++i) worst = std::max(worst, std::fabs(s.getQErr()[i]));
  for (int i = 0; i < s.getNUErr(); ++i) worst = std::max(worst, std::fabs(s.getUErr()[i]));
  if (worst <= tolerance) return false;
  bodies_.system().project(s, tolerance);
  x = bodies_.read(s);
  held_ = x;
  return true;
}

SimbodyDynamics::Binding::Binding(SimbodyDynamics& dynamics, const SimTK::State& s)
    : dynamics_(dynamics), view_(dynamics.view_), target_(dynamics.target_), held_(dynamics.held_) {
  dynamics_.view_ = &s;
  dynamics_.target_ = nullptr;
  dynamics_.held_ = dynamics_.bodies_.read(s);
}

SimbodyDynamics::Binding::Binding(SimbodyDynamics& dynamics, SimTK::State& s)
    : dynamics_(dynamics), view_(dynamics.view_), target_(dynamics.target_), held_(dynamics.held_) {
  dynamics_.view_ = &s;
  dynamics_.target_ = &s;
  dynamics_.held_ = dynamics_.bodies_.read(s);
}

SimbodyDynamics::Binding::~Binding() {
  dynamics_.view_ = view_;
  dynamics_.target_ = target_;
  dynamics_.held_ = held_;
}

}  // namespace vppsim
