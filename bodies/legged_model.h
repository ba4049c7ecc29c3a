// What the events, forces and runner need of a hopper model, TSLIP or
// XTSLIP ([P1] 2.1): the Simbody system, the hybrid state kept in the State
// (phase, foot point, rest length, VPP angle), the kinematics of trunk, CoM,
// hip and stance leg, the signals a control law may read, the apex state,
// and the model-specific parts of the hybrid dynamics: where the foot is in
// flight, what touchdown and takeoff do to the state (an impact, a stance
// constraint), and the ground reaction force.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Simbody.h>

#include "bodies/apex_layout.h"
#include "bodies/geometry.h"
#include "bodies/parameters.h"
#include "bodies/signals.h"

namespace vppsim {

// The leg of a stance phase, from the foot point to the hip.
struct StanceLeg {
  double ex = 0, ey = 0;  // unit vector foot -> hip
  double length = 0;      // l (m)
  double rate = 0;        // dl/dt (m/s)
  double angle = 0;       // phi_l (rad)
  double angle_rate = 0;  // dphi_l/dt (rad/s)
};

struct Force2 {
  double x = 0, y = 0;
};

// The apex state as an Eigen vector in the model's layout (bodies/apex_layout.h).
Eigen::VectorXd apexVector(const ApexState& a, const ApexLayout& layout);
// Throws std::invalid_argument for a vector of the wrong size.
ApexState apexFromVector(const Eigen::VectorXd& v, const ApexLayout& layout);

class LeggedModel {
 public:
  explicit LeggedModel(const ModelParams& params);
  virtual ~LeggedModel() = default;
  LeggedModel(const LeggedModel&) = delete;
  LeggedModel& operator=(const LeggedModel&) = delete;

  const ModelParams& params() const { return params_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::SimbodyMatterSubsystem& matter() { return matter_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }

  // Hybrid state.
  Phase phase(const SimTK::State& s) const;
  void setPhase(SimTK::State& s, Phase p) const;
  double footX(const SimTK::State& s) const { return foot_x_.getValue(s); }
  void setFootX(SimTK::State& s, double x) const { foot_x_.setValue(s, x); }
  double restLength(const SimTK::State& s) const { return rest_length_.getValue(s); }
  void setRestLength(SimTK::State& s, double l) const { rest_length_.setValue(s, l); }
  double vppAngle(const SimTK::State& s) const { return vpp_angle_.getValue(s); }
  void setVppAngle(SimTK::State& s, double g) const { vpp_angle_.setValue(s, g); }

  // F_leg = k (l_r - l) - d dl/dt along the leg, [P1] 2.1.1 and 2.1.2.
  double legForce(const StanceLeg& leg, double rest_length) const;

  // Kinematics (valid from Stage::Velocity on); CoM is the whole body's.
  virtual double trunkAngle(const SimTK::State& s) const = 0;
  virtual double trunkRate(const SimTK::State& s) const = 0;
  virtual double comX(const SimTK::State& s) const = 0;
  virtual double comY(const SimTK::State& s) const = 0;
  virtual double comVx(const SimTK::State& s) const = 0;
  virtual double comVy(const SimTK::State& s) const = 0;
  virtual double hipX(const SimTK::State& s) const = 0;
  virtual double hipY(const SimTK::State& s) const = 0;
  // The stance leg from the foot point to the hip.
  virtual StanceLeg stanceLeg(const SimTK::State& s) const = 0;

  // Every signal a law may read. In flight the leg placement law's direction
  // (hip -> foot) describes a massless leg; a leg with mass has its own.
  virtual Signals readSignals(const SimTK::State& s, double flight_dir_x, double flight_dir_y) const = 0;
  virtual Signals stanceSignals(const SimTK::State& s, const StanceLeg& leg) const = 0;

  // Puts the model at an apex: whole-body CoM at (0, y), vertical velocity
  // zero, descending flight, rest length l_0, VPP angle gamma.
  virtual void setApex(SimTK::State& s, const ApexState& apex, double gamma) const = 0;
  virtual ApexState apexState(const SimTK::State& s) const = 0;
  const ApexLayout& apexLayout() const { return apexLayoutOf(params_.type); }

  // Kinetic + gravitational + leg spring energy (J).
  virtual double mechanicalEnergy(const SimTK::State& s) const = 0;

  // The foot in flight: where the placement direction puts a massless leg,
  // where the leg body is for a leg with mass.
  virtual Point2 flightFoot(const SimTK::State& s, double placement_dir_x, double placement_dir_y) const = 0;
  // Touchdown at foot_x: starts the stance (and its impact, for a leg with
  // mass); returns the kinetic energy the impact removed (J).
  virtual double touchDown(SimTK::State& s, double foot_x) const = 0;
  // Takeoff: ends the stance.
  virtual void liftOff(SimTK::State& s) const = 0;
  // The stage the ground reaction force needs realized.
  virtual SimTK::Stage groundReactionStage() const = 0;
  // GRF on the foot in stance; stance_hip_torque is the hip-torque law's
  // output at this state (a massless leg transmits it to the ground).
  virtual Force2 groundReaction(const SimTK::State& s, double stance_hip_torque) const = 0;

 protected:
  // The signals every model reads the same way: time, phase, trunk, CoM and
  // the controller state; the leg fields are the model's to fill.
  Signals bodySignals(const SimTK::State& s) const;
  // The apex components every model has: CoM height and speed, trunk angle
  // and rate (apexState's common part; the leg fields keep their defaults).
  ApexState bodyApexState(const SimTK::State& s) const;
  // The hybrid state of an apex: descending flight, rest length l_0, VPP
  // angle gamma (setApex's common part).
  void startDescendingFlight(SimTK::State& s, double gamma) const;

  ModelParams params_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;

 private:
  SimTK::Measure::Variable phase_;
  SimTK::Measure::Variable foot_x_;
  SimTK::Measure::Variable rest_length_;
  SimTK::Measure::Variable vpp_angle_;
};

}  // namespace vppsim
