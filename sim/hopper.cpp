// Assembly of model, forces, laws and events, and the run loop; see hopper.h.
#include "sim/hopper.h"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "bodies/tslip_model.h"
#include "bodies/xtslip_model.h"
#include "forces/tslip_forces.h"
#include "forces/xtslip_forces.h"

namespace vppsim {
namespace {
// Whether every coordinate and speed of s is finite.
bool stateIsFinite(const SimTK::State& s) {
  for (int i = 0; i < s.getNY(); ++i)
    if (!std::isfinite(s.getY()[i])) return false;
  return true;
}

// A number for a reason, as short as it prints ("1e-08").
std::string shortNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The outcome of a run whose control law threw LawFailure in state s:
// non_finite when the state itself is no longer finite (the law only saw it
// first), law_failure with the law's message otherwise.
void endByLawFailure(RunResult& result, const SimTK::State& s, const std::string& message) {
  result.outcome = stateIsFinite(s) ? Outcome::LawFailure : Outcome::NonFinite;
  result.reason = message + " (near t = " + shortNumber(s.getTime()) + " s)";
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


const LawEntry& lawFor(Slot slot, const ControlSelection& control) {
  const auto it = control.find(slot);
  const std::string name = it == control.end() ? defaultLawName(slot) : it->second.name;
  const LawEntry* entry = findLaw(slot, name);
  if (!entry)
    throw std::invalid_argument(std::string("unknown ") + slotName(slot) + " law '" + name +
                                "'; registered: " + lawNames(slot));
  return *entry;
}

// The law's parameters: the selection's values over the declared defaults.
ParamValues paramsFor(const LawEntry& entry, Slot slot, const ControlSelection& control) {
  ParamValues values;
  for (const auto& spec : entry.params)
    if (!spec.list) values[spec.name] = spec.default_value;
  const auto it = control.find(slot);
  if (it != control.end()) {
    for (const auto& [name, value] : it->second.params) values[name] = value;
    values.lists = it->second.params.lists;
  }
  for (const auto& spec : entry.params) {
    const auto bad = [&](double v) {
      throw std::invalid_argument("<" + entry.name + "> " + spec.name + ": must be in " + spec.rangeText() +
                                  ", got " + formatValue(spec, v));
    };
    const bool absent = spec.optional && std::isnan(values[spec.name]);
    if (!spec.list && !absent && !spec.inRange(values[spec.name])) bad(values[spec.name]);
    for (double v : values.list(spec.name))
      if (!spec.inRange(v)) bad(v);
  }
  return values;
}

// The entry's law into its place in the control set: the factory's type is the slot.
void buildLaw(ControlSet& set, const LawEntry& entry, const ParamValues& values, const LawContext& context) {
  struct Into {
    ControlSet& set;
    const ParamValues& values;
    const LawContext& context;
    void operator()(const Factory<LegPlacementLaw>& f) const { set.leg_placement = f(values, context); }
    void operator()(const Factory<HipTorqueLaw>& f) const { set.hip_torque = f(values, context); }
    void operator()(const Factory<VppAdaptationLaw>& f) const { set.vpp_adaptation = f(values, context); }
    void operator()(const Factory<HeightLaw>& f) const { set.height = f(values, context); }
    void operator()(const Factory<FlightHipLaw>& f) const { set.flight_hip = f(values, context); }
  };
  std::visit(Into{set, values, context}, entry.make);
}

// A trajectory sample goes to the run's sink when it has one, else into the result.
void keepSample(RunResult& result, const TrajectorySample& sample, const RunSettings& settings) {
  ++result.trajectory_samples;
  if (settings.trajectory_sink)
    settings.trajectory_sink(sample);
  else
    result.trajectory.push_back(sample);
}
}  // namespace

Hopper::Hopper(const ModelParams& params, const ControlSelection& selection) {
  if (params.type == ModelType::Tslip)
    model_ = std::make_unique<TslipModel>(params);
  else
    model_ = std::make_unique<XtslipModel>(params);
  const LawContext context{model_->params()};
  for (Slot slot : allSlots()) {
    const LawEntry& entry = lawFor(slot, selection);
    const ParamValues values = paramsFor(entry, slot, selection);
    buildLaw(control_, entry, values, context);
    if (entry.nominal_vpp_angle)
      if (const std::optional<double> gamma = entry.nominal_vpp_angle(values)) nominal_gamma_ = *gamma;
  }
  if (auto* tslip = dynamic_cast<TslipModel*>(model_.get())) {
    SimTK::Force::Custom(model_->forces(), new LegSpringForce(*tslip));
    SimTK::Force::Custom(model_->forces(), new HipActuatorForce(*tslip, *control_.hip_torque));
  } else {
    const auto& xtslip = static_cast<const XtslipModel&>(*model_);
    SimTK::Force::Custom(model_->forces(), new XtslipLegSpring(xtslip));
    SimTK::Force::Custom(
        model_->forces(),
        new XtslipHipActuator(xtslip, *control_.hip_torque, *control_.leg_placement, *control_.flight_hip));
  }
  context_.reset(new HopContext{*model_, control_, nominal_gamma_, {}});
  handlers_ = addHopEvents(*model_, *context_);
  default_state_ = model_->system().realizeTopology();
  model_->system().realizeModel(default_state_);
  // TslipModel reads the trunk's q and u as the State's own (one mobilizer).
  if (params.type == ModelType::Tslip && (default_state_.getNQ() != 3 || default_state_.getNU() != 3))
    throw std::logic_error("TSLIP system must have exactly the trunk's 3 q and 3 u");
  stepper_ = std::make_unique<EventStepper>(model_->system(), handlers_);
}

TrajectorySample Hopper::sample(const SimTK::State& s) const {
  const LeggedModel& m = *model_;
  TrajectorySample out{};
  out.t = s.getTime();
  out.phase = m.phase(s);
  out.x = m.comX(s);
  out.y = m.comY(s);
  out.phi = m.trunkAngle(s);
  out.vx = m.comVx(s);
  out.vy = m.comVy(s);
  out.phidot = m.trunkRate(s);
  out.rest_length = m.restLength(s);
  out.vpp_angle = m.vppAngle(s);
  out.energy = m.mechanicalEnergy(s);
  if (inStance(out.phase)) {
    const StanceLeg leg = m.stanceLeg(s);
    out.leg_length = leg.length;
    out.leg_angle = leg.angle;
    out.leg_force = m.legForce(leg, out.rest_length);
    out.hip_torque = stanceHipTorque(m, *control_.hip_torque, s);
    m.system().realize(s, m.groundReactionStage());
    const Force2 grf = m.groundReaction(s, out.hip_torque);
    out.grf_x = grf.x;
    out.grf_y = grf.y;
    out.foot_x = m.footX(s);
  } else {
    const Direction2 d = flightFootDirection(*context_, s);
    const Signals flight = m.readSignals(s, d.x, d.y);
    out.leg_length = flight.leg_length;
    out.leg_angle = flight.leg_angle;
    out.foot_x = flight.foot_x;
    if (const auto* xtslip = dynamic_cast<const XtslipModel*>(&m))
      out.hip_torque = flightHipTorque(*xtslip, *control_.leg_placement, *control_.flight_hip, s);
  }
  return out;
}

RunResult Hopper::run(const ApexState& initial, const RunSettings& settings) {
  SimTK::State s = default_state_;
  HopLog& log = context_->log;
  startRun(s, initial, settings);

  RunResult result;
  // on_apex learns of hops by looking at the log after every step of vppsim's
  // integrator (or at the trajectory samples of Simbody's), so the event
  // handlers and the steps are the same with it or without.
  std::size_t apexes_reported = 1;  // log.apexes[0] is the initial apex
  const std::function<void()> report_apexes = [&] {
    if (!settings.on_apex) return;
    while (apexes_reported < log.apexes.size()) settings.on_apex(log.apexes[apexes_reported++]);
  };
  if (!initialFailure(s, result)) {
    if (settings.integrator == Integrator::Dop853 || settings.integrator == Integrator::Dopri5)
      runWithEventStepper(s, settings, report_apexes, result);
    else
      runWithSimbody(s, settings, report_apexes, result);
  }
  if (result.outcome == Outcome::TimeLimit)
    result.reason = "max_time " + shortNumber(settings.max_time) + " s reached after " +
                    std::to_string(log.hops_done) + " of " + std::to_string(settings.hops) + " hops, in " +
                    phaseName(model_->phase(s));
  if (result.reason.empty()) result.reason = log.reason;
  report_apexes();
  result.apexes = log.apexes;
  result.events = log.events;
  return result;
}

void Hopper::startRun(SimTK::State& s, const ApexState& initial, const RunSettings& settings) {
  HopLog& log = context_->log;
  log.reset(settings.hops);
  const double gamma0 = std::isnan(settings.initial_vpp_angle)
                            ? control_.vpp_adaptation->vppAngleAtApex(initial, nominal_gamma_)
                            : settings.initial_vpp_angle;
  model_->setApex(s, initial, gamma0);
  log.apexes.push_back({0, 0.0, initial, gamma0, kNaN, kNaN});
}

bool Hopper::initialFailure(const SimTK::State& s, RunResult& result) const {
  const Direction2 d = flightFootDirection(*context_, s);
  if (fallMargin(*model_, s) <= 0.0) {
    result.outcome = Outcome::Fell;
    result.reason = "the initial apex is already fallen: trunk horizontal or hip on the ground";
    return true;
  }
  if (model_->flightFoot(s, d.x, d.y).y <= 0.0) {
    result.outcome = Outcome::NoTouchdown;
    result.reason = "at the initial apex the leg placement puts the foot below the ground";
    return true;
  }
  return false;
}

void Hopper::runWithEventStepper(SimTK::State& s, const RunSettings& settings,
                                 const std::function<void()>& report_apexes, RunResult& result) {
  StepperSettings ss;
  ss.method = settings.integrator == Integrator::Dop853 ? RkMethod::Dop853 : RkMethod::Dopri5;
  ss.accuracy = settings.accuracy;
  ss.t_end = settings.max_time;
  ss.max_steps_per_phase = settings.max_steps_per_phase;
  const bool trajectory = settings.trajectory_interval > 0;
  ss.sample_interval = trajectory ? settings.trajectory_interval : 0.0;
  if (settings.on_apex) ss.after_step = report_apexes;
  EventStepper::Sampler sampler;
  if (trajectory)
    sampler = [&](const SimTK::State& st) {
      keepSample(result, sample(st), settings);
      if (settings.observer) settings.observer(st);
    };
  StepperStop stop;
  std::string simbody_error, law_error;
  try {
    stop = stepper_->run(s, ss, sampler);
  } catch (const LawFailure& e) {
    // A law that cannot compute its output here ends this run as an
    // outcome (a non-finite state is named as such), like Simbody below.
    law_error = e.what();
    stop = StepperStop::Terminated;
  } catch (const SimTK::Exception::Base& e) {
    // Simbody refuses states it cannot evaluate (a NaN in an inertia, a
    // singular configuration): that ends this run, never the program or
    // the sweep around it. Our own logic errors are not caught here.
    simbody_error = e.getMessageText();
    stop = stateIsFinite(s) ? StepperStop::StepSizeTooSmall : StepperStop::NonFinite;
  }
  result.stats = stepper_->stats();
  result.t_end = s.getTime();
  outcomeOfStop(stop, s, settings, result);
  if (!simbody_error.empty()) result.reason += "; Simbody: " + simbody_error;
  if (!law_error.empty()) endByLawFailure(result, s, law_error);
}

void Hopper::outcomeOfStop(StepperStop stop, const SimTK::State& s, const RunSettings& settings,
                           RunResult& result) const {
  const HopLog& log = context_->log;
  switch (stop) {
    case StepperStop::Terminated:
      result.outcome = log.outcome;
      break;
    case StepperStop::TimeLimit:
      result.outcome = Outcome::TimeLimit;
      break;
    case StepperStop::StepSizeTooSmall:
      result.outcome = Outcome::IntegratorFailure;
      result.reason = "step size fell below " + shortNumber(minStepSize(s.getTime())) +
                      " s at t = " + shortNumber(s.getTime()) + " s";
      break;
    case StepperStop::TooManySteps:
      result.outcome = Outcome::IntegratorFailure;
      result.reason = "more than " + std::to_string(settings.max_steps_per_phase) +
                      " integration steps in the " + phaseName(model_->phase(s)) + " of hop " +
                      std::to_string(log.hops_done + 1) + " (t = " + shortNumber(s.getTime()) +
                      " s): the dynamics are too stiff for accuracy " + shortNumber(settings.accuracy) +
                      " (a very small mass or inertia?)";
      break;
    case StepperStop::NonFinite:
      result.outcome = Outcome::NonFinite;
      result.reason = "the state became NaN or infinite near t = " + shortNumber(s.getTime()) + " s";
      break;
  }
}

void Hopper::runWithSimbody(SimTK::State& s, const RunSettings& settings,
                            const std::function<void()>& report_apexes, RunResult& result) {
  RunResult stepped;
  try {
    stepped = runWithTimeStepper(s, settings, report_apexes);
  } catch (const LawFailure& e) {
    stepped.t_end = s.getTime();
    endByLawFailure(stepped, s, e.what());
  }
  result.outcome = stepped.outcome;
  result.reason = stepped.reason;
  result.trajectory = stepped.trajectory;
  result.trajectory_samples = stepped.trajectory_samples;
  result.t_end = stepped.t_end;
  result.stats = stepped.stats;
}

RunResult Hopper::runWithTimeStepper(SimTK::State& s, const RunSettings& settings,
                                     const std::function<void()>& report_apexes) {
  std::unique_ptr<SimTK::Integrator> integ;
  if (settings.integrator == Integrator::SimbodyMerson)
    integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(model_->system());
  else
    integ = std::make_unique<SimTK::CPodesIntegrator>(model_->system(), SimTK::CPodes::Adams,
                                                      SimTK::CPodes::Functional);
  integ->setAccuracy(settings.accuracy);
  SimTK::TimeStepper stepper(model_->system(), *integ);
  stepper.initialize(s);
  RunResult result;
  const double interval = settings.trajectory_interval;
  if (interval > 0) keepSample(result, sample(stepper.getState()), settings);
  for (long k = 1;; ++k) {
    const double target = interval > 0 ? std::min(settings.max_time, k * interval) : settings.max_time;
    const SimTK::Integrator::SuccessfulStepStatus status = stepper.stepTo(target);
    if (interval > 0) keepSample(result, sample(stepper.getState()), settings);
    report_apexes();
    if (status == SimTK::Integrator::EndOfSimulation) {
      result.outcome = context_->log.outcome;
      break;
    }
    if (stepper.getTime() >= settings.max_time) {
      result.outcome = Outcome::TimeLimit;
      break;
    }
  }
  s = stepper.getState();
  result.t_end = s.getTime();
  result.stats.steps = integ->getNumStepsTaken();
  result.stats.realizations = integ->getNumRealizations();
  return result;
}

}  // namespace vppsim
