// Plain planar geometry shared by the models and the writers (no Simbody).
#pragma once

namespace vppsim {

struct Point2 {
  double x = 0, y = 0;
};

// A hopper of a trunk and a leg with mass (XTSLIP, [P1] 2.1.2): the trunk
// CoM lies at r_t e_t from the hip along the trunk axis e_t, the leg CoM at
// r_l e_l, and the whole-body CoM is the trunk CoM - w (r_t e_t + r_l e_l)
// with w = m_l / m. trunkComOffset is trunk CoM - whole-body CoM, computed
// in the operation order of XtslipModel::setApex: that order feeds the
// apex states, so every user of it must share it.
inline Point2 trunkComOffset(double leg_mass_fraction, double trunk_hip_to_com, Point2 trunk_axis,
                             double leg_hip_to_com, Point2 leg_axis) {
  const double w = leg_mass_fraction;
  return {w * (trunk_hip_to_com * trunk_axis.x + leg_hip_to_com * leg_axis.x),
          w * (trunk_hip_to_com * trunk_axis.y + leg_hip_to_com * leg_axis.y)};
}

// The hip from the whole-body CoM: trunk CoM - r_t e_t.
inline Point2 hipFromCom(Point2 com, double leg_mass_fraction, double trunk_hip_to_com, Point2 trunk_axis,
                         double leg_hip_to_com, Point2 leg_axis) {
  const Point2 offset =
      trunkComOffset(leg_mass_fraction, trunk_hip_to_com, trunk_axis, leg_hip_to_com, leg_axis);
  return {com.x + offset.x - trunk_hip_to_com * trunk_axis.x,
          com.y + offset.y - trunk_hip_to_com * trunk_axis.y};
}

}  // namespace vppsim
