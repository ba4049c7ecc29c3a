// The force elements of the massless TSLIP leg (Simbody Force::Custom).
//
// LegSpringForce: the damped leg spring, F_leg = k (l_r - l) - d dl/dt
// ([P1] 2.1.1, 2.1.2), pushing the hip away from the foot along the leg
// during stance; zero in flight. Its potential energy 1/2 k (l_r - l)^2
// enters Simbody's energy.
//
// HipActuatorForce: the hip torque tau of the active hip-torque law,
// counter-clockwise on the trunk during stance. The leg is massless, so the
// opposite torque -tau on the leg must be balanced by the ground: a force
// (tau / l) n at the foot, n = e turned clockwise, transmitted unchanged
// through the leg to the hip ([P2] eq. 3). The actuator therefore applies
// tau to the trunk and (tau / l) n at the hip.
#pragma once

#include <Simbody.h>

#include "bodies/tslip_model.h"
#include "controllers/laws.h"
#include "forces/hip_torque.h"

namespace vppsim {

class LegSpringForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit LegSpringForce(const TslipModel& model) : model_(model) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  const TslipModel& model_;
};

class HipActuatorForce : public SimTK::Force::Custom::Implementation {
 public:
  HipActuatorForce(const TslipModel& model, const HipTorqueLaw& law) : model_(model), law_(law) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const TslipModel& model_;
  const HipTorqueLaw& law_;
};

}  // namespace vppsim
