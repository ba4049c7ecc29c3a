// The plugin loader; see plugins.h. A library, once its entry point has been
// called, is never closed: the laws' code, their vtables and the lambdas of
// their factories live in it for as long as the registry holds them.
#include "controllers/plugins.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <regex>
#include <set>
#include <variant>

#include <dlfcn.h>

#include "controllers/plugin.h"
#include "controllers/registry.h"
#include "controllers/sha256.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;

std::vector<LoadedPlugin>& loaded() {
  static std::vector<LoadedPlugin> list;
  return list;
}

std::vector<SkippedPlugin>& skipped() {
  static std::vector<SkippedPlugin> list;
  return list;
}

// "lab.trunk_pd": a namespace and a name, lowercase, at least one dot. The
// built-in laws have none, so a plugin law never shadows one.
bool isNamespacedName(const std::string& name) {
  static const std::regex pattern("[a-z][a-z0-9_]*(\\.[a-z][a-z0-9_]*)+");
  return std::regex_match(name, pattern);
}

bool isAttributeName(const std::string& name) {
  static const std::regex pattern("[a-z][a-z0-9_]*");
  return std::regex_match(name, pattern);
}

// Where a registered law's name came from, for a clash's message.
std::string ownerOf(const std::string& law) {
  for (const LoadedPlugin& p : loaded())
    if (std::find(p.laws.begin(), p.laws.end(), law) != p.laws.end())
      return p.path + " (plugin " + p.name + " " + p.version + ")";
  return "vppsim's built-in laws";
}

// What is wrong with a plugin's law, or "" when it may be registered: the
// checks ControlLawRegistry.FindSortedUnknown makes of the built-in laws.
std::string lawProblem(const LawEntry& e, const std::set<std::string>& earlier) {
  const std::string law = "law <" + e.name + ">: ";
  if (!isNamespacedName(e.name))
    return "law name \"" + e.name +
           "\": a plugin law's name is namespaced, lowercase, with a dot, as lab.trunk_pd";
  if (earlier.count(e.name)) return law + "registered twice by this library";
  if (slotOfLawNamed(e.name)) return law + "clashes with the law of that name from " + ownerOf(e.name);
  if (e.summary.empty()) return law + "has no summary (the line `vppsim list` shows)";
  if (!std::visit([](const auto& factory) { return static_cast<bool>(factory); }, e.make))
    return law + "has no factory";
  if ((e.sensors & ~kFullState) != 0) return law + "declares sensors that bodies/signals.h does not have";
  std::set<std::string> names;
  for (const ParamSpec& p : e.params) {
    const std::string param = law + "parameter \"" + p.name + "\": ";
    if (!isAttributeName(p.name)) return param + "not an attribute name (lowercase letters, digits, _)";
    if (!names.insert(p.name).second) return param + "declared twice";
    if (static_cast<std::size_t>(p.unit) >= std::size(kUnits)) return param + "unknown unit";
    if (!(p.range.min <= p.range.max)) return param + "empty range";
    if (!p.list && !p.optional && !std::isnan(p.default_value) && !p.inRange(p.default_value))
      return param + "default " + formatValue(p, p.default_value) + " outside its range " + p.rangeText();
  }
  return "";
}

