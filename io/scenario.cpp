// Scenario XML reader (DESIGN.md "Scenario files"). tinyxml2 parses the file,
// the --set overrides are applied to the document, and only then is every
// element and attribute checked against its declaration: the ParamSpec lists
// of the model and the registered laws, and the tables below for the rest.
// Each error names where it came from: "file:line" for text from the file,
// "--set path@attr=value" for text an override put into the document.
#include "io/scenario.h"

#include "analysis/metrics.h"

#include <tinyxml2.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <utility>

namespace vppsim {
namespace {
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();

// A non-numeric attribute: any non-empty text when choices is empty, else
// one of choices. Absent and not required: default_value.
struct TextSpec {
  std::string name;
  bool required;
  std::string default_value;
  std::vector<std::string> choices;
};

struct IntegratorEntry {
  IntegratorKind kind;
  const char* name;
};
constexpr IntegratorEntry kIntegrators[] = {
    {IntegratorKind::Dopri5, "dopri5"},
    {IntegratorKind::SimbodyMerson, "simbody_merson"},
    {IntegratorKind::SimbodyCpodes, "simbody_cpodes"},
};

const std::vector<ParamSpec>& apexSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"height", Unit::Meter, 1.125, 0.0, 100.0, false, true, "CoM height y at apex"},
      {"vx", Unit::MeterPerSecond, 0.0, -50.0, 50.0, true, true, "forward CoM speed at apex"},
      {"trunk_angle", Unit::Radian, kPi / 2, 0.0, kPi, false, false,
       "trunk angle phi from +x, 90deg upright"},
      {"trunk_rate", Unit::RadianPerSecond, 0.0, -50.0, 50.0, true, true,
       "trunk angular rate at apex"},
  };
  return specs;
}

const std::vector<ParamSpec>& simulateSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"hops", Unit::Count, 20, 1, 1e6, true, true, "apex-to-apex hops to simulate"},
      {"max_time", Unit::Second, 60.0, 0.0, 1e5, false, true, "simulated time limit"},
      {"accuracy", Unit::None, 1e-8, 1e-14, 1e-2, true, true, "relative integration accuracy"},
  };
  return specs;
}

const TextSpec& integratorSpec() {
  static const TextSpec spec = [] {
    TextSpec s{"integrator", false, integratorName(IntegratorKind::Dopri5), {}};
    for (const IntegratorEntry& i : kIntegrators) s.choices.push_back(i.name);
    return s;
  }();
  return spec;
}

const std::vector<ParamSpec>& outputSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"trajectory_interval", Unit::Second, 0.005, 0.0, 10.0, true, true,
       "time between trajectory.csv rows; 0: no trajectory"},
  };
  return specs;
}

// One <expect> child: its numeric and text attributes.
struct ExpectSchema {
  std::string element;
  std::vector<ParamSpec> numbers;
  std::vector<TextSpec> texts;
};

const std::vector<ExpectSchema>& expectSchemas() {
  static const TextSpec metric{"metric", true, "", metricNames()};
  static const ParamSpec than{"than", Unit::None, kNoDefault, -kInf, kInf, false, false,
                              "bound on the metric"};
  static const std::vector<ExpectSchema> schemas = {
      {"near",
       {{"value", Unit::None, kNoDefault, -kInf, kInf, false, false, "expected value"},
        {"tolerance", Unit::None, kNoDefault, 0.0, kInf, true, false, "allowed |error|"}},
       {metric}},
      {"less", {than}, {metric}},
      {"greater", {than}, {metric}},
      {"settling_time",
       {{"fraction", Unit::None, 0.05, 0.0, 1.0, false, false,
         "settled: within this fraction of the initial deviation"},
        {"below", Unit::Second, kNoDefault, 0.0, kInf, false, false, "upper bound"},
        {"above", Unit::Second, 0.0, 0.0, kInf, true, false, "lower bound, 0: none"}},
       {{"signal", true, "", {"trunk_angle", "vx", "trunk_rate"}}}},
  };
  return schemas;
}

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A plain decimal number and nothing else: strtod alone would also accept
// leading blanks, hex, "nan" and "inf".
std::optional<double> parsePlain(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string expectedForm(Unit unit) {
  switch (unit) {
    case Unit::Radian: return "a number in rad, or in degrees with suffix deg (e.g. 110deg)";
    case Unit::RadianPerSecond:
      return "a number in rad/s, or in degrees with suffix deg/s (e.g. 50deg/s)";
    case Unit::None: return "a plain number";
    case Unit::Count: return "an integer";
    default: return std::string("a plain number in SI units (") + unitSymbol(unit) + ")";
  }
}

bool isXmlName(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  if (path.empty()) return parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t slash = path.find('/', begin);
    parts.push_back(path.substr(begin, slash - begin));
    if (slash == std::string::npos) return parts;
    begin = slash + 1;
  }
}

