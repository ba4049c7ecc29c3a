// Hip torque in flight for a leg with mass ([P1] 2.4.1): the leg placement
// law gives the leg direction; with leg mass the hip must turn the leg there,
// and the reaction acts on the trunk.
//
// `pd`: tau = sat(k_p (phi_l - phi_l^d) + k_d phi_l dot, tau_max), with
// phi_l^d the leg angle of the placement law's direction and tau, as every
// hip torque, counter-clockwise on the trunk (so -tau turns the leg towards
// phi_l^d). [P1]: saturation at 400 N m ("200 Nm for each leg"). The paper
// gives no gains; ours, k_p = 8000 N m/rad and k_d = 500 N m s/rad, make the
// XTSLIP leg (8.0 kg m^2 about the hip) critically damped at 32 rad/s, so
// that the leg reaches the placement law's angle well inside one flight
// (the torque saturates for large errors). Softer gains place the leg late,
// and the VPPC-FP gait of [P1] Fig. 10 loses its stability: at mu 0.27,
// r_VPP 0.05 m, lambda_max is 0.80 with these gains, 1.29 with k_p 2000,
// k_d 250, and 2.0 with k_p 500, k_d 100 (measured).
//
// `none`: no torque. TSLIP's massless leg is placed kinematically and never
// asks its flight law.
#pragma once

#include <algorithm>
#include <cmath>

#include "controllers/laws.h"

namespace vppsim {

class PdFlightHip : public FlightHipLaw {
 public:
  PdFlightHip(double kp, double kd, double max_torque) : kp_(kp), kd_(kd), max_(max_torque) {}
  static constexpr SensorSet kSensors = kLegAngle | kTrunkRate | kHipRate;
  SensorSet sensors() const override { return kSensors; }
  double flightTorque(const SignalView& s, double desired_leg_angle) const override {
    return std::clamp(unsaturated(s, desired_leg_angle), -max_, max_);
  }
  // tau_max - |k_p (phi_l - phi_l^d) + k_d phi_l dot|: negative while saturated.
  double kinkMargin(const SignalView& s, double desired_leg_angle) const override {
    return max_ - std::fabs(unsaturated(s, desired_leg_angle));
  }

 private:
  double unsaturated(const SignalView& s, double desired_leg_angle) const {
    const double leg_rate = s.trunkRate() + s.hipRate();
    return kp_ * (s.legAngle() - desired_leg_angle) + kd_ * leg_rate;
  }

  double kp_, kd_, max_;
};

class NoFlightHipTorque : public FlightHipLaw {
 public:
  static constexpr SensorSet kSensors = 0;
  SensorSet sensors() const override { return kSensors; }
  double flightTorque(const SignalView&, double) const override { return 0.0; }
};

}  // namespace vppsim
