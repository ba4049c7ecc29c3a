// Rules for the text that comes from other people's files (scenarios,
// results folders, journals: docs/hardening.md, "Threat model") and reaches
// a person's terminal, a JSON writer or a gnuplot script. One place decides
// what a name and a free text may hold, so that the scenario reader and
// every reader of a results folder apply the same rules, and how a value is
// quoted in an error message, so that a 10 MB attribute is not echoed whole.
#pragma once

#include <cstddef>
#include <string>

namespace vppsim {

// A name (<scenario name>, <variant name>): it titles plots and summaries.
constexpr std::size_t kMaxNameLength = 100;
// Free text (<description>): printed in the summary, kept in summary.json.
constexpr std::size_t kMaxFreeTextLength = 4000;
// How much of a value an error message quotes.
constexpr std::size_t kMaxQuotedLength = 80;

// Why text is not a valid name, or "" when it is: valid UTF-8, no control
// character (U+0000-U+001F, U+007F-U+009F: a newline would end a gnuplot
// command), not empty, at most kMaxNameLength bytes.
std::string nameProblem(const std::string& text);
// The same for free text, which may also hold newlines and tabs and be up
// to kMaxFreeTextLength bytes long.
std::string freeTextProblem(const std::string& text);
// Whether text is well-formed UTF-8 (no overlong forms, no surrogates).
bool isValidUtf8(const std::string& text);
// text for an error message: at most kMaxQuotedLength bytes of it, control
// characters and bytes that are not UTF-8 as \xNN, and "... (N bytes)"
// when it was cut. Not quoted: the caller adds quotes.
std::string quotedForMessage(const std::string& text);

// A number as the result files write it (CSV, the sweep journal, gnuplot
// data; nlohmann::json writes summary.json's the same way): the shortest
// text that reads back to the same double (std::to_chars), so 0.1 is
// "0.1", 3 is "3", 1e-300 is "1e-300"; "nan", "inf", "-inf".
std::string formatNumber(double v);
// A number for a person (the console summary, <expect> messages): at most
// `significant` significant digits (%g: 47.13, 0.990657, 1.2e-10), "nan",
// "inf", "-inf".
std::string formatForPeople(double v, int significant = 6);
// v for a person next to `other` it is compared with: as formatForPeople,
// with as many more digits as it takes (up to formatNumber's) for the two
// to read differently when they differ, so a failed check never reads
// "x = 1, expected < 1".
std::string formatAgainst(double v, double other);
// A time in seconds to the millisecond, trailing zeros dropped: "105.733",
// "47.13", "150".
std::string formatSeconds(double t);

}  // namespace vppsim
