// Name and free-text rules, message quoting and the number format of the
// result files (scenario/text_rules.h).
#include "scenario/text_rules.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace vppsim {
namespace {
// The length of the UTF-8 sequence that starts at text[i], or 0 when it is
// not well-formed (RFC 3629: no overlong forms, no surrogates, <= U+10FFFF).
std::size_t sequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF)
    n = 2;
  else if (b0 == 0xE0)
    n = 3, lo = 0xA0;
  else if (b0 >= 0xE1 && b0 <= 0xEC)
    n = 3;
  else if (b0 == 0xED)
    n = 3, hi = 0x9F;
  else if (b0 >= 0xEE && b0 <= 0xEF)
    n = 3;
  else if (b0 == 0xF0)
    n = 4, lo = 0x90;
  else if (b0 >= 0xF1 && b0 <= 0xF3)
    n = 4;
  else if (b0 == 0xF4)
    n = 4, hi = 0x8F;
  else
    return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

// A C0 or C1 control character, or DEL, starting at text[i] (a C1 control
// is the two-byte sequence C2 80 to C2 9F).
bool isControlAt(const std::string& text, std::size_t i, bool allow_layout) {
  const unsigned char b = static_cast<unsigned char>(text[i]);
  if (b < 0x20) return !(allow_layout && (b == '\n' || b == '\t'));
  if (b == 0x7F) return true;
  return b == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F;
}

std::string textProblem(const std::string& text, std::size_t max_length, bool allow_layout) {
  if (text.size() > max_length)
    return std::to_string(text.size()) + " bytes long; at most " + std::to_string(max_length) +
           " are allowed";
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) return "not valid UTF-8 at byte " + std::to_string(i + 1);
    if (isControlAt(text, i, allow_layout))
      return "control character at byte " + std::to_string(i + 1) +
             (allow_layout ? "; only newlines and tabs are allowed in free text"
                           : "; a name is one line of printable text");
    i += n;
  }
  return "";
}
}  // namespace

bool isValidUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string nameProblem(const std::string& text) {
  if (text.empty()) return "empty; a name needs at least one character";
  return textProblem(text, kMaxNameLength, false);
}

std::string freeTextProblem(const std::string& text) { return textProblem(text, kMaxFreeTextLength, true); }

std::string quotedForMessage(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < kMaxQuotedLength;) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0 || isControlAt(text, i, false)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(text[i]));
      out += hex;
      ++i;
      continue;
    }
    out.append(text, i, n);
    i += n;
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];  // the longest shortest form: "-2.2250738585072014e-308", 24 bytes
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string formatForPeople(double v, int significant) {
  if (!std::isfinite(v)) return formatNumber(v);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string formatAgainst(double v, double other) {
  const std::string exact = formatNumber(v);
  for (int digits = 6; digits < 17; ++digits) {
    const std::string text = formatForPeople(v, digits);
    if (text.size() >= exact.size()) break;
    if (v == other || text != formatForPeople(other, digits)) return text;
  }
  return exact;
}

std::string formatSeconds(double t) {
  if (!std::isfinite(t)) return formatNumber(t);
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  std::string text = buf;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

}  // namespace vppsim
