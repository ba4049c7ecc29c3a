// Estimating the virtual pivot point (VPP) from stance ground reaction
// forces: [P2] II.C and Appendix B (eqs. 16-19), with the paper's definition
// of the VPP ("the single point at which the total transferred angular
// momentum remains constant and the sum-of-squares difference to the original
// angular momentum over time is minimal, if the GRF is applied at exactly
// this point").
//
// Frame (the physical reading of eqs. 16-17). For sample i with CoM q_i,
// trunk angle phi_i, centre of pressure (foot point) f_i and GRF G_i, all in
// the ground frame, the CoM-centred trunk frame has its origin at the CoM,
// first axis the trunk axis t = (cos phi, sin phi) (hip -> CoM, so "above the
// CoM" of an upright trunk is +first axis) and second axis
// n_t = (-sin phi, cos phi), t turned CCW by pi/2. Coordinates in it are the
// proper rotation R(-phi):
//     c_i = R(-phi_i) (f_i - q_i),   F_i = R(-phi_i) G_i,
//     R(-phi) = [ cos phi  sin phi ; -sin phi  cos phi ],  det = 1.
// Printed eqs. 16-17 use the rows (sin phi, -cos phi) and (cos phi, -sin phi):
// determinant cos^2 phi - sin^2 phi = cos 2phi, not a rotation, and for an
// upright trunk the second coordinate is -(y_f - y), the foot *above* the
// CoM. The first row is -n_t (forward for an upright trunk); with the second
// row read as (cos phi, sin phi) = t the paper's frame is (x^c, y^c) =
// (-across, along), a proper rotation of ours by +pi/2. Rotations keep 2-D
// cross products, so every moment below equals the ground-frame one.
//
// Moments, eqs. 18-19. The moment about the CoM of F_i applied at c_i is
//     m_i = c_i x F_i = c_1 F_2 - c_2 F_1          (CCW positive, as the
// trunk's J phi'' = tau + (hip - CoM) x GRF in docs/conventions.md).
// Eq. 18 prints F^c x P^c = -m_i (sign only); eq. 19 prints
// tau = F_y^T Y - F_x^T X, which pairs F_y with y_f and is neither eq. 18
// summed (F_x^T Y - F_y^T X) nor a moment. Resolution: the physical m_i; its
// overall sign does not affect the estimate (the objective is a square).
//
// Estimate. The GRF applied at P instead of c_i transfers P x F_i; the
// difference to the original momentum is (c_i - P) x F_i, and P minimises
//     J(P) = sum_i ((c_i - P) x F_i)^2 = sum_i (m_i - (p_1 F_2,i - p_2 F_1,i))^2,
// linear least squares in P = (p_1, p_2) with rows a_i = (F_2,i, -F_1,i):
//     [ S22  -S12 ] [p_1]   [  sum m_i F_2,i ]
//     [ -S12  S11 ] [p_2] = [ -sum m_i F_1,i ],   S_jk = sum F_j,i F_k,i.
// Its determinant S11 S22 - S12^2 >= 0 (Cauchy-Schwarz) vanishes exactly when
// all forces are parallel: their lines then have no single intersection.
// This is the moment form the definition asks for: a line's miss is weighted
// by |F_i|^2, so the large mid-stance forces dominate and the small ones near
// touchdown and takeoff, whose directions are the least certain, count
// little. (Minimising the squared perpendicular distances would instead
// weight every line equally.) Eqs. 20-22 first restrict P to the line of
// constant total momentum, sum_i (c_i - P) x F_i = 0, and then minimise; the
// unconstrained minimum used here coincides with it whenever the lines meet
// in one point, and otherwise is the least-squares point of the definition's
// second condition without the first one imposed as a hard constraint.
//
// Assumptions: the samples are one (or several) stance phases sampled evenly
// in time, so the sum stands for the time integral of the definition; the
// sample time t is only checked and reported, not used as a weight. Samples
// with |GRF| < min_force are left out: the line of a vanishing force is
// undefined (touchdown, takeoff, flight rows).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace vppsim {

// One instant of stance, ground frame, SI: centre of pressure (foot point),
// GRF, CoM position and trunk angle phi (docs/conventions.md).
struct GrfSample {
  double t;
  double cop_x, cop_y;
  double grf_x, grf_y;
  double com_x, com_y;
  double trunk_angle;
};

// Values are NaN when !ok.
struct VppEstimate {
  bool ok = false;
  std::string failure;  // why there is no estimate, when !ok
  // VPP in the CoM-centred trunk frame (m): along the trunk axis (positive
  // above the CoM for an upright trunk) and along n_t (CCW from the trunk
  // axis; backwards, -x, for an upright trunk).
  double along = std::numeric_limits<double>::quiet_NaN();
  double across = std::numeric_limits<double>::quiet_NaN();
  double r_vpp = std::numeric_limits<double>::quiet_NaN();  // |CoM -> VPP| (m)
  // CCW angle from the trunk axis to CoM -> VPP (rad), the VPP angle gamma:
  // VPP = CoM + r_vpp (cos(phi + gamma), sin(phi + gamma)); 0 when r_vpp = 0.
  double gamma = std::numeric_limits<double>::quiet_NaN();
  // Perpendicular distances |(c_i - P) x F_i| / |F_i| of the used GRF lines
  // from the VPP (m): RMS and maximum, how tightly the lines pass around it.
  double rms_miss = std::numeric_limits<double>::quiet_NaN();
  double max_miss = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;  // samples used (|GRF| >= min_force)
};

// Least-squares VPP of the samples (see above). Not ok, with the reason in
// failure, when fewer than 2 samples have |GRF| >= min_force or the used
// forces are parallel (relative determinant (S11 S22 - S12^2) / (S11 + S22)^2
// below 1e-12, i.e. a spread of directions under about 2e-6 rad). Throws
// std::invalid_argument for a non-finite field, a sample time below its
// predecessor's, or min_force negative or non-finite.
VppEstimate estimateVpp(const std::vector<GrfSample>& samples, double min_force = 50.0);

}  // namespace vppsim