std::string overrideText(const Override& o) {
  return "--set " + (o.text.empty() ? o.path + "@" + o.attribute + "=" + o.value : o.text);
}

struct Values {
  ParamValues numbers;
  std::map<std::string, std::string> texts;
};

using Children = std::map<std::string, const XMLElement*>;

const XMLElement* find(const Children& c, const std::string& name) {
  const auto it = c.find(name);
  return it == c.end() ? nullptr : it->second;
}

// Validates one document. Remembers which nodes and attributes the overrides
// created, so that an error in them names the override, not a file line.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void applyOverrides(XMLElement* root, const std::vector<Override>& overrides) {
    for (const Override& o : overrides) {
      XMLElement* e = root;
      for (const std::string& name : splitPath(o.path)) e = childFor(e, name, overrideText(o));
      e->SetAttribute(o.attribute.c_str(), o.value.c_str());
      set_by_[{e, o.attribute}] = overrideText(o);
    }
  }

  Scenario read(const XMLElement* root) const {
    Scenario s;
    checkAttributes(root, {"name"});
    s.name = text(root, {"name", true, "", {}});
    const Children c = children(
        root, {"description", "model", "control", "initial", "simulate", "output", "expect"});
    s.description = description(find(c, "description"));
    s.model = model(find(c, "model"));
    s.control = control(find(c, "control"));
    s.initial = initial(find(c, "initial"));
    s.simulate = simulate(find(c, "simulate"));
    s.output = output(find(c, "output"));
    s.expects = expects(find(c, "expect"));
    return s;
  }

 private:
  // The named child of an override's path, created if missing. A law slot
  // holds one law, so naming another law replaces it.
  XMLElement* childFor(XMLElement* parent, const std::string& name, const std::string& origin) {
    if (XMLElement* c = parent->FirstChildElement(name.c_str())) return c;
    if (isLawSlot(parent)) {
      forgetChildren(parent);
      parent->DeleteChildren();
    }
    XMLElement* c = parent->GetDocument()->NewElement(name.c_str());
    parent->InsertEndChild(c);
    created_by_.emplace(c, origin);
    return c;
  }

  static bool isLawSlot(const XMLElement* e) {
    const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
    if (!parent || std::strcmp(parent->Name(), "control") != 0) return false;
    for (Slot slot : allSlots())
      if (std::strcmp(e->Name(), slotName(slot)) == 0) return true;
    return false;
  }

  // Drops the records of the nodes below n before they are deleted:
  // tinyxml2 reuses their memory for the nodes created next.
  void forgetChildren(const XMLNode* n) {
    for (const XMLNode* c = n->FirstChild(); c; c = c->NextSibling()) {
      created_by_.erase(c);
      for (auto it = set_by_.begin(); it != set_by_.end();)
        it = it->first.first == c ? set_by_.erase(it) : std::next(it);
      forgetChildren(c);
    }
  }

  std::string where(const XMLNode* n, const std::string& attr = "") const {
    if (!attr.empty()) {
      const auto it = set_by_.find({n, attr});
      if (it != set_by_.end()) return it->second;
    }
    const auto it = created_by_.find(n);
    if (it != created_by_.end()) return it->second;
    int line = n->GetLineNum();
    if (const XMLElement* e = n->ToElement(); e && !attr.empty())
      for (const auto* a = e->FirstAttribute(); a; a = a->Next())
        if (attr == a->Name()) line = a->GetLineNum();
    return file_ + ":" + std::to_string(line);
  }

  // "<where>: <element> attr: what"
  [[noreturn]] void failAttr(const XMLElement* e, const std::string& attr,
                             const std::string& what) const {
    throw ScenarioError(where(e, attr) + ": <" + e->Name() + "> " + attr + ": " + what);
  }

  // "<where of at>: <element> what"
  [[noreturn]] void failElem(const XMLElement* e, const std::string& what,
                             const XMLNode* at = nullptr) const {
    throw ScenarioError(where(at ? at : e) + ": <" + e->Name() + "> " + what);
  }

  void checkAttributes(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
      bool known = false;
      for (const auto& name : allowed) known = known || name == a->Name();
      if (!known)
        failAttr(e, a->Name(), std::string("unknown attribute; allowed: ") + join(allowed));
    }
  }

  void checkNoText(const XMLElement* e) const {
    for (const XMLNode* n = e->FirstChild(); n; n = n->NextSibling())
      if (n->ToText())
        failElem(e, std::string("unexpected text \"") + n->Value() +
                        "\"; only child elements and attributes are allowed here", n);
  }

  // The child elements of e by name: known and at most one of each.
  Children children(const XMLElement* e, const std::vector<std::string>& allowed) const {
    checkNoText(e);
    Children found;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      bool known = false;
      for (const auto& name : allowed) known = known || name == c->Name();
      if (!known)
        failElem(e, std::string("unknown element <") + c->Name() + ">; allowed: " + join(allowed),
                 c);
      if (!found.emplace(c->Name(), c).second)
        failElem(e, std::string("duplicate element <") + c->Name() + ">; it may appear once", c);
    }
    return found;
  }

  // The attribute as SI value (degrees converted for angles), nothing if
  // absent; malformed or out-of-range text is an error.
  std::optional<double> number(const XMLElement* e, const ParamSpec& spec) const {
    const char* raw = e ? e->Attribute(spec.name.c_str()) : nullptr;
    if (!raw) return std::nullopt;
    std::string text = raw;
    const std::string got = std::string("got \"") + raw + "\"";
    double scale = 1.0;
    const bool deg_s = endsWith(text, "deg/s");
    if (deg_s || endsWith(text, "deg")) {
      if (spec.unit == Unit::Radian && deg_s)
        failAttr(e, spec.name, got + "; an angle in degrees is written with suffix deg");
      if (spec.unit == Unit::RadianPerSecond && !deg_s)
        failAttr(e, spec.name, got + "; an angular rate in degrees is written with suffix deg/s");
      if (spec.unit != Unit::Radian && spec.unit != Unit::RadianPerSecond)
        failAttr(e, spec.name,
                 got + ", but \"deg\" is allowed only on angles and angular rates; this value "
                       "is in " + unitSymbol(spec.unit) + ", write " + expectedForm(spec.unit));
      text.resize(text.size() - (deg_s ? 5 : 3));
      scale = kPi / 180.0;
    }
    const std::optional<double> plain = parsePlain(text);
    if (!plain)
      failAttr(e, spec.name, "malformed number, " + got + "; expected " + expectedForm(spec.unit));
    const double value = *plain * scale;
    if (spec.unit == Unit::Count && value != std::floor(value))
      failAttr(e, spec.name, "must be an integer, " + got);
    if (!spec.inRange(value))
      failAttr(e, spec.name, "must be in " + spec.rangeText() + ", got " + formatValue(spec, value));
    return value;
  }

  std::string text(const XMLElement* e, const TextSpec& spec) const {
    const std::string allowed = spec.choices.empty() ? "any non-empty text" : join(spec.choices);
    const char* raw = e ? e->Attribute(spec.name.c_str()) : nullptr;
    if (!raw) {
      if (spec.required) failAttr(e, spec.name, "required, allowed: " + allowed);
      return spec.default_value;
    }
    bool ok = *raw != '\0';
    if (!spec.choices.empty()) {
      ok = false;
      for (const auto& c : spec.choices) ok = ok || c == raw;
    }
    if (!ok) failAttr(e, spec.name, std::string("got \"") + raw + "\", allowed: " + allowed);
    return raw;
  }

  // A leaf element's attributes, defaults filled in. e may be null (element
  // absent) only when nothing is required.
  Values read(const XMLElement* e, const std::vector<ParamSpec>& numbers,
              const std::vector<TextSpec>& texts = {}) const {
    if (e) {
      std::vector<std::string> allowed;
      for (const auto& s : numbers) allowed.push_back(s.name);
      for (const auto& s : texts) allowed.push_back(s.name);
      checkAttributes(e, allowed);
      children(e, {});
    }
    Values v;
    for (const ParamSpec& spec : numbers) {
      const std::optional<double> x = number(e, spec);
      if (!x && spec.required()) {
        if (!e) throw std::logic_error("no default for required parameter " + spec.name);
        failAttr(e, spec.name, "required, allowed: " + spec.rangeText());
      }
      v.numbers[spec.name] = x ? *x : spec.default_value;
    }
    for (const TextSpec& spec : texts) v.texts[spec.name] = text(e, spec);
    return v;
  }

  std::string description(const XMLElement* e) const {
    if (!e) return "";
    checkAttributes(e, {});
    std::string text;
    for (const XMLNode* n = e->FirstChild(); n; n = n->NextSibling()) {
      if (n->ToElement())
        failElem(e, std::string("unexpected element <") + n->Value() + ">; only text is allowed",
                 n);
      if (n->ToText()) text += n->Value();
    }
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
  }

  ModelParams model(const XMLElement* e) const {
    ModelParams p = defaultTslipParams();
    if (!e) return p;
    checkAttributes(e, {"type"});
    text(e, {"type", false, "tslip", {"tslip"}});
    const Children c = children(e, {"trunk", "leg", "gravity"});
    const ParamValues trunk = read(find(c, "trunk"), trunkParamSpecs()).numbers;
    p.trunk = {trunk.at("mass"), trunk.at("inertia"), trunk.at("hip_to_com")};
    p.gravity = read(find(c, "gravity"), gravityParamSpecs()).numbers.at("g");
    readLeg(find(c, "leg"), p);
    try {
      validate(p);
    } catch (const std::invalid_argument& x) {
      failElem(e, std::string("invalid model: ") + x.what());
    }
    return p;
  }

  // Leg stiffness is given either directly or relative to m g / l_0 ([P1]
  // 2.1.2); the relative form needs trunk mass and gravity, read before.
  void readLeg(const XMLElement* e, ModelParams& p) const {
    std::vector<std::string> allowed;
    for (const auto& s : legParamSpecs()) allowed.push_back(s.name);
    if (e) {
      checkAttributes(e, allowed);
      children(e, {});
    }
    ParamValues v;
    std::set<std::string> given;
    for (const ParamSpec& spec : legParamSpecs()) {
      const std::optional<double> x = number(e, spec);
      if (x) given.insert(spec.name);
      v[spec.name] = x.value_or(spec.default_value);
    }
    if (given.count("stiffness") && given.count("relative_stiffness")) {
      const bool relative_overridden = set_by_.count({e, "relative_stiffness"}) > 0;
      throw ScenarioError(where(e, relative_overridden ? "relative_stiffness" : "stiffness") +
                          ": <leg> stiffness: not allowed together with relative_stiffness; "
                          "give one of them");
    }
    p.leg.rest_length = v.at("rest_length");
    p.leg.damping_ratio = v.at("damping_ratio");
    p.leg.stiffness = given.count("stiffness")
                          ? v.at("stiffness")
                          : stiffnessFromRelative(v.at("relative_stiffness"), p);
  }

  std::map<Slot, LawChoice> control(const XMLElement* e) const {
    Children c;
    if (e) {
      checkAttributes(e, {});
      std::vector<std::string> names;
      for (Slot slot : allSlots()) names.push_back(slotName(slot));
      c = children(e, names);
    }
    std::map<Slot, LawChoice> laws;
    for (Slot slot : allSlots()) laws[slot] = law(slot, find(c, slotName(slot)));
    return laws;
  }

  LawChoice law(Slot slot, const XMLElement* e) const {
    if (!e) {
      const LawEntry* entry = findLaw(slot, defaultLawName(slot));
      if (!entry) throw std::logic_error(std::string("default law ") + defaultLawName(slot) + " not registered");
      return {entry->name, read(nullptr, entry->params).numbers};
    }
    checkAttributes(e, {});
    checkNoText(e);
    const XMLElement* l = e->FirstChildElement();
    if (!l) failElem(e, "needs one law element; registered: " + lawNames(slot));
    if (const XMLElement* extra = l->NextSiblingElement())
      failElem(e, std::string("second law element <") + extra->Name() + ">; give exactly one",
               extra);
    const LawEntry* entry = findLaw(slot, l->Name());
    if (!entry)
      failElem(e, std::string("unknown law <") + l->Name() + ">; registered: " + lawNames(slot),
               l);
    return {entry->name, read(l, entry->params).numbers};
  }

  ApexState initial(const XMLElement* e) const {
    const XMLElement* apex = nullptr;
    if (e) {
      checkAttributes(e, {});
      apex = find(children(e, {"apex"}), "apex");
    }
    const ParamValues v = read(apex, apexSpecs()).numbers;
    return {v.at("height"), v.at("trunk_angle"), v.at("vx"), v.at("trunk_rate")};
  }

  SimulateOptions simulate(const XMLElement* e) const {
    const Values v = read(e, simulateSpecs(), {integratorSpec()});
    SimulateOptions o;
    o.hops = static_cast<int>(v.numbers.at("hops"));
    o.max_time = v.numbers.at("max_time");
    o.accuracy = v.numbers.at("accuracy");
    for (const IntegratorEntry& i : kIntegrators)
      if (v.texts.at("integrator") == i.name) o.integrator = i.kind;
    return o;
  }

  OutputOptions output(const XMLElement* e) const {
    const Values v = read(e, outputSpecs(), {{"plots", false, "true", {"true", "false"}}});
    return {v.numbers.at("trajectory_interval"), v.texts.at("plots") == "true"};
  }

  std::vector<Expectation> expects(const XMLElement* e) const {
    std::vector<Expectation> list;
    if (!e) return list;
    checkAttributes(e, {"outcome"});
    checkNoText(e);
    const std::string outcome = text(e, {"outcome", false, "", finalOutcomeNames()});
    if (!outcome.empty()) {
      Expectation x;
      x.kind = "outcome";
      x.outcome = outcome;
      x.line = e->GetLineNum();
      list.push_back(x);
    }
    std::vector<std::string> allowed;
    for (const auto& s : expectSchemas()) allowed.push_back(s.element);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const ExpectSchema* schema = nullptr;
      for (const auto& s : expectSchemas())
        if (s.element == c->Name()) schema = &s;
      if (!schema)
        failElem(e, std::string("unknown element <") + c->Name() + ">; allowed: " + join(allowed),
                 c);
      list.push_back(expectation(c, *schema));
    }
    return list;
  }

  Expectation expectation(const XMLElement* e, const ExpectSchema& schema) const {
    const Values v = read(e, schema.numbers, schema.texts);
    const ParamValues& n = v.numbers;
    Expectation x;
    x.kind = schema.element;
    x.line = e->GetLineNum();
    if (v.texts.count("metric")) x.metric = v.texts.at("metric");
    if (x.kind == "near") {
      x.value = n.at("value");
      x.tolerance = n.at("tolerance");
    } else if (x.kind == "settling_time") {
      x.signal = v.texts.at("signal");
      x.fraction = n.at("fraction");
      x.below = n.at("below");
      x.above = n.at("above");
      // A window [above, below) that is empty can never be met.
      const ParamSpec& above = schema.numbers.back();
      if (x.above >= x.below)
        failAttr(e, "above", "must be less than below (" + formatValue(above, x.below) +
                                 " s), got " + formatValue(above, x.above));
    } else {
      x.value = n.at("than");
    }
    return x;
  }

  std::string file_;
  std::map<const XMLNode*, std::string> created_by_;
  std::map<std::pair<const XMLNode*, std::string>, std::string> set_by_;
};
}  // namespace

