#include "controllers/vbla.h"

#include <cmath>

namespace vppsim {

Direction2 vblaDirection(double mu, double vx, double vy, double g) {
  const double ox = (1.0 - mu) * vx;
  const double oy = (1.0 - mu) * vy - mu * g;
  const double norm = std::hypot(ox, oy);
  if (norm == 0.0) return {0.0, -1.0};  // mu = 0 at rest: no direction, keep vertical
  return {ox / norm, oy / norm};
}

}  // namespace vppsim
