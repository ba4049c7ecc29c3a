// lab.trunk_pd: a stance hip-torque law for vppsim, built out of its tree
// (docs/plugins.md). A PD controller of the trunk's pitch: in stance the hip
// pushes the trunk towards phi_ref,
//
//   tau = kp (phi_ref - phi) - kd dphi/dt                      (N m)
//
// with phi the trunk angle (counter-clockwise from +x, 90deg upright) and
// tau counter-clockwise on the trunk. Unlike vppsim's hzd law it does not
// cancel the trunk's dynamics (no inertia, no leg force in the law), which is
// why its gains are torques per radian: a researcher's first controller,
// kept small so that the plugin's parts stand out.
//
// Sensors: the trunk angle and rate only; the SignalView throws if the law
// reads anything else. Parameters, declared as vppsim's own laws declare
// theirs, so the scenario reader checks them and `vppsim list` shows them:
//   kp       N m/rad    2000     [0, 1e5]
//   kd       N m s/rad  300      [0, 1e4]
//   phi_ref  rad        90deg    (0, 180deg)
#include <memory>

#include <vppsim/plugin.h>

namespace {
using namespace vppsim;

constexpr double kPi = 3.14159265358979323846;

class TrunkPd : public HipTorqueLaw {
 public:
  TrunkPd(double kp, double kd, double phi_ref) : kp_(kp), kd_(kd), phi_ref_(phi_ref) {}
  static constexpr SensorSet kSensors = kTrunkAngle | kTrunkRate;
  SensorSet sensors() const override { return kSensors; }
  // Const and without state: a sweep calls the laws of its points from
  // several threads (<vppsim/plugin.h>).
  double stanceTorque(const SignalView& s) const override {
    return kp_ * (phi_ref_ - s.trunkAngle()) - kd_ * s.trunkRate();
  }

 private:
  double kp_, kd_, phi_ref_;
};

void registerLaws(PluginRegistrar& registrar) {
  LawEntry law;
  law.name = "lab.trunk_pd";
  law.summary = "PD control of the trunk angle in stance (example plugin, docs/plugins.md)";
  law.sensors = TrunkPd::kSensors;
  law.params = {
      {"kp", Unit::NewtonMeterPerRadian, 2000.0, Range::closed(0.0, 1e5), "hip torque per radian of trunk error"},
      {"kd", Unit::NewtonMeterSecondPerRadian, 300.0, Range::closed(0.0, 1e4),
       "hip torque per rad/s of trunk rate"},
      {"phi_ref", Unit::Radian, kPi / 2, Range::open(0.0, kPi),
       "desired trunk angle, counter-clockwise from +x; 90deg is upright"},
  };
  law.make = Factory<HipTorqueLaw>([](const ParamValues& p, const LawContext&) {
    return std::make_unique<TrunkPd>(p.at("kp"), p.at("kd"), p.at("phi_ref"));
  });
  registrar.add(std::move(law));
}
}  // namespace

VPPSIM_PLUGIN("lab-trunk-pd", LAB_TRUNK_PD_VERSION, registerLaws)
