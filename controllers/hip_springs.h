// Hip springs in stance: the passive compliant hip and the leg-force
// modulated hip spring of [P2] (Sharbafi & Seyfarth, "Stable running by leg
// force-modulated hip stiffness"), eqs. 8, 9 and Appendix A eqs. 11-15.
//
// `compliant_hip`, [P2] eq. 8: two unidirectional springs with rest angles
// psi1, psi2 and a damper,
//   tau = k1 max(0, psi - psi1) + k2 min(0, psi - psi2) + d psi',
// psi = phi_l - phi the hip angle, tau counter-clockwise on the trunk
// (docs/conventions.md). psi1 < psi2 makes both springs act between them
// (type 1 of [P2] III.A, "overlap", -5deg/+5deg); psi1 > psi2 leaves a dead
// zone with no spring torque (type 2, +2deg/-2deg).
//
// Signs. The trunk receives tau and the leg -tau, so the hip delivers the
// power P = tau phi' - tau phi_l' = -tau psi'. A spring with potential
// V(psi) is restoring iff tau = +dV/dpsi (then P = -dV/dt): the spring terms
// above are dV/dpsi of V = k1/2 max(0, psi - psi1)^2 + k2/2 min(0, psi - psi2)^2,
// so they are restoring as printed. Check with the trunk equation
// J phi'' = tau (1 + (r/l) cos psi) - r F sin psi (controllers/hzd.h): for
// psi > psi1, tau > 0 turns the trunk counter-clockwise, phi grows and
// psi = phi_l - phi shrinks back towards the rest band. A damper dissipates
// iff P = -tau psi' <= 0, i.e. tau = +d psi'. [P2] prints -d psi'; with its
// own tau and psi (eqs. 4 and 6 are ours, docs/conventions.md (b)) that
// damper would feed d psi'^2 into the gait, against [P2]'s purpose ("to
// compensate the energy injected ... by preloading the springs"). Whatever
// the sign convention, spring and damper terms of a passive joint carry the
// same sign, so the printed minus is a slip; this law uses +d psi'.
//
// `force_modulated_hip`, [P2] eq. 9 with Appendix A: the stiffnesses follow
// the leg force, k_i = k_i^0 F_s / F_s^n, so
//   tau = (F_s / F_s^n) [k1^0 max(0, psi - psi1) + k2^0 min(0, psi - psi2)] + d psi'.
// Eq. 9 is printed k_i = k_i^0 F_s^n / F_s, which is infinite at touchdown
// and takeoff (F_s = 0) and contradicts eqs. 13 and 15 of the same paper,
// tau_h = k^0 (F_s / F_s^n) psi, "a variable stiffness with a linear relation
// to leg force"; only F_s / F_s^n makes the torque vanish with F_s, the
// point of [P2] II.B.4, so eq. 9 is read inverted (docs/conventions.md (f)).
// F_s is the axial leg force F_leg = F_s + F_d of the signals, as in VPPC
// (docs/conventions.md (g); identical without leg damping). The damper is
// not modulated; [P2] removes it (d = 0, the default), and only then is the
// torque zero at touchdown and takeoff.
//
// Duality with VPPC, Appendix A. With psi1 = psi2 = 0, k1^0 = k2^0 = k^0 and
// d = 0, tau_h = k^0 (F/F_n) psi, while VPPC with gamma = 0 ([P2] eq. 7/11)
// is tau_VPP = F l r sin psi / (l + r cos psi), r = r_VPP + r_CoM the VPP's
// distance from the hip. Eq. 14 equates tau_h with the small-angle form
// eq. 12, tau_VPP ~ F l r psi / (l + r):
//   k^0 = l r F_n / (l + r).
// The approximation: sin psi -> psi and cos psi -> 1 in the denominator, and
// one fixed leg length l (the stance leg shortens; a k^0 designed for l_0
// overestimates the torque by the factor l_0 (l + r) / (l (l_0 + r)) at a
// shorter l). At the l used in eq. 14 the ratio is exactly
//   R(psi) = tau_h / tau_VPP = (psi / sin psi) (l + r cos psi) / (l + r),
// the first factor in [1, psi_m / sin psi_m], the second in
// [(l + r cos psi_m)/(l + r), 1] for |psi| <= psi_m, r >= 0, so
//   |R - 1| <= max(psi_m / sin psi_m - 1, r (1 - cos psi_m) / (l + r)),
// 4.72% for psi_m = 30deg and any r >= 0. The two errors partly cancel:
// R(30deg) - 1 is 1.48% at r = 0.3 l ([P2]'s "less than 1.5%", which holds
// for r near 0.3 l only), 2.84% at r = 0.155 m, l = 1 m (r_VPP 8 cm, r_CoM
// 7.5 cm), 4.72% as r -> 0 (tests/test_hip_springs.cpp measures them).
//
// Defaults of force_modulated_hip: [P2] III.A gives k^0 = 250 N m/rad,
// rest angles 0, no damping, and a torque "very close" to its VPPC with
// r_VPP = 8 cm, r_CoM = 0.1 m ([P2] Table I), but no F_s^n. Only k^0 / F_n
// matters; the F_n that makes [P2]'s k^0 its own VPPC by eq. 14 at l = l_0 =
// 1 m is F_n = k^0 (l + r) / (l r) = 250 * 1.18 / 0.18 = 1638.9 N, about
// 2.1 m g, a mid-stance leg force of running. (F_n = m g = 784.8 N with
// k^0 = 250 would put the VPP 0.47 m above the hip, beyond the 20 cm [P2]
// cites for r_VPP.) With the model's r_CoM = 0.075 m, this default is a VPP
// at r_VPP = 0.105 m.
#pragma once

