// Cholesky factorisation of the symmetric part of the assembly's last matrix, in the
// length-scaled coordinates of tangent_stiffness.h and shifted: A = S (M + M^T) S / 2 -
// sigma I (M the Newton matrix, S = diag(1 / coordinate length)), block by block along the
// string. A is block tridiagonal like M (beam i + 1 couples to beam i through its 6 frame
// coordinates only), so its Cholesky factor has no fill outside the blocks: P_0 = D_0,
// P_(i+1) = D_(i+1) - B_i P_i^-1 B_i^T (in the 6 x 6 frame corner), B_i the coupling rows
// of beam i + 1. It exists exactly when A is positive definite: the factorisation is the
// stability analysis's certificate (and the static descent's test), and its solves are the
// shift-invert operation of the eigensolver. The held coordinates (the top frame) take
// held_diagonal - sigma on the diagonal.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "system_assembly.h"

namespace tdsim::multibody {

class SymmetricBlockCholesky {
 public:
  explicit SymmetricBlockCholesky(const MultibodyModel& model);

  // Factors A (above) from the last matrix evaluation of sys; false if A is not positive
  // definite (or not finite).
  bool factor(const SystemAssembly& sys, const std::vector<double>& scale, double held_diagonal, double sigma);
  // out = A^-1 in (in and out of the model's size; may alias).
  void solve(const double* in, double* out) const;
  int size() const { return n_; }

 private:
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 24, 24>;
  using Coupling = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, 24, 6>;  // n_i x 6
  int n_ = 0, nb_ = 0;
  std::vector<int> offsets_, sizes_;
  std::vector<Eigen::LLT<Block>> pivots_;  // of P_i
  std::vector<Coupling> couplings_;        // B_i^T (n_i x 6)
  std::vector<Coupling> solved_;           // P_i^-1 B_i^T
  mutable std::vector<double> work_;
};

}  // namespace tdsim::multibody