// Loads one library and registers its laws, or throws PluginError with the
// reason (the caller names the library).
LoadedPlugin load(const fs::path& path) {
  LoadedPlugin record;
  record.path = path.string();
  record.sha256 = sha256OfFile(record.path);
  dlerror();
  void* handle = dlopen(record.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw PluginError(std::string("cannot be loaded: ") + dlerror());
  const auto entry = reinterpret_cast<vppsim_plugin_register_fn>(dlsym(handle, VPPSIM_PLUGIN_ENTRY));
  if (!entry) {
    dlclose(handle);
    throw PluginError(std::string("has no entry point ") + VPPSIM_PLUGIN_ENTRY +
                      ": not a vppsim plugin (a plugin defines it with VPPSIM_PLUGIN, <vppsim/plugin.h>)");
  }
  const vppsim_plugin_abi host = pluginAbi();
  vppsim_plugin_abi plugin{};
  PluginRegistrar registrar;
  const int status = entry(&host, &plugin, &registrar);
  const std::string rebuild = ": rebuild the plugin against this vppsim's SDK";
  if (plugin.api_version != host.api_version)
    throw PluginError("was built for vppsim plugin API " + std::to_string(plugin.api_version) +
                      ", and this vppsim has plugin API " + std::to_string(host.api_version) + rebuild);
  if (const std::string difference = abiDifference(plugin, host); !difference.empty())
    throw PluginError("was built for plugin API " + std::to_string(plugin.api_version) +
                      ", as this vppsim, but with structures of other sizes (the plugin's " + difference + ")" +
                      rebuild);
  if (status == VPPSIM_PLUGIN_REFUSED) throw PluginError("refused this vppsim's build" + rebuild);
  if (status != VPPSIM_PLUGIN_REGISTERED)
    throw PluginError("its registration failed" + (registrar.error.empty() ? "" : ": " + registrar.error));
  if (!plugin.plugin_name || !*plugin.plugin_name || !plugin.plugin_version || !*plugin.plugin_version)
    throw PluginError("reports no name or version (VPPSIM_PLUGIN(NAME, VERSION, ...))");
  record.name = plugin.plugin_name;
  record.version = plugin.plugin_version;
  // One word each: the sweep journal's record of a library is its words.
  static const std::regex word("[A-Za-z0-9._+-]+");
  if (!std::regex_match(record.name, word) || !std::regex_match(record.version, word))
    throw PluginError("name \"" + record.name + "\" or version \"" + record.version +
                      "\" is not one word of letters, digits and . _ + -");
  if (registrar.laws().empty()) throw PluginError("registered no law");
  // All or nothing: a library with one wrong law adds none.
  std::set<std::string> names;
  for (const LawEntry& e : registrar.laws()) {
    if (const std::string problem = lawProblem(e, names); !problem.empty()) throw PluginError(problem);
    names.insert(e.name);
  }
  for (const LawEntry& e : registrar.laws()) {
    record.laws.push_back(e.name);
    addPluginLaw(e);
  }
  return record;
}

// The line of a loaded library: "lab 1.0.0, laws lab.trunk_pd (hip_torque)".
std::string loadedText(const LoadedPlugin& p) {
  std::string laws;
  for (const std::string& law : p.laws)
    laws += (laws.empty() ? "" : ", ") + law + " (" + slotName(*slotOfLawNamed(law)) + ")";
  return p.name + " " + p.version + ", laws " + laws;
}

bool alreadyLoaded(const fs::path& path) {
  for (const LoadedPlugin& p : loaded())
    if (p.path == path.string()) return true;
  return false;
}

std::vector<std::string> folders(const std::string& search_path) {
  std::vector<std::string> list;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = search_path.find(':', begin);
    const std::string folder = search_path.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (!folder.empty()) list.push_back(folder);
    if (end == std::string::npos) return list;
    begin = end + 1;
  }
}

void skip(const std::string& path, const std::string& reason, std::ostream& log) {
  skipped().push_back({path, reason});
  log << "vppsim: plugin " << path << ": skipped: " << reason << "\n";
}
}  // namespace

void loadPlugins(const std::vector<std::string>& paths, const std::string& search_path, std::ostream& log) {
  for (const std::string& given : paths) {
    std::error_code error;
    const fs::path path = fs::canonical(given, error);
    if (error) throw PluginError("--plugin " + given + ": no such library (" + error.message() + ")");
    if (alreadyLoaded(path)) {
      log << "vppsim: plugin " << path.string() << ": skipped: already loaded\n";
      continue;
    }
    try {
      loaded().push_back(load(path));
    } catch (const PluginError& e) {
      throw PluginError("--plugin " + path.string() + ": " + e.what());
    }
    log << "vppsim: plugin " << path.string() << ": loaded " << loadedText(loaded().back()) << "\n";
  }
  for (const std::string& folder : folders(search_path)) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
      skip(folder, "VPPSIM_PLUGIN_PATH names no folder", log);
      continue;
    }
    std::vector<fs::path> files;
    for (const fs::directory_entry& f : fs::directory_iterator(folder, error)) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      if (file.extension() != ".so") {
        skip(file.string(), "not a plugin library (*.so)", log);
        continue;
      }
      const fs::path path = fs::canonical(file, error);
      if (error || !fs::is_regular_file(path)) {
        skip(file.string(), "not a regular file", log);
        continue;
      }
      if (alreadyLoaded(path)) {
        skip(path.string(), "already loaded", log);
        continue;
      }
      try {
        loaded().push_back(load(path));
        log << "vppsim: plugin " << path.string() << ": loaded " << loadedText(loaded().back()) << "\n";
      } catch (const PluginError& e) {
        skip(path.string(), e.what(), log);
      }
    }
  }
}

const std::vector<LoadedPlugin>& loadedPlugins() { return loaded(); }
const std::vector<SkippedPlugin>& skippedPlugins() { return skipped(); }

}  // namespace vppsim
