// The apex return map S_{k+1} = F(S_k) of [P1] section 2.2.2: one hop of a
// built Hopper from a given apex state to the next apex, or the failure that
// ended the hop (fell, no touchdown, no takeoff within the time limit,
// integrator failure). The hopper is built once; each call costs one hop and
// writes nothing.
//
// The apex state as a vector, [P1] eq. (1) (bodies/legged_model.h, ApexLayout):
// TSLIP S = [y, phi, xdot, phidot], XTSLIP [y, phi_l, phi, xdot, phi_l dot,
// phidot], in m, rad, m/s, rad/s. The VPP adaptation law of the hopper picks
// the VPP angle at the start apex, so F is the closed-loop map; the variant
// with an explicit VPP angle gives the open-loop input dependence B_gamma of
// eq. (6).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sim/hopper.h"

namespace vppsim {

struct ApexStep {
  bool ok = false;
  Eigen::VectorXd next;  // the next apex state when ok
  double hop_time = 0;   // s, apex to apex
  Outcome outcome = Outcome::Running;
  std::string reason;  // when !ok
};

struct ApexMapSettings {
  double accuracy = 1e-10;
  double max_hop_time = 10.0;  // s; a hop that takes longer has no apex
  Integrator integrator = Integrator::Dop853;
  Engine engine = Engine::Simbody;
};

class ApexMap {
 public:
  ApexMap(Hopper& hopper, const ApexMapSettings& settings) : hopper_(hopper), settings_(settings) {}

  ApexStep operator()(const Eigen::VectorXd& s) const { return hop(s, kLawChoosesGamma); }
  // One hop with the VPP angle of the next stance set to gamma (rad).
  ApexStep withVppAngle(const Eigen::VectorXd& s, double gamma) const { return hop(s, gamma); }

  const ApexMapSettings& settings() const { return settings_; }
  const ApexLayout& layout() const { return hopper_.model().apexLayout(); }
  long hops() const { return hops_; }

 private:
  static constexpr double kLawChoosesGamma = std::numeric_limits<double>::quiet_NaN();
  ApexStep hop(const Eigen::VectorXd& s, double gamma) const;

  Hopper& hopper_;
  ApexMapSettings settings_;
  mutable long hops_ = 0;
};

}  // namespace vppsim