#include "controllers/laws.h"

namespace vppsim {

// The spring-and-damper set of eq. 8: stiffnesses (N m/rad), rest angles
// (rad) and damping (N m s/rad).
struct HipSpringSet {
  double k1 = 0, k2 = 0;
  double psi1 = 0, psi2 = 0;
  double damping = 0;
};

// F_s^n of force_modulated_hip by default (N); derivation above.
constexpr double kDefaultHipForceNorm = 250.0 * (1.0 + 0.18) / 0.18;

// tau = scale [k1 max(0, psi - psi1) + k2 min(0, psi - psi2)] + d psi' (N m):
// eq. 8 with scale 1, eqs. 8-9 with scale F_s / F_s^n.
// The kinks of that torque in psi: at psi1 where k1 engages and at psi2
// where k2 does (at psi1 = psi2 one kink, none if also k1 = k2: the slope
// does not change). The margin is the product of psi - psi_i over the
// kinks, so that it changes sign at each; 1 for none.
double hipSpringKinkMargin(const HipSpringSet& springs, double hip_angle);
double hipSpringTorque(const HipSpringSet& springs, double stiffness_scale, double hip_angle,
                       double hip_rate);

// Eq. 14: k^0 = l r F_n / (l + r), r = r_vpp + r_com, the stiffness at leg
// force F_n whose force-modulated torque matches VPPC (gamma = 0) for small
// psi at leg length l. Throws std::invalid_argument unless l > 0, F_n > 0,
// r >= 0 (a VPP below the hip would need a negative stiffness) and all finite.
double forceModulatedStiffnessForVpp(double r_vpp, double r_com, double leg_length, double force_norm);

// Eq. 14 solved for the VPP: r_VPP = l c / (l - c) - r_com, c = k^0 / F_n.
// Throws std::invalid_argument unless l > 0, F_n > 0, 0 <= c < l, all finite.
double vppDistanceForForceModulatedStiffness(double stiffness, double r_com, double leg_length,
                                             double force_norm);

class CompliantHip : public HipTorqueLaw {
 public:
  // Throws std::invalid_argument for negative or non-finite k1, k2, d, or
  // non-finite rest angles.
  explicit CompliantHip(const HipSpringSet& springs);
  static constexpr SensorSet kSensors = kHipAngle | kHipRate;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView& s) const override;
  double kinkMargin(const SignalView& s) const override;

 private:
  HipSpringSet springs_;
};

class ForceModulatedHip : public HipTorqueLaw {
 public:
  // springs.k1, k2 are k_i^0. Throws std::invalid_argument as CompliantHip,
  // and unless force_norm is finite and > 0.
  ForceModulatedHip(const HipSpringSet& springs, double force_norm);
  static constexpr SensorSet kSensors = kLegForce | kHipAngle | kHipRate;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView& s) const override;
  double kinkMargin(const SignalView& s) const override;

 private:
  HipSpringSet springs_;
  double force_norm_;
};

}  // namespace vppsim
