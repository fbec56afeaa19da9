// The Newton matrix of a chain of beams is block tridiagonal: beam i couples to beams
// i - 1 and i + 1 only, through the 6 frame coordinates of the lower beam. This solver
// factors it block by block, from both ends at once (block_elimination.h).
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

#include "block_elimination.h"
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
  void multiply(const double* x, double* y) const;  // y = A x from the blocks

  const BlockTridiagonalMatrix& matrix_;
  int threads_;
  std::unique_ptr<LinearSolver> fallback_;
  bool fallback_analyzed_ = false, fallback_factored_ = false;
  std::vector<int> fallback_col_ptr_, fallback_row_index_;  // the pattern, for the fallback's analysis
  long fallbacks_ = 0;
  std::string error_;
  std::unique_ptr<BlockElimination> elimination_;
  AlignedVector work_, residual_, rhs_;
  AlignedVector fallback_values_;  // compressed columns of the matrix, for the fallback
};

}  // namespace tdsim::multibody
