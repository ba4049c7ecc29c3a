// libFuzzer target for the scenario reader: the bytes are a scenario file,
// read and validated as `vppsim validate` does it (readScenarioText: the
// XML, every element and attribute, the laws, each <compare> variant and
// each <sweep> grid point). Leading lines "--set path@attr=value" are the
// command-line overrides of `vppsim validate --set`, parsed and applied
// the same way. The reader's contract (scenario/scenario.h) is that bad input
// throws ScenarioError and nothing else, with a message that starts with
// the file name and, where the input has one, its line, or with the
// override it came from. Any other exception, a message without that
// prefix, and whatever the sanitizers catch (memory errors, leaks,
// undefined behaviour) abort, so libFuzzer reports them as crashes, and so
// does an accepted <sweep> whose points are not its whole grid (once per
// variant).
// tools/fuzz.sh builds and runs it.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include <tinyxml2.h>

#include "scenario/scenario.h"

namespace {
const char* const kFileName = "fuzz.xml";

// Grids up to this size are expanded; a few hundred milliseconds under
// the sanitizers, so that a run tries many inputs instead of a few maps.
constexpr double kMaxExpandedPoints = 2000;

// The words of a blank-separated list.
double wordCount(const char* list) {
  double n = 0;
  for (const char* c = list; *c; ++c)
    if (!std::isspace(static_cast<unsigned char>(*c)) &&
        (c == list || std::isspace(static_cast<unsigned char>(c[-1]))))
      ++n;
  return n;
}

// An upper estimate of the <sweep> grid the input asks for: the product
// over <parameter>s of their value counts or steps, times the variants, with the overrides
// applied as the reader applies them (a missing element is created). Only a
// guard of the fuzzer's time: the reader itself counts and limits the grid.
double requestedGridPoints(const std::string& xml, const std::vector<std::string>& sets) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return 0;
  for (const std::string& set : sets) {
    vppsim::Override o;
    try {
      o = vppsim::parseOverride(set);
    } catch (const vppsim::ScenarioError&) {
      return 0;
    }
    tinyxml2::XMLElement* e = doc.RootElement();
    for (std::size_t begin = 0; !o.path.empty() && begin <= o.path.size();) {
      const std::size_t slash = std::min(o.path.find('/', begin), o.path.size());
      const std::string name = o.path.substr(begin, slash - begin);
      tinyxml2::XMLElement* child = e->FirstChildElement(name.c_str());
      e = child ? child : e->InsertNewChildElement(name.c_str());
      begin = slash + 1;
    }
    e->SetAttribute(o.attribute.c_str(), o.value.c_str());
  }
  const tinyxml2::XMLElement* sweep = doc.RootElement()->FirstChildElement("sweep");
  if (!sweep) return 0;
  // The grid is crossed with the variants: a <compare>'s, or a law axis's laws.
  double points = 1;
  if (const tinyxml2::XMLElement* compare = doc.RootElement()->FirstChildElement("compare")) {
    double variants = 0;
    for (const tinyxml2::XMLElement* v = compare->FirstChildElement("variant"); v;
         v = v->NextSiblingElement("variant"))
      ++variants;
    points = std::max(1.0, variants);
  }
  for (const tinyxml2::XMLElement* p = sweep->FirstChildElement("parameter"); p;
       p = p->NextSiblingElement("parameter")) {
    double n = 1;
    if (const char* laws = p->Attribute("laws")) {
      n = wordCount(laws);
    } else if (const char* values = p->Attribute("values")) {
      n = wordCount(values);
    } else if (const char* steps = p->Attribute("steps")) {
      n = std::strtod(steps, nullptr);
    }
    if (n > 1) points *= n;
  }
  return points;
}

[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s: %s\n", what, detail.c_str());
  std::abort();
}

// "fuzz.xml:12: ...", for a document without elements "fuzz.xml: ...", or
// "--set ..." for an error in an override.
bool namesWhere(const std::string& message) {
  if (message.compare(0, 6, "--set ") == 0) return true;
  const std::string prefix = std::string(kFileName) + ":";
  if (message.compare(0, prefix.size(), prefix) != 0) return false;
  const std::size_t at = prefix.size();
  if (at < message.size() && message[at] == ' ') return true;
  std::size_t digits = at;
  while (digits < message.size() && std::isdigit(static_cast<unsigned char>(message[digits]))) ++digits;
  return digits > at && digits < message.size() && message[digits] == ':';
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string xml(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  while (xml.compare(0, 6, "--set ") == 0) {
    const std::size_t end = xml.find('\n');
    sets.push_back(xml.substr(6, end == std::string::npos ? end : end - 6));
    xml.erase(0, end == std::string::npos ? xml.size() : end + 1);
  }
  const double points = requestedGridPoints(xml, sets);
  // Too large to expand quickly but small enough that the reader would:
  // valid and slow, not interesting. Larger grids go on: the reader must
  // reject them at once.
  if (points > kMaxExpandedPoints && points <= static_cast<double>(vppsim::kMaxSweepPoints)) return -1;
  try {
    std::vector<vppsim::Override> overrides;
    for (const std::string& set : sets) overrides.push_back(vppsim::parseOverride(set));
    const vppsim::Scenario scenario = vppsim::readScenarioText(xml, kFileName, overrides);
    // An accepted map holds every point of its grid, once per variant, no
    // more, no fewer.
    double grid = std::max<double>(1, static_cast<double>(scenario.sweep.variants.size()));
    for (const vppsim::SweepParameter& p : scenario.sweep.parameters) grid *= p.values.size();
    if (!scenario.sweep.parameters.empty() && static_cast<double>(scenario.sweep.points.size()) != grid)
      bug("accepted sweep with a wrong grid",
          std::to_string(scenario.sweep.points.size()) + " points for a grid of " + std::to_string(grid));
  } catch (const vppsim::ScenarioError& e) {
    if (!namesWhere(e.what())) bug("ScenarioError without file:line or --set", e.what());
  } catch (const std::exception& e) {
    bug((std::string("uncaught ") + typeid(e).name()).c_str(), e.what());
  } catch (...) {
    bug("uncaught exception", "not derived from std::exception");
  }
  return 0;
}
