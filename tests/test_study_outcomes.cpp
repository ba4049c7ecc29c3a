// The study-level outcome table (study/outcomes.h): every name parses back
// to its outcome, none repeats a run outcome of events/outcome.h, and the
// names a sweep point may hold are those the journal accepts.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "events/outcome.h"
#include "study/outcomes.h"
#include "study/sweep_journal.h"

namespace vppsim {
namespace {

TEST(StudyOutcomes, EveryNameParsesBackToItsOutcome) {
  for (const StudyOutcomeInfo& i : studyOutcomes()) {
    EXPECT_STREQ(studyOutcomeName(i.outcome), i.name);
    ASSERT_TRUE(studyOutcomeFromName(i.name).has_value()) << i.name;
    EXPECT_EQ(*studyOutcomeFromName(i.name), i.outcome) << i.name;
    EXPECT_NE(std::string(i.meaning), "") << i.name;
  }
  EXPECT_FALSE(studyOutcomeFromName("completed").has_value());
  EXPECT_FALSE(studyOutcomeFromName("").has_value());
}

TEST(StudyOutcomes, TheNamesTheFilesHold) {
  // These bytes are in sweep.csv, compare.csv, the journal and summary.json.
  EXPECT_STREQ(studyOutcomeName(StudyOutcome::Ok), "ok");
  EXPECT_STREQ(studyOutcomeName(StudyOutcome::Error), "error");
  EXPECT_STREQ(studyOutcomeName(StudyOutcome::NoStability), "no_stability");
  EXPECT_STREQ(studyOutcomeName(StudyOutcome::Analysed), "analysed");
  EXPECT_STREQ(studyOutcomeName(StudyOutcome::LqrDesignFailed), "lqr_design_failed");
  EXPECT_TRUE(isOkOutcome("ok"));
  EXPECT_FALSE(isOkOutcome("completed"));
}

TEST(StudyOutcomes, NoNameIsARunOutcomeToo) {
  for (const StudyOutcomeInfo& i : studyOutcomes()) {
    EXPECT_FALSE(outcomeFromName(i.name).has_value()) << i.name;
  }
}

TEST(StudyOutcomes, ASweepPointHoldsTheMarkedOnesAndEveryFinalRunOutcome) {
  const std::vector<std::string>& names = sweepPointOutcomeNames();
  const std::set<std::string> unique(names.begin(), names.end());
  EXPECT_EQ(unique.size(), names.size());
  for (const StudyOutcomeInfo& i : studyOutcomes())
    EXPECT_EQ(unique.count(i.name), i.sweep_point ? 1u : 0u) << i.name;
  for (const std::string& n : finalOutcomeNames()) EXPECT_EQ(unique.count(n), 1u) << n;
  // Each is a record the journal reads back.
  for (const std::string& n : names) {
    JournalRecord r;
    r.point.values = {1.0};
    r.point.outcome = n;
    JournalRecord back;
    ASSERT_TRUE(parseJournalLine(journalLine(r), back)) << n;
    EXPECT_EQ(back.point.outcome, n);
  }
}

}  // namespace
}  // namespace vppsim
