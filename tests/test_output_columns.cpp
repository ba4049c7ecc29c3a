// The output schema declared once (output/columns.h, output/output_files.h):
// the CSV headers are the ones the files have always had, gnuplot's column
// numbers come from the names, and the --force list holds every fixed name.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "output/columns.h"
#include "output/output_files.h"
#include "output/output_folder.h"

namespace vppsim {
namespace {

TEST(OutputColumns, HeadersAreTheFilesHeaders) {
  EXPECT_EQ(csvHeader(trajectoryColumns()),
            "t,phase,x,y,phi,vx,vy,phidot,leg_length,leg_angle,leg_force,hip_torque,grf_x,grf_y,"
            "foot_x,rest_length,vpp_angle,energy\n");
  EXPECT_EQ(csvHeader(apexColumns(ModelType::Tslip)), "hop,t,y,phi,vx,phidot,gamma,rest_length\n");
  EXPECT_EQ(csvHeader(apexColumns(ModelType::Xtslip)),
            "hop,t,y,phi,vx,phidot,phi_leg,phi_leg_rate,gamma,rest_length,impact_loss\n");
  EXPECT_EQ(csvHeader(eventColumns()), "t,event,hop\n");
}

TEST(OutputColumns, RowsUseTheResultNumberFormat) {
  ApexRecord a{3, 0.5, {1.125, 1.5, 0.25, -0.125}, 0.1, 1.0, 2.0};
  // 0.1 as 0.1: the shortest text that reads back to the same double.
  EXPECT_EQ(csvRow(apexColumns(ModelType::Tslip), a), "3,0.5,1.125,1.5,0.25,-0.125,0.1,1\n");
  const EventRecord e{1.25, "touchdown", 2};
  EXPECT_EQ(csvRow(eventColumns(), e), "1.25,touchdown,2\n");
}

TEST(OutputColumns, NumbersByName) {
  EXPECT_EQ(trajectoryColumnNumber("t"), 1);
  EXPECT_EQ(trajectoryColumnNumber("phase"), 2);
  EXPECT_EQ(trajectoryColumnNumber("phi"), 5);
  EXPECT_EQ(trajectoryColumnNumber("hip_torque"), 12);
  EXPECT_EQ(trajectoryColumnNumber("foot_x"), 15);
  EXPECT_EQ(apexColumnNumber(ModelType::Tslip, "phidot"), 6);
  EXPECT_EQ(apexColumnNumber(ModelType::Xtslip, "phi_leg_rate"), 8);
  EXPECT_EQ(apexColumnNumber(ModelType::Xtslip, "impact_loss"), 11);
  EXPECT_THROW(apexColumnNumber(ModelType::Tslip, "phi_leg"), std::logic_error);
  EXPECT_THROW(trajectoryColumnNumber("speed"), std::logic_error);
}

TEST(OutputFiles, ForceMayRemoveEveryFixedName) {
  const std::vector<std::string> expected = {
      "summary.json",         "apex.csv",       "events.csv",        "trajectory.csv",
      "compare.csv",          "sweep.csv",      "variants",          "plots.gp",
      "animation.gif",        "animation.gp",   "time_response.png", "apex_sequence.png",
      "hip_torque_angle.png", "gait_cycle.png", "grf_vpp.png",       "gnuplot.log"};
  EXPECT_EQ(resultEntries(), expected);
  for (const std::string& name : resultEntries()) EXPECT_TRUE(isResultEntryName(name)) << name;
  EXPECT_TRUE(isResultEntryName(files::kSweepPlotScript));
  EXPECT_FALSE(isResultEntryName("notes.txt"));
}

}  // namespace
}  // namespace vppsim
