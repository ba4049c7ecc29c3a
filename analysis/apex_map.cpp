// One hop of the apex return map; see apex_map.h.
#include "analysis/apex_map.h"

#include <cmath>
#include <stdexcept>

namespace vppsim {

ApexStep ApexMap::hop(const Eigen::VectorXd& s, double gamma) const {
  RunSettings run;
  run.hops = 1;
  run.max_time = settings_.max_hop_time;
  run.accuracy = settings_.accuracy;
  run.integrator = settings_.integrator;
  run.engine = settings_.engine;
  run.initial_vpp_angle = gamma;
  ++hops_;
  const RunResult r = hopper_.run(apexFromVector(s, layout()), run);
  ApexStep step;
  step.outcome = r.outcome;
  if (r.outcome == Outcome::Completed && r.apexes.size() == 2) {
    step.ok = true;
    step.next = apexVector(r.apexes[1].state, layout());
    step.hop_time = r.apexes[1].t;
    if (!step.next.allFinite()) {
      step.ok = false;
      step.outcome = Outcome::NonFinite;
      step.reason = "the next apex state is not finite";
    }
    return step;
  }
  step.reason = r.reason;
  if (r.outcome == Outcome::TimeLimit)
    step.reason = "no apex within " + std::to_string(settings_.max_hop_time) + " s: " + r.reason;
  return step;
}

}  // namespace vppsim
