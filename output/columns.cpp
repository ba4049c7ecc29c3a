// The column tables of the run's CSV files (output/columns.h). Numbers are
// written by formatNumber: the shortest text that reads back, integers as integers.
#include "output/columns.h"

#include <stdexcept>

#include "scenario/text_rules.h"

namespace vppsim {
namespace {

std::string num(double v) { return formatNumber(v); }

template <class Row>
int columnNumber(const std::vector<Column<Row>>& columns, const std::string& name, const char* table) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (name == columns[i].name) return static_cast<int>(i) + 1;
  throw std::logic_error(std::string(table) + " has no column " + name);
}

using Apex = Column<ApexRecord>;
const Apex kHop{"hop", [](const ApexRecord& a) { return std::to_string(a.hop); }};
const Apex kApexT{"t", [](const ApexRecord& a) { return num(a.t); }};
const Apex kApexY{"y", [](const ApexRecord& a) { return num(a.state.y); }};
const Apex kApexPhi{"phi", [](const ApexRecord& a) { return num(a.state.phi); }};
const Apex kApexVx{"vx", [](const ApexRecord& a) { return num(a.state.vx); }};
const Apex kApexPhidot{"phidot", [](const ApexRecord& a) { return num(a.state.phidot); }};
const Apex kPhiLeg{"phi_leg", [](const ApexRecord& a) { return num(a.state.phi_leg); }};
const Apex kPhiLegRate{"phi_leg_rate", [](const ApexRecord& a) { return num(a.state.phi_leg_rate); }};
const Apex kGamma{"gamma", [](const ApexRecord& a) { return num(a.gamma); }};
const Apex kRestLength{"rest_length", [](const ApexRecord& a) { return num(a.rest_length); }};
const Apex kImpactLoss{"impact_loss", [](const ApexRecord& a) { return num(a.impact_loss); }};
}  // namespace

const std::vector<Column<TrajectorySample>>& trajectoryColumns() {
  using S = TrajectorySample;
  static const std::vector<Column<S>> columns = {
      {"t", [](const S& s) { return num(s.t); }},
      {"phase", [](const S& s) { return std::string(phaseName(s.phase)); }},
      {"x", [](const S& s) { return num(s.x); }},
      {"y", [](const S& s) { return num(s.y); }},
      {"phi", [](const S& s) { return num(s.phi); }},
      {"vx", [](const S& s) { return num(s.vx); }},
      {"vy", [](const S& s) { return num(s.vy); }},
      {"phidot", [](const S& s) { return num(s.phidot); }},
      {"leg_length", [](const S& s) { return num(s.leg_length); }},
      {"leg_angle", [](const S& s) { return num(s.leg_angle); }},
      {"leg_force", [](const S& s) { return num(s.leg_force); }},
      {"hip_torque", [](const S& s) { return num(s.hip_torque); }},
      {"grf_x", [](const S& s) { return num(s.grf_x); }},
      {"grf_y", [](const S& s) { return num(s.grf_y); }},
      {"foot_x", [](const S& s) { return num(s.foot_x); }},
      {"rest_length", [](const S& s) { return num(s.rest_length); }},
      {"vpp_angle", [](const S& s) { return num(s.vpp_angle); }},
      {"energy", [](const S& s) { return num(s.energy); }},
  };
  return columns;
}

const std::vector<Column<ApexRecord>>& apexColumns(ModelType type) {
  static const std::vector<Apex> tslip = {kHop,    kApexT,      kApexY, kApexPhi,
                                          kApexVx, kApexPhidot, kGamma, kRestLength};
  static const std::vector<Apex> xtslip = {kHop,    kApexT,      kApexY, kApexPhi,    kApexVx,    kApexPhidot,
                                           kPhiLeg, kPhiLegRate, kGamma, kRestLength, kImpactLoss};
  return type == ModelType::Xtslip ? xtslip : tslip;
}

const std::vector<Column<EventRecord>>& eventColumns() {
  using E = EventRecord;
  static const std::vector<Column<E>> columns = {
      {"t", [](const E& e) { return num(e.t); }},
      {"event", [](const E& e) { return std::string(e.event); }},
      {"hop", [](const E& e) { return std::to_string(e.hop); }},
  };
  return columns;
}

int trajectoryColumnNumber(const std::string& name) {
  return columnNumber(trajectoryColumns(), name, "trajectory.csv");
}

int apexColumnNumber(ModelType type, const std::string& name) {
  return columnNumber(apexColumns(type), name, "apex.csv");
}

}  // namespace vppsim
