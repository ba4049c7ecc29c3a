// Dead-beat hopping-height control by leg rest-length adjustment at maximum
// leg compression ([P1] section 2.4.2, eqs. 15-17, Appendix C).
//
// At MLC the leg length is y_c and the vertical speed is (nearly) zero. The
// law picks the rest length l_d for the rest of the stance so that the
// 1-D damped spring-mass stance of eq. (15),
//     m y'' = -m g + k (l_d - y) - d y',
// ends (leg force zero, y = l_d - d v_to / k, eq. C.1) with the take-off
// speed v_to of eq. (C.2) that carries the mass to the apex height y_d.
// The rest length returns to l_0 at the next apex (done by the apex event).
//
// Eq. (16) as printed gives l_d < y_c; the consistent closed form, derived in
// docs/conventions.md and checked against numerical shooting in the tests, is
//     theta = pi + atan(beta) - atan(P),  t_to = theta / omega,
//     l_d   = y_c + m g / k + a sqrt((1 + P^2) / (1 + beta^2)) exp(beta theta),
//     P     = beta + v_to / (a omega),  a = (m g - d v_to) / k,
// valid for a > 0 only. Strongly damped legs take off with a <= 0 (damping
// force above the weight); the form used, equal to the above for a > 0, is
//     q = v_to / (omega (1 + beta^2)),  theta = atan2(q, -(a + beta q)),
//     l_d = y_c + m g / k + exp(beta theta) hypot(q, a + beta q),
// solved for l_d by bracketed root finding because v_to depends on l_d.
#pragma once

#include <optional>

#include "controllers/laws.h"

namespace vppsim {

struct DeadBeatProblem {
  double mass = 0;               // m (kg), the whole body
  double stiffness = 0;          // k (N/m)
  double damping = 0;            // d (N s/m), d^2 < 4 k m
  double gravity = 0;            // g (m/s^2)
  double compressed_length = 0;  // y_c, leg length at MLC (m)
  double target_height = 0;      // y_d, apex height of the spring's top end (m)
};

struct DeadBeatSolution {
  double rest_length = 0;    // l_d (m)
  double takeoff_speed = 0;  // v_to (m/s), eq. (C.2)
  double takeoff_time = 0;   // t_to after MLC (s)
};

// The l_d of eqs. (16)-(17) (corrected, see above); nothing when no rest
// length reaches the target (target below the take-off point, or damping
// too high).
std::optional<DeadBeatSolution> solveDeadBeatRestLength(const DeadBeatProblem& problem);

// Height law `rest_length_at_mlc`: applies the dead-beat solution with y_c the
// leg length at MLC and y_d = apex_height - r_CoM, the hip height that puts
// the upright trunk's CoM at apex_height. Exact for vertical hopping with an
// upright trunk; an approximation otherwise, as in [P1].
// Height law `none`: the rest length stays l_0.
class NoHeightControl : public HeightLaw {
 public:
  static constexpr SensorSet kSensors = 0;
  SensorSet sensors() const override { return kSensors; }
  std::optional<double> restLengthAtMaxCompression(const SignalView&) const override { return std::nullopt; }
};

class RestLengthAtMlc : public HeightLaw {
 public:
  RestLengthAtMlc(double apex_height, const ModelParams& model);
  static constexpr SensorSet kSensors = kLegLength;
  SensorSet sensors() const override { return kSensors; }
  std::optional<double> restLengthAtMaxCompression(const SignalView& s) const override;

 private:
  double apex_height_;
  ModelParams model_;
};

}  // namespace vppsim
