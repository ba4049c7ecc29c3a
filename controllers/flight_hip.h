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
// The same law in a form a reader can interpret: the leg's natural frequency
// and damping ratio about the hip, with I_h = J_l + m_l r_leg^2 the leg's
// inertia about the hip (the linearised leg alone, trunk held):
//   omega = sqrt(k_p / I_h),  zeta = k_d / (2 sqrt(k_p I_h)),
//   so k_p = omega^2 I_h,     k_d = 2 zeta omega I_h.
// Our default gains are omega 31.6 rad/s, zeta 0.99 on the Table 1 leg
// (I_h = 2.76 + 26 x 0.45^2 = 8.025 kg m^2). Scenarios give either form
// (`<pd omega="20rad/s" zeta="0.7"/>`); the reader derives the other for the
// summary (controllers/registry.cpp, resolvePdForms).
//
// `none`: no torque. TSLIP's massless leg is placed kinematically and never
// asks its flight law.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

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

struct PdGains {
  double kp, kd;  // N m/rad, N m s/rad
};
struct PdModes {
  double omega, zeta;  // rad/s, 1
};
inline PdGains pdGainsOf(const PdModes& m, double hip_inertia) {
  return {m.omega * m.omega * hip_inertia, 2.0 * m.zeta * m.omega * hip_inertia};
}
// Without inertia about the hip or without stiffness the leg has no natural
// frequency: NaN.
inline PdModes pdModesOf(const PdGains& g, double hip_inertia) {
  if (!(hip_inertia > 0) || !(g.kp > 0))
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  return {std::sqrt(g.kp / hip_inertia), g.kd / (2.0 * std::sqrt(g.kp * hip_inertia))};
}

class NoFlightHipTorque : public FlightHipLaw {
 public:
  static constexpr SensorSet kSensors = 0;
  SensorSet sensors() const override { return kSensors; }
  double flightTorque(const SignalView&, double) const override { return 0.0; }
};

}  // namespace vppsim
