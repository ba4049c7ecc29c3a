// Stability of a periodic gait ([P1] section 2.2.2): the fixed point S* of
// the apex return map F, the Jacobian A = dF/dS (S*) by central differences,
// its eigenvalues and lambda_max = max_j |lambda_j|; asymptotically stable
// when lambda_max < 1.
//
// Finite-difference steps (defaultJacobianSteps): 1e-4 in every component
// (m, rad, m/s, rad/s). The map is integrated at accuracy 1e-10, so its
// value carries an error of order 1e-10 that is nearly the same for
// neighbouring starts; the truncation error of central differences is
// O(h^2) F''' ~ 1e-8 for the smooth hop. tests/test_analysis.cpp checks the
// choice (AnalysisStability.StepSizeStudyJustifiesTheDefaultSteps, 1e-2 ... 1e-7): the Jacobian entries agree
// across 1e-3 ... 1e-5 to the accuracy stated there.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/apex_map.h"
#include "analysis/finite_difference.h"

namespace vppsim {

// 1e-4 in each of the n apex components.
Eigen::VectorXd defaultJacobianSteps(std::size_t n);

// The map as a VectorMap for the finite-difference tools: nullopt on failure.
VectorMap vectorMapOf(const ApexMap& map);

// Newton on the map converges when max |F(S) - S| is at most the larger of
// the requested tolerance and 10 x the map's integration accuracy: below
// that the residual is integration error, and no step can reduce it.
NewtonSettings newtonSettingsFor(const ApexMap& map, NewtonSettings requested = {});

struct StabilitySettings {
  Eigen::VectorXd steps;  // empty: defaultJacobianSteps(n)
  bool refine = true;     // Newton from the start; false: the start is S* as given
  NewtonSettings newton;
  // A gait family (running without height control: the energy is neutral)
  // has a fixed point for every forward speed or apex height. hold >= 0 keeps
  // that component at its start value and solves the other equations for
  // the other components; the held component's own equation is then checked
  // in the residual.
  int hold = -1;
  // Identify the eigenvalue nearest 1 as the family's neutral direction and
  // leave it out of lambda_max.
  bool exclude_neutral = false;
};

struct StabilityResult {
  bool ok = false;
  std::string failure;
  std::vector<std::string> components;  // apex component names, in vector order
  Eigen::VectorXd start;                // where the search started (or the given S*)
  Eigen::VectorXd fixed_point;          // S*
  double residual = 0;                  // max |F(S*) - S*|
  // Newton stopped above its tolerance at the map's noise floor
  // (FixedPointResult::noise_floor); NaN when it met the tolerance.
  double noise_floor = std::numeric_limits<double>::quiet_NaN();
  int newton_iterations = 0;
  bool refined = false;
  Eigen::VectorXd steps;
  Eigen::MatrixXd jacobian;
  EigenSummary eigen;  // lambda_max without the neutral one when excluded
  bool neutral_excluded = false;
  std::complex<double> neutral;  // the eigenvalue taken as neutral
};

StabilityResult analyseStability(const ApexMap& map, const Eigen::VectorXd& start,
                                 const StabilitySettings& settings);

// Only the fixed point of analyseStability, by the same search (holding
// settings.hold, or free, or the start as given when refine is false),
// without the Jacobian: ok when found, failure says why not.
StabilityResult locateFixedPoint(const ApexMap& map, const Eigen::VectorXd& start,
                                 const StabilitySettings& settings);

// |lambda_j| of the analysed Jacobian, largest first, without the neutral
// eigenvalue when it was excluded: the first is lambda_max. Empty unless ok.
std::vector<double> sortedEigenvalueMagnitudes(const StabilityResult& result);

}  // namespace vppsim
