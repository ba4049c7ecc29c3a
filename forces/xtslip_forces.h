// The force elements of the XTSLIP leg (Simbody Force::Custom).
//
// XtslipLegSpring: the damped leg spring F_leg = k (l_r - l) - d dl/dt
// ([P1] 2.1.2), in stance, along the leg axis on the leg body (the stance
// constraint keeps the axis through the foot, so the line of action is the
// spring's); its potential energy 1/2 k (l_r - l)^2 enters Simbody's energy.
// The massless spring carries no force in flight.
//
// XtslipHipActuator: the hip torque tau, counter-clockwise on the trunk and
// -tau on the leg. In stance it is the hip-torque law's; in flight the
// flight-hip law's, towards the leg angle of the leg placement law.
#pragma once

#include <Simbody.h>

#include "bodies/xtslip_model.h"
#include "controllers/laws.h"

namespace vppsim {

// The flight hip torque at this state (zero in stance).
double flightHipTorque(const XtslipModel& model, const LegPlacementLaw& placement, const FlightHipLaw& law,
                       const SimTK::State& s);
// The flight law's kink margin at this state (FlightHipLaw::kinkMargin; a
// constant 1 in stance).
double flightHipKinkMargin(const XtslipModel& model, const LegPlacementLaw& placement,
                           const FlightHipLaw& law, const SimTK::State& s);

class XtslipLegSpring : public SimTK::Force::Custom::Implementation {
 public:
  explicit XtslipLegSpring(const XtslipModel& model) : model_(model) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  const XtslipModel& model_;
};

class XtslipHipActuator : public SimTK::Force::Custom::Implementation {
 public:
  XtslipHipActuator(const XtslipModel& model, const HipTorqueLaw& stance, const LegPlacementLaw& placement,
                    const FlightHipLaw& flight)
      : model_(model), stance_(stance), placement_(placement), flight_(flight) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const XtslipModel& model_;
  const HipTorqueLaw& stance_;
  const LegPlacementLaw& placement_;
  const FlightHipLaw& flight_;
};

}  // namespace vppsim
