// Least-squares virtual pivot point from stance GRFs ([P2] II.C, App. B
// eqs. 16-19 as resolved in vpp_estimate.h): rotate each foot point and GRF
// into the CoM-centred trunk frame and solve the 2 x 2 normal equations of
// sum_i ((c_i - P) x F_i)^2.
#include "analysis/vpp_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vppsim {
namespace {

// Below this relative determinant the forces count as parallel (see the
// header): the solution's error grows like 1/sqrt of it, so a spread of
// directions of ~2e-6 rad already amplifies rounding by ~1e6.
constexpr double kParallelDeterminant = 1e-12;

struct Vec2 {
  double x, y;
};

double cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }

// R(-phi) v: coordinates along t = (cos phi, sin phi) and n_t = (-sin phi, cos phi).
Vec2 toTrunkFrame(double phi, const Vec2& v) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

void checkSample(const GrfSample& s, std::size_t index, const GrfSample* previous) {
  const double fields[] = {s.t, s.cop_x, s.cop_y, s.grf_x, s.grf_y, s.com_x, s.com_y, s.trunk_angle};
  for (double v : fields) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument("estimateVpp: sample " + std::to_string(index) + " (t = " + number(s.t) +
                                  ") has a non-finite field");
    }
  }
  if (previous != nullptr && s.t < previous->t) {
    throw std::invalid_argument("estimateVpp: sample " + std::to_string(index) + " has t = " + number(s.t) +
                                " before its predecessor's t = " + number(previous->t));
  }
}

}  // namespace

VppEstimate estimateVpp(const std::vector<GrfSample>& samples, double min_force) {
  if (!std::isfinite(min_force) || min_force < 0.0) {
    throw std::invalid_argument("estimateVpp: min_force must be finite and >= 0, got " + number(min_force));
  }
  std::vector<Vec2> feet, forces;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const GrfSample& s = samples[i];
    checkSample(s, i, i > 0 ? &samples[i - 1] : nullptr);
    if (std::hypot(s.grf_x, s.grf_y) < min_force) continue;
    feet.push_back(toTrunkFrame(s.trunk_angle, {s.cop_x - s.com_x, s.cop_y - s.com_y}));
    forces.push_back(toTrunkFrame(s.trunk_angle, {s.grf_x, s.grf_y}));
  }

  VppEstimate result;
  result.samples = feet.size();
  if (feet.size() < 2) {
    result.failure = "fewer than 2 samples with |GRF| >= " + number(min_force) + " N (" +
                     std::to_string(feet.size()) + " of " + std::to_string(samples.size()) + ")";
    return result;
  }

  // Normal equations of min sum_i (m_i - a_i . P)^2, a_i = (F_2, -F_1).
  double s11 = 0.0, s22 = 0.0, s12 = 0.0, b1 = 0.0, b2 = 0.0;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const Vec2& f = forces[i];
    const double moment = cross(feet[i], f);
    s11 += f.x * f.x;
    s22 += f.y * f.y;
    s12 += f.x * f.y;
    b1 += moment * f.y;
    b2 -= moment * f.x;
  }
  const double det = s11 * s22 - s12 * s12;
  const double relative = det / ((s11 + s22) * (s11 + s22));
  if (!(relative >= kParallelDeterminant)) {
    result.failure = "the " + std::to_string(feet.size()) + " GRFs are parallel (relative determinant " +
                     number(relative) + " < " + number(kParallelDeterminant) +
                     "): their lines have no single intersection";
    return result;
  }
  const Vec2 p{(s11 * b1 + s12 * b2) / det, (s12 * b1 + s22 * b2) / det};

  double sum_sq = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const Vec2 offset{feet[i].x - p.x, feet[i].y - p.y};
    const double miss = std::abs(cross(offset, forces[i])) / std::hypot(forces[i].x, forces[i].y);
    sum_sq += miss * miss;
    worst = std::max(worst, miss);
  }

  result.ok = true;
  result.along = p.x;
  result.across = p.y;
  result.r_vpp = std::hypot(p.x, p.y);
  result.gamma = std::atan2(p.y, p.x);
  result.rms_miss = std::sqrt(sum_sq / static_cast<double>(feet.size()));
  result.max_miss = worst;
  return result;
}

}  // namespace vppsim
