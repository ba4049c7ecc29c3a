// Plain planar geometry shared by the models and the writers (no Simbody).
#pragma once

namespace vppsim {

struct Point2 {
  double x = 0, y = 0;
};

}  // namespace vppsim
