// Hybrid-zero-dynamics trunk control, HZD ([P1] section 3.1.3, after [32]
// Westervelt et al. 2007): the hip torque that makes the output
// y = phi - phi_ref obey, during stance, exactly
//     phi'' = v,   v = -kp (phi - phi_ref) - kd phi',
// by feedback linearisation of the TSLIP trunk dynamics. The rest of the
// hybrid system (CoM motion, flight) is the zero dynamics; in flight there
// is no torque and the trunk turns at constant rate.
//
// Derivation (signs of docs/conventions.md, "Leg force, hip torque, ground
// reaction force"). With t = (cos phi, sin phi) the trunk axis, e the leg
// axis foot -> hip, n = (e_y, -e_x) (e turned clockwise), psi = phi_l - phi,
// F = F_leg and r = r_CoM:
//   J phi'' = tau + (hip - CoM) x GRF,   hip - CoM = -r t   ([P2] eq. 4)
//   GRF = F e + (tau / l) n                                 ([P2] eq. 3)
//   t x e = sin psi,   t x n = sin(phi_l - pi/2 - phi) = -cos psi
//   (hip - CoM) x GRF = -r F sin psi + (r / l) cos psi tau
// so the trunk equation is linear in tau:
//   J phi'' = tau (1 + (r / l) cos psi) - r F sin psi,
// and phi'' = v for
//   tau = l (J v + r F sin psi) / (l + r cos psi).
// Check: v = 0 gives tau = F l r sin psi / (l + r cos psi), [P1] eq. 2 with
// r_VPP = 0 (GRF through the CoM, no moment about it), as it must. The
// denominator satisfies l + r cos psi >= l - r, so it cannot vanish while
// l > r_CoM; the law throws std::logic_error if the leg is not longer than
// r_CoM (a state outside the model's validity, not an input error).
//
// Assumptions: exact model and full-state measurement, as [P1] notes HZD
// needs; the law uses the model's J_t and r_CoM (LawContext::model) and the
// whole axial leg force F_leg = F_s + F_d, which is what the GRF carries.
// It reads F_leg, l, psi, phi and phi' but declares kFullState, the
// sensory class [P1] assigns to HZD.
//
// Gains: [P1] gives none. The defaults kp = 400 1/s^2, kd = 40 1/s are ours:
// critically damped (kd^2 = 4 kp), natural frequency 20 rad/s, so an error
// decays as (1 + 20 t) e^{-20 t}, to about 4% within one ~0.25 s stance.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// The feedback-linearising torque above (N m). kp in 1/s^2, kd in 1/s,
// angles in rad; inertia J_t about the trunk CoM (kg m^2), r_com = r_CoM (m).
// Throws std::logic_error if leg_length <= r_com.
double hzdTorque(double leg_force, double leg_length, double hip_angle, double trunk_angle, double trunk_rate,
                 double inertia, double r_com, double kp, double kd, double phi_ref);

class Hzd : public HipTorqueLaw {
 public:
  // Throws std::invalid_argument for negative or non-finite gains, a
  // non-positive inertia or a negative r_com.
  Hzd(double kp, double kd, double phi_ref, const TrunkParams& trunk);
  static constexpr SensorSet kSensors = kFullState;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView& s) const override;

 private:
  double kp_, kd_, phi_ref_;
  double inertia_, r_com_;
};

}  // namespace vppsim
