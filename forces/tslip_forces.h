// The Simbody force elements of the massless TSLIP leg (Force::Custom), on
// the plain forces of forces/leg_forces.h and forces/hip_torque.h.
//
// LegSpringForce: the damped leg spring F_leg e at the hip during stance;
// zero in flight. Its potential energy 1/2 k (l_r - l)^2 enters Simbody's
// energy.
//
// HipActuatorForce: the hip torque tau of the active hip-torque law,
// counter-clockwise on the trunk during stance, and its transmission
// (tau / l) n through the massless leg at the hip.
#pragma once

#include <Simbody.h>

#include "bodies/simbody_bodies.h"
#include "controllers/laws.h"

namespace vppsim {

class LegSpringForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit LegSpringForce(const SimbodyTslip& bodies) : bodies_(bodies) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  const SimbodyTslip& bodies_;
};

class HipActuatorForce : public SimTK::Force::Custom::Implementation {
 public:
  HipActuatorForce(const SimbodyTslip& bodies, const HipTorqueLaw& law) : bodies_(bodies), law_(law) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimbodyTslip& bodies_;
  const HipTorqueLaw& law_;
};

}  // namespace vppsim
