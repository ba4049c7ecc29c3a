// The plugin SDK, installed as <vppsim/plugin.h>: everything a control law
// built outside vppsim needs (docs/plugins.md walks through one).
//
// A plugin is a shared library that defines one entry point with
// VPPSIM_PLUGIN. Its registration function receives a PluginRegistrar and
// adds LawEntry declarations to it, the same declarations the built-in laws
// have in controllers/registry.cpp (controllers/law_entry.h): a name, a
// summary, ParamSpec parameters with unit, default and range, the sensors and
// one factory, whose type is the slot. The scenario reader validates a plugin
// law's parameters, `vppsim list` shows them and errors name file:line,
// exactly as for a built-in law, because they are the same declarations.
//
// Why this way:
// - Registration is one explicit call that vppsim makes after dlopen, never a
//   static initialiser: the order of static initialisers across libraries is
//   unspecified, and a library that registers as a side effect of loading
//   cannot be refused.
// - The entry point first compares what both sides were built with (the API
//   version and the sizes of the structures that cross the boundary). A
//   plugin built against another SDK refuses to register, and vppsim names
//   both versions and says to rebuild the plugin, rather than crashing on a
//   structure of another layout.
// - A law's name is namespaced, "lab.trunk_pd": the built-in laws have no
//   dot, so a plugin law can never take one's place, and a name two loaded
//   laws share is refused.
//
// Threads: a sweep builds one hopper per grid point on several worker threads
// at once, so a law's factory and its hooks (check, nominal_vpp_angle, ...)
// are called from several threads concurrently. They must not modify shared
// state. A law object is used by the one thread whose hopper made it; its
// const methods (stanceTorque, ...) must not keep mutable state either, or a
// run would depend on what ran before it (controllers/laws.h).
#pragma once

#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "bodies/export.h"
#include "bodies/parameters.h"
#include "bodies/signals.h"
#include "controllers/law_entry.h"
#include "controllers/laws.h"

// Raised whenever a structure that crosses the boundary, a law interface or
// the meaning of a call changes (docs/plugins.md, "What the SDK keeps
// stable").
#define VPPSIM_PLUGIN_API_VERSION 1
// The entry point's name, which VPPSIM_PLUGIN defines and vppsim looks up.
#define VPPSIM_PLUGIN_ENTRY "vppsim_plugin_register"

extern "C" {
// What one side of the boundary was built with. Plain C, and its layout is
// frozen: a plugin of any API version reads and writes it alike, so that a
// mismatch can always be reported.
struct vppsim_plugin_abi {
  std::uint32_t api_version;
  std::uint32_t sizeof_law_entry;
  std::uint32_t sizeof_param_spec;
  std::uint32_t sizeof_param_values;
  std::uint32_t sizeof_signals;
  std::uint32_t sizeof_signal_view;
  std::uint32_t sizeof_model_params;
  std::uint32_t sizeof_registrar;
  const char* plugin_name;     // the plugin's own name and version (summary.json); null on vppsim's side
  const char* plugin_version;
};

// What the entry point returns.
enum { VPPSIM_PLUGIN_REGISTERED = 0, VPPSIM_PLUGIN_REFUSED = 1, VPPSIM_PLUGIN_FAILED = 2 };
}

namespace vppsim {

// Collects the laws a plugin registers. vppsim checks them after the entry
// point returns (a namespaced name no other law has, a factory, defaults in
// their ranges) and refuses the whole library when one is wrong.
class PluginRegistrar {
 public:
  // Adds a law; its slot is the type of its factory (entry.make).
  void add(LawEntry entry) { laws_.push_back(std::move(entry)); }
  const std::vector<LawEntry>& laws() const { return laws_; }
  // What the registration function threw, set by VPPSIM_PLUGIN.
  std::string error;

 private:
  std::vector<LawEntry> laws_;
};

// This side's build, as compiled here: inline, so that a plugin's copy holds
// the sizes the plugin was compiled with.
inline vppsim_plugin_abi pluginAbi(const char* name = nullptr, const char* version = nullptr) {
  return {VPPSIM_PLUGIN_API_VERSION,
          static_cast<std::uint32_t>(sizeof(LawEntry)),
          static_cast<std::uint32_t>(sizeof(ParamSpec)),
          static_cast<std::uint32_t>(sizeof(ParamValues)),
          static_cast<std::uint32_t>(sizeof(Signals)),
          static_cast<std::uint32_t>(sizeof(SignalView)),
          static_cast<std::uint32_t>(sizeof(ModelParams)),
          static_cast<std::uint32_t>(sizeof(PluginRegistrar)),
          name,
          version};
}

// The differences between two builds, "plugin API 2 against 1, LawEntry 320
// bytes against 312", or "" when they agree.
inline std::string abiDifference(const vppsim_plugin_abi& a, const vppsim_plugin_abi& b) {
  std::string text;
  const auto compare = [&text](const char* what, std::uint32_t x, std::uint32_t y, const char* unit) {
    if (x != y)
      text += (text.empty() ? "" : ", ") + std::string(what) + " " + std::to_string(x) + unit + " against " +
              std::to_string(y);
  };
  compare("plugin API", a.api_version, b.api_version, "");
  if (a.api_version != b.api_version) return text;  // the sizes of another API say nothing more
  compare("LawEntry", a.sizeof_law_entry, b.sizeof_law_entry, " bytes");
  compare("ParamSpec", a.sizeof_param_spec, b.sizeof_param_spec, " bytes");
  compare("ParamValues", a.sizeof_param_values, b.sizeof_param_values, " bytes");
  compare("Signals", a.sizeof_signals, b.sizeof_signals, " bytes");
  compare("SignalView", a.sizeof_signal_view, b.sizeof_signal_view, " bytes");
  compare("ModelParams", a.sizeof_model_params, b.sizeof_model_params, " bytes");
  compare("PluginRegistrar", a.sizeof_registrar, b.sizeof_registrar, " bytes");
  return text;
}

}  // namespace vppsim

// The signature of the entry point.
using vppsim_plugin_register_fn = int (*)(const vppsim_plugin_abi* host, vppsim_plugin_abi* plugin,
                                          vppsim::PluginRegistrar* registrar);

// Defines the plugin's entry point. NAME and VERSION are string literals
// (summary.json and the sweep journal record them); REGISTER is a function
// void(vppsim::PluginRegistrar&) that adds the plugin's laws. The entry
// reports the plugin's build, refuses a vppsim of another build without
// touching the registrar, and turns an exception of REGISTER into a refusal
// with its message.
#define VPPSIM_PLUGIN(NAME, VERSION, REGISTER)                                                          \
  extern "C" VPPSIM_API int vppsim_plugin_register(const vppsim_plugin_abi* host, vppsim_plugin_abi* plugin, \
                                                   ::vppsim::PluginRegistrar* registrar) {              \
    *plugin = ::vppsim::pluginAbi(NAME, VERSION);                                                       \
    if (!::vppsim::abiDifference(*host, *plugin).empty()) return VPPSIM_PLUGIN_REFUSED;                  \
    try {                                                                                               \
      REGISTER(*registrar);                                                                             \
    } catch (const std::exception& e) {                                                                 \
      registrar->error = e.what();                                                                      \
      return VPPSIM_PLUGIN_FAILED;                                                                      \
    }                                                                                                   \
    return VPPSIM_PLUGIN_REGISTERED;                                                                    \
  }
