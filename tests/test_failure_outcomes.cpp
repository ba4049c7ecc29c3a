// Every way a run can end, provoked on purpose: each is a named outcome with
// its reason in summary.json and its own exit status (app/main.cpp), never a
// crash; in a sweep each is recorded at its grid point and the sweep goes on.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <Simbody.h>

#include "sim/event_stepper.h"
#include "simbody_stepper.h"
#include "sim/hopper.h"

namespace vppsim {
namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

// A TSLIP scenario ([P1] Table 1) with the given pieces substituted.
std::string scenario(const std::string& leg, const std::string& gravity, const std::string& hip,
                     const std::string& height, const std::string& apex, const std::string& simulate) {
  return "<scenario name=\"outcome\"><model type=\"tslip\"><trunk mass=\"80\" inertia=\"10.5\" "
         "hip_to_com=\"0.075\"/><leg rest_length=\"1\" relative_stiffness=\"20\" " +
         leg + "/>" + gravity +
         "</model><control><leg_placement><vbla mu=\"0.36\"/></leg_placement><hip_torque>" + hip +
         "</hip_torque><height>" + height + "</height></control><initial><apex height=\"1.125\" " + apex +
         "/></initial><simulate " + simulate + "/></scenario>";
}

struct Case {
  const char* name;
  std::string xml;
  int status;
  const char* outcome;
  const char* reason;  // a part of the reason
};

TEST(FailureOutcomes, EachEndingHasItsOutcomeReasonAndExitStatus) {
  const std::string vppc = "<vppc r_vpp=\"0.08\"/>",
                    dead_beat = "<rest_length_at_mlc apex_height=\"1.125\"/>";
  const Case cases[] = {
      {"completed", scenario("", "", vppc, dead_beat, "vx=\"0\"", "hops=\"3\""), 0, "completed", ""},
      // 1 s of simulated time is two hops.
      {"time_limit", scenario("", "", vppc, dead_beat, "vx=\"1\"", "hops=\"20\" max_time=\"1\""), 0,
       "time_limit", "max_time 1 s reached after"},
      // No posture control and a tilted trunk: it falls over.
      {"fell", scenario("", "", "<none/>", "<none/>", "vx=\"0.5\" trunk_angle=\"100deg\"", "hops=\"20\""), 3,
       "fell", "the trunk turned horizontal"},
      // Almost no gravity: the flight from the apex would last 10 s.
      {"no_touchdown", scenario("", "<gravity g=\"0.001\"/>", vppc, "<none/>", "vx=\"0\"", "hops=\"3\""), 5,
       "no_touchdown", "the flight of hop 1 has lasted 5 s"},
      // A near-critically damped leg comes to rest under the body's weight.
      {"no_takeoff", scenario("damping_ratio=\"0.95\"", "", vppc, "<none/>", "vx=\"0\"", "hops=\"3\""), 6,
       "no_takeoff", "the stance of hop 1 has lasted 5 s"},
  };
  const fs::path dir = scratchDir("outcomes");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = dir / (std::string(c.name) + ".xml"), out = dir / c.name;
    std::ofstream(file) << c.xml;
    const CommandResult r =
        runVppsim("run " + file.string() + " --out " + out.string() + " --no-plots --quiet");
    EXPECT_EQ(r.status, c.status) << r.output;
    const std::string summary = readFile(out / "summary.json");
    EXPECT_NE(summary.find(std::string("\"outcome\": \"") + c.outcome + "\""), std::string::npos) << summary;
    EXPECT_NE(summary.find(c.reason), std::string::npos) << summary;
  }
}

TEST(FailureOutcomes, ASweepRecordsEachPointsOutcomeAndGoesOn) {
  // Damping ratio 0, 0.95: the first point hops, the second comes to rest
  // in stance; both are in sweep.csv, the sweep itself succeeds.
  const std::string xml =
      "<scenario name=\"outcome-sweep\"><model type=\"tslip\"><leg relative_stiffness=\"20\"/></model>"
      "<control><leg_placement><vbla mu=\"0.36\"/></leg_placement><hip_torque><vppc r_vpp=\"0.08\"/>"
      "</hip_torque><height><none/></height></control><initial><apex height=\"1.125\"/></initial>"
      "<simulate hops=\"3\"/><sweep metrics=\"hops\"><parameter path=\"model/leg@damping_ratio\" "
      "values=\"0 0.95\"/></sweep></scenario>";
  const fs::path dir = scratchDir("outcome-sweep");
  std::ofstream(dir / "s.xml") << xml;
  const CommandResult r = runVppsim("sweep " + (dir / "s.xml").string() + " --out " + (dir / "out").string() +
                                    " --no-plots --quiet --threads 1");
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string csv = readFile(dir / "out" / "sweep.csv");
  EXPECT_NE(csv.find(",ok,3,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",no_takeoff,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("the leg has come to rest under load"), std::string::npos) << csv;
}

TEST(FailureOutcomes, NonFiniteStateEndsTheRunWithItsReason) {
  // An infinite trunk rate (only the API lets one in; the reader's ranges
  // stop it) makes the first step non-finite.
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  Hopper hopper(defaultTslipParams(), control);
  RunSettings rs;
  rs.hops = 3;
  const RunResult r = hopper.run(ApexState{1.125, 1.5707963267948966, 0.0, HUGE_VAL}, rs);
  EXPECT_EQ(r.outcome, Outcome::NonFinite) << outcomeName(r.outcome) << ": " << r.reason;
  EXPECT_NE(r.reason.find("NaN or infinite"), std::string::npos) << r.reason;
}

TEST(FailureOutcomes, ALawThatCannotComputeItsOutputEndsTheRunAsLawFailure) {
  // eVPPC cannot aim the ground force at a VPP at an infinite angle (only the
  // API lets one in): the law throws LawFailure in the first stance, from a
  // finite state. It reached main as "bad input" before; now the run ends as
  // law_failure with the law's message, on both integrator families.
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.27}}};
  control[Slot::HipTorque] = {"evppc", {{"r_vpp", 0.05}, {"gamma", 0.0}}};
  control[Slot::FlightHip] = {"pd", {}};
  for (Integrator integrator : {Integrator::Dop853, Integrator::SimbodyMerson}) {
    Hopper hopper(defaultXtslipParams(), control);
    RunSettings rs;
    rs.hops = 3;
    rs.integrator = integrator;
    rs.initial_vpp_angle = HUGE_VAL;
    const RunResult r = hopper.run(ApexState{1.125, 1.5707963267948966, 0.0, 0.0}, rs);
    EXPECT_EQ(r.outcome, Outcome::LawFailure) << outcomeName(r.outcome) << ": " << r.reason;
    EXPECT_NE(r.reason.find("evppc: r_vpp and gamma must be finite"), std::string::npos) << r.reason;
    EXPECT_STREQ(outcomeName(r.outcome), "law_failure");
  }
}