const char* integratorName(IntegratorKind k) {
  for (const IntegratorEntry& i : kIntegrators)
    if (i.kind == k) return i.name;
  return "?";
}

Override parseOverride(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::size_t eq = at == std::string::npos ? std::string::npos : text.find('=', at);
  bool ok = eq != std::string::npos;
  Override o;
  if (ok) {
    o = {text.substr(0, at), text.substr(at + 1, eq - at - 1), text.substr(eq + 1), text};
    ok = isXmlName(o.attribute);
    for (const std::string& part : splitPath(o.path)) ok = ok && isXmlName(part);
  }
  if (!ok)
    throw ScenarioError("--set " + text +
                        ": malformed override; expected path@attribute=value, e.g. "
                        "control/leg_placement/vbla@mu=0.3 or @name=x for <scenario> itself");
  return o;
}

Scenario readScenarioText(const std::string& xml, const std::string& name_for_messages,
                          const std::vector<Override>& overrides) {
  XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() repeats name and line before the detail; keep only the detail.
    const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    const std::size_t colon = full.find(": ");
    const std::string detail = colon == std::string::npos ? "" : " (" + full.substr(colon + 2) + ")";
    const int line = doc.ErrorLineNum();
    throw ScenarioError(name_for_messages + (line > 0 ? ":" + std::to_string(line) : "") +
                        ": XML syntax error: " + doc.ErrorName() + detail);
  }
  XMLElement* root = doc.RootElement();
  if (!root) throw ScenarioError(name_for_messages + ": no root element; expected <scenario>");
  if (std::strcmp(root->Name(), "scenario") != 0)
    throw ScenarioError(name_for_messages + ":" + std::to_string(root->GetLineNum()) +
                        ": root element is <" + root->Name() + ">; expected <scenario>");
  if (const XMLElement* second = root->NextSiblingElement())
    throw ScenarioError(name_for_messages + ":" + std::to_string(second->GetLineNum()) +
                        ": second top-level element <" + second->Name() +
                        ">; a file holds one <scenario>");
  Reader reader(name_for_messages);
  reader.applyOverrides(root, overrides);
  return reader.read(root);
}

Scenario readScenarioFile(const std::string& path, const std::vector<Override>& overrides) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ScenarioError(path + ": cannot read: " + std::strerror(errno));
  std::string xml;
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) xml.append(buffer, n);
  const bool failed = std::ferror(f) != 0;
  const int error = errno;
  std::fclose(f);
  if (failed) throw ScenarioError(path + ": cannot read: " + std::strerror(error));
  Scenario s = readScenarioText(xml, path, overrides);
  s.file = path;
  return s;
}

}  // namespace vppsim
