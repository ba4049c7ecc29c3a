// A test plugin built against another plugin API: its entry point is the
// one VPPSIM_PLUGIN of an SDK with API version VPPSIM_PLUGIN_API_VERSION + 1
// compiles to, written out, since this tree has only its own SDK. It reports
// its build and refuses vppsim's without registering anything.
#include <vppsim/plugin.h>

extern "C" VPPSIM_API int vppsim_plugin_register(const vppsim_plugin_abi* host, vppsim_plugin_abi* plugin,
                                                 vppsim::PluginRegistrar*) {
  *plugin = vppsim::pluginAbi("test-other-api", "9.9");
  plugin->api_version = VPPSIM_PLUGIN_API_VERSION + 1;
  return host->api_version == plugin->api_version ? VPPSIM_PLUGIN_REGISTERED : VPPSIM_PLUGIN_REFUSED;
}