TEST(FailureOutcomes, ATooStiffModelEndsAsIntegratorFailureNamingTheHop) {
  // A trunk inertia of 1e-12 kg m^2 makes the stance too stiff for an
  // explicit method: it ran for minutes with no event and no progress.
  // The watchdog ends the phase after max_steps_per_phase steps (here 1000,
  // so that the test is quick; the default 10 000 takes a few seconds).
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  ModelParams params = defaultTslipParams();
  params.trunk.inertia = 1e-12;
  Hopper hopper(params, control);
  RunSettings rs;
  rs.hops = 3;
  rs.max_steps_per_phase = 1000;
  const RunResult r = hopper.run(ApexState{1.125, 1.5707963267948966, 0.0, 0.0}, rs);
  EXPECT_EQ(r.outcome, Outcome::IntegratorFailure) << outcomeName(r.outcome) << ": " << r.reason;
  EXPECT_NE(r.reason.find("more than 1000 integration steps in the stance_compression of hop 1"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("too stiff for accuracy 1e-08"), std::string::npos) << r.reason;
  EXPECT_EQ(r.stats.steps + r.stats.rejected, 1000 + 2);  // the flight took 2
}

TEST(FailureOutcomes, AccuraciesBelowTheResolutionOfTimeStillEnd) {
  // simulate@accuracy=1e-13 and analysis@accuracy=1e-14 (the apex map's
  // runs) never ended: the event bracket tolerance, accuracy / 1000, fell
  // below the spacing of doubles at t. The reader may refuse such
  // accuracies; the engine must end on its own, so this is an API test.
  ControlSelection control;
  control[Slot::LegPlacement] = {"vbla", {{"mu", 0.36}}};
  control[Slot::HipTorque] = {"vppc", {{"r_vpp", 0.08}, {"gamma", 0.0}}};
  control[Slot::Height] = {"rest_length_at_mlc", {{"apex_height", 1.125}}};
  Hopper hopper(defaultTslipParams(), control);
  for (const double accuracy : {1e-13, 1e-14}) {
    RunSettings rs;
    rs.hops = 2;
    rs.accuracy = accuracy;
    const RunResult r = hopper.run(ApexState{1.125, 1.5707963267948966, 0.0, 0.0}, rs);
    EXPECT_EQ(r.outcome, Outcome::Completed)
        << accuracy << ": " << outcomeName(r.outcome) << ": " << r.reason;
  }
}

// A body pulled into a point by F = -c / x^2 reaches it in finite time with
// infinite speed: no step size is small enough, and the integrator says so.
class InverseSquarePull : public SimTK::Force::Custom::Implementation {
 public:
  explicit InverseSquarePull(const SimTK::MobilizedBody& body) : body_(body) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override {
    const double x = body_.getOneQ(s, SimTK::MobilizerQIndex(0));
    body_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), -1.0 / (x * x), mobility);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::MobilizedBody& body_;
};

TEST(FailureOutcomes, IntegratorReportsAStepSizeItCannotTake) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1)));
  const SimTK::MobilizedBody::Slider slider(matter.Ground(), body);
  SimTK::Force::Custom(forces, new InverseSquarePull(slider));
  SimTK::State s = system.realizeTopology();
  s.updQ()[0] = 1.0;  // collapses at t = pi / (2 sqrt 2) = 1.11 s
  SimbodyStepper stepper(system, {});
  StepperSettings settings;
  settings.t_end = 10.0;
  const StepperStop stop = stepper.run(s, settings);
  std::printf("[FailureOutcomes] stopped at t = %.9f s, x = %.3e\n", s.getTime(), s.getQ()[0]);
  EXPECT_TRUE(stop == StepperStop::StepSizeTooSmall || stop == StepperStop::NonFinite);
  EXPECT_LT(s.getTime(), 1.2);
  EXPECT_GT(s.getTime(), 1.0);
}

}  // namespace
}  // namespace vppsim
