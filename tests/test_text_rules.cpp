// Name and free-text rules and message quoting (scenario/text_rules.h): what a
// hostile file may not smuggle into a plot script, a JSON writer or a
// terminal, checked against hand-built byte strings.
#include <string>

#include <gtest/gtest.h>

#include "scenario/text_rules.h"

namespace vppsim {
namespace {

TEST(TextRules, NamesArePrintableOneLineUtf8) {
  EXPECT_EQ(nameProblem("VPPC-LQR mu 0.25"), "");
  EXPECT_EQ(nameProblem("\xCE\xBC = 0.25"), "");  // mu in UTF-8
  EXPECT_NE(nameProblem(""), "");
  EXPECT_NE(nameProblem("x\nsystem(\"touch /tmp/owned\")"), "");
  EXPECT_NE(nameProblem("x\ry"), "");
  EXPECT_NE(nameProblem("tab\there"), "");
  EXPECT_NE(nameProblem("del\x7F"), "");
  EXPECT_NE(nameProblem("c1 \xC2\x85 next line"), "");  // U+0085, NEL
  EXPECT_NE(nameProblem(std::string(kMaxNameLength + 1, 'a')), "");
  EXPECT_EQ(nameProblem(std::string(kMaxNameLength, 'a')), "");
  EXPECT_NE(nameProblem("latin-1 \xE9t\xE9").find("not valid UTF-8 at byte 9"), std::string::npos);
}

TEST(TextRules, FreeTextMayHoldNewlinesAndTabsButNoOtherControls) {
  EXPECT_EQ(freeTextProblem("two\nlines\tand a tab"), "");
  EXPECT_EQ(freeTextProblem(""), "");
  EXPECT_NE(freeTextProblem("bell\a"), "");
  EXPECT_NE(freeTextProblem("escape \x1B[2J"), "");
  EXPECT_NE(freeTextProblem(std::string(kMaxFreeTextLength + 1, 'a')), "");
}

TEST(TextRules, Utf8RejectsOverlongSurrogatesAndTruncatedSequences) {
  EXPECT_TRUE(isValidUtf8("plain ascii"));
  EXPECT_TRUE(isValidUtf8("\xF0\x9F\x98\x80"));   // U+1F600
  EXPECT_TRUE(isValidUtf8("\xF4\x8F\xBF\xBF"));   // U+10FFFF, the last code point
  EXPECT_FALSE(isValidUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(isValidUtf8("\xE0\x80\xAF"));      // overlong '/', three bytes
  EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));      // U+D800, a surrogate
  EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xE2\x82"));          // cut short
  EXPECT_FALSE(isValidUtf8("\x80"));              // a lone continuation byte
}

TEST(TextRules, MessagesQuoteAtMostEightyBytesWithControlsVisible) {
  EXPECT_EQ(quotedForMessage("0.3"), "0.3");
  EXPECT_EQ(quotedForMessage("a\nb"), "a\\x0Ab");
  EXPECT_EQ(quotedForMessage("\xFF"), "\\xFF");
  const std::string huge(10'000'000, '7');
  const std::string q = quotedForMessage(huge);
  EXPECT_EQ(q, std::string(kMaxQuotedLength, '7') + "... (10000000 bytes)");
}

}  // namespace
}  // namespace vppsim
