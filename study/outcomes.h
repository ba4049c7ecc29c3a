// The study-level outcomes: what a sweep point, a compare row or a journal
// record holds when it is not (only) a run outcome. One table with each
// name and meaning; the run outcomes themselves ("completed", "fell", ...)
// are the table of events/outcome.h, which this one does not repeat.
// A point or row holds the name as text, so the bytes of sweep.csv,
// compare.csv, the journal and summary.json are the names below.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vppsim {

enum class StudyOutcome {
  Ok,               // a sweep point whose study ended normally, with its metrics
  Error,            // a sweep point whose study threw (its message is the reason)
  NoStability,      // a sweep point whose stability analysis found no fixed point
  Analysed,         // a study that analysed but did not simulate
  LqrDesignFailed,  // a study whose LQR design step failed: nothing ran
};

struct StudyOutcomeInfo {
  StudyOutcome outcome;
  const char* name;
  bool sweep_point;  // a sweep point (and so a journal record) may hold it
  const char* meaning;
};

// Every study outcome, in enum order.
const std::vector<StudyOutcomeInfo>& studyOutcomes();
// "ok", "error", "no_stability", "analysed", "lqr_design_failed".
const char* studyOutcomeName(StudyOutcome o);
std::optional<StudyOutcome> studyOutcomeFromName(const std::string& name);
// True for "ok", the only outcome of a point that has metric values.
bool isOkOutcome(const std::string& name);
// Every name a sweep point or journal record may hold: the study outcomes
// marked sweep_point, then events/outcome.h's finalOutcomeNames().
const std::vector<std::string>& sweepPointOutcomeNames();

}  // namespace vppsim
