// The Newton matrix of a chain of beams is block tridiagonal: beam i couples to beams
// i - 1 and i + 1 only, through the 6 frame coordinates of the lower beam. This solver
// factors it block by block (dense LU with partial pivoting of each Schur-complemented
// diagonal block, no fill outside the blocks), from both ends at once: the upper half is
// eliminated downwards, the lower half upwards, and the two meet at the middle beam
// ("twisted" block elimination). The two halves are independent, so two threads factor
// and substitute them side by side; the split is the same whatever the number of threads,
// so the results are too.
//
// It factors the blocks of a BlockTridiagonalMatrix (block_tridiagonal_matrix.h: the
// assembly's, of its last matrix evaluation) directly; factor() ignores the compressed
// values it is given as a LinearSolver (the assembly need not write them). A solution
// whose residual is not small after one step of iterative refinement (block elimination
// pivots only within blocks) is recomputed by the fallback solver (KLU by default) on the
// same matrix, whose compressed-column values the solver then writes from the blocks into
// a buffer of its own; fallback_count() reports how often.
#pragma once

#include "aligned_vector.h"
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "block_tridiagonal_matrix.h"
#include "tdsim/linear_solver.h"

namespace tdsim::multibody {

class BlockTridiagonalSolver : public LinearSolver {
 public:
  // matrix: read at each factor(); it must outlive the solver.
  BlockTridiagonalSolver(const BlockTridiagonalMatrix& matrix, int threads, std::unique_ptr<LinearSolver> fallback);

  bool analyze(int n, const int* col_ptr, const int* row_index) override;
  bool factor(const double* values) override;
  bool solve(double* rhs_solution) override;
  std::string last_error() const override { return error_; }
  long fallback_count() const { return fallbacks_; }

 private:
  // Blocks of at most 24 x 24 (12 coordinates of node 2 and the frame plus 12 normal
  // modes) live on the stack: no allocation per factorisation.
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 24, 24>;
  using Coupling = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, 24, 6>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 24, 1>;

  void eliminate_down(int first, int last);  // blocks first..last-1 into last
  void eliminate_up(int first, int last);    // blocks last..first+1 into first
  void solve_blocks(double* x);
  void multiply(const double* x, double* y) const;  // y = A x from the blocks
  double row_sum_norm(int first, int last) const;   // of the block rows first..last-1

  const BlockTridiagonalMatrix& matrix_;
  int threads_;
  std::unique_ptr<LinearSolver> fallback_;
  bool fallback_analyzed_ = false, fallback_factored_ = false;
  std::vector<int> fallback_col_ptr_, fallback_row_index_;  // the pattern, for the fallback's analysis
  long fallbacks_ = 0;
  std::string error_;
  int nb_ = 0, middle_ = 0;
  std::vector<int> offsets_, sizes_;
  // Factored pivot blocks: S_i (upper half and the middle), T_i (lower half).
  std::vector<Eigen::PartialPivLU<Block>> lu_;
  // Upper half: X_i = S_i^-1 U_i (U_i: the 6 nonzero columns of A(i, i+1)).
  // Lower half: Y_i = T_i^-1 L_(i-1) (L_(i-1)^T: the 6 nonzero rows of A(i, i-1)).
  std::vector<Coupling> coupling_;
  std::vector<Block> pivot_;  // the Schur-complemented diagonal blocks
  Eigen::Matrix<double, 6, 6> into_middle_from_above_;
  Block into_middle_from_below_;  // U_m W_(m+1)[0:6] Lr_m
  double norm_ = 0.0;             // infinity norm of the matrix
  std::vector<Vec> partial_;      // S_i^-1 g_i, T_i^-1 h_i of the solve
  AlignedVector work_, residual_, rhs_;
  AlignedVector fallback_values_;  // compressed columns of the matrix, for the fallback
};

}  // namespace tdsim::multibody
