// Assembly of model, forces, laws and events, and the run loop; see hopper.h.
#include "sim/hopper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "bodies/tslip_model.h"
#include "bodies/xtslip_model.h"
#include "events/simbody_hop_events.h"
#include "forces/hip_torque.h"
#include "forces/tslip_forces.h"
#include "forces/xtslip_forces.h"
#include "sim/native_dynamics.h"

namespace vppsim {
namespace {
// Whether every coordinate and speed of x is finite.
bool stateIsFinite(const ModelState& x) {
  for (int i = 0; i < kMaxCoordinates; ++i)
    if (!std::isfinite(x.q[i]) || !std::isfinite(x.u[i])) return false;
  return true;
}

// A number for a reason, as short as it prints ("1e-08").
std::string shortNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The outcome of a run whose control law threw LawFailure in state x:
// non_finite when the state itself is no longer finite (the law only saw it
// first), law_failure with the law's message otherwise.
void endByLawFailure(RunResult& result, const ModelState& x, const std::string& message) {
  result.outcome = stateIsFinite(x) ? Outcome::LawFailure : Outcome::NonFinite;
  result.reason = message + " (near t = " + shortNumber(x.t) + " s)";
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The hops and the events per hop (touchdown, maximum compression,
// takeoff, apex) the log makes room for at the start of a run.
constexpr int kReservedHops = 10000;
constexpr std::size_t kEventsPerHop = 4;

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

// The Simbody engine of a hopper: the model's bodies with the force elements
// and the hop events as Simbody handlers (for TimeStepper), in that order.
struct Hopper::SimbodyEngine {
  std::unique_ptr<SimbodyModel> bodies;
  std::unique_ptr<SimbodyDynamics> dynamics;
  std::vector<WitnessedEvent*> handlers;  // owned by the system
  SimbodyEngine(const LeggedModel& model, const ControlSet& control, HopContext& context)
      : bodies(SimbodyModel::build(model)), dynamics(std::make_unique<SimbodyDynamics>(*bodies)) {
    if (auto* tslip = dynamic_cast<SimbodyTslip*>(bodies.get())) {
      SimTK::Force::Custom(tslip->forces(), new LegSpringForce(*tslip));
      SimTK::Force::Custom(tslip->forces(), new HipActuatorForce(*tslip, *control.hip_torque));
    } else {
      auto& xtslip = static_cast<SimbodyXtslip&>(*bodies);
      SimTK::Force::Custom(xtslip.forces(), new XtslipLegSpring(xtslip));
      SimTK::Force::Custom(
          xtslip.forces(),
          new XtslipHipActuator(xtslip, *control.hip_torque, *control.leg_placement, *control.flight_hip));
    }
    handlers = addSimbodyHopEvents(*bodies, *dynamics, context);
    dynamics->realizeTopology();
  }
};

Hopper::Hopper(const ModelParams& params, const ControlSelection& selection)
    : model_(params.type == ModelType::Tslip ? std::unique_ptr<LeggedModel>(new TslipModel(params))
                                             : std::unique_ptr<LeggedModel>(new XtslipModel(params))),
      reader_(*model_, control_),
      context_(new HopContext{*model_, control_, 0.0, nullptr, &reader_, {}}),
      system_(*context_),
      stepper_(system_) {
  const LawContext context{model_->params()};
  for (Slot slot : allSlots()) {
    const LawEntry& entry = lawFor(slot, selection);
    const ParamValues values = paramsFor(entry, slot, selection);
    buildLaw(control_, entry, values, context);
    if (entry.nominal_vpp_angle)
      if (const std::optional<double> gamma = entry.nominal_vpp_angle(values)) nominal_gamma_ = *gamma;
  }
  context_->nominal_gamma = nominal_gamma_;
}

Hopper::~Hopper() = default;

Hopper::SimbodyEngine& Hopper::simbody() {
  if (!simbody_) simbody_ = std::make_unique<SimbodyEngine>(*model_, control_, *context_);
  return *simbody_;
}

ModelDynamics& Hopper::dynamics(Engine engine) {
  if (engine == Engine::Simbody) return *simbody().dynamics;
  if (!native_) native_ = makeNativeDynamics(*model_, reader_);
  return *native_;
}

TrajectorySample Hopper::sample(const ModelState& x, ModelDynamics& dynamics) const {
  const LeggedModel& m = *model_;
  TrajectorySample out{};
  out.t = x.t;
  out.phase = x.hybrid.phase;
  out.x = m.comX(x);
  out.y = m.comY(x);
  out.phi = m.trunkAngle(x);
  out.vx = m.comVx(x);
  out.vy = m.comVy(x);
  out.phidot = m.trunkRate(x);
  out.rest_length = x.hybrid.rest_length;
  out.vpp_angle = x.hybrid.vpp_angle;
  out.energy = m.mechanicalEnergy(x);
  if (inStance(out.phase)) {
    const StanceLeg leg = m.stanceLeg(x);
    out.leg_length = leg.length;
    out.leg_angle = leg.angle;
    out.leg_force = m.legForce(leg, out.rest_length);
    out.hip_torque = stanceHipTorque(m, *control_.hip_torque, x);
    const Force2 grf = dynamics.groundReaction(x, out.hip_torque);
    out.grf_x = grf.x;
    out.grf_y = grf.y;
    out.foot_x = x.hybrid.foot_x;
  } else {
    const Direction2 d = flightFootDirection(*context_, x);
    const Signals flight = m.readSignals(x, d.x, d.y);
    out.leg_length = flight.leg_length;
    out.leg_angle = flight.leg_angle;
    out.foot_x = flight.foot_x;
    if (const auto* xtslip = dynamic_cast<const XtslipModel*>(&m))
      out.hip_torque = flightHipTorque(*xtslip, *control_.leg_placement, *control_.flight_hip, x);
  }
  return out;
}

RunResult Hopper::run(const ApexState& initial, const RunSettings& settings) {
  const bool own_integrator =
      settings.integrator == Integrator::Dop853 || settings.integrator == Integrator::Dopri5;
  if (!own_integrator && settings.engine != Engine::Simbody)
    throw std::invalid_argument(std::string("integrator ") + integratorName(settings.integrator) +
                                " needs engine simbody, got " + engineName(settings.engine));
  ModelDynamics& engine = dynamics(settings.engine);
  context_->dynamics = &engine;
  HopLog& log = context_->log;
  const ModelState start = startRun(initial, settings);

  RunResult result;
  // on_apex learns of hops by looking at the log after every step of vppsim's
  // integrator (or at the trajectory samples of Simbody's), so the event
  // handlers and the steps are the same with it or without.
  std::size_t apexes_reported = 1;  // log.apexes[0] is the initial apex
  const std::function<void()> report_apexes = [&] {
    if (!settings.on_apex) return;
    while (apexes_reported < log.apexes.size()) settings.on_apex(log.apexes[apexes_reported++]);
  };
  ModelState end = start;
  if (!initialFailure(start, result)) {
    if (own_integrator)
      end = runWithEventStepper(start, engine, settings, report_apexes, result);
    else
      end = runWithSimbody(start, settings, report_apexes, result);
  }
  if (result.outcome == Outcome::TimeLimit)
    result.reason = "max_time " + shortNumber(settings.max_time) + " s reached after " +
                    std::to_string(log.hops_done) + " of " + std::to_string(settings.hops) + " hops, in " +
                    phaseName(end.hybrid.phase);
  if (result.reason.empty()) result.reason = log.reason;
  report_apexes();
  result.apexes = log.apexes;
  result.events = log.events;
  return result;
}

ModelState Hopper::startRun(const ApexState& initial, const RunSettings& settings) {
  HopLog& log = context_->log;
  log.reset(settings.hops);
  reader_.forget();  // the laws start the run afresh
  // The log's room for the hops asked (up to a bound, for runs of a million
  // hops): a growing vector would allocate in the middle of a run, which
  // the native engine's hops never do otherwise.
  const std::size_t hops = static_cast<std::size_t>(std::clamp(settings.hops, 1, kReservedHops));
  log.apexes.reserve(hops + 1);
  log.events.reserve(kEventsPerHop * hops + kEventsPerHop);
  const double gamma0 = std::isnan(settings.initial_vpp_angle)
                            ? control_.vpp_adaptation->vppAngleAtApex(initial, nominal_gamma_)
                            : settings.initial_vpp_angle;
  const ModelState x = model_->atApex(initial, gamma0);
  log.apexes.push_back({0, 0.0, initial, gamma0, kNaN, kNaN});
  return x;
}

bool Hopper::initialFailure(const ModelState& x, RunResult& result) const {
  if (fallMargin(*model_, x) <= 0.0) {
    result.outcome = Outcome::Fell;
    result.reason = "the initial apex is already fallen: trunk horizontal or hip on the ground";
    return true;
  }
  if (footInFlight(*context_, x).y <= 0.0) {
    result.outcome = Outcome::NoTouchdown;
    result.reason = "at the initial apex the leg placement puts the foot below the ground";
    return true;
  }
  return false;
}

ModelState Hopper::runWithEventStepper(const ModelState& x, ModelDynamics& dynamics,
                                       const RunSettings& settings,
                                       const std::function<void()>& report_apexes, RunResult& result) {
  StepperSettings ss;
  ss.method = settings.integrator == Integrator::Dop853 ? RkMethod::Dop853 : RkMethod::Dopri5;
  ss.accuracy = settings.accuracy;
  ss.t_end = settings.max_time;
  ss.max_steps_per_phase = settings.max_steps_per_phase;
  const bool trajectory = settings.trajectory_interval > 0;
  ss.sample_interval = trajectory ? settings.trajectory_interval : 0.0;
  if (settings.on_apex) ss.after_step = report_apexes;
  if (auto* simbody = dynamic_cast<SimbodyDynamics*>(&dynamics)) simbody->start(x);
  system_.start(dynamics, x);
  system_.stateVector(x, y_);
  EventStepper::Sampler sampler;
  if (trajectory)
    sampler = [&](double t, const double* y) {
      const ModelState& at = system_.at(t, y);
      keepSample(result, sample(at, dynamics), settings);
      if (settings.observer) settings.observer(at);
    };
  StepperStop stop;
  std::string simbody_error, law_error;
  double t = x.t;
  try {
    stop = stepper_.run(t, y_, ss, sampler);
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
    stop = stateIsFinite(system_.last()) ? StepperStop::StepSizeTooSmall : StepperStop::NonFinite;
  }
  const ModelState& end = system_.last();
  result.stats = stepper_.stats();
  result.t_end = end.t;
  outcomeOfStop(stop, end, settings, result);
  if (!simbody_error.empty()) result.reason += "; Simbody: " + simbody_error;
  if (!law_error.empty()) endByLawFailure(result, end, law_error);
  return end;
}

void Hopper::outcomeOfStop(StepperStop stop, const ModelState& x, const RunSettings& settings,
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
      result.reason =
          "step size fell below " + shortNumber(minStepSize(x.t)) + " s at t = " + shortNumber(x.t) + " s";
      break;
    case StepperStop::TooManySteps:
      result.outcome = Outcome::IntegratorFailure;
      result.reason = "more than " + std::to_string(settings.max_steps_per_phase) +
                      " integration steps in the " + phaseName(x.hybrid.phase) + " of hop " +
                      std::to_string(log.hops_done + 1) + " (t = " + shortNumber(x.t) +
                      " s): the dynamics are too stiff for accuracy " + shortNumber(settings.accuracy) +
                      " (a very small mass or inertia?)";
      break;
    case StepperStop::NonFinite:
      result.outcome = Outcome::NonFinite;
      result.reason = "the state became NaN or infinite near t = " + shortNumber(x.t) + " s";
      break;
  }
}

ModelState Hopper::runWithSimbody(const ModelState& x, const RunSettings& settings,
                                  const std::function<void()>& report_apexes, RunResult& result) {
  SimbodyEngine& engine = simbody();
  SimTK::State s = engine.dynamics->defaultState();
  engine.bodies->write(x, s);
  RunResult stepped;
  try {
    stepped = runWithTimeStepper(s, settings, report_apexes);
  } catch (const LawFailure& e) {
    stepped.t_end = s.getTime();
    endByLawFailure(stepped, engine.bodies->read(s), e.what());
  }
  result.outcome = stepped.outcome;
  result.reason = stepped.reason;
  result.trajectory = stepped.trajectory;
  result.trajectory_samples = stepped.trajectory_samples;
  result.t_end = stepped.t_end;
  result.stats = stepped.stats;
  return engine.bodies->read(s);
}

RunResult Hopper::runWithTimeStepper(SimTK::State& s, const RunSettings& settings,
                                     const std::function<void()>& report_apexes) {
  SimbodyEngine& engine = simbody();
  const SimTK::MultibodySystem& system = engine.bodies->system();
  std::unique_ptr<SimTK::Integrator> integ;
  if (settings.integrator == Integrator::SimbodyMerson)
    integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  else
    integ =
        std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::Adams, SimTK::CPodes::Functional);
  integ->setAccuracy(settings.accuracy);
  // Simbody's TimeStepper reads the witnesses on every realize.
  struct ReadBySimbody {
    std::vector<WitnessedEvent*>& handlers;
    explicit ReadBySimbody(std::vector<WitnessedEvent*>& h) : handlers(h) {
      for (auto* e : handlers) e->readBySimbody(true);
    }
    ~ReadBySimbody() {
      for (auto* e : handlers) e->readBySimbody(false);
    }
  } read_by_simbody(engine.handlers);
  SimTK::TimeStepper stepper(system, *integ);
  stepper.initialize(s);
  RunResult result;
  const auto sampleNow = [&] {
    const SimTK::State& now = stepper.getState();
    const SimbodyDynamics::Binding bound(*engine.dynamics, now);
    keepSample(result, sample(engine.bodies->read(now), *engine.dynamics), settings);
  };
  const double interval = settings.trajectory_interval;
  if (interval > 0) sampleNow();
  for (long k = 1;; ++k) {
    const double target = interval > 0 ? std::min(settings.max_time, k * interval) : settings.max_time;
    const SimTK::Integrator::SuccessfulStepStatus status = stepper.stepTo(target);
    if (interval > 0) sampleNow();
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
