// The stiffness of the dead loads at the bit: K_bit = -dQ_bit/dq of the force F and moment
// M (fixed in space: MultibodyModel::bit_force, bit_moment) acting on node 2 of the last
// beam, by its 12 coordinates (r, angles, w[0..5]).
//
// The loads are dead, but their generalised forces are not constant: node 2 sits at
// r + A (w[0..2] + L e_z), so its lever arm turns with the frame's angles and grows with
// w, and Q_angles = G^T (u2 x A^T F + A^T M), Q_w = (A^T F, A^T M). Under a compressive
// WOB it is what makes the free end buckle by itself (README "The free end"): on
// bench_buckling (350 kN) it is -19 939 N/m along the end mode, and without it in the
// matrix the stability analysis saw a twist of the whole string (the last beam's spin
// swings its bent node 2 under the 350 kN) at -0.094 N/m where the forces' own derivative
// along that mode is +0.919 N/m. The assembly adds it to the last beam's diagonal block of
// every matrix (Newton's and the stability analysis's alike). A conservative load: K_bit
// is the Hessian of -F . node2(q) (with M = 0) and symmetric at any q.
#pragma once

#include <Eigen/Dense>

#include "system_model.h"

namespace tdsim::multibody {

// K_bit at the last beam's coordinates q (12 x 12; zero without bit loads).
Eigen::MatrixXd bit_load_stiffness(const MultibodyModel& model, const double* q);

}  // namespace tdsim::multibody
