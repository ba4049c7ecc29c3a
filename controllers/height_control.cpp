// Dead-beat hopping-height control by rest-length change at maximum leg
// compression ([P1] section 2.4.2, eqs. 15-17; Appendix C, eqs. C.1-C.9), in
// the corrected closed form stated in height_control.h.
//
// Stance after MLC, with z = y - (l_d - m g/k) (C.3-C.4):
//     m z'' + d z' + k z = 0,  z(0) = alpha2 = y_c - l_d + m g/k < 0,  z'(0) = 0,
//     z  = alpha2 e^(-beta omega t) (beta sin(omega t) + cos(omega t)),
//     z' = -alpha2 omega (1 + beta^2) e^(-beta omega t) sin(omega t).
// Take-off is the first zero of the leg force k (l_d - y) - d y', where
// z = a = (m g - d v_to)/k and z' = v_to (C.1, C.5); the apex condition gives
// v_to (C.2). Assumes a vertical, point-mass stance and 0 <= d < 2 sqrt(k m).
#include "controllers/height_control.h"
#include "bodies/units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vppsim {
namespace {
// Bisection stops when the bracket on l_d is this narrow (m).
constexpr double kRestLengthTolerance = 1e-13;
// More than enough halvings for a bracket of any physical width to reach the
// tolerance (or the spacing of doubles, whichever comes first).
constexpr int kMaxBisections = 200;

// The l_d-independent constants of the stance.
struct Stance {
  double mg_over_k;  // static spring deflection m g / k (m)
  double omega;      // damped frequency sqrt(4 k m - d^2) / (2 m) (rad/s)
  double beta;       // d / (2 m omega)
  double s;          // d g / k (m/s)
  double gravity;
  double damping_over_k;
  double compressed_length;
  double target_height;
};

// Take-off state reached from (y_c, 0) under a trial rest length l_d, and the
// l_d that this take-off state implies (the right-hand side of eq. 16).
struct TrialTakeoff {
  double implied_rest_length;
  double speed;  // v_to
  double theta;  // omega t_to
};

TrialTakeoff evaluateTrial(const Stance& st, double rest_length) {
  // Eq. (C.2), the '+' root: the only one that is a first force zero (see the
  // bracket in solveDeadBeatRestLength). Clamped because the upper bracket end
  // makes the discriminant zero up to rounding.
  const double disc = std::max(0.0, st.s * st.s + 2.0 * st.gravity * (st.target_height - rest_length));
  const double v = st.s + std::sqrt(disc);
  const double a = st.mg_over_k - st.damping_over_k * v;
  // At take-off: alpha2 e^(-beta theta) sin(theta) = -q and
  // alpha2 e^(-beta theta) cos(theta) = a + beta q, with alpha2 < 0. Using
  // atan2 and hypot instead of P = beta + v_to/(a omega) keeps this valid when
  // a <= 0 (damping force above the weight at take-off, e.g. stiffly damped legs).
  const double q = v / (st.omega * (1.0 + st.beta * st.beta));
  const double c = a + st.beta * q;
  const double theta = std::atan2(q, -c);
  const double minus_alpha2 = std::exp(st.beta * theta) * std::hypot(q, c);
  return {st.compressed_length + st.mg_over_k + minus_alpha2, v, theta};
}

}  // namespace

