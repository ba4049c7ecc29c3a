// Passive and leg-force modulated hip springs, [P2] eqs. 8, 9, 14; the
// equations, signs and defaults are derived in hip_springs.h.
#include "controllers/hip_springs.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {

void validate(const HipSpringSet& s, const char* law) {
  const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!nonNegative(s.k1) || !nonNegative(s.k2) || !nonNegative(s.damping))
    throw std::invalid_argument(std::string(law) +
                                ": stiffnesses and damping must be finite and >= 0, got k1 = " +
                                std::to_string(s.k1) + " N m/rad, k2 = " + std::to_string(s.k2) +
                                " N m/rad, damping = " + std::to_string(s.damping) + " N m s/rad");
  if (!std::isfinite(s.psi1) || !std::isfinite(s.psi2))
    throw std::invalid_argument(std::string(law) + ": rest angles psi1, psi2 must be finite");
}

void checkLegAndNorm(double leg_length, double force_norm, const char* what) {
  if (!(std::isfinite(leg_length) && leg_length > 0) || !(std::isfinite(force_norm) && force_norm > 0))
    throw std::invalid_argument(std::string(what) + ": needs leg length > 0 and force norm > 0, got l = " +
                                std::to_string(leg_length) + " m, F_n = " + std::to_string(force_norm) +
                                " N");
}

}  // namespace

double hipSpringTorque(const HipSpringSet& springs, double stiffness_scale, double hip_angle,
                       double hip_rate) {
  const double spring = springs.k1 * std::max(0.0, hip_angle - springs.psi1) +
                        springs.k2 * std::min(0.0, hip_angle - springs.psi2);
  return stiffness_scale * spring + springs.damping * hip_rate;
}

double hipSpringKinkMargin(const HipSpringSet& springs, double hip_angle) {
  // The slope in psi changes by k1 at psi1 and by -k2 at psi2; where the
  // two rest angles coincide, by k1 - k2 there.
  if (springs.psi1 == springs.psi2) return springs.k1 != springs.k2 ? hip_angle - springs.psi1 : 1.0;
  double margin = 1.0;
  if (springs.k1 > 0) margin *= hip_angle - springs.psi1;
  if (springs.k2 > 0) margin *= hip_angle - springs.psi2;
  return margin;
}

double forceModulatedStiffnessForVpp(double r_vpp, double r_com, double leg_length, double force_norm) {
  checkLegAndNorm(leg_length, force_norm, "forceModulatedStiffnessForVpp");
  const double r = r_vpp + r_com;
  if (!(std::isfinite(r) && r >= 0))
    throw std::invalid_argument(
        "forceModulatedStiffnessForVpp: the VPP must not lie below the hip (r_vpp + r_com = " +
        std::to_string(r) + " m), a hip spring cannot have negative stiffness");
  return leg_length * r * force_norm / (leg_length + r);
}

double vppDistanceForForceModulatedStiffness(double stiffness, double r_com, double leg_length,
                                             double force_norm) {
  checkLegAndNorm(leg_length, force_norm, "vppDistanceForForceModulatedStiffness");
  const double c = stiffness / force_norm;
  if (!(std::isfinite(c) && c >= 0 && c < leg_length) || !std::isfinite(r_com))
    throw std::invalid_argument(
        "vppDistanceForForceModulatedStiffness: needs 0 <= k^0 / F_n < l for a VPP at finite "
        "distance, got k^0 / F_n = " +
        std::to_string(c) + " m, l = " + std::to_string(leg_length) + " m");
  return leg_length * c / (leg_length - c) - r_com;
}

CompliantHip::CompliantHip(const HipSpringSet& springs) : springs_(springs) {
  validate(springs_, "compliant_hip");
}

double CompliantHip::stanceTorque(const SignalView& s) const {
  return hipSpringTorque(springs_, 1.0, s.hipAngle(), s.hipRate());
}

ForceModulatedHip::ForceModulatedHip(const HipSpringSet& springs, double force_norm)
    : springs_(springs), force_norm_(force_norm) {
  validate(springs_, "force_modulated_hip");
  if (!(std::isfinite(force_norm) && force_norm > 0))
    throw std::invalid_argument("force_modulated_hip: force_norm must be finite and > 0, got " +
                                std::to_string(force_norm) + " N");
}

double CompliantHip::kinkMargin(const SignalView& s) const {
  return hipSpringKinkMargin(springs_, s.hipAngle());
}

double ForceModulatedHip::kinkMargin(const SignalView& s) const {
  return hipSpringKinkMargin(springs_, s.hipAngle());
}

double ForceModulatedHip::stanceTorque(const SignalView& s) const {
  return hipSpringTorque(springs_, s.legForce() / force_norm_, s.hipAngle(), s.hipRate());
}

}  // namespace vppsim
