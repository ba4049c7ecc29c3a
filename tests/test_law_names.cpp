// Every law's specifics live behind the registry (docs/architecture.md,
// "Where to change what"): no source file outside controllers/ names a
// registered law or one of its parameters in a string literal, as a whole
// literal ("gamma") or in a scenario path (vbla@mu, <vppc ...). A new law,
// or one loaded from a plugin, then needs nothing outside its class and
// its registry entry. tests/ and scenarios/ name laws on purpose.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "controllers/registry.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;

// The words that are both a law's or parameter's name and the name of
// something else: "none", the empty list in a reader message; "gamma", the
// VPP angle column of apex.csv (output/columns.cpp), which every VPP law
// sets; "r_vpp" and "gamma", the VPP that summary.json's vpp_estimate
// measures from the ground reaction forces ([P2] App. B), whatever the law.
bool allowed(const std::string& file, const std::string& literal) {
  static const std::set<std::pair<std::string, std::string>> kAllowed = {
      {"scenario/scenario.cpp", "none"},
      {"output/columns.cpp", "gamma"},
      {"output/run_files.cpp", "r_vpp"},
      {"output/run_files.cpp", "gamma"},
  };
  return kAllowed.count({file, literal}) > 0;
}

std::set<std::string> lawAndParameterNames() {
  std::set<std::string> names;
  for (Slot slot : allSlots())
    for (const LawEntry& law : lawsOf(slot)) {
      names.insert(law.name);
      for (const ParamSpec& p : law.params) names.insert(p.name);
    }
  return names;
}

// The string literals of a line of C++, escapes kept, up to a // comment
// outside them (a comment may name a law: it explains, it does not decide).
std::vector<std::string> literalsOf(const std::string& line) {
  std::vector<std::string> out;
  bool in_literal = false;
  std::string literal;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_literal) {
      if (c == '\\' && i + 1 < line.size()) {
        literal += c;
        literal += line[++i];
      } else if (c == '"') {
        out.push_back(literal);
        in_literal = false;
      } else {
        literal += c;
      }
    } else if (c == '"') {
      in_literal = true;
      literal.clear();
    } else if (c == '\'' && i + 2 < line.size()) {
      i += line[i + 1] == '\\' ? 3 : 2;  // a character literal such as '"'
    } else if (line.compare(i, 2, "//") == 0) {
      break;
    }
  }
  return out;
}

// Whether literal names the law or parameter `name`: the whole literal, or
// in a scenario path or element (vbla@mu, @mu=, <vppc ...).
bool namesLaw(const std::string& literal, const std::string& name) {
  if (literal == name) return true;
  if (literal.find(name) == std::string::npos || literal.find_first_of("@<") == std::string::npos)
    return false;
  const std::regex in_path("(^|[</ ])" + name + "(@|[ />=]|$)|@" + name + "(=|$)");
  return std::regex_search(literal, in_path);
}

TEST(LawNames, NoSourceOutsideControllersNamesALawOrItsParameters) {
  const fs::path root = VPPSIM_SOURCE_DIR;
  const std::set<std::string> names = lawAndParameterNames();
  ASSERT_GT(names.size(), 20u);
  std::vector<std::string> found;
  for (const char* folder : {"bodies", "forces", "events", "sim", "analysis", "scenario", "study", "output",
                             "app", "bench", "fuzz"})
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      const std::string file = fs::relative(entry.path(), root).string();
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        for (const std::string& literal : literalsOf(line))
          for (const std::string& name : names)
            if (namesLaw(literal, name) && !allowed(file, literal))
              found.push_back(file + ":" + std::to_string(number) + ": \"" + literal + "\" names " + name);
      }
    }
  std::string report;
  for (const std::string& f : found) report += f + "\n";
  EXPECT_TRUE(found.empty()) << report;
}

// The check finds what it is for: a literal naming a law, and a path.
TEST(LawNames, TheCheckRecognisesALawNameAndAScenarioPath) {
  EXPECT_TRUE(namesLaw("lqr", "lqr"));
  EXPECT_TRUE(namesLaw("control/leg_placement/vbla@mu", "vbla"));
  EXPECT_TRUE(namesLaw("control/leg_placement/vbla@mu", "mu"));
  EXPECT_TRUE(namesLaw("<hip_torque><vppc r_vpp=\\\"0.08\\\"/>", "vppc"));
  EXPECT_FALSE(namesLaw("no fixed point found", "fixed"));
  EXPECT_FALSE(namesLaw("leg damping ratio", "damping"));
  EXPECT_EQ(literalsOf(R"(f("lqr", '"', "a\"b"); // "vppc")"), (std::vector<std::string>{"lqr", "a\\\"b"}));
}

std::string trimmed(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return line.substr(first, line.find_last_not_of(" \t") - first + 1);
}

// docs/adding-a-law.md quotes the code of its example law; each line of its
// C++ blocks is a line of controllers/, so the walk-through stays the code.
TEST(AddingALaw, TheWalkThroughQuotesTheCodeAsItIs) {
  const fs::path root = VPPSIM_SOURCE_DIR;
  std::set<std::string> code;
  for (const auto& entry : fs::directory_iterator(root / "controllers")) {
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) code.insert(trimmed(line));
  }
  std::ifstream doc(root / "docs" / "adding-a-law.md");
  ASSERT_TRUE(doc) << "docs/adding-a-law.md";
  bool in_cpp = false;
  int quoted = 0;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("```", 0) == 0) {
      in_cpp = line == "```cpp";
      continue;
    }
    if (!in_cpp || trimmed(line).empty()) continue;
    ++quoted;
    EXPECT_EQ(code.count(trimmed(line)), 1u)
        << "docs/adding-a-law.md quotes a line that controllers/ does not have:\n"
        << line;
  }
  EXPECT_GT(quoted, 10);
}

}  // namespace
}  // namespace vppsim
