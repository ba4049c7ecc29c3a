// A test plugin whose law's name has no namespace ("hold"): refused, since a
// plugin law's name must have a dot, so that it can never be a built-in one.
#include <memory>

#include <vppsim/plugin.h>

namespace {
using namespace vppsim;

void registerLaws(PluginRegistrar& registrar) {
  LawEntry law;
  law.name = "hold";
  law.summary = "a law named without a namespace (a test plugin)";
  law.make = Factory<HipTorqueLaw>([](const ParamValues&, const LawContext&) -> std::unique_ptr<HipTorqueLaw> {
    return nullptr;
  });
  registrar.add(std::move(law));
}
}  // namespace

VPPSIM_PLUGIN("test-unnamespaced", "1.0", registerLaws)
