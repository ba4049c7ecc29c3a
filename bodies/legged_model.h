// What the events, forces, engines and runner need of a hopper model, TSLIP
// or XTSLIP ([P1] 2.1), as plain functions of a ModelState
// (bodies/model_state.h): the kinematics of trunk, CoM, hip and stance leg,
// the signals a control law may read, the apex state and the state of an
// apex, the energy, and where the foot is in flight. No engine: the Simbody
// bodies are in bodies/simbody_bodies.h, the equations of motion behind
// ModelDynamics (bodies/model_dynamics.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bodies/apex_layout.h"
#include "bodies/geometry.h"
#include "bodies/model_dynamics.h"
#include "bodies/model_state.h"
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
  double hip_x = 0;       // the hip, where the leg meets the trunk (m)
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
  // Generalised coordinates (as many speeds): TSLIP 3, XTSLIP 4.
  virtual int coordinates() const = 0;

  // F_leg = k (l_r - l) - d dl/dt along the leg, [P1] 2.1.1 and 2.1.2.
  double legForce(const StanceLeg& leg, double rest_length) const;

  // Kinematics; CoM is the whole body's.
  // q[0] and u[0] are the trunk angle and rate in every model.
  double trunkAngle(const ModelState& x) const { return x.q[0]; }
  double trunkRate(const ModelState& x) const { return x.u[0]; }
  struct CentreOfMass {
    double x, y, vx, vy;
  };
  // Position and velocity together: an XTSLIP CoM costs the kinematics of
  // both bodies (two sines and cosines), once for all four.
  virtual CentreOfMass centreOfMass(const ModelState& x) const = 0;
  double comX(const ModelState& x) const { return centreOfMass(x).x; }
  double comY(const ModelState& x) const { return centreOfMass(x).y; }
  double comVx(const ModelState& x) const { return centreOfMass(x).vx; }
  double comVy(const ModelState& x) const { return centreOfMass(x).vy; }
  virtual double hipX(const ModelState& x) const = 0;
  virtual double hipY(const ModelState& x) const = 0;
  // The stance leg from the foot point to the hip.
  virtual StanceLeg stanceLeg(const ModelState& x) const = 0;

  // Every signal a law may read. In flight the leg placement law's direction
  // (hip -> foot) describes a massless leg; a leg with mass has its own.
  virtual Signals readSignals(const ModelState& x, double flight_dir_x, double flight_dir_y) const = 0;
  virtual Signals stanceSignals(const ModelState& x, const StanceLeg& leg) const = 0;

  // The model at an apex: whole-body CoM at (0, y), vertical velocity zero,
  // descending flight, rest length l_0, VPP angle gamma.
  virtual ModelState atApex(const ApexState& apex, double gamma) const = 0;
  virtual ApexState apexState(const ModelState& x) const = 0;
  const ApexLayout& apexLayout() const { return apexLayoutOf(params_.type); }

  // Kinetic + gravitational + leg spring energy (J).
  virtual double mechanicalEnergy(const ModelState& x) const = 0;

  // The foot in flight: where the placement direction puts a massless leg,
  // where the leg body is for a leg with mass.
  virtual Point2 flightFoot(const ModelState& x, double placement_dir_x, double placement_dir_y) const = 0;

 protected:
  // The signals every model reads the same way: time, phase, trunk, CoM and
  // the controller state; the leg fields are the model's to fill.
  Signals bodySignals(const ModelState& x) const { return bodySignals(x, centreOfMass(x)); }
  Signals bodySignals(const ModelState& x, const CentreOfMass& com) const;
  // The apex components every model has: CoM height and speed, trunk angle
  // and rate (apexState's common part; the leg fields keep their defaults).
  ApexState bodyApexState(const ModelState& x) const;
  // The hybrid state of an apex: descending flight, rest length l_0, VPP
  // angle gamma (atApex's common part).
  HybridState descendingFlight(double gamma) const;
  // The leg spring's potential energy 1/2 k (l_r - l)^2 in stance, 0 in flight.
  double springEnergy(const ModelState& x) const;

  ModelParams params_;

 private:
  double leg_damping_;  // d of params_, computed once (a square root per leg force)
};

}  // namespace vppsim
