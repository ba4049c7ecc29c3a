// The study-level outcome table; see outcomes.h.
#include "study/outcomes.h"

#include "events/outcome.h"

namespace vppsim {

const std::vector<StudyOutcomeInfo>& studyOutcomes() {
  static const std::vector<StudyOutcomeInfo> table = {
      {StudyOutcome::Ok, "ok", true, "the study ended normally; the point has its metrics"},
      {StudyOutcome::Error, "error", true, "the study threw at this point; the reason is its message"},
      {StudyOutcome::NoStability, "no_stability", true, "the stability analysis found no fixed point"},
      {StudyOutcome::Analysed, "analysed", false, "the study analysed without simulating"},
      {StudyOutcome::LqrDesignFailed, "lqr_design_failed", true,
       "the LQR design step failed; nothing was simulated or analysed"},
  };
  return table;
}

const char* studyOutcomeName(StudyOutcome o) {
  for (const StudyOutcomeInfo& i : studyOutcomes())
    if (i.outcome == o) return i.name;
  return "?";
}

std::optional<StudyOutcome> studyOutcomeFromName(const std::string& name) {
  for (const StudyOutcomeInfo& i : studyOutcomes())
    if (name == i.name) return i.outcome;
  return std::nullopt;
}

bool isOkOutcome(const std::string& name) { return name == studyOutcomeName(StudyOutcome::Ok); }

const std::vector<std::string>& sweepPointOutcomeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const StudyOutcomeInfo& i : studyOutcomes())
      if (i.sweep_point) out.push_back(i.name);
    for (const std::string& n : finalOutcomeNames()) out.push_back(n);
    return out;
  }();
  return names;
}

}  // namespace vppsim
