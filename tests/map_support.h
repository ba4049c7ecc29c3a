// Synthetic return maps with closed-form behaviour, shared by the
// robustness and progress-hook tests.
#pragma once

#include <Eigen/Dense>

#include "analysis/robustness.h"

namespace vppsim::test_support {

// S_{k+1} - S* = diag(lambda) (S_k - S*).
inline ReturnMap linearMap(const Eigen::VectorXd& fixed, const Eigen::VectorXd& lambda) {
  return [fixed, lambda](const Eigen::VectorXd& s) {
    MapStep step;
    step.ok = true;
    step.next = fixed + lambda.cwiseProduct(s - fixed);
    return step;
  };
}

}  // namespace vppsim::test_support
