// Design of VPPC-LQR ([P1] section 2.3.3, eqs. 3-13).
//
// 1. The hopper with the VPP held at gamma* (VPPC-FP, same model and laws
//    otherwise) is linearised at its fixed point S*:
//      dS_{k+1} = A_S dS_k + B_gamma (gamma_k - gamma*)            (eq. 3)
//    with A_S = dF/dS and B_gamma = dF/dgamma by central differences
//    (eqs. 5, 6; steps as in stability.h, 1e-4 rad for gamma). B_r = 0 at an
//    upright fixed point and is not used.
// 2. The apex height is decoupled (eq. 7): at in-place hopping the y row
//    and column of A_S vanish apart from lambda by symmetry, and B_gamma has
//    no y entry. Dropping them leaves X = [phi, xdot, phidot] (eq. 8) and
//    X_{k+1} = A X_k + B gamma_k (eq. 9). The largest dropped coupling is
//    reported, so a user sees when the decoupling does not hold.
// 3. Discrete LQR with Q = W^T W, W = diag(weights), and input weight R >= 0
//    (eq. 11; R = 0 is the paper's case) gives K (eqs. 12, 13).
//
// Units are SI and radians throughout: X = [rad, m/s, rad/s], gamma in
// rad. The weights multiply these units. A user who thinks of phi and
// phidot in degrees and wants the same trade-off must multiply those two
// weights by 180/pi (a weight w on degrees equals w * 180/pi on radians);
// the paper's W = diag(8, 1, 1) is used as written, on SI/radian states.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/apex_map.h"
#include "analysis/finite_difference.h"
#include "analysis/lqr.h"

namespace vppsim {

struct LqrDesignSettings {
  Eigen::VectorXd weights;   // diag(W) over X; empty: the law's request
  double r = 0;              // R
  double accuracy = 1e-10;   // integration accuracy of the linearisation
  Engine engine = Engine::Simbody;
  double gamma_step = 1e-4;  // rad
  NewtonSettings newton;
};

struct LqrDesign {
  bool ok = false;
  std::string failure;
  std::string summary_key;      // the law's LinearDesign::summary_key ("lqr"): its name in the results
  Eigen::VectorXd fixed_point;  // S* of the VPPC-FP map
  double residual = 0;          // max |F(S*) - S*|
  std::vector<int> states;      // indices of X in S
  std::vector<std::string> state_names;
  Eigen::MatrixXd A_full;       // A_S
  Eigen::VectorXd B_full;       // B_gamma
  Eigen::MatrixXd A, B, Q, R;   // eq. 9 and 11
  double dropped_coupling = 0;  // max |A_S(y, X)|, |A_S(X, y)|, |B_gamma(y)|
  EigenSummary open_loop;       // eig(A)
  LqrResult lqr;                // K, P, closed-loop eigenvalues
};

// The weights of [P1] (controllers/vpp_adaptation.h, lqrDefaultWeights).
Eigen::VectorXd defaultLqrWeights(const ApexLayout& layout);

// The slot whose law asks for a design step before the run
// (LawEntry::design and its `needed`); nullopt for none.
std::optional<Slot> designStepSlot(const ControlSelection& control);
// The design of a selected law (LawEntry::design); nullptr for none.
const LinearDesign* linearDesignOf(const LawSelection& law, Slot slot);

// Designs K for the hopper described by model and control: the law with a
// design step is replaced by its baseline_law (VPPC-FP) for the
// linearisation, and the fixed-point search starts at start. Empty weights:
// those the law's request gives for the model.
LqrDesign designLqr(const ModelParams& model, const ControlSelection& control, const Eigen::VectorXd& start,
                    const LqrDesignSettings& settings);

// The design settings a selection of the vpp_adaptation slot asks for (its
// request): r and the accuracy. The weights depend on the model, and
// designLqr asks for them.
LqrDesignSettings lqrDesignSettings(const LawSelection& law);

// control with the design's result (gain and reference) applied by the law.
ControlSelection withDesignedGain(ControlSelection control, const LqrDesign& design);

}  // namespace vppsim
