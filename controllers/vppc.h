// Virtual pendulum posture control, VPPC ([P1] section 2.3.1, eq. 2;
// [P2] eq. 6).
//
// The hip torque that turns the ground reaction force of the massless leg,
// GRF = F_s e_leg + (tau / l) n (n: e_leg turned clockwise), towards the
// virtual pivot point at distance r_VPP from the CoM, at angle gamma from
// the trunk axis:
//   tau = F_s l (r_CoM sin psi + r_VPP sin(psi - gamma))
//             / (l + r_CoM cos psi + r_VPP cos(psi - gamma)),
// with psi = phi_l - phi the leg angle relative to the trunk. It needs only
// F_s, l and psi, never the absolute trunk angle. With leg damping the law
// uses the whole leg force F_leg = F_s + F_d: the GRF's component along the
// leg is F_leg, so the GRF still points at the VPP.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// Eq. (2).
double vppcTorque(double leg_force, double leg_length, double hip_angle, double r_com, double r_vpp,
                  double gamma);

class Vppc : public HipTorqueLaw {
 public:
  Vppc(double r_vpp, double r_com) : r_vpp_(r_vpp), r_com_(r_com) {}
  static constexpr SensorSet kSensors = kLegForce | kLegLength | kHipAngle;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView& s) const override {
    return vppcTorque(s.legForce(), s.legLength(), s.hipAngle(), r_com_, r_vpp_, s.vppAngle());
  }

 private:
  double r_vpp_;
  double r_com_;
};

class NoHipTorque : public HipTorqueLaw {
 public:
  static constexpr SensorSet kSensors = 0;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView&) const override { return 0.0; }
};

}  // namespace vppsim
