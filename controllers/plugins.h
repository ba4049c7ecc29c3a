// Loading plugin laws (docs/plugins.md): the libraries the user names with
// --plugin PATH and those in the folders of VPPSIM_PLUGIN_PATH, never one a
// scenario names. Each library is hashed, dlopen'ed, asked through its
// entry point (controllers/plugin.h) to register its laws after the build
// handshake, and its laws are checked and added to the registry. What was
// loaded is kept for the reproducibility records (summary.json, the sweep
// journal); what was skipped, for the reader's message when a scenario
// requires a law that no loaded library provides.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vppsim {

// A library that registered its laws.
struct LoadedPlugin {
  std::string path;                // canonical
  std::string name, version;       // as the plugin reports them (VPPSIM_PLUGIN)
  std::string sha256;              // of the file's bytes, read just before dlopen
  std::vector<std::string> laws;   // the names it registered, in its order
};

// A library of VPPSIM_PLUGIN_PATH that was not loaded, and why.
struct SkippedPlugin {
  std::string path, reason;
};

// A library named by --plugin that cannot be loaded, or a plugin's laws that
// vppsim refuses: bad input, exit status 2 (app/cli.cpp).
class PluginError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Loads every library of `paths` (--plugin, in order; any failure throws
// PluginError naming the library and the reason), then every *.so of the
// folders of `search_path` (VPPSIM_PLUGIN_PATH: folders separated by ':',
// files in name order; one that fails is skipped), a library already loaded
// being skipped either way. Writes one line per library to `log`: what it
// loaded (name, version, laws) or what it skipped and why. Call once, at
// start-up, before anything reads the registry (controllers/registry.h).
void loadPlugins(const std::vector<std::string>& paths, const std::string& search_path, std::ostream& log);

// In load order.
const std::vector<LoadedPlugin>& loadedPlugins();
const std::vector<SkippedPlugin>& skippedPlugins();

}  // namespace vppsim
