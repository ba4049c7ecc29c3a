// The number text of the result files and of the console
// (scenario/text_rules.h): files hold the shortest text that reads back to
// the same double, people read 6 significant digits, never float noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "scenario/text_rules.h"

namespace vppsim {
namespace {

double readBack(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

TEST(NumberText, FilesHoldTheShortestTextThatReadsBack) {
  EXPECT_EQ(formatNumber(0.1), "0.1");  // %.17g wrote 0.10000000000000001
  EXPECT_EQ(formatNumber(47.13), "47.13");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");  // not 0.3: a different double
  const double third = 1.0 / 3;
  EXPECT_EQ(formatNumber(third), "0.3333333333333333");
  EXPECT_EQ(readBack(formatNumber(third)), third);
  EXPECT_EQ(formatNumber(3), "3");
  EXPECT_EQ(formatNumber(-1000), "-1000");
  EXPECT_EQ(formatNumber(292), "292");
  EXPECT_EQ(formatNumber(1e-10), "1e-10");
  EXPECT_EQ(formatNumber(-0.0), "-0");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  const double denormal = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(formatNumber(denormal), "5e-324");
  EXPECT_EQ(readBack(formatNumber(denormal)), denormal);
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::min()), "-2.2250738585072014e-308");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
}

TEST(NumberText, EveryDoubleReadsBackExactly) {
  // A deterministic spread over the whole range, bit patterns included.
  std::uint64_t bits = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 20000; ++i) {
    bits = bits * 6364136223846793005ull + 1442695040888963407ull;
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = formatNumber(v);
    ASSERT_EQ(readBack(text), v) << text;
    ASSERT_LE(text.size(), 24u) << text;
  }
}

TEST(NumberText, PeopleReadSixSignificantDigits) {
  EXPECT_EQ(formatForPeople(47.130000000000003), "47.13");
  EXPECT_EQ(formatForPeople(103.67700000000001), "103.677");
  EXPECT_EQ(formatForPeople(0.99066012345), "0.99066");
  EXPECT_EQ(formatForPeople(1.0 / 3), "0.333333");
  EXPECT_EQ(formatForPeople(4.123456e-10), "4.12346e-10");
  EXPECT_EQ(formatForPeople(150), "150");
  EXPECT_EQ(formatForPeople(std::nan("")), "nan");
  EXPECT_EQ(formatForPeople(1.23456789, 4), "1.235");
}

TEST(NumberText, AComparedValueShowsItsDifference) {
  EXPECT_EQ(formatAgainst(0.990657, 0.99066), "0.990657");
  // Equal at 6 digits: more until they differ.
  EXPECT_EQ(formatAgainst(1.0000001, 1.0), "1.0000001");
  EXPECT_EQ(formatAgainst(2.0004, 2.0), "2.0004");
  // Neighbouring doubles need all the digits, and get the shortest text.
  EXPECT_EQ(formatAgainst(std::nextafter(1.0, 2.0), 1.0), "1.0000000000000002");
  EXPECT_EQ(formatAgainst(1.0, 1.0), "1");
}

TEST(NumberText, SecondsToTheMillisecond) {
  EXPECT_EQ(formatSeconds(47.130000000000003), "47.13");
  EXPECT_EQ(formatSeconds(105.7329), "105.733");
  EXPECT_EQ(formatSeconds(150), "150");
  EXPECT_EQ(formatSeconds(3.2), "3.2");
  EXPECT_EQ(formatSeconds(0.0004), "0");
  EXPECT_EQ(formatSeconds(std::nan("")), "nan");
}

}  // namespace
}  // namespace vppsim
