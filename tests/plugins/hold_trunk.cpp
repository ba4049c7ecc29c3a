// A test plugin: one stance hip-torque law, test.hold_trunk, a spring that
// holds the trunk upright. Built twice by tests/CMakeLists.txt, as
// test_plugin_hold_trunk and test_plugin_hold_trunk_again, so that loading
// both shows the name clash refused (tests/test_plugins.cpp).
#include <memory>

#include <vppsim/plugin.h>

namespace {
using namespace vppsim;

class HoldTrunk : public HipTorqueLaw {
 public:
  explicit HoldTrunk(double stiffness) : stiffness_(stiffness) {}
  static constexpr SensorSet kSensors = kTrunkAngle;
  SensorSet sensors() const override { return kSensors; }
  double stanceTorque(const SignalView& s) const override { return stiffness_ * (kUpright - s.trunkAngle()); }

 private:
  static constexpr double kUpright = 1.5707963267948966;
  double stiffness_;
};

void registerLaws(PluginRegistrar& registrar) {
  LawEntry law;
  law.name = "test.hold_trunk";
  law.summary = "a spring from the trunk to upright (a test plugin)";
  law.sensors = HoldTrunk::kSensors;
  law.params = {{"stiffness", Unit::NewtonMeterPerRadian, 1000.0, Range::closed(0.0, 1e5),
                 "torque per radian of trunk angle from upright"}};
  law.make = Factory<HipTorqueLaw>(
      [](const ParamValues& p, const LawContext&) { return std::make_unique<HoldTrunk>(p.at("stiffness")); });
  registrar.add(std::move(law));
}
}  // namespace

VPPSIM_PLUGIN("test-hold-trunk", "1.0", registerLaws)