std::optional<DeadBeatSolution> solveDeadBeatRestLength(const DeadBeatProblem& p) {
  const bool finite = std::isfinite(p.mass) && std::isfinite(p.stiffness) && std::isfinite(p.damping) &&
                      std::isfinite(p.gravity) && std::isfinite(p.compressed_length) &&
                      std::isfinite(p.target_height);
  if (!finite || p.mass <= 0 || p.stiffness <= 0 || p.gravity <= 0 || p.damping < 0)
    throw std::invalid_argument(
        "solveDeadBeatRestLength: need finite inputs with mass, stiffness, gravity > 0 and "
        "damping >= 0 (got m=" +
        std::to_string(p.mass) + ", k=" + std::to_string(p.stiffness) + ", d=" + std::to_string(p.damping) +
        ", g=" + std::to_string(p.gravity) + ")");

  // Damping ratio >= 1: the leg never returns to a force zero after MLC.
  const double disc = 4.0 * p.stiffness * p.mass - p.damping * p.damping;
  if (disc <= 0) return std::nullopt;

  Stance st{};
  st.mg_over_k = p.mass * p.gravity / p.stiffness;
  st.omega = std::sqrt(disc) / (2.0 * p.mass);
  st.beta = p.damping / (2.0 * p.mass * st.omega);
  st.s = p.damping * p.gravity / p.stiffness;
  st.gravity = p.gravity;
  st.damping_over_k = p.damping / p.stiffness;
  st.compressed_length = p.compressed_length;
  st.target_height = p.target_height;

  // Bracket for f(l) = l - implied_rest_length(l), increasing in l:
  //  - Lower end, the grazing rest length: the leg force
  //    m g + k |alpha2| sqrt(1 + beta^2) e^(-beta theta) cos(theta + atan(beta))
  //    has its first minimum at theta = pi - 2 atan(beta); it just touches zero
  //    there when |alpha2| = (m g/k) e^(beta (pi - 2 atan(beta))). A smaller
  //    rest length never lifts off; every take-off has |alpha2| at least this,
  //    so f(l_graze) <= 0. This take-off has v_to = s exactly, and larger
  //    rest lengths take off earlier and faster, so physical take-offs have
  //    v_to >= s: the '+' root of eq. (C.2).
  //  - Upper end: v_to real needs y_d - l_d >= -s^2/(2 g), i.e. l_d <= l_max.
  //    There v_to = s, which is the grazing take-off, so f(l_max) = l_max - l_graze.
  // l_graze > l_max means the target apex is below the lowest apex reachable
  // from y_c (l_graze - s^2/(2 g)).
  const double l_graze =
      p.compressed_length + st.mg_over_k * (1.0 + std::exp(st.beta * (kPi - 2.0 * std::atan(st.beta))));
  const double l_max = p.target_height + st.s * st.s / (2.0 * p.gravity);
  if (!(l_graze <= l_max)) return std::nullopt;

  double lo = l_graze, hi = l_max;
  for (int i = 0; i < kMaxBisections && hi - lo > kRestLengthTolerance; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // bracket at the spacing of doubles
    if (mid - evaluateTrial(st, mid).implied_rest_length < 0)
      lo = mid;
    else
      hi = mid;
  }
  const double rest_length = 0.5 * (lo + hi);
  const TrialTakeoff t = evaluateTrial(st, rest_length);
  return DeadBeatSolution{rest_length, t.speed, t.theta / st.omega};
}

RestLengthAtMlc::RestLengthAtMlc(double apex_height, const ModelParams& model)
    : apex_height_(apex_height), model_(model) {}

std::optional<double> RestLengthAtMlc::restLengthAtMaxCompression(const SignalView& s) const {
  DeadBeatProblem problem;
  problem.mass = model_.totalMass();
  problem.stiffness = model_.leg.stiffness;
  problem.damping = model_.legDamping();
  problem.gravity = model_.gravity;
  problem.compressed_length = s.legLength();
  // Upright trunk and vertical leg: the whole-body CoM is
  // (m_t r_CoM - m_l r_leg) / m above the hip (r_CoM for TSLIP's massless
  // leg), and the hip is the spring's top end.
  const double com_above_hip =
      (model_.trunk.mass * model_.trunk.hip_to_com - model_.leg.mass * model_.leg.hip_to_com) /
      model_.totalMass();
  problem.target_height = apex_height_ - com_above_hip;
  const std::optional<DeadBeatSolution> solution = solveDeadBeatRestLength(problem);
  if (!solution) return std::nullopt;
  return solution->rest_length;
}

}  // namespace vppsim
