// The columns of apex.csv, events.csv and trajectory.csv, declared once
// (their meaning: docs/conventions.md). The CSV writer writes the header and
// every row from these tables, the gnuplot scripts find a column's number by
// its name here, and the animation reads trajectory.csv by these names.
#pragma once

#include <string>
#include <vector>

#include "bodies/parameters.h"
#include "sim/hopper.h"

namespace vppsim {

// One column: its header name and the text of its cell in a row.
template <class Row>
struct Column {
  const char* name;
  std::string (*cell)(const Row&);
};

// t, phase, x, y, phi, vx, vy, phidot, leg_length, leg_angle, leg_force,
// hip_torque, grf_x, grf_y, foot_x, rest_length, vpp_angle, energy.
const std::vector<Column<TrajectorySample>>& trajectoryColumns();
// TSLIP: hop, t, y, phi, vx, phidot, gamma, rest_length; XTSLIP adds the
// leg's apex angle and rate after phidot, and impact_loss at the end.
const std::vector<Column<ApexRecord>>& apexColumns(ModelType type);
// t, event, hop.
const std::vector<Column<EventRecord>>& eventColumns();

// The header line of a table ("t,phase,x,...\n") and one row of it, cells
// separated by ','.
template <class Row>
std::string csvHeader(const std::vector<Column<Row>>& columns) {
  std::string line;
  for (const Column<Row>& c : columns) line += (line.empty() ? "" : ",") + std::string(c.name);
  return line + "\n";
}
template <class Row>
std::string csvRow(const std::vector<Column<Row>>& columns, const Row& row) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + columns[i].cell(row);
  return line + "\n";
}

// The 1-based number of the named column, as gnuplot counts them; throws
// std::logic_error for a name the table does not have.
int trajectoryColumnNumber(const std::string& name);
int apexColumnNumber(ModelType type, const std::string& name);

}  // namespace vppsim
