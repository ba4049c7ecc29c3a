// The Simbody force elements of the XTSLIP leg (Force::Custom), on the
// plain forces of forces/leg_forces.h and forces/hip_torque.h.
//
// XtslipLegSpring: the damped leg spring F_leg e ([P1] 2.1.2), in stance,
// along the leg axis on the leg body at the hip (the stance constraint
// keeps the axis through the foot, so the line of action is the spring's);
// its potential energy 1/2 k (l_r - l)^2 enters Simbody's energy. The
// massless spring carries no force in flight.
//
// XtslipHipActuator: the hip torque tau, counter-clockwise on the trunk and
// -tau on the leg. In stance it is the hip-torque law's; in flight the
// flight-hip law's, towards the leg angle of the leg placement law.
#pragma once

#include <Simbody.h>

#include "bodies/simbody_bodies.h"
#include "controllers/laws.h"

namespace vppsim {

class XtslipLegSpring : public SimTK::Force::Custom::Implementation {
 public:
  explicit XtslipLegSpring(const SimbodyXtslip& bodies) : bodies_(bodies) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  const SimbodyXtslip& bodies_;
};

class XtslipHipActuator : public SimTK::Force::Custom::Implementation {
 public:
  XtslipHipActuator(const SimbodyXtslip& bodies, const HipTorqueLaw& stance, const LegPlacementLaw& placement,
                    const FlightHipLaw& flight)
      : bodies_(bodies), stance_(stance), placement_(placement), flight_(flight) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimbodyXtslip& bodies_;
  const HipTorqueLaw& stance_;
  const LegPlacementLaw& placement_;
  const FlightHipLaw& flight_;
};

}  // namespace vppsim
